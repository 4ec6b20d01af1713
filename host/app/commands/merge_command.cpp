// `hollow merge`: adds the films of shards rendered with `--samples A:B --film F` (same scene and
// settings, disjoint sample ranges) and writes the image of all their samples, exactly as one render of
// those samples would (sums are in double, added in sample order). Every overlap and every missing range
// is named and refused; --allow-partial merges what exists.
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
    std::uint32_t spp = 0;  // the render's samples per pixel: 0..spp-1 must all be in a shard
    bool allowPartial = false;
};

struct Shard {
    FilmFile file;
    std::string path;
};

std::string range(std::uint32_t first, std::uint32_t end) {
    return end == first + 1 ? "sample " + std::to_string(first)
                            : "samples " + std::to_string(first) + " to " + std::to_string(end - 1);
}

// Shards sorted by their first sample; every one of the first one's render (else InputError).
std::vector<Shard> readShards(const std::vector<std::string>& paths) {
    std::vector<Shard> shards;
    for (const std::string& p : paths) shards.push_back({readFilmFile(p), p});
    std::sort(shards.begin(), shards.end(),
              [](const Shard& a, const Shard& b) { return a.file.firstSample < b.file.firstSample; });
    for (const Shard& s : shards) {
        if (s.file.renderKey != shards.front().file.renderKey) {
            throw InputError(s.path, "film", "rendered from another scene or with other settings than " +
                                                 shards.front().path);
        }
    }
    return shards;
}

// Every overlap between shards (always refused: samples would count twice), then every range of
// [0, spp) that no shard holds (refused unless allowPartial), each named.
void checkCoverage(const std::vector<Shard>& shards, std::uint32_t spp, bool allowPartial) {
    std::vector<std::string> overlaps, missing;
    std::uint32_t covered = 0;  // samples [0, covered) are accounted for
    const Shard* last = nullptr;
    for (const Shard& s : shards) {
        if (last && s.file.firstSample < last->file.endSample) {
            overlaps.push_back(s.path + " (" + range(s.file.firstSample, s.file.endSample) + ") overlaps " + last->path +
                               " (" + range(last->file.firstSample, last->file.endSample) + ")");
        }
        if (s.file.firstSample > covered) missing.push_back(range(covered, s.file.firstSample));
        covered = std::max(covered, s.file.endSample);
        last = &s;
    }
    if (spp > covered) missing.push_back(range(covered, spp));
    std::string problems;
    for (const std::string& o : overlaps) problems += "\n  " + o;
    if (!allowPartial) {
        for (const std::string& m : missing) problems += "\n  " + m + " in no shard";
    }
    if (!problems.empty()) {
        throw InputError("merge", "shards", "cannot be merged:" + problems +
                                                (overlaps.empty() ? "\n(--allow-partial merges the samples that exist)" : ""));
    }
    for (const std::string& m : missing) std::fprintf(stderr, "warning: %s in no shard (--allow-partial)\n", m.c_str());
}

// The shards' sums; not what they learned, which no later render could continue from.
FilmFile mergeShards(const std::vector<Shard>& shards) {
    FilmFile merged = shards.front().file;
    merged.film.learned.clear();
    for (std::size_t i = 1; i < shards.size(); ++i) {
        accumulate(merged.film, shards[i].file.film);
        merged.endSample = shards[i].file.endSample;
    }
    return merged;
}

std::uint32_t sampleCount(const std::vector<Shard>& shards) {
    std::uint32_t n = 0;
    for (const Shard& s : shards) n += s.file.endSample - s.file.firstSample;
    return n;
}

int runMerge(const MergeArgs& a) {
    for (const std::string& out : a.outputs) checkImagePath(out);
    std::vector<Shard> shards = readShards(a.films);
    checkCoverage(shards, a.spp, a.allowPartial);
    const std::uint32_t samples = sampleCount(shards);
    FilmFile merged = mergeShards(shards);
    const bool contiguous = samples == merged.endSample - merged.firstSample;
    if (!a.film.empty() && !contiguous) {
        throw InputError(a.film, "film", "not written: the shards' samples are not one range, and a film holds one");
    }
    Image image = filmMean(merged.film);
    for (const std::string& out : a.outputs) {
        writeImage(out, image);
        std::fprintf(stderr, "wrote %s\n", out.c_str());
    }
    if (!a.film.empty()) {
        writeFilmFile(a.film, merged);
        std::fprintf(stderr, "wrote %s (%s)\n", a.film.c_str(), range(merged.firstSample, merged.endSample).c_str());
    }
    const std::uint32_t total = std::max(a.spp, merged.endSample);
    std::fprintf(stderr, "merged %zu films: %u of %u samples per pixel\n", shards.size(), samples, total);
    return 0;
}

}  // namespace

Action addMergeCommand(CLI::App& app) {
    auto args = std::make_shared<MergeArgs>();
    CLI::App* cmd = app.add_subcommand("merge", "Combine the .film files of shards (render --samples A:B --film F)");
    cmd->add_option("films", args->films, "Film files of the shards, in any order")->required()->check(CLI::ExistingFile);
    cmd->add_option("--out", args->outputs, "Output image, .exr or .png; repeatable")->required();
    cmd->add_option("--film", args->film, "Also write the merged film (to merge further or --resume)");
    cmd->add_option("--spp", args->spp,
                    "Samples per pixel of the whole render: samples 0 to N-1 must all be in some shard (default: "
                    "up to the last shard's end)");
    cmd->add_flag("--allow-partial", args->allowPartial,
                  "Merge the samples that exist even where some range is in no shard (overlaps are always refused); "
                  "the image is unbiased, with fewer samples");
    return [args]() { return runMerge(*args); };
}

}  // namespace hollow
