#include "film/film_file.h"

#include <cstring>
#include <filesystem>
#include <fstream>

#include "scene/content_hash.h"
#include "scene/error.h"
#include "scene/file_bytes.h"

namespace hollow {
namespace {

constexpr char kMagic[8] = {'H', 'O', 'L', 'L', 'O', 'W', 'F', 'M'};

struct Header {
    char magic[8];
    std::uint32_t version;
    std::uint32_t width;
    std::uint32_t height;
    std::uint32_t firstSample;
    std::uint32_t endSample;
    std::uint32_t learnedBytes;  // version 2: the learned state after the squares (version 1: none)
    std::uint64_t renderKey;
    std::uint64_t checksum;  // of the payload: sums, squares, then the learned state
};
static_assert(sizeof(Header) == 48, "film file header layout");

std::uint64_t checksum(const FilmSums& film) {
    Hash h;
    h.bytes(film.sum.data(), film.sum.size() * sizeof(glm::dvec4));
    h.bytes(film.squares.data(), film.squares.size() * sizeof(glm::dvec4));
    h.bytes(film.learned.data(), film.learned.size());
    return h.result();
}

}  // namespace

void writeFilmFile(const std::string& path, const FilmFile& file) {
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof kMagic);
    h.version = kFilmFileVersion;
    h.width = file.film.width;
    h.height = file.film.height;
    h.firstSample = file.firstSample;
    h.endSample = file.endSample;
    h.renderKey = file.renderKey;
    h.learnedBytes = std::uint32_t(file.film.learned.size());
    h.checksum = checksum(file.film);
    std::string temp = path + ".partial";
    {
        std::ofstream out(temp, std::ios::binary);
        out.write(reinterpret_cast<const char*>(&h), sizeof h);
        out.write(reinterpret_cast<const char*>(file.film.sum.data()), std::streamsize(file.film.sum.size() * sizeof(glm::dvec4)));
        out.write(reinterpret_cast<const char*>(file.film.squares.data()),
                  std::streamsize(file.film.squares.size() * sizeof(glm::dvec4)));
        out.write(reinterpret_cast<const char*>(file.film.learned.data()), std::streamsize(file.film.learned.size()));
        if (!out) {
            throw std::runtime_error(path + ": cannot write the film file");
        }
    }
    std::filesystem::rename(temp, path);
}

FilmFile readFilmFile(const std::string& path) {
    const std::optional<std::string> file = readFileBytes(path);
    if (!file) {
        throw InputError(path, "film file", "cannot be opened");
    }
    const std::string& data = *file;
    Header h{};
    if (data.size() < sizeof h || std::memcmp(data.data(), kMagic, sizeof kMagic) != 0) {
        throw InputError(path, "header", "not a Hollow film file");
    }
    std::memcpy(&h, data.data(), sizeof h);
    if (h.version != kFilmFileVersion && h.version != 1) {
        throw InputError(path, "header", "film file version " + std::to_string(h.version) + ", expected " +
                                             std::to_string(kFilmFileVersion));
    }
    const std::size_t pixels = std::size_t(h.width) * h.height;
    const std::size_t learned = h.version == 1 ? 0 : h.learnedBytes;
    if (h.width == 0 || h.height == 0 || h.width > 16384 || h.height > 16384 || h.endSample < h.firstSample ||
        data.size() != sizeof h + 2 * pixels * sizeof(glm::dvec4) + learned) {
        throw InputError(path, "header", "size " + std::to_string(data.size()) + " bytes does not match a " +
                                             std::to_string(h.width) + "x" + std::to_string(h.height) +
                                             " film (truncated or corrupt)");
    }
    FilmFile f;
    f.renderKey = h.renderKey;
    f.firstSample = h.firstSample;
    f.endSample = h.endSample;
    f.film = emptyFilm(h.width, h.height);
    std::memcpy(f.film.sum.data(), data.data() + sizeof h, pixels * sizeof(glm::dvec4));
    std::memcpy(f.film.squares.data(), data.data() + sizeof h + pixels * sizeof(glm::dvec4), pixels * sizeof(glm::dvec4));
    const char* learnedStart = data.data() + sizeof h + 2 * pixels * sizeof(glm::dvec4);
    f.film.learned.assign(learnedStart, learnedStart + learned);
    if (checksum(f.film) != h.checksum) {
        throw InputError(path, "payload", "checksum mismatch (corrupt film file)");
    }
    return f;
}

}  // namespace hollow
