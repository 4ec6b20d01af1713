// `--guide-at`'s picture shows the density the render samples: where the point's leaf has a portal, the
// portal's share of it, seen from the point, beside the quadtree's (app/guide_picture.h).
#include <gtest/gtest.h>

#include "app/guide_picture.h"
#include "guide/trained_field.h"
#include "shared/equal_area.h"

namespace hollow::test {
namespace {

// A unit-cube root with a uniform prior and a 1 x 1 portal in the plane z = 2 over it, share 0.5.
GuideField fieldWithPortal() {
    gpu::GuidePortal portal = rootPortal(glm::vec3(0.0f, 0.0f, 2.0f), glm::vec3(1.0f, 0.0f, 0.0f), glm::vec3(0.0f, 1.0f, 0.0f));
    portal.share = 0.5f;
    return GuideField({FieldRoot{glm::vec3(0.0f), glm::vec3(1.0f), FieldPrior{}, portal}}, {});
}

TEST(GuidePicture, TheDensityIntegratesToOneOverTheSquare) {
    const GuideField field = fieldWithPortal();
    const glm::vec3 p(0.5f);
    const std::uint32_t leaf = field.leafAt(0, p);
    // Midpoint rule on a fine grid: the portal's edges cut cells, so a few cells' worth of error.
    constexpr int n = 1024;
    double sum = 0.0;
    for (int y = 0; y < n; ++y) {
        for (int x = 0; x < n; ++x) {
            sum += guideSquareDensity(field, leaf, p, (glm::vec2(x, y) + 0.5f) / float(n));
        }
    }
    EXPECT_NEAR(sum / (double(n) * n), 1.0, 0.01);
}

TEST(GuidePicture, ThePortalShowsFromThePoint) {
    const GuideField field = fieldWithPortal();
    const glm::vec3 p(0.5f);
    const std::uint32_t leaf = field.leafAt(0, p);
    const glm::vec2 up = gpu::directionToSquare(glm::vec3(0.0f, 0.0f, 1.0f));
    const glm::vec2 down = gpu::directionToSquare(glm::vec3(0.0f, 0.0f, -1.0f));
    // Straight up the portal is 1.5 away: density t^2 / A = 2.25 per steradian, 4 pi times that on the square.
    EXPECT_NEAR(guideSquareDensity(field, leaf, p, up), 0.5f + 0.5f * 4.0f * HOLLOW_PI * 2.25f, 1e-3f);
    EXPECT_NEAR(guideSquareDensity(field, leaf, p, down), 0.5f, 1e-6f);
    // From the point beside the portal's plane's edge the same direction misses it.
    EXPECT_NEAR(guideSquareDensity(field, leaf, glm::vec3(0.5f, 1.5f, 0.5f), up), 0.5f, 1e-6f);
}

}  // namespace
}  // namespace hollow::test
