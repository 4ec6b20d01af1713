// From a hit to what shading needs: position, normals, uv, BSDF parameters and emitted radiance.
#ifndef HOLLOW_SURFACE_GLSL
#define HOLLOW_SURFACE_GLSL
#define HOLLOW_FETCH_TEXEL(i) texels[i]
#include "bsdf.h"
#include "texture.h"

struct Surface {
    vec3 position;
    vec3 geometricNormal; // faces the incoming ray
    vec3 shadingNormal;   // same side as geometricNormal
    vec2 uv;
    bool frontFace;       // the ray hit the side the triangle's winding faces
    uint material;
};

Surface makeSurface(uint tri, vec2 b, vec3 rayDirection) {
    Triangle t = triangles[tri];
    TriangleShading s = shading[tri];
    float b0 = 1.0 - b.x - b.y;
    Surface surf;
    surf.position = b0 * t.p0 + b.x * t.p1 + b.y * t.p2;
    vec3 ng = normalize(cross(t.p1 - t.p0, t.p2 - t.p0));
    surf.frontFace = dot(ng, rayDirection) < 0.0;
    if (!surf.frontFace) {
        ng = -ng;
    }
    vec3 ns = b0 * s.n0 + b.x * s.n1 + b.y * s.n2;
    float len = length(ns);
    ns = len > 0.0 ? ns / len : ng;
    if (dot(ns, ng) < 0.0) {
        ns = -ns;
    }
    // An interpolated normal that faces away from the viewer would give wo.z <= 0: use the true normal.
    if (dot(ns, -rayDirection) <= 0.0) {
        ns = ng;
    }
    surf.geometricNormal = ng;
    surf.shadingNormal = ns;
    surf.uv = b0 * s.uv0 + b.x * s.uv1 + b.y * s.uv2;
    surf.material = s.material;
    return surf;
}

vec4 sampleTexture(uint texture, vec2 uv) {
    return texture == HOLLOW_NO_TEXTURE ? vec4(1.0) : sampleTextureBilinear(textures[texture], uv);
}

BsdfParams materialBsdf(uint materialIndex, vec2 uv) {
    Material m = materials[materialIndex];
    BsdfParams p;
    p.baseColor = m.baseColor * sampleTexture(m.baseColorTexture, uv).rgb;
    vec4 mr = sampleTexture(m.metallicRoughnessTexture, uv); // glTF: G = roughness, B = metallic
    p.metallic = m.metallic * mr.b;
    float roughness = m.roughness * mr.g;
    p.alpha = max(roughness * roughness, HOLLOW_MIN_ALPHA);
    p.dielectricF0 = m.dielectricF0;
    p.specularWeight = m.specularWeight;
    return p;
}

vec3 emittedRadiance(uint materialIndex, vec2 uv, bool frontFace) {
    Material m = materials[materialIndex];
    if (!frontFace && m.doubleSided == 0u) {
        return vec3(0.0);
    }
    return m.emission * sampleTexture(m.emissiveTexture, uv).rgb;
}

#endif
