// How a render samples each bounce: which sampler, whether it uses a guide, and with which parameters.
// The command line and the descriptor are parsed once into a SamplerSpec; `render`, `bench` and both
// integrators take it, and the kernels' frame flags are derived from it (integrator_settings.h).
// Adding a sampler: a value here, its row in samplers() (sampler_spec.cpp), and its sampling code in
// shaders/shared (path_vertex.h's continuePath, with its density in mixturePdf).
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace hollow {

enum class Sampler {
    Bsdf,      // BSDF sampling alone
    Skeleton,  // the paper's method: always the cos^s lobe toward the importance point (c = 1, biased)
    Mis,       // one-sample balance heuristic of the lobe (probability c) and the BSDF
    Guide,     // the learned guide field on the skeleton's node regions, from the skeleton's prior
    Ppg,       // the same learning on a spatial tree over the scene, uniform prior (Müller et al. 2017)
};

// One row of the sampler list.
struct SamplerInfo {
    Sampler sampler;
    const char* name;  // the --sampler value
    const char* help;  // for --help
    bool usesSkeleton; // needs the skeleton precompute (falls back to bsdf without one)
    float lobeProbability;  // c the sampler always uses, or kProbabilityFromSpec (SamplerSpec::probability)
};
inline constexpr float kProbabilityFromSpec = -1.0f;

// Every sampler, in --help's order.
const std::vector<SamplerInfo>& samplers();
const SamplerInfo& samplerInfo(Sampler sampler);
std::optional<Sampler> samplerNamed(std::string_view name);
std::vector<std::string> samplerNames();

struct SamplerSpec {
    Sampler sampler = Sampler::Mis;
    bool nee = true;           // next-event estimation, MIS-weighted against the bounce's density
    float probability = 0.5f;  // c of Mis (Skeleton always 1, Bsdf 0: see lobeProbability)
    float exponent = 8.0f;     // s, the lobe exponent
    bool adaptive = false;     // Mis with c and s per skeleton node, learned during the render
    // Russian roulette and splitting by expected contribution (shared/guided_roulette.h), from a guide
    // field's L_o; else roulette by throughput. Guide and ppg sample their field; bsdf with guided
    // roulette learns one only for its L_o.
    bool guidedRoulette = false;
    // Next-event estimation samples the environment through the windows the skeleton found, where the
    // render has a skeleton (shared/window_sampling.h).
    bool windows = true;

    // c as the kernels use it.
    float lobeProbability() const;
    bool usesSkeleton() const { return samplerInfo(sampler).usesSkeleton; }
    // Whether bounces sample a learned guide field (host/guide).
    bool samplesField() const { return sampler == Sampler::Guide || sampler == Sampler::Ppg; }
    // Whether the render learns a guide field between passes: to sample it, or for guided roulette.
    bool learnsField() const { return samplesField() || guidedRoulette; }
    // Whether any bounce may read the skeleton (the lobe, or the field's node regions).
    bool guided() const {
        return usesSkeleton() && (lobeProbability() > 0.0f || adaptive || sampler == Sampler::Guide);
    }
    std::string name() const { return samplerInfo(sampler).name; }
};

// The sampler options as typed: empty strings and negative numbers were not given.
struct SamplerArgs {
    std::string sampler = "mis";
    std::string cSkel;       // a number in [0, 1], "auto", or empty
    float exponent = -1.0f;  // s
    std::string nee;         // "on", "off" or empty
    std::string roulette;    // "guided", "throughput" or empty (guided where the sampler samples a field)
    std::string windows;     // "on", "off" or empty (on)
};

// Command line over the descriptor's render block over the defaults (sampler mis, nee on; mis: c and s
// learned per node, --c-skel auto, unless a c is given; s 8). Throws std::invalid_argument naming the
// flag for combinations that mean nothing (--c-skel without mis, --s without a lobe).
SamplerSpec resolveSamplerSpec(const SamplerArgs& args, const RenderSettings& descriptor);

// "--c-skel C" validation for the command line: empty when `text` is a number in [0, 1] or auto.
std::string checkSkeletonProbability(const std::string& text);

}  // namespace hollow
