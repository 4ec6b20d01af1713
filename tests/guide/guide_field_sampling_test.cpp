// The guide field's directional density (shared/guide_field.h), as the kernels and the CPU backend
// sample it: the quadtree times its cosine bound integrates to 1 over the sphere, its samples follow it
// (chi-square on the square), and a sample carries the density evaluation gives, before and after training.
#include <gtest/gtest.h>

#include "cpu/scene_binding.h"
#include "guide/render_field.h"
#include "guide/trained_field.h"
#include "shared/path_vertex.h"
#include "support/chi_square.h"

namespace hollow::test {
namespace {

constexpr int kTests = 4;  // chi-square cases below, for the Sidak correction
double significance() { return 1.0 - std::pow(1.0 - 0.01, 1.0 / kTests); }

const glm::vec3 kNormals[] = {glm::vec3(0.0f, 0.0f, 1.0f), glm::normalize(glm::vec3(-0.6f, 0.2f, 0.3f)),
                              glm::vec3(0.0f, -1.0f, 0.0f)};

// The field's first leaf's quadtree, through the accessors the kernels use.
struct BoundField {
    explicit BoundField(const GuideField& field) : scene{nullptr, nullptr, nullptr, nullptr, &field}, binding(scene) {
        root = field.spatialNodes()[field.leafAt(0, glm::vec3(0.5f))].child;
    }
    BoundScene scene;
    SceneBinding binding;
    std::uint32_t root = 0;
};

// Midpoints of a 2^depth grid on the equal-area square: exact for densities constant on its cells.
double integrateOverSphere(std::uint32_t root, glm::vec3 n) {
    const int cells = 1 << HOLLOW_GUIDE_MAX_QUAD_DEPTH;
    double sum = 0.0;
    for (int i = 0; i < cells; ++i) {
        for (int j = 0; j < cells; ++j) {
            glm::vec3 w = gpu::squareToDirection(glm::vec2((i + 0.5f) / cells, (j + 0.5f) / cells));
            sum += gpu::guideQuadtreePdf(root, n, w);
        }
    }
    return sum * 4.0 * HOLLOW_PI / (double(cells) * cells);
}

TEST(GuideFieldSampling, DensityIntegratesToOneBeforeAndAfterTraining) {
    GuideField prior(unitCubeRoot(), {});
    GuideField trained = trainedField(3, 20000);
    for (const GuideField* field : {&prior, &trained}) {
        BoundField bound(*field);
        for (glm::vec3 n : kNormals) {
            EXPECT_NEAR(integrateOverSphere(bound.root, n), 1.0, 1e-3)
                << (field == &prior ? "prior" : "trained") << " field, normal " << n.x << " " << n.y << " " << n.z;
        }
    }
}

TEST(GuideFieldSampling, TrainingConcentratesTheDensityOnTheRecords) {
    GuideField trained = trainedField(3, 20000);
    BoundField bound(trained);
    // Uniform would be 1 / 4 pi; 70 % of the records in a cone of 4.7 % of the sphere is 15x that.
    const float inCone = gpu::guideQuadtreePdf(bound.root, kRecordCone, kRecordCone) * 4.0f * HOLLOW_PI;
    EXPECT_GT(inCone, 5.0f);
    EXPECT_LT(gpu::guideQuadtreePdf(bound.root, kRecordCone, -kRecordCone) * 4.0f * HOLLOW_PI, 1.0f);
}

TEST(GuideFieldSampling, SamplesCarryTheEvaluatedDensity) {
    GuideField trained = trainedField(3, 20000);
    BoundField bound(trained);
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (glm::vec3 n : kNormals) {
        for (int i = 0; i < 20000; ++i) {
            glm::vec3 w;
            float pdf = 0.0f;
            ASSERT_TRUE(gpu::sampleGuideQuadtree(bound.root, n, glm::vec3(unit(rng), unit(rng), unit(rng)), w, pdf));
            ASSERT_NEAR(glm::length(w), 1.0f, 1e-4f);
            const float evaluated = gpu::guideQuadtreePdf(bound.root, n, w);
            // A sample on a cell's edge may be classified into its neighbour by evaluation.
            if (std::abs(evaluated - pdf) > 1e-4f * pdf) {
                glm::vec2 s = gpu::directionToSquare(w) * float(1 << HOLLOW_GUIDE_MAX_QUAD_DEPTH);
                EXPECT_LT(std::min(std::abs(s.x - std::round(s.x)), std::abs(s.y - std::round(s.y))), 1e-2f)
                    << "sampled pdf " << pdf << " but evaluated " << evaluated << " away from any cell edge";
            }
        }
    }
}

TEST(GuideFieldSampling, NothingIsSampledWhereTheCosineBoundIsZero) {
    GuideField trained = trainedField(3, 20000);
    BoundField bound(trained);
    std::mt19937 rng(6);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    const glm::vec3 n(0.0f, 0.0f, 1.0f);
    int below = 0;
    for (int i = 0; i < 20000; ++i) {
        glm::vec3 w;
        float pdf;
        if (gpu::sampleGuideQuadtree(bound.root, n, glm::vec3(unit(rng), unit(rng), unit(rng)), w, pdf) &&
            w.z < -0.02f) {
            ++below;
        }
    }
    // Quadrants straddling the horizon keep a sliver below it; whole quadrants below get nothing.
    EXPECT_EQ(below, 0);
}

// Chi-square on the equal-area square, 32 x 32 bins: the density is constant on the square's finest
// quadtree cells, so summing it over the 1024 x 1024 cells gives each bin's expected count exactly.
void expectChiSquare(const GuideField& field, glm::vec3 n, unsigned seed) {
    BoundField bound(field);
    constexpr int kBins = 32, kCells = 1 << HOLLOW_GUIDE_MAX_QUAD_DEPTH, kSamples = 1000000;
    std::vector<double> observed(kBins * kBins, 0.0), expected(kBins * kBins, 0.0);
    auto cellBin = [](glm::vec2 s) {
        glm::ivec2 b = glm::clamp(glm::ivec2(s * float(kBins)), glm::ivec2(0), glm::ivec2(kBins - 1));
        return std::size_t(b.y * kBins + b.x);
    };
    // A direction sampled on a cell's edge may round to the far side of it, in a bin the density
    // leaves empty: it then counts in the bin across the edge.
    auto binOf = [&](glm::vec2 s) {
        for (glm::vec2 nudge : {glm::vec2(0.0f), glm::vec2(1e-5f, 0.0f), glm::vec2(-1e-5f, 0.0f), glm::vec2(0.0f, 1e-5f),
                                glm::vec2(0.0f, -1e-5f)}) {
            if (expected[cellBin(s + nudge)] > 0.0) return cellBin(s + nudge);
        }
        return cellBin(s);
    };
    for (int i = 0; i < kCells; ++i) {
        for (int j = 0; j < kCells; ++j) {
            glm::vec2 s((i + 0.5f) / kCells, (j + 0.5f) / kCells);
            float pdf = gpu::guideQuadtreePdf(bound.root, n, gpu::squareToDirection(s));
            expected[cellBin(s)] += pdf * (4.0 * HOLLOW_PI / (double(kCells) * kCells)) * kSamples;
        }
    }
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    for (int k = 0; k < kSamples; ++k) {
        glm::vec3 w;
        float pdf;
        if (gpu::sampleGuideQuadtree(bound.root, n, glm::vec3(unit(rng), unit(rng), unit(rng)), w, pdf)) {
            observed[binOf(gpu::directionToSquare(w))] += 1.0;
        }
    }
    EXPECT_GT(gpu::chiSquarePValue(observed, expected), significance()) << "normal " << n.x << " " << n.y << " " << n.z;
}

TEST(GuideFieldSampling, ChiSquareOfThePrior) {
    GuideField prior(unitCubeRoot(), {});
    expectChiSquare(prior, kNormals[1], 11);
}

TEST(GuideFieldSampling, ChiSquareAfterTraining) {
    GuideField trained = trainedField(3, 20000);
    for (int i = 0; i < 3; ++i) expectChiSquare(trained, kNormals[i], 12 + unsigned(i));
}

// A vertex of a leaf that is on keeps its c, its number and its record; of a leaf that is off, where the
// backend's off leaves explore (the CPU's), a share explore (path_vertex.h's vertexStrategy): they sample the
// field with the exploring c, by a number rescaled to stay uniform, and alone give records. Stratified
// numbers make the counts exact.
TEST(GuideFieldSampling, AnOffLeafExploresAShareOfItsVertices) {
    GuideField prior(unitCubeRoot(), {});
    BoundField bound(prior);
    gpu::FrameUniforms frame{};
    frame.flags = HOLLOW_FLAG_GUIDE_FIELD | HOLLOW_FLAG_FIELD_SAMPLING;
    frame = withField(frame, &prior, true);
    ASSERT_NE(frame.flags & HOLLOW_FLAG_FIELD_EXPLORE, 0u);
    gpu::GuideWorkItem guide{};
    guide.axis = kNormals[0];
    guide.node = 0;
    guide.fieldLeaf = prior.leafAt(0, glm::vec3(0.5f));
    guide.probability = 0.3f;
    gpu::VertexStrategy on = gpu::vertexStrategy(frame, guide, 0.7f);
    EXPECT_TRUE(on.recorded);
    EXPECT_EQ(on.probability, 0.3f);
    EXPECT_EQ(on.u, 0.7f);

    guide.probability = 0.0f;
    const int n = 10000;
    int recorded = 0, guided = 0;
    double uSum = 0.0;
    for (int i = 0; i < n; ++i) {
        gpu::VertexStrategy s = gpu::vertexStrategy(frame, guide, (i + 0.5f) / n);
        if (!s.recorded) {
            EXPECT_EQ(s.probability, 0.0f) << "an off leaf's unrecorded vertex samples the BSDF alone";
            continue;
        }
        ++recorded;
        EXPECT_EQ(s.probability, HOLLOW_GUIDE_EXPLORE_PROBABILITY);
        ASSERT_GE(s.u, 0.0f);
        ASSERT_LT(s.u, 1.0f);
        uSum += s.u;
        guided += s.u < s.probability ? 1 : 0;
    }
    EXPECT_EQ(recorded, int(HOLLOW_GUIDE_OFF_RECORD_SHARE * n));
    EXPECT_NEAR(double(guided) / recorded, HOLLOW_GUIDE_EXPLORE_PROBABILITY, 1.0 / recorded + 1e-6);
    EXPECT_NEAR(uSum / recorded, 0.5, 1e-3);

    // Where they do not (the GPU's), an off leaf's vertices sample the BSDF and all give records.
    gpu::FrameUniforms plain{};
    plain.flags = HOLLOW_FLAG_GUIDE_FIELD | HOLLOW_FLAG_FIELD_SAMPLING;
    plain = withField(plain, &prior, false);
    EXPECT_EQ(plain.flags & HOLLOW_FLAG_FIELD_EXPLORE, 0u);
    for (float u : {0.1f, 0.6f}) {
        gpu::VertexStrategy s = gpu::vertexStrategy(plain, guide, u);
        EXPECT_TRUE(s.recorded);
        EXPECT_EQ(s.probability, 0.0f);
        EXPECT_EQ(s.u, u);
    }
}

}  // namespace
}  // namespace hollow::test
