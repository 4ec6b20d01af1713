// Guided Russian roulette and splitting (shared/guided_roulette.h) keep every path's expected weight:
// over u, copies x weight averages exactly 1 whatever the estimates and caps, and the copies stay within
// their caps. And the guide field learns the L_o guided roulette reads: the mean of its records'.
#include <algorithm>

#include <gtest/gtest.h>

#include "guide/trained_field.h"
#include "shared/guided_roulette.h"

namespace hollow::test {
namespace {

gpu::FrameUniforms guidedFrame() {
    gpu::FrameUniforms f{};
    f.flags = HOLLOW_FLAG_GUIDED_ROULETTE;
    f.rouletteDepth = 1;
    f.rouletteFloor = 0.8f;
    f.rouletteFloorDepth = 16;
    return f;
}

constexpr int kPoints = 1 << 16;

// E over u of copies x weight, by a midpoint rule on kPoints points: exact for these step functions but
// for the placement of their steps, so the error is below one point's weight, 1 / (kPoints q) for a
// survival probability q.
double tolerance(float survival) { return 1.0 / (kPoints * double(survival)); }

double expectedWeight(const gpu::FrameUniforms& f, uint32_t depth, glm::vec3 beta, float outgoing, float direct,
                      float estimate, uint32_t maxCopies, uint32_t* mostCopies) {
    const int n = kPoints;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
        gpu::RouletteDecision d =
            gpu::arrivalRoulette(f, depth, beta, outgoing, direct, estimate, maxCopies, (float(i) + 0.5f) / n);
        // A copy continues with probability survival, then with weight 1 / survival (continuePath).
        EXPECT_GE(d.survival, std::min(HOLLOW_MIN_SURVIVAL, float(beta.x)));
        EXPECT_LE(d.survival, 1.0f);
        sum += double(d.copies) * double(d.weight);
        *mostCopies = std::max(*mostCopies, d.copies);
    }
    return sum / n;
}

TEST(GuidedRoulette, KeepsEveryPathsExpectedWeight) {
    const gpu::FrameUniforms f = guidedFrame();
    for (float ratio : {0.001f, 0.05f, 0.2f, 0.3f, 0.34f, 1.0f, 1.7f, 2.5f, 3.9f, 7.0f, 1000.0f}) {
        for (uint32_t maxCopies : {1u, 2u, 16u}) {
            uint32_t most = 0;
            // beta of luminance 1 against L_o / I = ratio; and with the field not knowing (roulette by throughput).
            // Light samples that bring all of L_o (a cut path keeps its light sample) or none (it ends here).
            for (float direct : {ratio, 0.0f}) {
                const double known = expectedWeight(f, 5, glm::vec3(1.0f), ratio, direct, 1.0f, maxCopies, &most);
                EXPECT_NEAR(known, 1.0, tolerance(std::clamp(ratio, HOLLOW_MIN_SURVIVAL, 1.0f)))
                    << "ratio " << ratio << " direct " << direct << " max copies " << maxCopies;
                EXPECT_LE(most, std::min(maxCopies, HOLLOW_MAX_SPLIT));
            }
            const double unknown = expectedWeight(f, 20, glm::vec3(ratio), 0.0f, 0.0f, 1.0f, maxCopies, &most);
            EXPECT_NEAR(unknown, 1.0, tolerance(std::min(ratio, 1.0f))) << "beta " << ratio << " without an estimate";
        }
    }
}

TEST(GuidedRoulette, SplitsLargeContributionsAndThinsSmallOnes) {
    const gpu::FrameUniforms f = guidedFrame();
    // direct = ratio: the light sample is all of L_o, so a path that may not survive keeps it.
    auto mean = [&](float ratio, uint32_t depth, float direct) {
        double copies = 0.0;
        for (int i = 0; i < 1000; ++i) {
            gpu::RouletteDecision d =
                gpu::arrivalRoulette(f, depth, glm::vec3(1.0f), ratio, direct, 1.0f, 16, (float(i) + 0.5f) / 1000.0f);
            copies += d.copies * d.survival;  // the copies expected to continue past their light samples
        }
        return copies / 1000.0;
    };
    EXPECT_NEAR(mean(2.5f, 5, 2.5f), 2.5, 1e-3) << "about r copies where r is above the window";
    EXPECT_NEAR(mean(1.0f, 5, 1.0f), 1.0, 0.0) << "inside the window the path goes on as it is";
    EXPECT_NEAR(mean(0.25f, 5, 0.25f), std::max(0.25f, HOLLOW_MIN_SURVIVAL), 1e-3) << "below it, it survives with probability max(r, floor)";
    EXPECT_NEAR(mean(0.01f, 5, 0.01f), HOLLOW_MIN_SURVIVAL, 1e-3) << "but not less than the floor";
    EXPECT_NEAR(mean(0.01f, 0, 0.01f), 1.0, 0.0) << "no roulette before rouletteDepth";
    int ended = 0;
    for (int i = 0; i < 1000; ++i) {
        gpu::RouletteDecision d = gpu::arrivalRoulette(f, 5, glm::vec3(1.0f), 0.25f, 0.1f, 1.0f, 16, (float(i) + 0.5f) / 1000.0f);
        EXPECT_EQ(d.survival, 1.0f) << "a light sample of less than half of L_o: the path ends at arrival or goes on whole";
        ended += d.copies == 0u ? 1 : 0;
    }
    EXPECT_NEAR(ended / 1000.0, 1.0 - std::max(0.25f, HOLLOW_MIN_SURVIVAL), 1e-3);
}

TEST(GuidedRoulette, CopiesDrawTheirOwnNumbers) {
    EXPECT_EQ(gpu::splitBranch(7u, 3u, 0u), 7u) << "the first copy keeps its parent's numbers";
    std::vector<uint32_t> branches;
    for (uint32_t depth = 0; depth < 64; ++depth) {
        for (uint32_t copy = 1; copy < HOLLOW_MAX_SPLIT; ++copy) branches.push_back(gpu::splitBranch(0u, depth, copy));
    }
    std::sort(branches.begin(), branches.end());
    EXPECT_EQ(std::adjacent_find(branches.begin(), branches.end()), branches.end());
    EXPECT_EQ(std::count(branches.begin(), branches.end(), 0u), 0) << "branch 0 is the unsplit path's";
}

// The copies of a split take consecutive blocks that tile the splitting copy's range exactly (its own
// slot and its spare ones): no two copies of a camera path ever share a slot, and none is lost.
TEST(GuidedRoulette, CopiesTileTheirSlotRange) {
    for (std::uint32_t spare = 0; spare <= HOLLOW_MAX_PATH_SPLITS; ++spare) {
        for (std::uint32_t copies = 1; copies <= std::min(HOLLOW_MAX_SPLIT, spare + 1u); ++copies) {
            std::uint32_t next = 0;
            for (std::uint32_t c = 0; c < copies; ++c) {
                EXPECT_EQ(gpu::copyOffset(spare, copies, c), next) << "spare " << spare << " copies " << copies;
                next += 1u + gpu::copyShare(spare, copies, c);
            }
            EXPECT_EQ(next, spare + 1u) << "spare " << spare << " copies " << copies;
            EXPECT_EQ(gpu::copyShare(spare, 1u, 0u), spare) << "a copy that does not split keeps its budget";
        }
    }
}

TEST(GuideField, LearnsEachLeafsOutgoingRadiance) {
    GuideFieldOptions options;
    options.spatialSplitRecords = 1.0e9f;  // one leaf
    SyntheticRecords synthetic = syntheticRecords(4000, 5);
    std::vector<gpu::GuideFieldRecord>& records = synthetic.records;
    double sum = 0.0;
    for (std::size_t i = 0; i < records.size(); ++i) {
        records[i].outgoing = float(i % 7);
        sum += records[i].outgoing;
    }
    GuideField field(unitCubeRoot(), options);
    EXPECT_EQ(field.spatialNodes()[0].outgoingRadiance, 0.0f) << "unknown before any record";
    placeInLeaves(field, synthetic);
    field.add(records.data(), records.size());
    field.endPass();
    EXPECT_NEAR(field.spatialNodes()[0].outgoingRadiance, sum / double(records.size()), 1e-5);
    field.add(records.data(), 8);  // too few to learn from: the last estimate stays
    field.endPass();
    EXPECT_NEAR(field.spatialNodes()[0].outgoingRadiance, sum / double(records.size()), 1e-5);
}

// A record names its leaf; one naming a node that is no leaf of the field (a stale or corrupt index) is
// dropped, not counted in some other leaf.
TEST(GuideField, DropsRecordsThatNameNoLeaf) {
    GuideFieldOptions options;
    options.spatialSplitRecords = 1.0e9f;  // one leaf
    SyntheticRecords synthetic = syntheticRecords(200, 6);
    std::vector<gpu::GuideFieldRecord>& records = synthetic.records;
    GuideField field(unitCubeRoot(), options);
    placeInLeaves(field, synthetic);
    for (std::size_t i = 0; i < records.size(); ++i) {
        records[i].outgoing = i % 2 == 0 ? 1.0f : 5.0f;
        if (i % 2 == 1) records[i].leaf = i % 4 == 1 ? std::uint32_t(field.spatialNodes().size()) : HOLLOW_INVALID_INDEX;
    }
    field.add(records.data(), records.size());
    field.endPass();
    EXPECT_FLOAT_EQ(field.spatialNodes()[0].outgoingRadiance, 1.0f);
}

}  // namespace
}  // namespace hollow::test
