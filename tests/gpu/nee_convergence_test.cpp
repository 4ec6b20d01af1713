// Next-event estimation with MIS and plain BSDF sampling estimate the same image: per-block means of the
// Cornell box agree within 3 standard errors. A direct-light-only render must not pass the same check,
// which shows the comparison can tell different images apart.
#include "support/gpu_test.h"

namespace hollow::test {
namespace {

constexpr std::uint32_t kSize = 64;
constexpr std::uint32_t kBlocks = 4;  // 4 x 4 blocks of 16 x 16 pixels

class NeeConvergence : public GpuTest {};

TEST_F(NeeConvergence, CornellBoxNeeOnEqualsNeeOff) {
    const std::string scene = repoScene("cornell-box");
    RenderResult withNee = renderForTest(ctx(), scene, kSize, kSize, 128, 8, true, 1);
    RenderResult withoutNee = renderForTest(ctx(), scene, kSize, kSize, 512, 8, false, 2);
    BlockComparison z = compareBlocks(withNee.film, withoutNee.film, kBlocks);
    std::printf("largest block z, NEE on vs off: %.2f (Sidak threshold %.2f)\n", z.largestZ, z.threshold());
    EXPECT_LT(z.largestZ, z.threshold()) << z.comparisons << " comparisons";
    RenderResult directOnly = renderForTest(ctx(), scene, kSize, kSize, 128, 1, true, 3);
    BlockComparison zDirect = compareBlocks(withNee.film, directOnly.film, kBlocks);
    std::printf("largest block z, full vs direct only: %.2f\n", zDirect.largestZ);
    EXPECT_GT(zDirect.largestZ, zDirect.threshold()) << "the comparison cannot see missing bounces";
}

}  // namespace
}  // namespace hollow::test
