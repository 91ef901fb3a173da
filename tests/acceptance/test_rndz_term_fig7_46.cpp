// R-446 Fig. 7.46 (7.6.2): the three cases of Fig. 7.45 at the higher initial weight of 5680 lb.
// "The major effect is a reduced overall terminal phase time for the 5680 weight condition. The
// heavier weight LEM requires longer thrust maneuvers with resulting shorter coast periods
// (especially the first coast period of Case 3) for the same R-Rdot schedule." R-446 prints no
// numbers for it; the test holds those statements, case by case against Fig. 7.45's 4480 lb.
#include <gtest/gtest.h>

#include "test_rndz_term_support.hpp"

namespace {
using namespace term_test;

RunResult run_case(const char* plan, double weight_lb) {
  RunSetup su;
  su.kase = kFig745;
  su.weight_lb = weight_lb;
  su.cfg.burn.steering = lgc::rendezvous::terminal::Steering::delta_v;
  cfg::parse_enum(plan, su.cfg.engines.high_rate_plan);
  return run(su);
}

// Thrust time of the first correction (all its engines).
double first_thrust_s(const RunResult& r) {
  double t = 0;
  int k = -1;
  for (const auto& p : r.periods) {
    if (!p.continuation) ++k;
    if (k == 0) t += p.t_cutoff_s - p.t_ignition_s;
  }
  return t;
}

TEST(RndzTermFig746, HeavierLemShortensThePhase) {
  double coast_cut[3] = {0, 0, 0};
  const char* plans[3] = {"ascent", "ascent_rcs_x", "ascent_rcs_z"};
  for (int i = 0; i < 3; ++i) {
    const RunResult light = run_case(plans[i], 4480.0);
    const RunResult heavy = run_case(plans[i], 5680.0);
    print(heavy, (std::string("Fig. 7.46 case ") + std::to_string(i + 1)).c_str());
    ASSERT_TRUE(light.ended && heavy.ended);
    EXPECT_EQ(corrections(heavy).size(), 3u);
    std::printf("case %d: phase %.1f -> %.1f s, first thrust %.1f -> %.1f s, first coast %.1f -> %.1f s\n", i + 1,
                light.duration_s(), heavy.duration_s(), first_thrust_s(light), first_thrust_s(heavy),
                coast_after(light, 0), coast_after(heavy, 0));
    EXPECT_LT(heavy.duration_s(), light.duration_s()) << plans[i];
    EXPECT_GT(first_thrust_s(heavy), first_thrust_s(light)) << plans[i];
    for (int k = 0; k < 2; ++k) EXPECT_LT(coast_after(heavy, k), coast_after(light, k)) << plans[i] << " coast " << k;
    EXPECT_NEAR(heavy.rdot_500ft_fps, -5.0, 1.0);
    coast_cut[i] = coast_after(light, 0) - coast_after(heavy, 0);
  }
  // "especially the first coast period of Case 3"
  EXPECT_GT(coast_cut[2], coast_cut[0]);
  EXPECT_GT(coast_cut[2], coast_cut[1]);
}

}  // namespace
