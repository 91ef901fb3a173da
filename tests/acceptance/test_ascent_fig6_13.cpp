// R-446 Fig. 6.13: launch delays of 0 to 100 s on the Fig. 6.8 ascent (phi_FF = 153.5 deg,
// I0 = 0.5 deg, 60,000 ft, theta_0 = 8.5 deg at zero delay) with the time of arrival fixed: the
// ascent-to-intercept guidance absorbs the delay (R-446 Eqs. 6.70-6.71). Truth: the figure's rows.
#include <gtest/gtest.h>

#include <ostream>

#include "tests/acceptance/r446_registry.hpp"
#include "tests/acceptance/test_ascent_support.hpp"

namespace {

using namespace ascent_test;

struct Row {
  double delay_s, t_ff_s, v1_fps, alpha1_deg, dv2_fps, h_per_ft;
  bool before;
};
// R-446 Fig. 6.13 (T_FF, V1, alpha1, dV2, H_per, perilune location w.r.t. rendezvous).
constexpr Row kRows[] = {
    {0, 2963, 5576, 0.26, 140, 59400, false},  {20, 2943, 5579, -0.07, 155, 59800, true},
    {40, 2923, 5584, -0.40, 176, 56200, true}, {60, 2903, 5588, -0.74, 200, 48100, true},
    {80, 2883, 5593, -1.08, 227, 36200, true}, {100, 2863, 5598, -1.42, 255, 21200, true},
};

void PrintTo(const Row& r, std::ostream* os) { *os << "launch delay " << r.delay_s << " s"; }

class AscentFig6_13 : public ::testing::TestWithParam<Row> {};

TEST_P(AscentFig6_13, LaunchDelayRow) {
  const Row row = GetParam();
  FlightSetup fs;
  fs.launch_delay_s = row.delay_s;
  const auto r = fly<fx::RefArith>(fs);
  print("Fig. 6.13 row", r);
  std::printf("Fig. 6.13 delay %3.0f s: V1 %.1f (%+.1f) fps, alpha1 %+.2f (%+.2f) deg, dV2 %.1f (%+.1f) "
              "fps, H_per %.0f (%+.0f) ft, perilune %s (R-446 %s), T_ff %.0f (R-446 %.0f) s\n",
              row.delay_s, r.v1_fps, r.v1_fps - row.v1_fps, r.gamma_deg, r.gamma_deg - row.alpha1_deg,
              r.dv2_fps, r.dv2_fps - row.dv2_fps, r.h_perilune_ft, r.h_perilune_ft - row.h_per_ft,
              r.perilune_before_aim ? "before" : "after", row.before ? "before" : "after",
              r.t_ff_s - row.delay_s - (r.burn_s - 421.0), row.t_ff_s);
  ASSERT_TRUE(r.cut_off);
  EXPECT_NEAR(r.v1_fps, row.v1_fps, 10.0);
  EXPECT_NEAR(r.gamma_deg, row.alpha1_deg, 0.15);
  EXPECT_EQ(r.perilune_before_aim, row.before);
  EXPECT_LT(r.miss_ft, 500.0);
  const std::string id = "fig6_13.delay_" + std::to_string(static_cast<int>(row.delay_s)) + "s.";
  r446::check(id + "dv2.ref", r.dv2_fps, row.dv2_fps, 15.0);
  r446::check(id + "h_perilune.ref", r.h_perilune_ft, row.h_per_ft, 3000.0);
}

INSTANTIATE_TEST_SUITE_P(Rows, AscentFig6_13, ::testing::ValuesIn(kRows),
                         [](const auto& info) { return "delay_" + std::to_string(static_cast<int>(info.param.delay_s)) + "s"; });

}  // namespace
