// The program's contracts (lgc/targeting/aimpoint.hpp): inputs it cannot use are refused naming the
// field; the launch-time outputs follow R-446 Fig. 5.4's definitions; the time per degree of
// theta_0 is the CSM's period / 360 (R-446 Sec. 5.4: "every degree of theta_0 represents 20.4
// seconds"), checked against the analytic period of the circular orbit.
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "lgc/targeting/aimpoint.hpp"

namespace {

using namespace lgc::targeting;
constexpr double kPi = 3.14159265358979323846;

AimpointInputs inputs(double i0_deg) {
  AimpointInputs in;
  in.moon_radius_m = 1741.6e3;
  in.mu_m3ps2 = 4.904e12;
  const double a = in.moon_radius_m + 80 * 1852.0, vc = std::sqrt(in.mu_m3ps2 / a), ph = -2.0 * kPi / 180;
  in.r_csm_mci_m = {a * std::cos(ph), a * std::sin(ph), 0};
  in.v_csm_mci_mps = {-vc * std::sin(ph), vc * std::cos(ph), 0};
  const double lat = i0_deg * kPi / 180;
  in.r_site_mci_m = {in.moon_radius_m * std::cos(lat), 0, in.moon_radius_m * std::sin(lat)};
  return in;
}

TEST(AimpointProgram, RefusesUnusableInputsNamingTheField) {
  AimpointConfig cfg;
  auto expect_field = [&](AimpointInputs in, const std::string& field) {
    try {
      run_aimpoint(in, cfg, Arithmetic::reference);
      ADD_FAILURE() << "accepted bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  AimpointInputs in = inputs(0.5);
  in.mu_m3ps2 = 0;
  expect_field(in, "mu_m3ps2");
  in = inputs(0.5);
  in.r_csm_mci_m = {1e6, 0, 0};
  expect_field(in, "r_csm_mci_m");
  in = inputs(0.5);
  in.v_csm_mci_mps = {0, 0, 0};
  expect_field(in, "v_csm_mci_mps");
  in = inputs(0.5);
  in.r_site_mci_m = {0, 0, 0};
  expect_field(in, "r_site_mci_m");
}

TEST(AimpointProgram, LaunchTimesFollowFig5_4) {
  AimpointConfig cfg;
  cfg.injection_altitude_ft = 50000;
  const AimpointInputs in = inputs(0.5);
  const AimpointResult r = run_aimpoint(in, cfg, Arithmetic::reference);
  const double a = in.moon_radius_m + 80 * 1852.0;
  const double s_per_deg = 2 * kPi * std::sqrt(a * a * a / in.mu_m3ps2) / 360.0;
  EXPECT_NEAR(r.seconds_per_deg_theta0, s_per_deg, 1e-6);
  std::printf("seconds per degree of theta0: %.3f (R-446 20.4)\n", r.seconds_per_deg_theta0);
  EXPECT_NEAR(r.seconds_per_deg_theta0, 20.4, 0.1);
  for (const FamilyResult* f : {&r.above, &r.below}) {
    ASSERT_TRUE(f->found) << f->reason;
    // t_ndl and t_ldl: injection times at the window's theta_0 limits less the ascent time.
    EXPECT_NEAR(f->t_ldl_s - f->t_ndl_s, (f->theta0_max_deg - f->theta0_min_deg) * s_per_deg, 0.05);
    EXPECT_NEAR(f->t_injection_s - cfg.ascent_time_s - f->t_ndl_s, (cfg.theta0_initial_deg - f->theta0_min_deg) * s_per_deg,
                0.05);
    EXPECT_DOUBLE_EQ(f->t_lpo_s, f->t_ndl_s + cfg.parking_orbit_limit_after_ndl_s);
    EXPECT_LE(f->theta0_min_deg, cfg.theta0_initial_deg);
    EXPECT_GE(f->theta0_max_deg, cfg.theta0_initial_deg);
    // The trajectories at the limits pass both checks, and the aim point is where the CSM is.
    EXPECT_TRUE(f->first.dv_ok && f->first.perilune_ok && f->last.dv_ok && f->last.perilune_ok);
    EXPECT_LT(f->aim.aim_miss_ft, 1.0);
    EXPECT_NEAR(std::hypot(f->aim_point_mci_ft[0], f->aim_point_mci_ft[1]), a / 0.3048, 1.0);
  }
  EXPECT_GT(r.above.aim.phi_deg, 180.0);
  EXPECT_LT(r.below.aim.phi_deg, 180.0);
}

TEST(AimpointProgram, OneFamilyOnly) {
  AimpointConfig cfg;
  cfg.family = lgc::targeting::FamilySearch::below;
  const AimpointResult r = run_aimpoint(inputs(0.5), cfg, Arithmetic::reference);
  EXPECT_TRUE(r.above.family.empty());
  EXPECT_EQ(r.below.family, "below");
}

}  // namespace
