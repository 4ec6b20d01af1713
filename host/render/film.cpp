#include "film.h"

namespace hollow {

Image filmMean(const FilmSums& film) {
    Image image;
    image.width = film.width;
    image.height = film.height;
    image.pixels.resize(film.sum.size());
    for (std::size_t i = 0; i < film.sum.size(); ++i) {
        float n = film.sum[i].w;
        image.pixels[i] = n > 0.0f ? glm::vec3(film.sum[i]) / n : glm::vec3(0.0f);
    }
    return image;
}

}  // namespace hollow
