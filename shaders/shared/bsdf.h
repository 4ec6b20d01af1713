// The glTF 2.0 metallic-roughness BRDF (spec appendix B) with KHR_materials_specular and KHR_materials_ior:
// a Lambert base under a Fresnel-weighted GGX layer for dielectrics, GGX with a tinted Fresnel for metals.
// All directions are in the local shading frame (+z = shading normal, wo.z > 0).
#ifndef HOLLOW_BSDF_H
#define HOLLOW_BSDF_H
#include "shared/glsl_cpp.h"
#include "shared/sampling.h"

HOLLOW_BEGIN

// GGX with alpha below this is numerically a mirror; the loader warns when it raises a material to it.
#define HOLLOW_MIN_ALPHA 1e-3f

struct BsdfParams {
    vec3 baseColor;
    float metallic;
    vec3 dielectricF0;    // min(((ior-1)/(ior+1))^2 * specularColor, 1)
    float specularWeight; // KHR_materials_specular specularFactor; 0 = pure Lambert dielectric
    float alpha;          // GGX alpha = roughness^2
};

HOLLOW_FN vec3 schlickFresnel(vec3 f0, float cosTheta) {
    float m = clamp(1.0f - cosTheta, 0.0f, 1.0f);
    float m2 = m * m;
    return f0 + (vec3(1.0f) - f0) * (m2 * m2 * m);
}

HOLLOW_FN float ggxD(vec3 h, float alpha) {
    float a2 = alpha * alpha;
    float d = h.z * h.z * (a2 - 1.0f) + 1.0f;
    return a2 / (HOLLOW_PI * d * d);
}

HOLLOW_FN float ggxLambda(vec3 w, float alpha) {
    float z2 = w.z * w.z;
    float tan2 = max(0.0f, 1.0f - z2) / max(z2, 1e-12f);
    return 0.5f * (-1.0f + sqrt(1.0f + alpha * alpha * tan2));
}

HOLLOW_FN float ggxG1(vec3 w, float alpha) { return 1.0f / (1.0f + ggxLambda(w, alpha)); }

// Height-correlated Smith masking-shadowing.
HOLLOW_FN float ggxG2(vec3 wo, vec3 wi, float alpha) {
    return 1.0f / (1.0f + ggxLambda(wo, alpha) + ggxLambda(wi, alpha));
}

// Visible-normal sampling: Heitz, "Sampling the GGX Distribution of Visible Normals", JCGT 7(4), 2018.
HOLLOW_FN vec3 sampleGgxVisibleNormal(vec3 wo, float alpha, vec2 u) {
    vec3 vh = normalize(vec3(alpha * wo.x, alpha * wo.y, wo.z));
    float lensq = vh.x * vh.x + vh.y * vh.y;
    vec3 t1 = lensq > 0.0f ? vec3(-vh.y, vh.x, 0.0f) / sqrt(lensq) : vec3(1.0f, 0.0f, 0.0f);
    vec3 t2 = cross(vh, t1);
    float r = sqrt(u.x);
    float phi = 2.0f * HOLLOW_PI * u.y;
    float p1 = r * cos(phi);
    float p2 = r * sin(phi);
    float s = 0.5f * (1.0f + vh.z);
    p2 = (1.0f - s) * sqrt(max(0.0f, 1.0f - p1 * p1)) + s * p2;
    vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * vh;
    return normalize(vec3(alpha * nh.x, alpha * nh.y, max(1e-7f, nh.z)));
}

// Density of wi = reflect(-wo, h) with h drawn from the visible normals: D_wo(h) / (4 wo.h).
HOLLOW_FN float ggxReflectionPdf(vec3 wo, vec3 wi, float alpha) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) {
        return 0.0f;
    }
    vec3 h = normalize(wo + wi);
    return ggxG1(wo, alpha) * ggxD(h, alpha) / (4.0f * wo.z);
}

// Probability of picking the GGX lobe: its Fresnel-weighted share at normal incidence of wo. It depends on
// wo only, so the mixture pdf below is exact.
HOLLOW_FN float specularLobeProbability(BsdfParams p, vec3 wo) {
    float dielectricSpecular = p.specularWeight * maxComponent(schlickFresnel(p.dielectricF0, wo.z));
    float spec = p.metallic + (1.0f - p.metallic) * dielectricSpecular;
    float diffuse = (1.0f - p.metallic) * (1.0f - dielectricSpecular) * maxComponent(p.baseColor);
    return spec + diffuse > 0.0f ? spec / (spec + diffuse) : 0.0f;
}

// f(wo, wi) without the cosine factor.
HOLLOW_FN vec3 bsdfEval(BsdfParams p, vec3 wo, vec3 wi) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) {
        return vec3(0.0f);
    }
    vec3 h = normalize(wo + wi);
    float cosVH = max(dot(wo, h), 0.0f);
    float microfacet = ggxD(h, p.alpha) * ggxG2(wo, wi, p.alpha) / (4.0f * wo.z * wi.z);
    vec3 dielectricFresnel = p.specularWeight * schlickFresnel(p.dielectricF0, cosVH);
    vec3 dielectric = (1.0f - maxComponent(dielectricFresnel)) * p.baseColor * HOLLOW_INV_PI +
                      dielectricFresnel * microfacet;
    vec3 metal = schlickFresnel(p.baseColor, cosVH) * microfacet;
    return mix(dielectric, metal, p.metallic);
}

HOLLOW_FN float bsdfPdf(BsdfParams p, vec3 wo, vec3 wi) {
    if (wo.z <= 0.0f || wi.z <= 0.0f) {
        return 0.0f;
    }
    float ps = specularLobeProbability(p, wo);
    return ps * ggxReflectionPdf(wo, wi, p.alpha) + (1.0f - ps) * cosineHemispherePdf(wi.z);
}

// Draws wi from the lobe mixture; returns false when the draw leaves the upper hemisphere.
HOLLOW_FN bool bsdfSample(BsdfParams p, vec3 wo, vec3 u, HOLLOW_OUT(vec3) wi, HOLLOW_OUT(float) pdf) {
    float ps = specularLobeProbability(p, wo);
    if (u.x < ps) {
        vec3 h = sampleGgxVisibleNormal(wo, p.alpha, vec2(u.y, u.z));
        wi = reflect(-wo, h);
    } else {
        wi = sampleCosineHemisphere(vec2(u.y, u.z));
    }
    pdf = bsdfPdf(p, wo, wi);
    return wi.z > 0.0f && pdf > 0.0f;
}

HOLLOW_END
#endif
