// Next-event estimation: pick a light by power through the light list's CDF, then a point on it.
// Reads the lights through sceneLight(i) and sceneLightCount() (scene_access.h).
#ifndef HOLLOW_LIGHT_SAMPLING_H
#define HOLLOW_LIGHT_SAMPLING_H
#include "shared/environment.h"
#include "shared/lights.h"
#include "shared/sampling.h"
#include "shared/surface.h"

HOLLOW_BEGIN

struct LightSample {
    vec3 direction;  // from the shading point toward the light
    float distance;  // to the sampled point; HOLLOW_INFINITE_DISTANCE for directional lights
    vec3 radiance;   // arriving radiance (or intensity / distance^2 for punctual lights)
    float pdf;       // solid-angle density, or the selection probability for delta lights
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
    bool throughWindow = HOLLOW_WINDOWS_COMPILED && v < HOLLOW_WINDOW_SAMPLE_SHARE && lights.windowCount > 0u &&
                         sampleWindows(lights, origin, v / HOLLOW_WINDOW_SAMPLE_SHARE, u, ls.direction);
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

// A light sample for the point `from`, whose shadow ray starts at `origin` (the environment's windows
// are seen from there, as they are by the rays that leave the scene: environment.h).
HOLLOW_FN LightSample sampleLight(SceneLights lights, vec3 from, vec3 origin, vec3 u) {
    Light light = sceneLight(pickLight(u.x));
    if (light.type == HOLLOW_LIGHT_TRIANGLE) {
        return sampleTriangleLight(light, from, vec2(u.y, u.z));
    }
    if (light.type == HOLLOW_LIGHT_ENVIRONMENT) {
        // u.x again, rescaled within the light's interval of the list: a fresh uniform number.
        float v = clamp((u.x - (light.cdf - light.pmf)) / light.pmf, 0.0f, 0.99999994f);
        return sampleEnvironmentLight(lights, light, origin, v, vec2(u.y, u.z));
    }
    if (light.type == HOLLOW_LIGHT_SUN) {
        return sampleSunLight(light, vec2(u.y, u.z));
    }
    return samplePunctualLight(light, from);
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
