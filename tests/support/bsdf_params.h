// BSDF parameters for the CPU tests of shaders/shared/bsdf.h.
#pragma once
#include <algorithm>

#include "shared/bsdf.h"

namespace hollow::gpu {

inline BsdfParams testBsdf(vec3 baseColor, float metallic, float roughness, float specularWeight) {
    BsdfParams p;
    p.baseColor = baseColor;
    p.metallic = metallic;
    p.dielectricF0 = vec3(0.04f);
    p.specularWeight = specularWeight;
    p.alpha = std::max(roughness * roughness, HOLLOW_MIN_ALPHA);
    return p;
}

}  // namespace hollow::gpu
