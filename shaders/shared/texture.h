// Bilinear lookup of RGBA8 textures packed in one buffer, read through sceneTexel(i) (scene_access.h), so
// GPU and CPU share the filtering and colour decoding.
#ifndef HOLLOW_TEXTURE_H
#define HOLLOW_TEXTURE_H
#include "shared/glsl_cpp.h"
#include "shared/layout.h"
#include "shared/scene_access.h"

HOLLOW_BEGIN

HOLLOW_FN vec3 srgbToLinear(vec3 c) {
    vec3 lo = c / 12.92f;
    vec3 hi = pow((c + vec3(0.055f)) / 1.055f, vec3(2.4f));
    return mix(hi, lo, lessThanEqual(c, vec3(0.04045f)));
}

HOLLOW_FN vec4 unpackTexel(uint packed) {
    return vec4(float(packed & 0xffu), float((packed >> 8u) & 0xffu), float((packed >> 16u) & 0xffu),
                float(packed >> 24u)) * (1.0f / 255.0f);
}

// Repeat wrapping (the glTF default sampler).
HOLLOW_FN uint texelIndex(TextureInfo info, int x, int y) {
    int w = int(info.width);
    int h = int(info.height);
    int wx = ((x % w) + w) % w;
    int wy = ((y % h) + h) % h;
    return info.offset + uint(wy) * info.width + uint(wx);
}

HOLLOW_FN vec4 sampleTextureBilinear(TextureInfo info, vec2 uv) {
    vec2 st = uv * vec2(float(info.width), float(info.height)) - vec2(0.5f);
    vec2 base = floor(st);
    vec2 f = st - base;
    int x = int(base.x);
    int y = int(base.y);
    vec4 c00 = unpackTexel(sceneTexel(texelIndex(info, x, y)));
    vec4 c10 = unpackTexel(sceneTexel(texelIndex(info, x + 1, y)));
    vec4 c01 = unpackTexel(sceneTexel(texelIndex(info, x, y + 1)));
    vec4 c11 = unpackTexel(sceneTexel(texelIndex(info, x + 1, y + 1)));
    vec4 c = mix(mix(c00, c10, f.x), mix(c01, c11, f.x), f.y);
    if (info.srgb != 0u) {
        c = vec4(srgbToLinear(vec3(c.x, c.y, c.z)), c.w);
    }
    return c;
}

HOLLOW_END
#endif
