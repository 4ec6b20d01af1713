// `hollow merge`: adds the films of shards rendered with `--samples A:B --film F` (same scene and
// settings, disjoint sample ranges) and writes the image of all their samples, exactly as one render of
// those samples would (sums are in double, added in sample order).
#include <algorithm>
#include <cstdio>
#include <memory>

#include "app/commands/commands.h"
#include "scene/error.h"
#include "film/film_file.h"

namespace hollow {
namespace {

struct MergeArgs {
    std::vector<std::string> films;
    std::vector<std::string> outputs;
    std::string film;
};

FilmFile mergeFilms(const std::vector<std::string>& paths) {
    std::vector<std::pair<FilmFile, std::string>> shards;
    for (const std::string& p : paths) shards.push_back({readFilmFile(p), p});
    std::sort(shards.begin(), shards.end(),
              [](const auto& a, const auto& b) { return a.first.firstSample < b.first.firstSample; });
    FilmFile merged = shards.front().first;
    for (std::size_t i = 1; i < shards.size(); ++i) {
        const auto& [f, path] = shards[i];
        if (f.renderKey != merged.renderKey) {
            throw InputError(path, "film", "rendered from another scene or with other settings than " +
                                               shards.front().second);
        }
        if (f.firstSample < merged.endSample) {
            throw InputError(path, "film", "samples " + std::to_string(f.firstSample) + " to " +
                                               std::to_string(f.endSample - 1) + " overlap " + shards[i - 1].second);
        }
        if (f.firstSample > merged.endSample) {
            std::fprintf(stderr, "warning: samples %u to %u are in no shard; the image is unbiased, the merged "
                                 "film's range is not contiguous\n", merged.endSample, f.firstSample - 1);
        }
        accumulate(merged.film, f.film);
        merged.endSample = f.endSample;
    }
    return merged;
}

int runMerge(const MergeArgs& a) {
    for (const std::string& out : a.outputs) checkImagePath(out);
    FilmFile merged = mergeFilms(a.films);
    Image image = filmMean(merged.film);
    for (const std::string& out : a.outputs) {
        writeImage(out, image);
        std::fprintf(stderr, "wrote %s\n", out.c_str());
    }
    if (!a.film.empty()) {
        writeFilmFile(a.film, merged);
        std::fprintf(stderr, "wrote %s (samples %u to %u)\n", a.film.c_str(), merged.firstSample, merged.endSample - 1);
    }
    std::fprintf(stderr, "merged %zu films: samples %u to %u\n", a.films.size(), merged.firstSample,
                 merged.endSample - 1);
    return 0;
}

}  // namespace

Action addMergeCommand(CLI::App& app) {
    auto args = std::make_shared<MergeArgs>();
    CLI::App* cmd = app.add_subcommand("merge", "Combine the .film files of shards (render --samples A:B --film F)");
    cmd->add_option("films", args->films, "Film files of the shards, in any order")->required()->check(CLI::ExistingFile);
    cmd->add_option("--out", args->outputs, "Output image, .exr or .png; repeatable")->required();
    cmd->add_option("--film", args->film, "Also write the merged film (to merge further or --resume)");
    return [args]() { return runMerge(*args); };
}

}  // namespace hollow
