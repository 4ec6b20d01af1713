// Light samples by group: the scene's own lights (emissive triangles and punctual lights, the head of
// the light list), the environment and the sun (its tail: scene_tables.cpp). Picking by power gives each
// group its share of the scene's power, as if the sky and the sun reached every point unoccluded. Inside
// a room lit through windows (window_sampling.h) they reach a point only through them: the environment
// by the windows' solid angle from the point (of the 2 pi a point under the open sky sees), the sun only
// where the point's ray toward it leaves through a window (on sky-room, its patch on the floor). The
// infinite groups' weights are scaled so, each keeping at least the share of the sky the skeleton saw
// beside the windows (unseenSkyShare); a point that sees no window from inside keeps the shares by power.
//
// The group's probability is a function of the point alone, so the sample stays unbiased by dividing by
// the density it was drawn with. Its MIS weight keeps the density by power (LightSample.misPdf), as the
// emitter a bounce reaches does (emissionAtHit, escapedAtMiss): the two weights still sum to 1.
#ifndef HOLLOW_LIGHT_GROUPS_H
#define HOLLOW_LIGHT_GROUPS_H
#include "shared/layout.h"
#include "shared/scene_access.h"
#include "shared/window_sampling.h"

HOLLOW_BEGIN

#define HOLLOW_LIGHT_GROUP_LOCAL 0u
#define HOLLOW_LIGHT_GROUP_ENVIRONMENT 1u
#define HOLLOW_LIGHT_GROUP_SUN 2u

// The least share of its weight by power that the environment or the sun keeps at a point inside where
// the windows say it does not reach: what window sampling leaves to the map (window_sampling.h), which
// is at least the sky the skeleton measured beside the windows (SceneLights.skyBesideWindows: sky-room
// 0 %, hotel-room 16 %, Sponza's atrium, open to the sky above, 98 %).
HOLLOW_FN float unseenSkyShare(SceneLights lights) { return 1.0f - windowSampleShare(lights); }

// Lights at the head of the list that are the scene's own: those before the first light at infinity.
HOLLOW_FN uint localLightCount(SceneLights lights) {
    if (lights.environment != HOLLOW_INVALID_INDEX) return lights.environment;
    if (lights.sun != HOLLOW_INVALID_INDEX) return lights.sun;
    return lights.count;
}

// Each group's probability under the pick by power: the length of its interval of the light list's CDF.
HOLLOW_FN vec3 lightGroupShares(SceneLights lights) {
    uint local = localLightCount(lights);
    return vec3(local > 0u ? sceneLight(local - 1u).cdf : 0.0f,
                lights.environment != HOLLOW_INVALID_INDEX ? sceneLight(lights.environment).pmf : 0.0f,
                lights.sun != HOLLOW_INVALID_INDEX ? sceneLight(lights.sun).pmf : 0.0f);
}

// Whether light samples from origin pick their group by other probabilities than by power: where the
// render has windows and the scene a light at infinity.
HOLLOW_FN bool lightGroupsReweighed(SceneLights lights) {
    return HOLLOW_WINDOWS_COMPILED && lights.windowCount > 0u &&
           (lights.sun != HOLLOW_INVALID_INDEX || lights.environment != HOLLOW_INVALID_INDEX);
}

// The groups' probabilities for light samples from origin (lightGroupsReweighed).
HOLLOW_FN vec3 lightGroupSelection(SceneLights lights, vec3 shares, vec3 origin) {
    vec3 toSun = lights.sun != HOLLOW_INVALID_INDEX ? -sceneLight(lights.sun).direction : vec3(0.0f, 1.0f, 0.0f);
    // The windows' weights' sum, and toward the sun a density that is not 0 where its ray leaves
    // through one of them.
    WindowDensity view = windowDensity(lights, origin, toSun);
    if (!(view.weightSum > 0.0f)) {
        return shares;
    }
    vec3 weights = shares;
    float unseen = unseenSkyShare(lights);
    weights.y *= clamp(view.weightSum / (2.0f * HOLLOW_PI), unseen, 1.0f);
    weights.z *= view.pdf > 0.0f ? 1.0f : unseen;
    return weights / (weights.x + weights.y + weights.z);
}

// Where a uniform number u falls among the groups of probabilities `selection`: the group, its
// probability and its share by power, and u rescaled to a fresh uniform number within it. A group
// without lights (of share 0) is never picked, whatever rounding leaves in its selection.
struct LightGroupPick {
    uint group;
    float selection;
    float share;
    float v;
};

HOLLOW_FN LightGroupPick pickLightGroup(vec3 selection, vec3 shares, float u) {
    float local = shares.x > 0.0f ? selection.x : 0.0f;
    float environment = shares.y > 0.0f ? selection.y : 0.0f;
    float sun = shares.z > 0.0f ? selection.z : 0.0f;
    float total = local + environment + sun;
    float target = u * total;
    LightGroupPick pick;
    float below = 0.0f;
    if (local > 0.0f && (target < local || !(environment + sun > 0.0f))) {
        pick.group = HOLLOW_LIGHT_GROUP_LOCAL;
        pick.selection = local;
        pick.share = shares.x;
    } else if (environment > 0.0f && (target < local + environment || !(sun > 0.0f))) {
        pick.group = HOLLOW_LIGHT_GROUP_ENVIRONMENT;
        pick.selection = environment;
        pick.share = shares.y;
        below = local;
    } else {
        pick.group = HOLLOW_LIGHT_GROUP_SUN;
        pick.selection = sun;
        pick.share = shares.z;
        below = local + environment;
    }
    pick.v = clamp((target - below) / pick.selection, 0.0f, 0.99999994f);
    pick.selection /= total;
    return pick;
}

HOLLOW_END
#endif
