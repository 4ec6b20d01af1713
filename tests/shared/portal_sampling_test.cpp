// A guide field leaf's portal (shared/guide_portal.h), as the kernels and the CPU backend sample it: the
// samples follow the density (chi-square on the sphere), each carries the density evaluation gives, and
// the density integrates to 1 over the directions that reach the rectangle. The chi-square's bins are
// integrated by a midpoint rule, which a density with edges defeats where the rectangle is narrow: there
// the portal's solid angle from its own samples (the mean of 1 / pdf) must agree with uniform directions'.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "shared/guide_portal.h"
#include "shared/sampling.h"
#include "support/chi_square.h"

namespace hollow::gpu {
namespace {

constexpr int kTests = 1;  // chi-square cases below, for the Sidak correction
double significance() { return 1.0 - std::pow(1.0 - 0.01, 1.0 / kTests); }

GuidePortal portal(vec3 corner, vec3 edgeU, vec3 edgeV) {
    GuidePortal q{};
    q.corner = corner;
    q.edgeU = edgeU;
    q.edgeV = edgeV;
    q.share = 1.0f;
    return q;
}

// Seen from the origin: a large rectangle ahead, and a narrow one (a slit) off to the side and tilted
// away, where t^2 / cos varies most across it.
const GuidePortal kAhead = portal(vec3(-1.0f, -0.5f, 0.3f), vec3(2.0f, 0.0f, 0.0f), vec3(0.0f, 1.5f, 0.0f));
const GuidePortal kSlit = portal(vec3(0.4f, -1.0f, 0.2f), vec3(0.0f, 2.0f, 0.0f), vec3(0.1f, 0.0f, 0.6f));

void expectFits(GuidePortal q, unsigned seed) {
    double pValue = chiSquarePValue([&](vec3 u, vec3& w) {
        float pdf;
        return samplePortal(q, vec3(0.0f), vec2(u.x, u.y), w, pdf);
    }, [&](vec3 w) { return portalPdf(q, vec3(0.0f), w); }, seed);
    EXPECT_GT(pValue, significance());
}

TEST(PortalSampling, ChiSquareAhead) { expectFits(kAhead, 21); }

// Mean and standard error of n draws of f.
template <typename F>
glm::dvec2 meanAndError(int n, F f) {
    double sum = 0.0, squares = 0.0;
    for (int i = 0; i < n; ++i) {
        double x = f();
        sum += x;
        squares += x * x;
    }
    const double mean = sum / n;
    return {mean, std::sqrt(std::max(0.0, squares / n - mean * mean) / n)};
}

TEST(PortalSampling, SolidAngleOfTheSlitAgreesBothWays) {
    std::mt19937 rng(22);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int n = 1000000;
    glm::dvec2 sampled = meanAndError(n, [&] {
        vec3 w;
        float pdf;
        return samplePortal(kSlit, vec3(0.0f), vec2(unit(rng), unit(rng)), w, pdf) ? 1.0 / double(pdf) : 0.0;
    });
    glm::dvec2 uniform = meanAndError(n, [&] {
        vec3 w = sampleUniformCone(vec2(unit(rng), unit(rng)), -1.0f);
        return portalPdf(kSlit, vec3(0.0f), w) > 0.0f ? 4.0 * HOLLOW_PI : 0.0;
    });
    EXPECT_NEAR(sampled.x, uniform.x, 5.0 * std::sqrt(sampled.y * sampled.y + uniform.y * uniform.y))
        << "solid angle " << sampled.x << " from the portal's samples, " << uniform.x << " from uniform directions";
}

TEST(PortalSampling, SamplesCarryTheEvaluatedDensity) {
    std::mt19937 rng(23);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const vec3 from(-0.3f, 0.2f, -0.4f);
    for (const GuidePortal& q : {kAhead, kSlit}) {
        for (int i = 0; i < 10000; ++i) {
            vec3 w;
            float pdf;
            ASSERT_TRUE(samplePortal(q, from, vec2(unit(rng), unit(rng)), w, pdf));
            ASSERT_NEAR(length(w), 1.0f, 1e-5f);
            EXPECT_NEAR(portalPdf(q, from, w), pdf, 1e-3f * pdf);
        }
    }
}

// Uniform directions over the sphere: the mean of 4 pi pdf is the integral, 1, within 5 standard errors
// of the estimate; directions away from the rectangle have density 0.
TEST(PortalSampling, DensityIntegratesToOne) {
    std::mt19937 rng(24);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const int n = 2000000;
    for (const GuidePortal& q : {kAhead, kSlit}) {
        glm::dvec2 integral = meanAndError(n, [&] {
            vec3 w = sampleUniformCone(vec2(unit(rng), unit(rng)), -1.0f);  // the whole sphere
            return 4.0 * HOLLOW_PI * double(portalPdf(q, vec3(0.0f), w));
        });
        EXPECT_NEAR(integral.x, 1.0, 5.0 * integral.y) << "standard error " << integral.y;
        EXPECT_EQ(portalPdf(q, vec3(0.0f), vec3(0.0f, 0.0f, -1.0f)), 0.0f);
    }
}

}  // namespace
}  // namespace hollow::gpu
