// The multiple-comparison threshold of the block tests against known normal quantiles.
#include "support/gpu_test.h"

namespace hollow::test {
namespace {

TEST(SidakZThreshold, MatchesNormalQuantiles) {
    EXPECT_NEAR(sidakZThreshold(1, 0.05), 1.95996, 1e-4);  // the two-sided 95% quantile
    EXPECT_NEAR(sidakZThreshold(1, 0.01), 2.57583, 1e-4);
    // 48 comparisons (4 x 4 blocks, 3 channels) at 1% overall: 2.094e-4 each.
    EXPECT_NEAR(sidakZThreshold(48, 0.01), 3.7074, 1e-3);
    EXPECT_GT(sidakZThreshold(480, 0.01), sidakZThreshold(48, 0.01));
}

}  // namespace
}  // namespace hollow::test
