// Next-event estimation: pick a light by power through the light list's CDF, then a point on it.
// Reads the lights through sceneLight(i) and sceneLightCount() (scene_access.h).
#ifndef HOLLOW_LIGHT_SAMPLING_H
#define HOLLOW_LIGHT_SAMPLING_H
#include "shared/environment.h"
#include "shared/light_groups.h"
#include "shared/lights.h"
#include "shared/sampling.h"
#include "shared/surface.h"

HOLLOW_BEGIN

struct LightSample {
    vec3 direction;  // from the shading point toward the light
    float distance;  // to the sampled point; HOLLOW_INFINITE_DISTANCE for directional lights
    vec3 radiance;   // arriving radiance (or intensity / distance^2 for punctual lights)
    float pdf;       // solid-angle density, or the selection probability for delta lights
    float misPdf;    // ... where the light is picked by power, which MIS weighs it by (light_groups.h)
    bool isDelta;
};

#define HOLLOW_INFINITE_DISTANCE 3.0e38f

HOLLOW_FN uint pickLight(float u) {
    uint lo = 0u;
    uint hi = sceneLightCount() - 1u;
    while (lo < hi) {
        uint mid = (lo + hi) / 2u;
        if (u < sceneLight(mid).cdf) {
            hi = mid;
        } else {
            lo = mid + 1u;
        }
    }
    return lo;
}

HOLLOW_FN LightSample sampleTriangleLight(Light light, vec3 from, vec2 u) {
    LightSample ls;
    Triangle t = sceneTriangle(light.triangle);
    TriangleShading s = sceneShading(light.triangle);
    vec2 b = sampleUniformTriangle(u);
    float b0 = 1.0f - b.x - b.y;
    vec3 p = b0 * t.p0 + b.x * t.p1 + b.y * t.p2;
    vec3 n = cross(t.p1 - t.p0, t.p2 - t.p0);
    float area = 0.5f * length(n);
    n = normalize(n);
    vec3 toLight = p - from;
    float dist2 = dot(toLight, toLight);
    ls.distance = sqrt(dist2);
    ls.direction = toLight / ls.distance;
    float cosLight = dot(n, -ls.direction);
    ls.radiance = emittedRadiance(s.material, b0 * s.uv0 + b.x * s.uv1 + b.y * s.uv2, cosLight > 0.0f);
    ls.pdf = triangleLightPdf(light.pmf, area, abs(cosLight), dist2);
    ls.isDelta = false;
    return ls;
}

HOLLOW_FN LightSample samplePunctualLight(Light light, vec3 from) {
    LightSample ls;
    ls.isDelta = true;
    ls.pdf = light.pmf;
    if (light.type == HOLLOW_LIGHT_DIRECTIONAL) {
        ls.direction = -light.direction;
        ls.distance = HOLLOW_INFINITE_DISTANCE;
        ls.radiance = light.intensity;
        return ls;
    }
    vec3 toLight = light.position - from;
    float dist2 = dot(toLight, toLight);
    ls.distance = sqrt(dist2);
    ls.direction = toLight / ls.distance;
    ls.radiance = light.intensity / dist2;
    if (light.type == HOLLOW_LIGHT_SPOT) {
        ls.radiance *= spotFalloff(dot(-ls.direction, light.direction), light.cosOuter, light.cosInner);
    }
    return ls;
}

// The environment seen from origin (environment.h): through its windows (window_sampling.h) with v
// below their share where origin sees one from inside, else from the map; v uniform, u the 2-D sample.
HOLLOW_FN LightSample sampleEnvironmentLight(SceneLights lights, Light light, vec3 origin, float v, vec2 u) {
    LightSample ls;
    ls.isDelta = false;
    ls.distance = HOLLOW_INFINITE_DISTANCE;
    float mapPdf;
    float share = windowSampleShare(lights);
    bool throughWindow = HOLLOW_WINDOWS_COMPILED && v < share && lights.windowCount > 0u &&
                         sampleWindows(lights, origin, v / share, u, ls.direction);
    if (throughWindow) {
        vec2 uv = environmentUv(lights, ls.direction);
        uvec2 t = environmentTexel(lights, uv);
        ls.radiance = texelRadiance(lights, t);
        mapPdf = environmentPdfAt(lights, uv, t);
    } else {
        ls.direction = sampleEnvironment(lights, u, mapPdf, ls.radiance);
    }
    ls.pdf = light.pmf * environmentLightPdf(lights, origin, ls.direction, mapPdf);
    return ls;
}

// The sun (environment.h): a direction in its cone, no distance.
HOLLOW_FN LightSample sampleSunLight(Light light, vec2 u) {
    LightSample ls;
    ls.isDelta = false;
    ls.distance = HOLLOW_INFINITE_DISTANCE;
    ls.direction = sampleSun(light, u);
    ls.radiance = light.intensity;
    ls.pdf = light.pmf * uniformConePdf(light.cosOuter);
    return ls;
}

// Light i's sample for the point `from`, whose shadow ray starts at `origin` (the environment's windows
// are seen from there, as they are by the rays that leave the scene: environment.h); v: a uniform number
// of its own (the environment's choice of window or map), u: the point on the light.
HOLLOW_FN LightSample samplePickedLight(SceneLights lights, uint i, float v, vec3 from, vec3 origin, vec2 u) {
    Light light = sceneLight(i);
    LightSample ls;
    if (light.type == HOLLOW_LIGHT_TRIANGLE) {
        ls = sampleTriangleLight(light, from, u);
    } else if (light.type == HOLLOW_LIGHT_ENVIRONMENT) {
        ls = sampleEnvironmentLight(lights, light, origin, v, u);
    } else if (light.type == HOLLOW_LIGHT_SUN) {
        ls = sampleSunLight(light, u);
    } else {
        ls = samplePunctualLight(light, from);
    }
    ls.misPdf = ls.pdf;
    return ls;
}

// Which light a light sample draws: its index, a fresh uniform number v for it, and how much likelier it
// is than under the pick by power (the sample's density is scaled by that).
struct LightChoice {
    uint index;
    float v;
    float scale;
};

// The light of u's interval of the light list's CDF; v: u rescaled within it.
HOLLOW_FN LightChoice chooseLightByPower(float u) {
    LightChoice c;
    c.index = pickLight(u);
    Light light = sceneLight(c.index);
    c.v = clamp((u - (light.cdf - light.pmf)) / light.pmf, 0.0f, 0.99999994f);
    c.scale = 1.0f;
    return c;
}

// The group u picks by the point's selection (light_groups.h), then a light of the group by power: the
// group's lights keep their order of the list, so the scene's own are picked within their interval of
// its CDF.
HOLLOW_FN LightChoice chooseLightByGroup(SceneLights lights, vec3 origin, float u) {
    vec3 shares = lightGroupShares(lights);
    LightGroupPick g = pickLightGroup(lightGroupSelection(lights, shares, origin), shares, u);
    LightChoice c;
    c.index = g.group == HOLLOW_LIGHT_GROUP_SUN ? lights.sun : lights.environment;
    if (g.group == HOLLOW_LIGHT_GROUP_LOCAL) {
        c.index = pickLight(g.v * shares.x);
    }
    c.v = g.v;
    c.scale = g.selection / g.share;
    return c;
}

// A light sample for the point `from`, whose shadow ray starts at `origin`. One call of
// samplePickedLight, whichever way the light is chosen: on lavapipe a second copy of the light
// sampling code slowed sky-room's shade stage by a sixth.
HOLLOW_FN LightSample sampleLight(SceneLights lights, vec3 from, vec3 origin, vec3 u) {
    LightChoice c = lightGroupsReweighed(lights) ? chooseLightByGroup(lights, origin, u.x) : chooseLightByPower(u.x);
    LightSample ls = samplePickedLight(lights, c.index, c.v, from, origin, vec2(u.y, u.z));
    ls.pdf *= c.scale;
    return ls;
}

// Density with which sampleLight would have produced the emitter point hit at distance t.
HOLLOW_FN float triangleLightPdfAtHit(uint tri, vec3 rayDirection, float t) {
    uint lightIndex = sceneShading(tri).light;
    if (lightIndex == HOLLOW_INVALID_INDEX) {
        return 0.0f;
    }
    Triangle tr = sceneTriangle(tri);
    vec3 n = cross(tr.p1 - tr.p0, tr.p2 - tr.p0);
    float area = 0.5f * length(n);
    float cosLight = abs(dot(normalize(n), rayDirection));
    return triangleLightPdf(sceneLight(lightIndex).pmf, area, cosLight, t * t);
}

HOLLOW_END
#endif
