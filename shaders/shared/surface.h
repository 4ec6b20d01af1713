// From a hit to what shading needs: position, normals, uv, BSDF parameters and emitted radiance.
// Reads the scene through the accessors of scene_access.h.
#ifndef HOLLOW_SURFACE_H
#define HOLLOW_SURFACE_H
#include "shared/bsdf.h"
#include "shared/layout.h"
#include "shared/scene_access.h"
#include "shared/texture.h"

HOLLOW_BEGIN

struct Surface {
    vec3 position;
    vec3 geometricNormal; // faces the incoming ray
    vec3 shadingNormal;   // same side as geometricNormal
    vec2 uv;
    bool frontFace;       // the ray hit the side the triangle's winding faces
    uint material;
};

HOLLOW_FN Surface makeSurface(uint tri, vec2 b, vec3 rayDirection) {
    Triangle t = sceneTriangle(tri);
    TriangleShading s = sceneShading(tri);
    float b0 = 1.0f - b.x - b.y;
    Surface surf;
    surf.position = b0 * t.p0 + b.x * t.p1 + b.y * t.p2;
    vec3 ng = normalize(cross(t.p1 - t.p0, t.p2 - t.p0));
    surf.frontFace = dot(ng, rayDirection) < 0.0f;
    if (!surf.frontFace) {
        ng = -ng;
    }
    vec3 ns = b0 * s.n0 + b.x * s.n1 + b.y * s.n2;
    float len = length(ns);
    ns = len > 0.0f ? ns / len : ng;
    if (dot(ns, ng) < 0.0f) {
        ns = -ns;
    }
    // An interpolated normal that faces away from the viewer would give wo.z <= 0: use the true normal.
    if (dot(ns, -rayDirection) <= 0.0f) {
        ns = ng;
    }
    surf.geometricNormal = ng;
    surf.shadingNormal = ns;
    surf.uv = b0 * s.uv0 + b.x * s.uv1 + b.y * s.uv2;
    surf.material = s.material;
    return surf;
}

HOLLOW_FN vec4 sampleTexture(uint texture, vec2 uv) {
    return texture == HOLLOW_NO_TEXTURE ? vec4(1.0f) : sampleTextureBilinear(sceneTexture(texture), uv);
}

HOLLOW_FN BsdfParams materialBsdf(uint materialIndex, vec2 uv) {
    Material m = sceneMaterial(materialIndex);
    BsdfParams p;
    p.baseColor = m.baseColor * vec3(sampleTexture(m.baseColorTexture, uv));
    vec4 mr = sampleTexture(m.metallicRoughnessTexture, uv);  // glTF: G = roughness, B = metallic
    p.metallic = m.metallic * mr.z;
    float roughness = m.roughness * mr.y;
    p.alpha = max(roughness * roughness, HOLLOW_MIN_ALPHA);
    p.dielectricF0 = m.dielectricF0;
    p.specularWeight = m.specularWeight;
    return p;
}

HOLLOW_FN vec3 emittedRadiance(uint materialIndex, vec2 uv, bool frontFace) {
    Material m = sceneMaterial(materialIndex);
    if (!frontFace && m.doubleSided == 0u) {
        return vec3(0.0f);
    }
    return m.emission * vec3(sampleTexture(m.emissiveTexture, uv));
}

HOLLOW_END
#endif
