// A pass's field vertices, laid out by bounce, finished and gathered into the field's order
// (guide/pass_records.h): path by path, bounce by bounce, whatever the layers and thread blocks they were
// read in, each finished with what its path's copy slots up to its spare one gathered and with its light
// sample where that arrived.
#include <random>

#include <gtest/gtest.h>

#include "guide/pass_records.h"
#include "shared/field_vertex_finish.h"

namespace hollow::test {
namespace {

struct Pass {
    std::vector<gpu::PathFieldState> states;
    std::vector<gpu::FieldVertex> vertices;  // by bounce, then path
    std::vector<glm::vec3> slotRadiance;     // by copy slot, then path
};

constexpr std::uint32_t kSlots = 17;

// Random recorded bounces (none on some paths), random copies on a few, and each vertex's leaf and
// direction naming its place (leaf = path, direction.x = bounce).
Pass randomPass(std::uint32_t pathCount, std::uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.1f, 1.0f);
    Pass pass;
    pass.states.resize(pathCount);
    for (gpu::PathFieldState& s : pass.states) {
        s.recordedDepths = rng() % 4 == 0 ? 0u : std::uint32_t(rng()) & ((1u << HOLLOW_FIELD_RECORDED_DEPTHS) - 1u);
        s.usedSlots = rng() % 8 == 0 ? (std::uint32_t(rng()) & ((1u << kSlots) - 1u)) | 1u : 1u;
        s.litDepths = std::uint32_t(rng()) & ((1u << HOLLOW_FIELD_RECORDED_DEPTHS) - 1u);
    }
    pass.vertices.resize(std::size_t(HOLLOW_FIELD_RECORDED_DEPTHS) * pathCount);
    for (std::uint32_t d = 0; d < HOLLOW_FIELD_RECORDED_DEPTHS; ++d) {
        for (std::uint32_t p = 0; p < pathCount; ++p) {
            gpu::FieldVertex& v = pass.vertices[std::size_t(d) * pathCount + p];
            v.record.leaf = p;
            v.record.direction = gpu::vec3(float(d), 0.0f, 0.0f);
            v.radianceBefore = gpu::vec3(0.01f * unit(rng));
            v.throughputAfter = gpu::vec3(unit(rng), unit(rng), unit(rng));
            v.throughputIn = gpu::vec3(unit(rng), unit(rng), unit(rng));
            v.ownLight = gpu::vec3(0.005f * unit(rng));
            v.spare = std::uint32_t(rng() % kSlots);
        }
    }
    pass.slotRadiance.resize(std::size_t(kSlots) * pathCount);
    for (glm::vec3& r : pass.slotRadiance) r = glm::vec3(unit(rng), unit(rng), unit(rng));
    return pass;
}

// What the vertex's continuation gathered: its path's used slots 0 .. spare, in slot order.
glm::vec3 expectedThrough(const Pass& pass, std::uint32_t pathCount, std::uint32_t p, std::uint32_t spare) {
    glm::vec3 sum(0.0f);
    for (std::uint32_t c = 0; c <= spare; ++c) {
        if ((pass.states[p].usedSlots >> c) & 1u) sum += pass.slotRadiance[std::size_t(c) * pathCount + p];
    }
    return sum;
}

// Across several of the gather's thread blocks.
TEST(PassRecords, ArePathByPathAndBounceByBounceFinishedWithTheirContinuationsSlotsAndLightSamples) {
    const std::uint32_t pathCount = 20000;
    const Pass pass = randomPass(pathCount, 7);
    std::vector<gpu::GuideFieldRecord> records(3 * std::size_t(pathCount) * HOLLOW_FIELD_RECORDED_DEPTHS);  // a larger pass's
    gatherPassRecords(pass.states.data(), pass.vertices.data(), pass.slotRadiance.data(), pathCount, records);
    std::size_t i = 0, split = 0, unlit = 0;
    for (std::uint32_t p = 0; p < pathCount; ++p) {
        for (std::uint32_t d = 0; d < HOLLOW_FIELD_RECORDED_DEPTHS; ++d) {
            if (((pass.states[p].recordedDepths >> d) & 1u) == 0u) continue;
            ASSERT_LT(i, records.size());
            ASSERT_EQ(records[i].leaf, p) << "record " << i;
            ASSERT_EQ(records[i].direction.x, float(d)) << "record " << i;
            // As the CPU backend begins it: the light sample in both sums where it arrived, else in neither.
            gpu::FieldVertex v = pass.vertices[std::size_t(d) * pathCount + p];
            const bool lit = (pass.states[p].litDepths >> d) & 1u;
            v.radianceBefore = lit ? v.radianceBefore + v.ownLight : v.radianceBefore;
            v.ownLight = lit ? v.ownLight : glm::vec3(0.0f);
            const gpu::GuideFieldRecord want = gpu::finishFieldVertex(v, expectedThrough(pass, pathCount, p, v.spare));
            ASSERT_EQ(records[i].radiance, want.radiance) << "record " << i;
            ASSERT_EQ(records[i].outgoing, want.outgoing) << "record " << i;
            ASSERT_EQ(records[i].direct, want.direct) << "record " << i;
            split += pass.states[p].usedSlots != 1u && v.spare > 0u;
            unlit += !lit;
            ++i;
        }
    }
    EXPECT_EQ(records.size(), i);
    EXPECT_GT(split, 1000u);  // the copies' slots were exercised
    EXPECT_GT(unlit, 10000u);  // and occluded light samples
}

TEST(PassRecords, NoneWhereNoPathRecorded) {
    Pass pass = randomPass(5, 3);
    for (gpu::PathFieldState& s : pass.states) s.recordedDepths = 0;
    std::vector<gpu::GuideFieldRecord> records(10);
    gatherPassRecords(pass.states.data(), pass.vertices.data(), pass.slotRadiance.data(), 5, records);
    EXPECT_TRUE(records.empty());
}

}  // namespace
}  // namespace hollow::test
