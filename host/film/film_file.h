// A film on disk: the running sums of a range of samples, with what made them. `hollow render --film`
// writes one at the end and when interrupted (a checkpoint), `--resume` continues one, and `hollow merge`
// adds shards rendered with `--samples A:B`. Format version, size and a payload checksum are checked;
// files are written under a temporary name and renamed.
#pragma once
#include <cstdint>
#include <string>

#include "film/film.h"

namespace hollow {

// 2 added the learned state (FilmSums::learned); version 1 files are read as having none.
inline constexpr std::uint32_t kFilmFileVersion = 2;

struct FilmFile {
    std::uint64_t renderKey = 0;   // render_key.h: only films of the same render combine
    std::uint32_t firstSample = 0; // the samples [firstSample, endSample) are in the sums
    std::uint32_t endSample = 0;
    FilmSums film;
};

void writeFilmFile(const std::string& path, const FilmFile& file);
// Throws InputError naming the file and what is wrong (missing, not a film, other version, truncated,
// corrupt).
FilmFile readFilmFile(const std::string& path);

}  // namespace hollow
