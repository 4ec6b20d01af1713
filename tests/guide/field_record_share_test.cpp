// Which camera paths give the guide field records (shared/field_record_share.h): every path of a field
// pass of up to HOLLOW_FIELD_RECORDED_PATHS, that many in expectation of a larger one, and the host
// weighs their records back by the share (render_field.h's fieldRecordWeight).
#include <cmath>

#include <gtest/gtest.h>

#include "guide/render_field.h"
#include "shared/field_record_share.h"

namespace hollow::test {
namespace {

// Pass k holds samples 2^k - 1 .. 2^(k+1) - 2: the kernels' pass (fieldPassOf) and the host's pass ends
// (endsFieldPass) are the same passes.
TEST(FieldRecordShare, FieldPassesDoubleAndEndWhereTheHostRebuildsTheField) {
    std::uint32_t first = 0;
    for (std::uint32_t k = 0; k < 12; ++k) {
        const std::uint32_t last = 2 * first;  // 2^(k+1) - 2
        for (std::uint32_t s = first; s <= last; ++s) {
            ASSERT_EQ(gpu::fieldPassOf(s), k) << "sample " << s;
            ASSERT_EQ(endsFieldPass(s), s == last) << "sample " << s;
        }
        first = last + 1;
    }
}

TEST(FieldRecordShare, EveryPathGivesRecordsUntilTheFieldHasLearned) {
    for (std::uint32_t pixels : {64u * 64u, 512u * 512u}) {
        for (std::uint32_t s = 0; s < 31; ++s) EXPECT_EQ(gpu::fieldRecordShare(pixels, s), 1.0f) << "sample " << s;
    }
    EXPECT_EQ(gpu::fieldRecordShare(64 * 64, 31), 0.5f);  // pass 5: 32 samples of 4096 pixels
    EXPECT_EQ(gpu::fieldRecordShare(64 * 64, 62), 0.5f);
    EXPECT_EQ(gpu::fieldRecordShare(64 * 64, 63), 0.25f);  // pass 6
    EXPECT_EQ(gpu::fieldRecordShare(64 * 64, 127), 0.125f);
    EXPECT_EQ(gpu::fieldRecordShare(64 * 64, 255), 0.0625f);  // pass 8
    EXPECT_EQ(gpu::fieldRecordShare(64 * 64, 511), 0.0625f);  // pass 9 would take 1/32: no fewer than 1/16
    EXPECT_EQ(gpu::fieldRecordShare(16 * 16, 127), 1.0f);      // 32768 paths a pass: all of them
    EXPECT_EQ(gpu::fieldRecordShare(32 * 32, 255), 0.25f);    // 65536 of 262144
}

// A thinned pass keeps no fewer paths than the pass before it, however large the film, until the least
// share: the field never learns from fewer paths than it did at 16 samples.
TEST(FieldRecordShare, APassKeepsTheRecordsOfThePassBeforeIt) {
    const std::uint32_t pixels = 512 * 512;
    EXPECT_EQ(gpu::fieldRecordShare(pixels, 31), 0.5f);
    EXPECT_EQ(gpu::fieldRecordShare(pixels, 63), 0.25f);
    EXPECT_EQ(gpu::fieldRecordShare(pixels, 127), 0.125f);
    EXPECT_EQ(gpu::fieldRecordShare(pixels, 255), 0.0625f);
    EXPECT_EQ(gpu::fieldRecordShare(pixels, 1u << 30), 0.0625f);
}

// The paths that give records over a 256x256 film at samples 127 and 255 (passes 7 and 8: shares 1/8
// and 1/16, the least) and over a 32x32 one (1/2 and 1/4) are that share of the pixels, within 5 standard
// deviations of the binomial; the host weighs each record back.
TEST(FieldRecordShare, ThePathsThatGiveRecordsAreTheShare) {
    for (std::uint32_t side : {256u, 32u}) {
        gpu::FrameUniforms frame{};
        frame.width = side;
        frame.height = side;
        frame.seed = 7;
        IntegratorSettings settings;
        settings.width = side;
        settings.height = side;
        const std::uint32_t pixels = side * side;
        for (std::uint32_t s : {127u, 255u}) {
            const double share = gpu::fieldRecordShare(pixels, s);
            double recorded = 0.0;
            for (std::uint32_t p = 0; p < pixels; ++p) recorded += gpu::fieldPathRecorded(frame, p, s) ? 1.0 : 0.0;
            EXPECT_NEAR(recorded, share * pixels, 5.0 * std::sqrt(pixels * share * (1.0 - share)))
                << side << "x" << side << ", sample " << s;
            EXPECT_EQ(fieldRecordWeight(settings, nullptr, s) * share, 1.0);
        }
    }
}

}  // namespace
}  // namespace hollow::test
