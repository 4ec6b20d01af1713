#include "app/bench/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace hollow {
namespace {

// The paper's Table 1 (seconds to MSE 100 and 40, standard PT / skeleton) and Table 2 (grid, time,
// memory), for the scenes we have counterparts of (method.md sections 2 and 5).
struct PaperRow {
    double pt100, skeleton100, pt40, skeleton40;
    const char* grid;
    const char* precompute;
};
const std::map<std::string, PaperRow>& paperRows() {
    static const std::map<std::string, PaperRow> rows = {
        {"corridor-1", {145, 57, 434, 260, "93x205x250", "13 s, 18 MB"}},
        {"corridor-2", {301, 156, 924, 628, "93x205x250", "13 s, 18 MB"}},
        {"sponza", {881, 826, 2678, 2570, "210x308x500", "30 s, 130 MB"}},
    };
    return rows;
}

std::string seconds(double s) {
    char text[32];
    if (s < 0.0) return "—";
    std::snprintf(text, sizeof text, s < 10.0 ? "%.2f" : "%.1f", s);
    return text;
}

std::string ratio(double baseline, double value) {
    char text[32];
    if (baseline < 0.0 || value <= 0.0) return "—";
    std::snprintf(text, sizeof text, "%.2fx", baseline / value);
    return text;
}

std::string number(double v, const char* format) {
    char text[48];
    std::snprintf(text, sizeof text, format, v);
    return text;
}

// When the run's MSE against the truth reaches `mse`: its MSE against the reference includes the
// reference's own noise floor, so the measured curve must reach mse + floor.
double reach(const SceneBench& scene, const SamplerRun& run, double mse) {
    return secondsToReach(run.curve, mse + scene.reference.floor.mse8Bit);
}

// Speedup of `run` over `baseline` at both thresholds: "a / b".
std::string speedups(const SceneBench& scene, const SamplerRun* baseline, const SamplerRun& run) {
    if (!baseline) return "—";
    std::string out;
    for (double mse : kMseThresholds) {
        if (!out.empty()) out += " / ";
        out += ratio(reach(scene, *baseline, mse), reach(scene, run, mse));
    }
    return out;
}

// Every run's final point, its errors against the truth (the reference's floor taken off): the main
// run's, then its repeats'.
std::vector<ConvergencePoint> finals(const SamplerRun& run, const NoiseFloor& floor) {
    std::vector<ConvergencePoint> f;
    if (!run.curve.empty()) f.push_back(run.curve.back());
    f.insert(f.end(), run.repeats.begin(), run.repeats.end());
    for (ConvergencePoint& p : f) {
        p.mse8Bit = errorAgainstTruth(p.mse8Bit, floor.mse8Bit);
        p.relativeMse = errorAgainstTruth(p.relativeMse, floor.relativeMse);
    }
    return f;
}

// The floor of the metric `mse` picks.
double floorOf(const NoiseFloor& floor, double ConvergencePoint::*mse) {
    return mse == &ConvergencePoint::mse8Bit ? floor.mse8Bit : floor.relativeMse;
}

}  // namespace

const SamplerRun* findRun(const SceneBench& scene, const std::string& name) {
    for (const SamplerRun& r : scene.runs) {
        if (r.sampler.name == name) return &r;
    }
    return nullptr;
}

std::string equalTimeRatio(const SceneBench& scene, const SamplerRun* baseline, const SamplerRun& run,
                           double ConvergencePoint::*mse) {
    if (!baseline) return "—";
    const NoiseFloor& floor = scene.reference.floor;
    std::vector<ConvergencePoint> a = finals(*baseline, floor), b = finals(run, floor);
    if (a.empty() || a.size() != b.size()) return "—";
    double logSum = 0.0, low = 1e300, high = 0.0;
    bool uncertain = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!(a[i].*mse > 0.0) || !(b[i].*mse > 0.0)) return "— (floor)";
        uncertain = uncertain || std::min(a[i].*mse, b[i].*mse) < floorOf(floor, mse);
        double r = a[i].*mse / b[i].*mse;
        logSum += std::log(r);
        low = std::min(low, r);
        high = std::max(high, r);
    }
    std::string text = number(std::exp(logSum / double(a.size())), "%.2fx");
    if (a.size() > 1) text += " (" + number(low, "%.2f") + "-" + number(high, "%.2f") + ")";
    return uncertain ? text + "*" : text;
}

namespace {

void tableOne(std::ostream& md, const std::vector<SceneBench>& scenes) {
    md << "| scene | sampler | spp | MSE (8-bit) | MSE - floor | rel. MSE | s to MSE 100 | s to MSE 40 "
          "| speedup vs pt (100 / 40) | speedup vs pt+nee (100 / 40) | equal-time MSE ratio vs pt / vs pt+nee |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const SceneBench& s : scenes) {
        const SamplerRun* pt = findRun(s, "pt");
        const SamplerRun* nee = findRun(s, "pt+nee");
        for (const SamplerRun& r : s.runs) {
            const ConvergencePoint& last = r.curve.back();
            md << "| " << s.name << " | " << r.sampler.name << " | " << last.samples << " | "
               << number(last.mse8Bit, "%.2f") << " | " << number(errorAgainstTruth(last.mse8Bit, s.reference.floor.mse8Bit), "%.2f")
               << " | " << number(last.relativeMse, "%.3g") << " | " << seconds(reach(s, r, kMseThresholds[0]))
               << " | " << seconds(reach(s, r, kMseThresholds[1])) << " | " << speedups(s, pt, r) << " | "
               << speedups(s, nee, r) << " | " << equalTimeRatio(s, pt, r, &ConvergencePoint::mse8Bit) << " / "
               << equalTimeRatio(s, nee, r, &ConvergencePoint::mse8Bit) << " |\n";
        }
    }
    md << "\nThe paper (Table 1, its own machine and resolution; seconds, standard PT / skeleton):\n\n"
          "| scene | MSE 100 | MSE 40 | speedup (100 / 40) |\n|---|---|---|---|\n";
    for (const SceneBench& s : scenes) {
        auto it = paperRows().find(s.name);
        if (it == paperRows().end()) continue;
        const PaperRow& p = it->second;
        md << "| " << s.name << " | " << p.pt100 << " / " << p.skeleton100 << " | " << p.pt40 << " / " << p.skeleton40
           << " | " << ratio(p.pt100, p.skeleton100) << " / " << ratio(p.pt40, p.skeleton40) << " |\n";
    }
}

// The run's point at exactly `samples` spp, if it has one.
const ConvergencePoint* pointAt(const SamplerRun& run, std::uint32_t samples) {
    for (const ConvergencePoint& p : run.curve) {
        if (p.samples == samples) return &p;
    }
    return nullptr;
}

// Relative MSE of baseline over run at equal spp, at 1, 4, 16 and 64 spp (first round): "a / b / c / d".
std::string equalSppRatios(const SamplerRun* baseline, const SamplerRun& run) {
    std::string out;
    for (std::uint32_t spp : {1u, 4u, 16u, 64u}) {
        if (!out.empty()) out += " / ";
        const ConvergencePoint* a = baseline ? pointAt(*baseline, spp) : nullptr;
        const ConvergencePoint* b = pointAt(run, spp);
        out += a && b && b->relativeMse > 0.0 ? number(a->relativeMse / b->relativeMse, "%.2fx") : "—";
    }
    return out;
}

// Equal time against pt, pt+nee and pt+nee/grr (the unguided baselines) in both metrics, and equal spp
// against pt+nee and ppg+nee: what the guide field is worth, and what its prior is worth early.
void ratioTable(std::ostream& md, const std::vector<SceneBench>& scenes) {
    md << "| scene | sampler | equal-time 8-bit MSE ratio vs pt / pt+nee / pt+nee/grr | equal-time rel. MSE ratio vs "
          "pt / pt+nee / pt+nee/grr | rel. MSE ratio at 1 / 4 / 16 / 64 spp vs pt+nee | ... vs ppg+nee |\n"
          "|---|---|---|---|---|---|\n";
    for (const SceneBench& s : scenes) {
        const SamplerRun* pt = findRun(s, "pt");
        const SamplerRun* nee = findRun(s, "pt+nee");
        const SamplerRun* grr = findRun(s, "pt+nee/grr");
        const SamplerRun* ppg = findRun(s, "ppg+nee");
        for (const SamplerRun& r : s.runs) {
            md << "| " << s.name << " | " << r.sampler.name << " | ";
            for (double ConvergencePoint::*mse : {&ConvergencePoint::mse8Bit, &ConvergencePoint::relativeMse}) {
                md << equalTimeRatio(s, pt, r, mse) << " / " << equalTimeRatio(s, nee, r, mse) << " / "
                   << equalTimeRatio(s, grr, r, mse) << " | ";
            }
            md << equalSppRatios(nee, r) << " | " << equalSppRatios(ppg, r) << " |\n";
        }
    }
}

// The sweep (bench --sweep): equal-time 8-bit MSE of pt+nee over each sampler's, > 1 where it wins.
void sweepTable(std::ostream& md, const std::vector<SceneBench>& scenes) {
    md << "| scene | sampler | spp | MSE (8-bit) | rel. MSE | equal-time 8-bit MSE ratio vs pt+nee | "
          "equal-time rel. MSE ratio vs pt+nee |\n"
          "|---|---|---|---|---|---|---|\n";
    for (const SceneBench& s : scenes) {
        const SamplerRun* nee = findRun(s, "pt+nee");
        for (const SamplerRun& r : s.runs) {
            const ConvergencePoint& last = r.curve.back();
            md << "| " << s.name << " | " << r.sampler.name << " | " << last.samples << " | "
               << number(last.mse8Bit, "%.2f") << " | " << number(last.relativeMse, "%.3g") << " | "
               << equalTimeRatio(s, nee, r, &ConvergencePoint::mse8Bit) << " | "
               << equalTimeRatio(s, nee, r, &ConvergencePoint::relativeMse) << " |\n";
        }
    }
}

bool isSweep(const std::vector<SceneBench>& scenes) {
    return !scenes.empty() && findRun(scenes.front(), "c=0.1,s=2") != nullptr;
}

void tableTwo(std::ostream& md, const std::vector<SceneBench>& scenes) {
    if (scenes.empty()) return;
    md << "| scene | grid | void cells | nodes / edges / cycles |";
    std::string rule = "|---|---|---|---|";
    for (const StageReport& st : scenes.front().skeleton.stages) {
        md << " " << st.name << " s (MB) |";
        rule += "---|";
    }
    md << " total s | largest stage MB | paper |\n" << rule << "---|---|---|\n";
    for (const SceneBench& s : scenes) {
        const SkeletonPrecompute& k = s.skeleton;
        md << "| " << s.name << " | " << k.grid.size.x << "x" << k.grid.size.y << "x" << k.grid.size.z << " | "
           << k.voidCells << " | " << k.graph.nodes.size() << " / " << k.graph.edges.size() << " / "
           << k.graph.cycles() << " |";
        double total = 0.0;
        std::size_t largest = 0;
        for (const StageReport& st : k.stages) {
            md << " " << number(st.seconds, "%.3f") << " (" << number(double(st.bytes) / 1e6, "%.1f") << ") |";
            total += st.seconds;
            largest = std::max(largest, st.bytes);
        }
        auto it = paperRows().find(s.name);
        md << " " << number(total, "%.2f") << " | " << number(double(largest) / 1e6, "%.1f") << " | "
           << (it == paperRows().end() ? std::string("—") : std::string(it->second.grid) + ", " + it->second.precompute)
           << " |\n";
    }
}

void figures(std::ostream& md, const std::vector<SceneBench>& scenes) {
    for (const SceneBench& s : scenes) {
        md << "\n### " << s.name << "\n\n![convergence](" << s.name << "/convergence.png)\n\n![final images]("
           << s.name << "/figure.png)\n\nLeft to right: reference (" << s.reference.spp << " spp)";
        for (const SamplerRun& r : s.runs) {
            md << ", " << r.sampler.name << " (MSE " << number(r.curve.back().mse8Bit, "%.1f") << ")";
        }
        const Reference& ref = s.reference;
        md << ". Exposure " << number(ref.tonemap.exposure, "%.3g") << "; reference noise floor (from its halves): "
           << "8-bit MSE " << number(ref.floor.mse8Bit, "%.3g") << ", rel. MSE " << number(ref.floor.relativeMse, "%.3g")
           << ".\n";
    }
}

std::string quoted(const std::string& s) { return "'" + s + "'"; }

}  // namespace

void writeConvergenceCsv(const std::string& path, const SceneBench& scene) {
    std::ofstream out(path);
    out << "scene,sampler,nee,c,s,samples,seconds,mse_8bit,relative_mse\n";
    for (const SamplerRun& r : scene.runs) {
        for (const ConvergencePoint& p : r.curve) {
            out << scene.name << ',' << r.sampler.name << ',' << (r.sampler.spec.nee ? 1 : 0) << ',';
            if (r.sampler.spec.adaptive) {
                out << "auto,auto";
            } else {
                out << r.sampler.spec.lobeProbability() << ',' << r.sampler.spec.exponent;
            }
            out << ',' << p.samples << ',' << p.seconds << ',' << p.mse8Bit << ','
                << p.relativeMse << '\n';
        }
    }
    if (!out) throw std::runtime_error(path + ": cannot write CSV");
}

bool plotConvergence(const std::string& directory, const SceneBench& scene) {
    std::filesystem::path dir(directory);
    std::filesystem::path data = dir / "convergence.dat";
    std::filesystem::path script = dir / "convergence.gp";
    std::filesystem::path png = dir / "convergence.png";
    {
        std::ofstream out(data);
        for (const SamplerRun& r : scene.runs) {
            out << "# " << r.sampler.name << "\n";
            for (const ConvergencePoint& p : r.curve) out << p.seconds << ' ' << p.mse8Bit << ' ' << p.samples << '\n';
            out << "\n\n";  // a gnuplot data block per sampler
        }
    }
    {
        std::ofstream gp(script);
        gp << "set terminal pngcairo size 900,600 noenhanced\nset output " << quoted(png.string()) << "\n"
           << "set logscale xy\nset grid\nset key top right\nset xlabel 'rendering time (s)'\n"
           << "set ylabel 'MSE (8-bit tonemapped)'\nset title " << quoted(scene.name + ": MSE vs time") << "\n"
           << "plot ";
        for (std::size_t i = 0; i < scene.runs.size(); ++i) {
            gp << (i ? ", " : "") << quoted(data.string()) << " index " << i << " using 1:2 with linespoints title "
               << quoted(scene.runs[i].sampler.name);
        }
        gp << "\n";
    }
    std::string command = "gnuplot " + quoted(script.string()) + " 2>&1";
    if (std::system(command.c_str()) != 0 || !std::filesystem::exists(png)) {
        std::fprintf(stderr, "warning: gnuplot failed or is missing; %s not written (data in %s)\n",
                     png.string().c_str(), data.string().c_str());
        return false;
    }
    return true;
}

void writeFigure(const std::string& path, const SceneBench& scene) {
    constexpr std::uint32_t gap = 4;
    const Image& ref = scene.reference.image;
    std::vector<const Image*> images = {&ref};
    for (const SamplerRun& r : scene.runs) images.push_back(&r.final);
    Image strip;
    strip.width = std::uint32_t(images.size()) * (ref.width + gap) - gap;
    strip.height = ref.height;
    strip.pixels.assign(std::size_t(strip.width) * strip.height, glm::vec3(1.0f));
    for (std::size_t k = 0; k < images.size(); ++k) {
        for (std::uint32_t y = 0; y < ref.height; ++y) {
            for (std::uint32_t x = 0; x < ref.width; ++x) {
                strip.pixels[std::size_t(y) * strip.width + k * (ref.width + gap) + x] =
                    images[k]->pixels[std::size_t(y) * ref.width + x] * scene.reference.tonemap.exposure;
            }
        }
    }
    writeImage(path, strip);
}

void writeReport(const std::string& path, const BenchSetup& setup, const std::vector<SceneBench>& scenes) {
    std::ostringstream md;
    md << "# Hollow benchmark\n\nDevice: " << setup.device << ". " << setup.width << "x" << setup.height << ", "
       << seconds(setup.secondsPerSampler) << " s of rendering per sampler (equal time, same process), references "
       << setup.referenceSpp << " spp of bsdf + NEE on the " << setup.referenceBackend
       << " backend, skeleton grid " << setup.skeletonGrid << " cells on the longest axis.\n\n"
       << "Samplers: pt = BSDF sampling, no NEE (the paper's standard path tracing); pt+nee = BSDF sampling with "
          "NEE; skeleton = the paper's method (c = 1, no NEE); mis = one-sample balance heuristic of the skeleton "
          "lobe and the BSDF; mis+nee = the same with NEE; "
          "auto+nee = adaptive guiding with NEE (--c-skel auto: c and s per skeleton node, learned between "
          "samples); on the CPU backend also pt+nee/grr = pt+nee with guided roulette and splitting (from a "
          "field learned for its L_o alone), guide = the learned guide field on the skeleton's node regions with "
          "guided roulette, ppg = the same field over the scene with a uniform prior (practical path guiding), "
          "+nee with NEE, /trr with roulette by throughput instead. MSE is over 8-bit sRGB values (0..255) after the "
          "scene's exposure (its reference's mean luminance to 0.18); rel. MSE is (x - r)^2 / (r^2 + 0.01) on "
          "exposed linear values. Both are measured against the reference and so include its own noise floor "
          "(estimated from its two halves, below each figure); the seconds to reach an MSE are read where the "
          "measured 8-bit MSE reaches the threshold plus that floor, i.e. where the error against the truth "
          "reaches the threshold. Equal-time ratios compare the final errors against the truth: each measured "
          "MSE less the floor (* where one is below the floor itself, so the reference's noise is most of what "
          "was measured; — (floor) where one is within it: raise --reference-spp).";
    if (setup.repeats > 1) {
        md << " Every sampler ran " << setup.repeats << " times (seeds 0 to " << setup.repeats - 1
           << ", one round of all samplers per seed): ratios are the geometric mean over the rounds of each "
              "round's ratio, with their range; spp, MSEs, curves and images are the first round's.";
    }
    md << "\n\n";
    if (isSweep(scenes)) {
        md << "## Sweep of fixed (c, s) against adaptive guiding, all with NEE\n\n";
        sweepTable(md, scenes);
    } else {
        md << "## Table 1: seconds to reach an MSE\n\n";
        tableOne(md, scenes);
        md << "\n## Table 3: equal-time and equal-spp ratios (> 1: the row's sampler has the lower error)\n\n";
        ratioTable(md, scenes);
    }
    md << "\n## Table 2: skeleton precompute (single run, not cached)\n\n";
    tableTwo(md, scenes);
    md << "\n## Convergence and final images\n";
    figures(md, scenes);
    std::string temp = path + ".partial";
    std::ofstream(temp) << md.str();
    std::filesystem::rename(temp, path);
}

}  // namespace hollow
