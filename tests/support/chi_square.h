// Chi-square goodness-of-fit of a direction sampler against its density on a binned sphere, after
// pbrt-v4's BSDF chi-square test: expected counts from integrating the pdf over each of 16 x 32 bins in
// (theta, phi), bins with expected counts below 5 pooled, one million samples.
#pragma once
#include <functional>
#include <vector>

#include "shared/glsl_cpp.h"
#include "shared/sampling.h"

namespace hollow::gpu {

// p-value that the samples follow the pdf. `sample` maps three uniform numbers to a direction and
// returns false when a draw fails (it then counts in no bin, matching a pdf that integrates to the
// success rate).
double chiSquarePValue(const std::function<bool(vec3, vec3&)>& sample, const std::function<float(vec3)>& pdf,
                       unsigned seed);

// p-value of observed bin counts against expected ones, bins expected below 5 pooled into one.
double chiSquarePValue(const std::vector<double>& observed, const std::vector<double>& expected);

}  // namespace hollow::gpu
