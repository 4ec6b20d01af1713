// Next-event estimation of the environment through the windows the skeleton found (Bitterli et al.
// 2015's portals, found here instead of placed by hand: precompute/skeleton/windows.h). In a room lit
// through a window, most directions the environment map's own sampling draws end on a wall; a point
// drawn on a window the sample's origin sees from inside reaches the sky wherever nothing stands in the
// way. The map keeps a share of the samples, so directions no window covers (an opening the skeleton
// missed) keep a density, and the estimator stays unbiased whatever the windows are.
//
// Light samples and the rays that leave the scene weigh each other by this density (MIS) from the same
// point: the vertex's offset ray origin, where both its shadow ray and its continuation start.
#ifndef HOLLOW_WINDOW_SAMPLING_H
#define HOLLOW_WINDOW_SAMPLING_H
#include "shared/window.h"
#include "shared/layout.h"
#include "shared/sampling.h"
#include "shared/scene_access.h"

HOLLOW_BEGIN

// Whether window sampling is compiled in, and how many windows its loops visit: in the kernels, their
// specialization constant kWindowCount, the render's window count (lib/bindings.glsl), so that renders
// without windows do not carry its code (on lavapipe it alone cost the Cornell box's shade stage a
// fifth, never running) and llvmpipe unrolls the loops (with the count read from the frame they cost
// sky-room's shade stage, one window, a quarter of its time: mis 1.57-1.66 -> 1.17 s at 64x64, 256 spp);
// on the CPU always, and the frame's windowCount decides.
#ifndef HOLLOW_WINDOWS_COMPILED
#define HOLLOW_WINDOWS_COMPILED true
#define HOLLOW_WINDOW_LOOP_COUNT(lights) (lights).windowCount
#endif

// The share of environment light samples drawn through the windows where a point sees one from inside.
// Guide+nee at 256 spp, relative MSE minus the reference's floor: sky-room 6.30e-3 at 0.5, 6.00e-3 at
// 0.75, 5.80e-3 at 0.9; hotel-room 7.59e-3 at 0.75, 7.62e-3 at 0.9. A quarter stays with the map, for
// the openings the skeleton missed.
#define HOLLOW_WINDOW_SAMPLE_SHARE 0.75f

// ... and no more than the share of the sky seen from inside that the windows cover (1 -
// SceneLights.skyBesideWindows; sky-room's window covers all of it, hotel-room's 84 %). Windows that
// cover less than half are not sampled at all (windowsCoverEnough, film/integrator_settings.h), so this
// takes fewer than three in four only between a half and three quarters. Under Sponza's atrium, whose
// eight windows cover 2 %, this share alone (windows still sampled) took sponza-sky's guide+nee from
// 0.76x to 0.78x of pt+nee at equal time; dropping the windows, to 0.93x.
HOLLOW_FN float windowSampleShare(SceneLights lights) {
    return min(HOLLOW_WINDOW_SAMPLE_SHARE, 1.0f - lights.skyBesideWindows);
}

HOLLOW_FN float windowWeightSum(SceneLights lights, vec3 x) {
    float sum = 0.0f;
    for (uint k = 0u; k < HOLLOW_WINDOW_LOOP_COUNT(lights); ++k) {
        sum += windowWeight(sceneWindow(k), x);
    }
    return sum;
}

// The density (solid angle) of direction d from x under window sampling, every window's share of it (they
// may lie behind one another), and the weights' sum (0: x sees no window from inside), in one pass.
struct WindowDensity {
    float pdf;
    float weightSum;
};

HOLLOW_FN WindowDensity windowDensity(SceneLights lights, vec3 x, vec3 d) {
    WindowDensity r;
    r.pdf = 0.0f;
    r.weightSum = 0.0f;
    for (uint k = 0u; k < HOLLOW_WINDOW_LOOP_COUNT(lights); ++k) {
        Window q = sceneWindow(k);
        float w = windowWeight(q, x);
        if (w > 0.0f) {
            r.weightSum += w;
            r.pdf += w * windowRayPdf(q, x, d);
        }
    }
    if (r.weightSum > 0.0f) {
        r.pdf /= r.weightSum;
    }
    return r;
}

// A direction from x through a window, picked by weight with v and drawn uniformly on it with u; false
// where x sees no window from inside, or lies in the drawn one's plane.
HOLLOW_FN bool sampleWindows(SceneLights lights, vec3 x, float v, vec2 u, HOLLOW_OUT(vec3) d) {
    float sum = windowWeightSum(lights, x);
    if (!(sum > 0.0f)) {
        return false;
    }
    float target = v * sum;
    uint chosen = 0u;
    for (uint k = 0u; k < HOLLOW_WINDOW_LOOP_COUNT(lights); ++k) {
        float w = windowWeight(sceneWindow(k), x);
        if (w > 0.0f) {
            chosen = k;
            if (target < w) {
                break;
            }
            target -= w;
        }
    }
    Window w = sceneWindow(chosen);
    float pdf;
    return sampleRectangle(w.corner, w.edgeU, w.edgeV, w.areaNormal, x, u, d, pdf);
}

// The environment's light-sample density of direction d from x, its light's selection left out: the
// mixture of window sampling (where x sees a window from inside) and the map's own density mapPdf.
HOLLOW_FN float environmentLightPdf(SceneLights lights, vec3 x, vec3 d, float mapPdf) {
    if (!(HOLLOW_WINDOWS_COMPILED && lights.windowCount > 0u)) {
        return mapPdf;
    }
    WindowDensity w = windowDensity(lights, x, d);
    if (!(w.weightSum > 0.0f)) {
        return mapPdf;
    }
    float share = windowSampleShare(lights);
    return share * w.pdf + (1.0f - share) * mapPdf;
}

HOLLOW_END
#endif
