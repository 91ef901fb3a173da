// SERVICER against the truth: truth sim + IMU (perfect) + CDU + LgcComponent + a scripted
// ascent-engine burn, in one lockstep node on memq://. The LGC sees only PIPA and CDU pulses and
// its pre-launch load.
//
// Expected errors (derivation in docs/lgc-node.md, "Error budget"):
//  coast, 80 nm... here 60,000 ft circular (r = 1759.9 km, |g| = 1.583 m/s^2, omega = 9.49e-4
//  rad/s), h = 2 s, N = 600 cycles in 20 min:
//   * Average-G truncation: local position error h^3 |g| omega / 6 = 2.0 mm, local velocity
//     error h^3 |g| omega^2 / 12 = 0.95 um/s; summed coherently over N and the velocity error
//     carried to position with the along-track factor 3 t: <= 1.2 m + 3 * 0.57 mm/s * 600 s
//     = 2.2 m.
//   * fixed point: GDT/2 rounds to B7 (LSB 4.77e-5 m/s, rms 1.4e-5 m/s) and each rounding
//     enters VN twice (as g_n dt/2 and g_{n+1} dt/2): a velocity random walk of 2.8e-5 m/s per
//     cycle, 6.8e-4 m/s (1 sigma) after N = 600, and its integral about 0.5 m; RN rounds to
//     1/16 m (rms 1.8 cm a cycle: 0.44 m over N). MUM is exact at B36 for 4.904e8 m^3/cs^2.
//     About 1 m and 2e-3 m/s (3 sigma) against the double instance.
//   * PIPA quantization: coasting, no pulses at all (zero sensed force): 0.
//   => coast bound 3.5 m, velocity 3.5 mm/s (omega x bound).
//  burn (60 s, 3500 lbf on 10,500 lb, a_T ~ 3.3 m/s^2, engine switched at READACCS times):
//   * PIPA: the carried remainder keeps the velocity error under 1 pulse per axis (1.7 cm/s
//     in magnitude); its integral over the burn <= 1.7 cm/s * 60 s = 1.0 m.
//   * Average-G's constant-thrust assumption: local h^3 |d a_T/dt| / 12 with
//     d a_T/dt = a_T^2 / v_e = 3.6e-3 m/s^3: 2.4 mm per cycle, 0.07 m in 30 cycles.
//   => after the burn: the coast bound + 1.1 m in position, + 1.7 cm/s in velocity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "node_harness.hpp"

namespace {

using node_test::Compared;

const Compared& at(const std::vector<Compared>& s, double t) {
  for (const auto& c : s)
    if (std::fabs(c.t_s - t) < 1e-6) return c;
  throw std::runtime_error("no sample at t = " + std::to_string(t));
}

void print(const char* what, const Compared& c) {
  std::printf("%-24s t=%7.1f s  fixed-truth %.3f m %.5f m/s | double-truth %.3f m %.5f m/s | fixed-double %.3f m "
              "%.6f m/s | UNITX %.2e rad\n",
              what, c.t_s, c.dr_m, c.dv_mps, c.ref_dr_m, c.ref_dv_mps, c.fx_ref_dr_m, c.fx_ref_dv_mps,
              c.body_x_err_rad);
}

}  // namespace

TEST(NodeServicer, CoastTwentyMinutesThenBurnMatchesTruth) {
  node_test::RunOptions o;
  node_test::load_orbit(o);
  o.duration_s = 1302;  // the 1300 s cycle completes after its reading
  o.burn_on_s = 1200;  // on and off at READACCS times (see the header: no switching error)
  o.burn_off_s = 1260;
  // Body +X (the thrust axis) 40 deg from MCI +x toward +y (middle gimbal 40 deg, clear of
  // gimbal lock); at 1200 s the LEM is at 65 deg, so the burn is mostly radial, partly retrograde.
  o.q_body_to_mci = {std::cos(20.0 * M_PI / 180), 0, 0, std::sin(20.0 * M_PI / 180)};
  const node_test::RunResult res = node_test::run_node(o);
  ASSERT_GE(res.samples.size(), 640u);
  EXPECT_EQ(res.telemetry.alarm_count, 0);

  const Compared& coast = at(res.samples, 1200);
  const Compared& burn = at(res.samples, 1260);
  const Compared& after = at(res.samples, 1300);
  print("end of coast", coast);
  print("end of burn", burn);
  print("40 s after the burn", after);
  double worst_coast_dr = 0, worst_dr = 0;
  for (const auto& c : res.samples) {
    if (c.t_s <= 1200) worst_coast_dr = std::max(worst_coast_dr, c.dr_m);
    worst_dr = std::max(worst_dr, c.dr_m);
  }
  std::printf("worst |dr| in coast %.3f m, overall %.3f m; duty mean %.4f, max %.4f\n", worst_coast_dr, worst_dr,
              res.telemetry.duty_cumulative, res.duty_max);

  // Coast: the bounds derived above.
  EXPECT_LT(worst_coast_dr, 3.5);
  EXPECT_LT(coast.dv_mps, 3.5e-3);
  // The double instance has no fixed-point error: Average-G truncation only (2.2 m).
  EXPECT_LT(coast.ref_dr_m, 2.2);
  // Fixed point against the double instance on the same readings (the fixed-point error).
  for (const auto* c : {&coast, &burn, &after}) {
    EXPECT_LT(c->fx_ref_dr_m, 1.0) << c->t_s;
    EXPECT_LT(c->fx_ref_dv_mps, 2e-3) << c->t_s;
  }
  // Burn: coast bound plus PIPA quantization and the thrust-variation term.
  EXPECT_LT(burn.dr_m, 3.5 + 1.1);
  EXPECT_LT(burn.dv_mps, 3.5e-3 + 0.017);
  EXPECT_LT(after.dv_mps, 3.5e-3 + 0.017);
  EXPECT_LT(after.dr_m, 3.5 + 1.1 + 0.017 * 40);
  // UNITX (body +X from CDUX/Y/Z and REFSMMAT) against the truth attitude: the CDU count is
  // 2^-15 rev = 1.9e-4 rad; two angles, plus the fixed-point sin/cos.
  for (const auto& c : res.samples)
    if (c.t_s > 0) {  // t = 0: the load, no reading yet
      EXPECT_LT(c.body_x_err_rad, 4e-4) << c.t_s;
    }
}

// On the surface: the LGC navigates the site vector turning with the Moon, then integrates from
// the ignition time it was given. The LEM stands 30 s, then the ascent engine fires 40 s (the
// vertical rise and beyond); ignition at 31.37 s is not a READACCS time, so the lift-off cycle's
// support-force correction is exercised.
TEST(NodeServicer, SurfaceThenLiftOffMatchesTruth) {
  node_test::RunOptions o;
  o.sim.lem.initial = sim::LemInitial::on_surface;
  o.sim.lem.staged = true;
  o.sim.lem.thrust_termination_sigma_fps = 0.0;
  o.sim.csm.enabled = false;
  o.sim.lem.site.latitude_deg = 10.0;
  o.sim.lem.site.longitude_deg = 25.0;
  ground::apply_scenario_load(o.lgc, o.sim, imu::ImuConfig::perfect().initial_q_sm_to_mci);
  ASSERT_EQ(o.lgc.load.lem_initial, lgc::LemLoad::surface);
  o.lgc.servicer.liftoff_s = 31.37;
  o.burn_on_s = 31.37;
  o.burn_off_s = 71.37;
  o.duration_s = 82;
  // The truth's surface attitude is the site's (body +X up); the script's hold command is not
  // used on the surface and after lift-off holds the same attitude.
  const Eigen::Quaterniond q = sim::site_attitude_fixed(o.sim.lem.site);
  o.q_body_to_mci = {q.w(), q.x(), q.y(), q.z()};
  const node_test::RunResult res = node_test::run_node(o);
  ASSERT_GE(res.samples.size(), 39u);
  EXPECT_EQ(res.telemetry.alarm_count, 0);
  const Compared& standing = at(res.samples, 30);
  const Compared& lift = at(res.samples, 32);
  const Compared& end = at(res.samples, 80);
  print("standing", standing);
  print("first cycle in flight", lift);
  print("end", end);
  if (std::getenv("LGCB_PRINT_SAMPLES"))
    for (const auto& c : res.samples) print("", c);
  // Standing: the site vector in fixed point (B24: 1/16 m LSB, rotation angle B1 rev) against
  // the truth's rotating site: a few LSB.
  EXPECT_LT(standing.dr_m, 0.25);
  EXPECT_LT(standing.dv_mps, 1e-3);
  // Lift-off cycle: the support-force share removed, Average-G over the 0.63 s left; the PIPA
  // remainder (< 1 pulse per axis) and the thrust-onset within the frame: cm/s, cm.
  EXPECT_LT(lift.dv_mps, 0.02);
  EXPECT_LT(lift.dr_m, 0.25);
  // 48 s later, 40 s of them thrusting: PIPA bound 1.7 cm/s * 48 s = 0.8 m; and the cutoff at
  // 71.37 s, 1.37 s into a 2 s interval: Average-G spreads that interval's increment over the
  // whole interval, a position error a_T tau (h - tau) / 2 <= a_T h^2 / 8 = 3.42 * 4 / 8 = 1.7 m
  // (a_T = 15.57 kN / 4555 kg at cutoff). Velocity is not affected (the increment is exact).
  EXPECT_LT(end.dv_mps, 0.02);
  EXPECT_LT(end.dr_m, 0.8 + 1.7 + 0.1);
}

// The LGC's own mu, 0.1% above the truth's: an independent prediction from the
// Clohessy-Wiltshire equations. The LGC's extra pull f = -eps g radial acts like a constant
// radial force on a circular orbit (g = n^2 r): x(t) = -eps r (1 - cos nt) (radial),
// y(t) = 2 eps r (nt - sin nt) (along-track, ahead). At 1200 s, nt = 1.138 rad:
// x = -1021 m, y = +810 m (|dr| = 1304 m); the linearisation is good to O(eps) = 0.1%, and the
// navigation error of the nominal run (about 1 m) is beside it.
TEST(NodeServicer, WrongMuGivesTheClohessyWiltshireDrift) {
  node_test::RunOptions o;
  node_test::load_orbit(o);
  const double eps = 1e-3;
  const sim::MoonProfile moon = sim::moon_profile(o.sim.profile);
  o.lgc.moon.mu_m3ps2 = moon.mu_m3ps2 * (1 + eps);
  o.duration_s = 1202;
  const node_test::RunResult res = node_test::run_node(o);
  const Compared& c = at(res.samples, 1200);
  const Eigen::Vector3d ur = c.r_truth.normalized();
  const Eigen::Vector3d ut = (c.v_truth - c.v_truth.dot(ur) * ur).normalized();
  const double r = c.r_truth.norm(), n = std::sqrt(moon.mu_m3ps2 / (r * r * r)), nt = n * 1200.0;
  const double x_cw = -eps * r * (1 - std::cos(nt)), y_cw = 2 * eps * r * (nt - std::sin(nt));
  const double x = c.dr_vec.dot(ur), y = c.dr_vec.dot(ut);
  std::printf("mu +0.1%%: radial %.1f m (CW %.1f), along-track %.1f m (CW %.1f)\n", x, x_cw, y, y_cw);
  EXPECT_NEAR(x, x_cw, 0.01 * std::fabs(x_cw) + 2.0);
  EXPECT_NEAR(y, y_cw, 0.01 * std::fabs(y_cw) + 2.0);
}

// Restart protection: a GOJAM during the burn, while SERVICER of the 1230 s reading is still
// being computed. Restart group 2 re-enters SERVICER from DELV (kept in erasable), group 1
// re-establishes READACCS: the reading is not lost and the navigation stays within the burn
// bound. (A lost 2 s reading would be a 6.6 m/s error.)
TEST(NodeServicer, HardwareRestartDuringBurnKeepsNavigation) {
  node_test::RunOptions o;
  node_test::load_orbit(o);
  o.duration_s = 1262;
  o.burn_on_s = 1200;
  o.burn_off_s = 1260;
  o.q_body_to_mci = {std::cos(20.0 * M_PI / 180), 0, 0, std::sin(20.0 * M_PI / 180)};
  o.hardware_restart_after_frame = 123000;  // READACCS ran in frame 123000 (1230.00 s)
  const node_test::RunResult res = node_test::run_node(o);
  ASSERT_EQ(res.restarts.size(), 1u);
  EXPECT_GE(res.restarts[0].jobs_lost, 1);  // SERVICER was in progress and was dropped
  EXPECT_EQ(res.telemetry.restarts_hardware, 1);
  const Compared& last = res.samples.back();
  print("after restart, end", last);
  EXPECT_GT(last.t_s, 1255.0);
  EXPECT_LT(last.dr_m, 3.5 + 1.1 + 1.7);  // burn bound, plus one off-grid interval (a_T h^2/8)
  EXPECT_LT(last.dv_mps, 3.5e-3 + 0.017);
}

// Bit-reproducible: the same run twice gives the same navigated states, to the last bit.
TEST(NodeServicer, RunsAreBitIdentical) {
  node_test::RunOptions o;
  node_test::load_orbit(o);
  o.duration_s = 130;
  o.burn_on_s = 100.37;
  o.burn_off_s = 120;
  const node_test::RunResult a = node_test::run_node(o), b = node_test::run_node(o);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_EQ(a.samples[i].t_s, b.samples[i].t_s);
    EXPECT_EQ(a.samples[i].dr_vec, b.samples[i].dr_vec);
    EXPECT_EQ(a.samples[i].dv_mps, b.samples[i].dv_mps);
  }
}
