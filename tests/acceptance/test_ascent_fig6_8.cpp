// R-446 Figs. 6.8-6.12 and 6.15: the powered ascent to intercept, flown closed loop on the truth
// simulation with perfect navigation, in the reference (double) and the flight (fixed point)
// instances of the same E guidance. Truth: the figures' values; tolerances from issue 5.
#include <gtest/gtest.h>

#include "tests/acceptance/r446_registry.hpp"
#include "tests/acceptance/test_ascent_support.hpp"

namespace {

using namespace ascent_test;

struct Figure {
  const char* name;
  const char* id;  // the registry's prefix (tests/acceptance/disagreements.yaml)
  double phi_ff_deg;
  double burn_s, v1_fps, gamma_deg, h_per_ft, dv2_fps;
  bool perilune_before;
};
// R-446 Sec. 6.3 text and Figs. 6.8, 6.10: burn 421 s for both.
constexpr Figure kFig6_8{"Fig. 6.8/6.9", "fig6_8", 153.5, 421.0, 5576.0, 0.26, 59433.0, 140.0, false};
constexpr Figure kFig6_10{"Fig. 6.10/6.11", "fig6_10", 213.5, 421.0, 5580.0, -0.18, 59540.0, 148.0, true};

template <class A>
FlightResult fly_figure(const Figure& f) {
  FlightSetup fs;
  fs.spec.phi_ff_deg = f.phi_ff_deg;
  return fly<A>(fs);
}

void check_figure(const Figure& f, const FlightResult& r, const char* arith) {
  std::printf("%s [%s] differences from R-446: burn %+.2f s, V1 %+.2f fps, gamma %+.3f deg, "
              "h_per %+.0f ft, dV2 %+.1f fps\n",
              f.name, arith, r.burn_s - f.burn_s, r.v1_fps - f.v1_fps, r.gamma_deg - f.gamma_deg,
              r.h_perilune_ft - f.h_per_ft, r.dv2_fps - f.dv2_fps);
  ASSERT_TRUE(r.cut_off);
  EXPECT_NEAR(r.burn_s, f.burn_s, 3.0);
  EXPECT_NEAR(r.v1_fps, f.v1_fps, 10.0);
  EXPECT_NEAR(r.gamma_deg, f.gamma_deg, 0.15);
  EXPECT_NEAR(r.h_perilune_ft, f.h_per_ft, 3000.0);
  EXPECT_EQ(r.perilune_before_aim, f.perilune_before);
  // The guidance's own objective: burnout at 60,000 ft on an intercept course. The miss at the
  // aim point after the 2963 s coast is the burnout velocity error times the coast.
  EXPECT_NEAR(r.alt_bo_ft, 60000.0, 100.0);
  EXPECT_LT(r.miss_ft, 500.0);
}

// Delta V2 on its own: with the intercept met (miss of tens of feet), Delta V2 is fixed by the
// geometry built from I0 (docs/lgc-ascent.md, "I0"), not by the guidance, so a failure here points
// at the case construction.
void check_dv2(const Figure& f, const FlightResult& r, const char* arith) {
  ASSERT_TRUE(r.cut_off);
  r446::check(std::string(f.id) + ".dv2." + arith, r.dv2_fps, f.dv2_fps, 15.0);
}

TEST(AscentFig6_8, ReferenceArithmetic) {
  const auto r = fly_figure<fx::RefArith>(kFig6_8);
  print("Fig. 6.8 ref", r);
  check_figure(kFig6_8, r, "ref");
}
TEST(AscentFig6_8, DeltaV2Reference) { check_dv2(kFig6_8, fly_figure<fx::RefArith>(kFig6_8), "ref"); }
TEST(AscentFig6_8, DeltaV2Flight) { check_dv2(kFig6_8, fly_figure<fx::FlightArith>(kFig6_8), "flight"); }
TEST(AscentFig6_8, FlightArithmetic) {
  const auto r = fly_figure<fx::FlightArith>(kFig6_8);
  print("Fig. 6.8 flight", r);
  check_figure(kFig6_8, r, "flight");
}
TEST(AscentFig6_10, ReferenceArithmetic) {
  const auto r = fly_figure<fx::RefArith>(kFig6_10);
  print("Fig. 6.10 ref", r);
  check_figure(kFig6_10, r, "ref");
}
TEST(AscentFig6_10, DeltaV2Reference) { check_dv2(kFig6_10, fly_figure<fx::RefArith>(kFig6_10), "ref"); }
TEST(AscentFig6_10, DeltaV2Flight) { check_dv2(kFig6_10, fly_figure<fx::FlightArith>(kFig6_10), "flight"); }
TEST(AscentFig6_10, FlightArithmetic) {
  const auto r = fly_figure<fx::FlightArith>(kFig6_10);
  print("Fig. 6.10 flight", r);
  check_figure(kFig6_10, r, "flight");
}

// Fixed point against double: the same ascent, the injection-state difference stated.
TEST(AscentFixedVsDouble, InjectionStateDifference) {
  const auto rf = fly_figure<fx::FlightArith>(kFig6_8);
  const auto rr = fly_figure<fx::RefArith>(kFig6_8);
  const double dr_ft = (rf.r_inj - rr.r_inj).norm() / kFtToM;
  const double dv_fps = (rf.v_inj - rr.v_inj).norm() / kFtToM;
  std::printf("fixed - double at injection (Fig. 6.8): |dr| %.2f ft, |dv| %.4f fps, burn %+.4f s, "
              "dV2 %+.3f fps\n", dr_ft, dv_fps, rf.burn_s - rr.burn_s, rf.dv2_fps - rr.dv2_fps);
  EXPECT_LT(dr_ft, 100.0);
  EXPECT_LT(dv_fps, 0.5);
}

// Fig. 6.12: 421.5 s, initial and final acceleration 10.8 and 19.8 fps^2, cut-off velocity
// 5500-5600 fps. Fig. 6.15 / Sec. 5.4 item 5: Delta-V lost about 460 fps, about 10 fps apart for
// positive and negative injection flight-path angles.
TEST(AscentFig6_12, AccelerationsAndCutoffBand) {
  const auto r8 = fly_figure<fx::RefArith>(kFig6_8);
  const auto r10 = fly_figure<fx::RefArith>(kFig6_10);
  std::printf("Fig. 6.12: burn %.2f s (R-446 421.5), a0 %.2f (10.8), af %.2f (19.8) fps^2, "
              "V1 %.1f / %.1f fps (5500-5600)\n",
              r8.burn_s, r8.a_initial_fps2, r8.a_final_fps2, r8.v1_fps, r10.v1_fps);
  std::printf("Fig. 6.15: dV lost %.1f fps (gamma %+.2f), %.1f fps (gamma %+.2f); difference %.1f "
              "fps (R-446: ~460, ~10 apart)\n",
              r8.dv_lost_fps, r8.gamma_deg, r10.dv_lost_fps, r10.gamma_deg,
              r8.dv_lost_fps - r10.dv_lost_fps);
  EXPECT_NEAR(r8.burn_s, 421.5, 3.0);
  EXPECT_NEAR(r8.a_initial_fps2, 10.8, 0.15);
  EXPECT_NEAR(r8.a_final_fps2, 19.8, 0.3);
  for (double v : {r8.v1_fps, r10.v1_fps}) {
    EXPECT_GT(v, 5500.0);
    EXPECT_LT(v, 5600.0);
  }
  EXPECT_NEAR(r8.dv_lost_fps, 460.0, 30.0);
  EXPECT_NEAR(r10.dv_lost_fps, 460.0, 30.0);
  // "About 10 fps apart" (Fig. 6.15), no sign given: R-446 states the difference to one figure,
  // so what it would write as "about 10" lies in 5 .. 15 fps. The former bound (|d| < 20) passed
  // any difference from 0 to twice R-446's.
  r446::check("fig6_15.dv_lost_difference", std::fabs(r8.dv_lost_fps - r10.dv_lost_fps), 10.0, 5.0);
}

}  // namespace
