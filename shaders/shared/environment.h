// The lights at infinity: an equirectangular environment map (equirect.h) and a sun, sampled for
// next-event estimation and seen by the rays that leave the scene.
//
// The map's radiance is constant over a texel, and so is its sampling density in (u, v): a
// piecewise-constant 2-D distribution proportional to luminance x sin(theta) (pbrt-v4's
// PiecewiseConstant2D), stored as cumulative tables: the marginal over rows (height + 1 entries from 0
// to 1) and, after it, each row's conditional over columns (width + 1 entries each).
#ifndef HOLLOW_ENVIRONMENT_H
#define HOLLOW_ENVIRONMENT_H
#include "shared/equirect.h"
#include "shared/sampling.h"
#include "shared/scene_access.h"
#include "shared/window_sampling.h"

HOLLOW_BEGIN

HOLLOW_FN uint environmentRowTable(SceneLights lights, uint row) {
    return lights.environmentSize.y + 1u + row * (lights.environmentSize.x + 1u);
}

// The interval i in [0, count) of the cumulative table at `first` (count + 1 increasing entries) that u
// falls in: the last with cdf[i] <= u, so intervals of zero probability are never chosen.
HOLLOW_FN uint findCdfInterval(uint first, uint count, float u) {
    uint lo = 0u;
    uint hi = count - 1u;
    while (lo < hi) {
        uint mid = (lo + hi + 1u) / 2u;
        if (sceneEnvironmentCdf(first + mid) <= u) {
            lo = mid;
        } else {
            hi = mid - 1u;
        }
    }
    return lo;
}

// Density in (u, v) of the texel's cell: count x its probability, for the marginal and the conditional.
HOLLOW_FN float environmentUvPdf(SceneLights lights, uvec2 texel) {
    uint row = environmentRowTable(lights, texel.y);
    float pRow = sceneEnvironmentCdf(texel.y + 1u) - sceneEnvironmentCdf(texel.y);
    float pColumn = sceneEnvironmentCdf(row + texel.x + 1u) - sceneEnvironmentCdf(row + texel.x);
    return pRow * float(lights.environmentSize.y) * pColumn * float(lights.environmentSize.x);
}

// (u, v) -> direction stretches area by 2 pi^2 sin(theta).
HOLLOW_FN float environmentSolidAnglePdf(float uvPdf, float v) {
    float sinTheta = sin(v * HOLLOW_PI);
    return sinTheta > 0.0f ? uvPdf / (2.0f * HOLLOW_PI * HOLLOW_PI * sinTheta) : 0.0f;
}

HOLLOW_FN vec3 texelRadiance(SceneLights lights, uvec2 t) {
    return sceneEnvironmentRadiance(t.y * lights.environmentSize.x + t.x);
}

HOLLOW_FN vec3 environmentRadiance(SceneLights lights, vec3 d) {
    return texelRadiance(lights, environmentTexel(lights, environmentUv(lights, d)));
}

// Solid-angle density with which sampleEnvironment draws d at (u, v) in texel t (the light's selection
// left out).
HOLLOW_FN float environmentPdfAt(SceneLights lights, vec2 uv, uvec2 t) {
    return environmentSolidAnglePdf(environmentUvPdf(lights, t), uv.y);
}

HOLLOW_FN float environmentPdf(SceneLights lights, vec3 d) {
    vec2 uv = environmentUv(lights, d);
    return environmentPdfAt(lights, uv, environmentTexel(lights, uv));
}

// A direction toward the environment, with its solid-angle density (0: none drawn) and radiance.
HOLLOW_FN vec3 sampleEnvironment(SceneLights lights, vec2 u, HOLLOW_OUT(float) pdf, HOLLOW_OUT(vec3) radiance) {
    uint row = findCdfInterval(0u, lights.environmentSize.y, u.x);
    float rowLo = sceneEnvironmentCdf(row);
    float dv = (u.x - rowLo) / (sceneEnvironmentCdf(row + 1u) - rowLo);
    uint table = environmentRowTable(lights, row);
    uint column = findCdfInterval(table, lights.environmentSize.x, u.y);
    float columnLo = sceneEnvironmentCdf(table + column);
    float du = (u.y - columnLo) / (sceneEnvironmentCdf(table + column + 1u) - columnLo);
    vec2 uv = vec2((float(column) + clamp(du, 0.0f, 1.0f)) / float(lights.environmentSize.x),
                   (float(row) + clamp(dv, 0.0f, 1.0f)) / float(lights.environmentSize.y));
    pdf = environmentPdfAt(lights, uv, uvec2(column, row));
    radiance = texelRadiance(lights, uvec2(column, row));
    return environmentDirection(lights, uv);
}

// The sun's radiance along d (0 outside its cone), and the density of sampling d uniformly in the cone.
HOLLOW_FN bool inSunCone(Light sun, vec3 d) { return dot(d, -sun.direction) >= sun.cosOuter; }

HOLLOW_FN vec3 sampleSun(Light sun, vec2 u) {
    vec3 axis = -sun.direction;
    vec3 t;
    vec3 b;
    orthonormalBasis(axis, t, b);
    return toWorld(sampleUniformCone(u, sun.cosOuter), t, b, axis);
}

// What a ray from origin along d that leaves the scene brings back per unit throughput: the environment
// and the sun, each MIS-weighted against its light sampling (power heuristic) where next-event
// estimation could have drawn it, i.e. when neeWeighted (the ray was drawn by a bounce of density
// mixturePdf; the environment's light samples from origin may go through its windows).
HOLLOW_FN vec3 escapedRadiance(SceneLights lights, vec3 origin, vec3 d, bool neeWeighted, float mixturePdf) {
    vec3 l = vec3(0.0f);
    if (lights.environment != HOLLOW_INVALID_INDEX) {
        vec2 uv = environmentUv(lights, d);  // once, for the radiance and the density
        uvec2 t = environmentTexel(lights, uv);
        vec3 le = texelRadiance(lights, t);
        float w = 1.0f;
        if (neeWeighted) {
            float lightPdf = environmentLightPdf(lights, origin, d, environmentPdfAt(lights, uv, t));
            w = powerHeuristic(mixturePdf, sceneLight(lights.environment).pmf * lightPdf);
        }
        l += le * w;
    }
    if (lights.sun != HOLLOW_INVALID_INDEX) {
        Light sun = sceneLight(lights.sun);
        if (inSunCone(sun, d)) {
            float w = neeWeighted ? powerHeuristic(mixturePdf, sun.pmf * uniformConePdf(sun.cosOuter)) : 1.0f;
            l += sun.intensity * w;
        }
    }
    return l;
}

HOLLOW_END
#endif
