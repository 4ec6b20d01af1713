// Which camera paths give the guide field records (shared/field_record_share.h): every path of a field
// pass of up to HOLLOW_FIELD_RECORDED_PATHS, that many in expectation of a larger one, and the host
// weighs their records back by the share (render_field.h's fieldRecordWeight).
#include <cmath>

#include <gtest/gtest.h>

#include "guide/render_field.h"
#include "shared/field_record_share.h"

namespace hollow::test {
namespace {

TEST(FieldRecordShare, EveryPathOfASmallPassGivesRecords) {
    const std::uint32_t pixels = 64 * 64;  // pass 4 (samples 15-30) holds 16 * 4096 = 65536 paths
    for (std::uint32_t s = 0; s <= 30; ++s) EXPECT_EQ(gpu::fieldRecordShare(pixels, s), 1.0f) << "sample " << s;
    EXPECT_EQ(gpu::fieldRecordShare(pixels, 31), 0.5f);  // pass 5: 32 samples
    EXPECT_EQ(gpu::fieldRecordShare(pixels, 62), 0.5f);
    EXPECT_EQ(gpu::fieldRecordShare(pixels, 63), 0.25f);  // pass 6: 64 samples
    EXPECT_EQ(gpu::fieldRecordShare(512 * 512, 0), 0.25f);
}

// Over a 512x512 film, the paths that give records at samples 0 (share 1/4) and 1 (pass 1: 1/8) are that
// share of the pixels, within 5 standard deviations of the binomial; the host weighs each record back.
TEST(FieldRecordShare, ThePathsThatGiveRecordsAreTheShare) {
    gpu::FrameUniforms frame{};
    frame.width = 512;
    frame.height = 512;
    frame.seed = 7;
    IntegratorSettings settings;
    settings.width = frame.width;
    settings.height = frame.height;
    const double pixels = double(frame.width) * frame.height;
    for (std::uint32_t s : {0u, 1u}) {
        const double share = gpu::fieldRecordShare(frame.width * frame.height, s);
        double recorded = 0.0;
        for (std::uint32_t p = 0; p < frame.width * frame.height; ++p) recorded += gpu::fieldPathRecorded(frame, p, s) ? 1.0 : 0.0;
        EXPECT_NEAR(recorded, share * pixels, 5.0 * std::sqrt(pixels * share * (1.0 - share))) << "sample " << s;
        EXPECT_EQ(fieldRecordWeight(settings, s) * share, 1.0);
    }
}

}  // namespace
}  // namespace hollow::test
