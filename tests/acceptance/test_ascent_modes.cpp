// The other modes of the ascent program, flown closed loop: parking-orbit and emergency-launch
// (clear perilune) targets (R-446 Sec. 6.1, 6.2.1), the free-altitude mode (6.2.4) and the
// burnout-attitude mode (6.2.7). Truths: the conic of the truth state at cutoff against the
// definition of each target (circular orbit; perilune at burnout and the vis-viva apolune; the
// commanded r', v_theta, alpha at burnout).
#include <gtest/gtest.h>

#include "tests/acceptance/test_ascent_support.hpp"

namespace {

using namespace ascent_test;

template <class A>
void parking_orbit() {
  FlightSetup fs;
  fs.targeting = Targeting::parking_orbit;
  fs.launch_delay_s = 300;  // past the direct-ascent window
  const auto r = fly<A>(fs);
  print(A::kFlight ? "parking orbit flight" : "parking orbit ref", r);
  ASSERT_TRUE(r.cut_off);
  std::printf("parking orbit: perilune %.0f ft, apolune %.0f ft (circular at 60,000)\n", r.h_perilune_ft, r.h_apolune_ft);
  EXPECT_NEAR(r.h_perilune_ft, 60000, 1000);
  EXPECT_NEAR(r.h_apolune_ft, 60000, 1000);
}
TEST(AscentParkingOrbit, CircularAtBurnoutAltitudeRef) { parking_orbit<fx::RefArith>(); }
TEST(AscentParkingOrbit, CircularAtBurnoutAltitudeFlight) { parking_orbit<fx::FlightArith>(); }

template <class A>
void emergency() {
  FlightSetup fs;
  fs.targeting = Targeting::emergency;
  fs.overspeed_fps = 20;
  fs.launch_delay_s = 1234;  // any time
  const auto r = fly<A>(fs);
  ASSERT_TRUE(r.cut_off);
  // Vis-viva: r_p = r_D, v_p = v_circ + 20 fps -> r_a = r_p v_p^2 r_p / (2 mu - v_p^2 r_p).
  const double mu = 4.904e12, rp = 1741.6e3 + 60000 * kFtToM;
  const double vp = std::sqrt(mu / rp) + 20 * kFtToM;
  const double ra = rp * rp * vp * vp / (2 * mu - vp * vp * rp);
  const double ha_ft = (ra - 1741.6e3) / kFtToM;
  std::printf("emergency launch (%s): perilune %.0f ft (60,000), apolune %.0f ft (vis-viva %.0f)\n",
              A::kFlight ? "flight" : "ref", r.h_perilune_ft, r.h_apolune_ft, ha_ft);
  EXPECT_NEAR(r.h_perilune_ft, 60000, 1000);
  EXPECT_NEAR(r.h_apolune_ft, ha_ft, 2000);
  EXPECT_GT(r.h_perilune_ft, 35000);  // R-446 Sec. 5.4's perilune limit
}
TEST(AscentEmergencyLaunch, ClearPeriluneWithOverspeedRef) { emergency<fx::RefArith>(); }
TEST(AscentEmergencyLaunch, ClearPeriluneWithOverspeedFlight) { emergency<fx::FlightArith>(); }

template <class A>
void free_altitude() {
  FlightSetup fs;
  fs.targeting = Targeting::orbit_insertion;
  fs.mode = lgc::guidance::AscentMode::free_altitude;
  fs.rdot_d_fps = 30;
  fs.vtheta_d_fps = 5500;
  const auto r = fly<A>(fs);
  ASSERT_TRUE(r.cut_off);
  std::printf("free altitude (%s): r' %.2f (30) fps, v_theta %.2f (5500) fps, burnout %.0f ft, predicted "
              "(Eq. 6.69, last cycle) %.0f ft\n",
              A::kFlight ? "flight" : "ref", r.rdot_bo_fps, r.vtheta_bo_fps, r.alt_bo_ft, r.alt_bo_pred_ft);
  EXPECT_NEAR(r.rdot_bo_fps, 30, 1.0);
  EXPECT_NEAR(r.vtheta_bo_fps, 5500, 1.0);
  EXPECT_NEAR(r.alt_bo_pred_ft, r.alt_bo_ft, 200);
}
TEST(AscentFreeAltitude, MeetsVelocityTargetsAndPredictsRadiusRef) { free_altitude<fx::RefArith>(); }
TEST(AscentFreeAltitude, MeetsVelocityTargetsAndPredictsRadiusFlight) { free_altitude<fx::FlightArith>(); }

template <class A>
void burnout_attitude() {
  FlightSetup fs;
  fs.targeting = Targeting::orbit_insertion;
  fs.mode = lgc::guidance::AscentMode::burnout_attitude;
  fs.rdot_d_fps = 0;
  fs.vtheta_d_fps = 5500;
  fs.sin_alpha_d = std::sin(-5 * kDeg);
  const auto r = fly<A>(fs);
  ASSERT_TRUE(r.cut_off);
  std::printf("burnout attitude (%s): r' %.2f (0) fps, v_theta %.2f (5500) fps, alpha at the last cycle %.2f "
              "(-5) deg, burnout %.0f ft\n",
              A::kFlight ? "flight" : "ref", r.rdot_bo_fps, r.vtheta_bo_fps, std::asin(r.sin_alpha_final) / kDeg,
              r.alt_bo_ft);
  EXPECT_NEAR(r.rdot_bo_fps, 0, 1.0);
  EXPECT_NEAR(r.vtheta_bo_fps, 5500, 1.0);
  EXPECT_NEAR(std::asin(r.sin_alpha_final) / kDeg, -5, 0.5);
}
TEST(AscentBurnoutAttitude, MeetsVelocityAndThrustAngleRef) { burnout_attitude<fx::RefArith>(); }
TEST(AscentBurnoutAttitude, MeetsVelocityAndThrustAngleFlight) { burnout_attitude<fx::FlightArith>(); }

}  // namespace
