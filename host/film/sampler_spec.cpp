#include "film/sampler_spec.h"

#include <cstdlib>
#include <stdexcept>

namespace hollow {

const std::vector<SamplerInfo>& samplers() {
    static const std::vector<SamplerInfo> list = {
        {Sampler::Bsdf, "bsdf", "plain BSDF sampling", false, 0.0f},
        {Sampler::Skeleton, "skeleton",
         "the paper's method, c = 1: always the cos^s lobe toward the importance point; biased near surfaces "
         "the lobe misses",
         true, 1.0f},
        {Sampler::Mis, "mis", "one-sample balance heuristic of the lobe, probability c, and the BSDF", true,
         kProbabilityFromSpec},
        {Sampler::Guide, "guide",
         "a guide field learned from the render's own paths in passes of doubling length, one cell tree per "
         "skeleton node region, starting from the skeleton's prior, drawing toward the skeleton's narrow "
         "openings and (with NEE) toward the patch the sun lights through a window; mixed with the BSDF. "
         "It tries itself against BSDF sampling with roulette by throughput, and keeps whichever had the "
         "smaller relative variance times rays per sample, and the field wherever it cut the variance per "
         "sample by 30 % or more: first in samples 7-14, where a share of the pixels renders without the "
         "field (about 32768 samples, at most half the pixels; the field retires at sample 15 where it did "
         "not pay and a guided sample cost under 1.5x an unguided one); where that does not decide, "
         "samples 63-78 render with the field and the next 4 to 32 without it (32 on films of up to 2048 "
         "pixels, 16 at 64x64, 4 from 128x128 up), and the render goes on the way chosen. Unbiased either way",
         true, 0.0f},
        {Sampler::Ppg, "ppg",
         "practical path guiding (Mueller 2017) as a baseline: the same learning on one spatial tree over the "
         "scene with a uniform prior, no skeleton",
         false, 0.0f},
    };
    return list;
}

const SamplerInfo& samplerInfo(Sampler sampler) {
    for (const SamplerInfo& s : samplers()) {
        if (s.sampler == sampler) return s;
    }
    throw std::logic_error("sampler missing from samplers()");
}

std::optional<Sampler> samplerNamed(std::string_view name) {
    for (const SamplerInfo& s : samplers()) {
        if (name == s.name) return s.sampler;
    }
    return std::nullopt;
}

std::vector<std::string> samplerNames() {
    std::vector<std::string> names;
    for (const SamplerInfo& s : samplers()) names.push_back(s.name);
    return names;
}

float SamplerSpec::lobeProbability() const {
    const float fixed = samplerInfo(sampler).lobeProbability;
    if (fixed != kProbabilityFromSpec) return fixed;
    return adaptive ? 0.0f : probability;  // adaptive: c per node (NodeGuide)
}

std::string checkSkeletonProbability(const std::string& text) {
    if (text == "auto") return {};
    char* end = nullptr;
    float c = std::strtof(text.c_str(), &end);
    return end != text.c_str() && *end == '\0' && c >= 0.0f && c <= 1.0f
               ? std::string()
               : "--c-skel " + text + ": expected a number in [0, 1] or auto";
}

SamplerSpec resolveSamplerSpec(const SamplerArgs& a, const RenderSettings& descriptor) {
    std::optional<Sampler> sampler = samplerNamed(a.sampler);
    if (!sampler) {
        throw std::invalid_argument("--sampler " + a.sampler + ": unknown sampler");
    }
    SamplerSpec spec;
    spec.sampler = *sampler;
    spec.nee = a.nee.empty() ? descriptor.nee.value_or(true) : a.nee == "on";
    // mis learns its c and s per node unless a c is given (flag or descriptor): what it learned is in the
    // film, so resumed renders and shards stay exact, and it retires where the lobe does not pay.
    const bool defaultAuto = a.cSkel.empty() && spec.sampler == Sampler::Mis && !descriptor.skeletonProbability;
    spec.adaptive = a.cSkel == "auto" || defaultAuto;
    // Only mis mixes the lobe with a probability, and only the lobe's samplers have an exponent: given to
    // another sampler, the flag would change nothing.
    if (!a.cSkel.empty() && spec.sampler != Sampler::Mis) {
        throw std::invalid_argument("--c-skel " + a.cSkel + " needs --sampler mis");
    }
    if (a.exponent >= 0.0f && spec.sampler != Sampler::Mis && spec.sampler != Sampler::Skeleton) {
        throw std::invalid_argument("--s needs --sampler mis or skeleton (the exponent of their lobe)");
    }
    if (!spec.adaptive) {
        std::string error = a.cSkel.empty() ? std::string() : checkSkeletonProbability(a.cSkel);
        if (!error.empty()) throw std::invalid_argument(error);
        spec.probability = !a.cSkel.empty() ? std::stof(a.cSkel) : descriptor.skeletonProbability.value_or(0.5f);
    }
    spec.exponent = a.exponent >= 0.0f ? a.exponent : descriptor.skeletonExponent.value_or(8.0f);
    if (a.roulette == "guided" && !spec.samplesField() && spec.sampler != Sampler::Bsdf) {
        throw std::invalid_argument("--roulette guided needs --sampler guide, ppg or bsdf (the skeleton lobe's "
                                    "samplers learn no guide field)");
    }
    spec.guidedRoulette = spec.samplesField() ? a.roulette != "throughput" : a.roulette == "guided";
    spec.windows = a.windows != "off";
    return spec;
}

}  // namespace hollow
