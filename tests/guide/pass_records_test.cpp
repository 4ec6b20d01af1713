// A pass's field vertices, laid out by bounce, gathered into the field's order (guide/pass_records.h):
// path by path, bounce by bounce, whatever the layers and thread blocks they were read in.
#include <random>

#include <gtest/gtest.h>

#include "guide/pass_records.h"

namespace hollow::test {
namespace {

// Each vertex's record names its place: leaf = path, direction.x = bounce.
std::vector<gpu::FieldVertex> labelledVertices(std::uint32_t pathCount) {
    std::vector<gpu::FieldVertex> vertices(std::size_t(HOLLOW_FIELD_RECORDED_DEPTHS) * pathCount);
    for (std::uint32_t d = 0; d < HOLLOW_FIELD_RECORDED_DEPTHS; ++d) {
        for (std::uint32_t p = 0; p < pathCount; ++p) {
            gpu::FieldVertex& v = vertices[std::size_t(d) * pathCount + p];
            v.record.leaf = p;
            v.record.direction = gpu::vec3(float(d), 0.0f, 0.0f);
        }
    }
    return vertices;
}

// Across several of the gather's thread blocks, random recorded bounces (none on some paths).
TEST(PassRecords, ArePathByPathAndBounceByBounce) {
    const std::uint32_t pathCount = 20000;
    std::mt19937 rng(7);
    std::vector<gpu::PathFieldState> states(pathCount);
    for (gpu::PathFieldState& s : states) {
        s.recordedDepths = rng() % 4 == 0 ? 0u : std::uint32_t(rng()) & ((1u << HOLLOW_FIELD_RECORDED_DEPTHS) - 1u);
    }
    const std::vector<gpu::FieldVertex> vertices = labelledVertices(pathCount);
    std::vector<gpu::GuideFieldRecord> records(3 * std::size_t(pathCount) * HOLLOW_FIELD_RECORDED_DEPTHS);  // a larger pass's
    gatherPassRecords(states.data(), vertices.data(), pathCount, records);
    std::size_t i = 0;
    for (std::uint32_t p = 0; p < pathCount; ++p) {
        for (std::uint32_t d = 0; d < HOLLOW_FIELD_RECORDED_DEPTHS; ++d) {
            if (((states[p].recordedDepths >> d) & 1u) == 0u) continue;
            ASSERT_LT(i, records.size());
            ASSERT_EQ(records[i].leaf, p) << "record " << i;
            ASSERT_EQ(records[i].direction.x, float(d)) << "record " << i;
            ++i;
        }
    }
    EXPECT_EQ(records.size(), i);
}

TEST(PassRecords, NoneWhereNoPathRecorded) {
    std::vector<gpu::PathFieldState> states(5);
    const std::vector<gpu::FieldVertex> vertices = labelledVertices(5);
    std::vector<gpu::GuideFieldRecord> records(10);
    gatherPassRecords(states.data(), vertices.data(), 5, records);
    EXPECT_TRUE(records.empty());
}

}  // namespace
}  // namespace hollow::test
