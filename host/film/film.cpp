#include "film/film.h"

#include <stdexcept>
#include <string>

namespace hollow {

Image filmMean(const FilmSums& film) {
    Image image;
    image.width = film.width;
    image.height = film.height;
    image.pixels.resize(film.sum.size());
    for (std::size_t i = 0; i < film.sum.size(); ++i) {
        double n = film.sum[i].w;
        image.pixels[i] = n > 0.0 ? glm::vec3(glm::dvec3(film.sum[i]) / n) : glm::vec3(0.0f);
    }
    return image;
}

FilmSums emptyFilm(std::uint32_t width, std::uint32_t height) {
    FilmSums film;
    film.width = width;
    film.height = height;
    film.sum.assign(std::size_t(width) * height, glm::dvec4(0.0));
    film.squares = film.sum;
    return film;
}

void accumulate(FilmSums& a, const FilmSums& b) {
    if (a.width != b.width || a.height != b.height) {
        throw std::runtime_error("films of " + std::to_string(a.width) + "x" + std::to_string(a.height) + " and " +
                                 std::to_string(b.width) + "x" + std::to_string(b.height) + " cannot be combined");
    }
    for (std::size_t i = 0; i < a.sum.size(); ++i) {
        a.sum[i] += b.sum[i];
        a.squares[i] += b.squares[i];
    }
}

}  // namespace hollow
