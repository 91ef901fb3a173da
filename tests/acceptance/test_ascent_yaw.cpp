// The out-of-plane channel of the E guidance (R-446 Fig. 6.3: the burnout state constrained to a
// specified plane): the Fig. 6.8 case built with I0 read at the nominal injection point
// (R-446 5.3-5.4, tools/ground/ascent_case.hpp), where the site lies off the target plane
// through R'_LEM and the aim point and the Moon's rotation carries it further. Truth: the
// definition of the target (y = y' = 0 at burnout) and the intercept (the CSM at the aim point at
// TOF). Delta V2 is printed beside R-446's for this reading of I0 (docs/lgc-ascent.md).
#include <gtest/gtest.h>

#include "tests/acceptance/test_ascent_support.hpp"

namespace {

using namespace ascent_test;

template <class A>
void yaw_case(double phi_ff_deg, double dv2_r446) {
  FlightSetup fs;
  fs.spec.phi_ff_deg = phi_ff_deg;
  const auto r = fly<A>(fs);
  ASSERT_TRUE(r.cut_off);
  std::printf("injection-offset I0, phi_FF %.1f (%s): y %.1f ft, y' %.3f fps at burnout, miss %.0f ft, "
              "V1 %.1f fps, gamma %+.3f deg, dV2 %.1f fps (R-446 %.0f: %+.1f), dV lost %.1f fps\n",
              phi_ff_deg, A::kFlight ? "flight" : "ref", r.y_bo_ft, r.ydot_bo_fps, r.miss_ft, r.v1_fps,
              r.gamma_deg, r.dv2_fps, dv2_r446, r.dv2_fps - dv2_r446, r.dv_lost_fps);
  EXPECT_LT(std::fabs(r.y_bo_ft), 50.0);
  EXPECT_LT(std::fabs(r.ydot_bo_fps), 0.1);
  EXPECT_LT(r.miss_ft, 500.0);
}

TEST(AscentOutOfPlane, Fig6_8SiteOffTargetPlaneRef) { yaw_case<fx::RefArith>(153.5, 140); }
TEST(AscentOutOfPlane, Fig6_8SiteOffTargetPlaneFlight) { yaw_case<fx::FlightArith>(153.5, 140); }
TEST(AscentOutOfPlane, Fig6_10SiteOffTargetPlaneRef) { yaw_case<fx::RefArith>(213.5, 148); }

}  // namespace
