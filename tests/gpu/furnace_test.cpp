// A closed box whose walls all emit Le and reflect with Lambert albedo a has radiance Le / (1 - a)
// everywhere, for every unbiased estimator: the test of energy conservation and MIS weights.
#include "support/gpu_test.h"

namespace hollow::test {
namespace {

struct FurnaceCase {
    Backend backend;
    bool nee;
};

void PrintTo(const FurnaceCase& c, std::ostream* os) {
    *os << (c.backend == Backend::Gpu ? "gpu" : "cpu") << ", NEE " << (c.nee ? "on" : "off");
}

class Furnace : public GpuTest, public ::testing::WithParamInterface<FurnaceCase> {};

TEST_P(Furnace, MeanEqualsLeOverOneMinusAlbedo) {
    const double le = 1.0, albedo = 0.5, expected = le / (1.0 - albedo);
    // With depth 64, the truncated series misses albedo^65 ~ 3e-20 of the answer.
    RenderResult r = renderForTest(ctx(), repoScene("furnace"), 32, 32, 64, 64, GetParam().nee, 7, GetParam().backend);
    FilmStats s = blockStats(r.film, 0, 0, 32, 32, -1);
    ASSERT_GT(s.standardError, 0.0);
    EXPECT_NEAR(s.mean, expected, 3.0 * s.standardError)
        << "standard error " << s.standardError;
    EXPECT_LT(s.standardError, 0.01 * expected) << "too few samples for the test to mean anything";
    EXPECT_EQ(r.stats.nonFiniteSamples, 0u);
}

// Russian roulette from the first bounce, with and without the survival floor, and with the floor ending
// early so both of its regimes act: every rule stays unbiased (Sidak over the 2 backends x 3 rules).
class FurnaceRoulette : public GpuTest {};

TEST_F(FurnaceRoulette, ExactUnderEveryRule) {
    const double expected = 1.0 / (1.0 - 0.5);
    struct Rule { float floor; std::uint32_t floorDepth; };
    for (Backend backend : {Backend::Gpu, Backend::Cpu}) {
        for (Rule rule : {Rule{0.0f, 0u}, Rule{0.8f, 1024u}, Rule{0.8f, 3u}}) {
            RenderResult r = renderForTest(ctx(), repoScene("furnace"), 32, 32, 64, 64, true, 8, backend, {}, 0,
                                           [rule](IntegratorSettings& s) {
                                               s.rouletteDepth = 1;
                                               s.rouletteFloor = rule.floor;
                                               s.rouletteFloorDepth = rule.floorDepth;
                                           });
            FilmStats s = blockStats(r.film, 0, 0, 32, 32, -1);
            EXPECT_NEAR(s.mean, expected, sidakZThreshold(6) * s.standardError)
                << (backend == Backend::Gpu ? "gpu" : "cpu") << " floor " << rule.floor << " until bounce "
                << rule.floorDepth << ", standard error " << s.standardError;
            EXPECT_LT(s.standardError, 0.02 * expected) << "too few samples for the test to mean anything";
        }
    }
}

INSTANTIATE_TEST_SUITE_P(BothBackends, Furnace,
                         ::testing::Values(FurnaceCase{Backend::Gpu, true}, FurnaceCase{Backend::Gpu, false},
                                           FurnaceCase{Backend::Cpu, true}, FurnaceCase{Backend::Cpu, false}),
                         [](const ::testing::TestParamInfo<FurnaceCase>& p) {
                             return std::string(p.param.backend == Backend::Gpu ? "Gpu" : "Cpu") +
                                    (p.param.nee ? "NeeOn" : "NeeOff");
                         });

}  // namespace
}  // namespace hollow::test
