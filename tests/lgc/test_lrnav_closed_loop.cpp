// The landing radar in the loop: truth sim + IMU + CDU (perfect) + the LR model (perfect noise,
// rays against the Moon's sphere: the site and its mesh are a quarter of the Moon away) + the LGC
// running SERVICER and R12, in one lockstep node on memq://. The LGC is loaded with its altitude
// 100 m too high; it sees only the PIPAs, the CDUs and the LR's words.
//
// The LEM coasts in a circular orbit 2 nm up (12,152 ft: below READLR's 35,000 ft; 5,500 fps: above
// READVEL's 2,000 fps, so altitude readings only) with body +X radial at t = 0. Expected:
//   - each accepted reading moves the altitude error e by -WH (1 - H/LRHMAX) (e - b) = -0.35 x 0.65
//     (e - b), b the LR's own error: e - b shrinks by 0.77 a pass, so 100 m is below 0.01 m after
//     35 passes (the first usable reading is the fourth: READLR's pass, then STILBADH's two);
//   - b is not 0: the altimeter beam (44 deg off the vertical in position 1) meets the curving
//     sphere farther out than flat ground would, so h_measured = s cos(theta) exceeds h by about
//     (h tan theta)^2 / (2 R), 3.7 m here; the test computes it exactly from the truth's attitude
//     and position at the end. The navigated altitude converges to truth + b within: the word's
//     quantum (1.079 ft of slant, 0.24 m of altitude at cos theta = 0.71: +-0.12 m), the lag of
//     the weighted average behind b (b changes 1e-4 m/s as the attitude turns: lag b' 2 s (1 - w)
//     / w < 1 mm), the reading 0-10 ms from PIPTIME (|hdot| < 0.1 m/s in this orbit: 1 mm), the
//     fixed point (0.1 m, test_lrnav_update's bound). Bound: 0.3 m.
//   - with R12 bypassed the error stays 100 m (the coast moves it 0.02 m in 100 s).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "node_harness.hpp"
#include "lgc/programs/lr_beams.hpp"
#include "lgc/programs/r12_program.hpp"
#include "radar_model/radar_components.hpp"

namespace {

struct Result {
  double nav_alt_err_m = 0;  // |R_lgc| - |R_truth| at the end
  double bias_m = 0;         // the LR's altitude minus the sphere's, at the end (exact)
  double bias_rate_mps = 0;  // its change over the last pass, per second
  double nav_v_err_mps = 0;  // |V_lgc - V_truth| at the end
  lgc::programs::LrCounts counts;
  int alarms = 0;
};

constexpr double kRMoon = 1741.6e3;

// What the LEM does and how the LGC's load is wrong.
struct Case {
  bool lr_enabled = true;
  double duration_s = 100.0;
  bool falling = false;            // false: the 2 nm orbit; true: dropped 5 km above the sphere
  double altitude_error_m = 100.0;  // added to the load's |R|
  Eigen::Vector3d velocity_error_mps = Eigen::Vector3d::Zero();  // added to the load's V
};

Result run(const Case& k) {
  node_test::RunOptions o;
  o.sim.lem.orbit.altitude_nm = 2.0;
  node_test::load_orbit(o);
  if (k.falling) {
    // At rest over the rotating Moon 5 km up on MCI +x: V = WM x R; it falls 2.9 km in 60 s.
    const double r = kRMoon + 5000.0, w = 2.6616995e-6;
    o.sim.lem.initial = sim::LemInitial::state;
    o.sim.lem.state.r_mci_m = {r, 0.0, 0.0};
    o.sim.lem.state.v_mci_mps = {0.0, w * r, 0.0};
    ground::apply_scenario_load(o.lgc, o.sim, imu::ImuConfig::perfect().initial_q_sm_to_mci);
  }
  o.lgc.programs = {"servicer", "r12"};
  o.lgc.bus.publish_lr_cmd = true;
  o.lgc.lr_update.enabled = k.lr_enabled;
  o.lgc.load.site_fixed_m = {0.0, kRMoon, 0.0};  // |RLS|: the LR's sphere
  const Eigen::Vector3d r0(o.lgc.load.lem.r_mci_m[0], o.lgc.load.lem.r_mci_m[1], o.lgc.load.lem.r_mci_m[2]);
  const Eigen::Vector3d r_wrong = r0 * ((r0.norm() + k.altitude_error_m) / r0.norm());
  for (int i = 0; i < 3; ++i) {
    o.lgc.load.lem.r_mci_m[static_cast<std::size_t>(i)] = r_wrong[i];
    o.lgc.load.lem.v_mci_mps[static_cast<std::size_t>(i)] += k.velocity_error_mps[i];
  }
  // Body +X along MCI +x, where the LEM starts.
  o.sim.lem.attitude.q_body_to_mci = {1, 0, 0, 0};
  const double duration_s = k.duration_s;

  bus::Bus b("memq://");
  const std::int64_t frames = static_cast<std::int64_t>(std::llround(duration_s * 100.0)) + 1;
  sim::TruthComponent truth(b, o.sim, o.seed, sim::kDefaultFrameNs, frames, {"LEM_EFFECTORS"});
  imu::ImuComponent imu_c(b, imu::ImuConfig::perfect(), o.seed);
  cdu::CduComponent cdu_c(b, cdu::CduConfig{});
  radar::LrConfig lr;
  lr.terrain_file = std::string(LGCB_SOURCE_DIR) + "/scenarios/terrain/flat.obj";
  lr.site.latitude_deg = 0.0;
  lr.site.longitude_deg = 90.0;
  lr.site.radius_m = kRMoon;
  radar::LrComponent lr_c(b, lr, o.seed);
  lgc::LgcComponent lgc_c(b, o.lgc);
  node_test::ScriptedEffectors coast(b, 1e9, 1e9, o.sim.lem.attitude.q_body_to_mci);  // engine off, attitude held
  Eigen::Vector3d r_truth, v_truth;
  Eigen::Quaterniond q_truth;
  b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [&](const lgcb::truth_state_t& m) {
    r_truth = node_test::vec(m.r_mci_m);
    v_truth = node_test::vec(m.v_mci_mps);
    q_truth = Eigen::Quaterniond(m.q_body_to_mci[0], m.q_body_to_mci[1], m.q_body_to_mci[2], m.q_body_to_mci[3]);
  });
  Result res;
  double t_last = -1;
  sim::LockstepOptions opt;
  opt.frames = frames;
  opt.on_frame_done = [&](std::int64_t) {
    const lgc::programs::NavReadout s = lgc_c.servicer()->state();
    if (s.t_s == t_last) return;  // a new SERVICER state (|r| changes < 1 mm in the job's latency)
    t_last = s.t_s;
    res.nav_alt_err_m = node_test::vec(s.r_mci_m).norm() - r_truth.norm();
    res.nav_v_err_mps = (node_test::vec(s.v_mci_mps) - v_truth).norm();
    // The exact bias of the LR's altitude at this attitude: the beam's ray to the sphere.
    const auto& h = lgc::programs::kLrBeams[0].hbeam;
    const Eigen::Vector3d beam = q_truth * Eigen::Vector3d(h[0], h[1], h[2]).normalized();
    const double r = r_truth.norm(), c = -beam.dot(r_truth / r);
    const double slant = r * c - std::sqrt(kRMoon * kRMoon - r * r * (1 - c * c));
    const double bias = slant * c - (r - kRMoon);
    res.bias_rate_mps = (bias - res.bias_m) / 2.0;
    res.bias_m = bias;
  };
  sim::run_lockstep(b, {&truth, &imu_c, &cdu_c, &lr_c, &lgc_c, &coast}, opt);
  res.counts = lgc_c.program<lgc::programs::R12>()->counts();
  res.alarms = lgc_c.computer().telemetry().alarm_count;
  return res;
}

TEST(LrnavClosedLoop, APerturbedAltitudeConvergesToTheLandingRadarsOnFlatGround) {
  const Result on = run(Case{});
  std::printf("LR on: altitude error %.3f m, LR bias %.3f m (changing %.4f m/s); readings %d, accepted %d, bad %d, rejected %d; "
              "DELTAH %.3f m\n",
              on.nav_alt_err_m, on.bias_m, on.bias_rate_mps, on.counts.h_read, on.counts.h_accepted, on.counts.h_bad,
              on.counts.h_rejected, on.counts.deltah_m);
  EXPECT_EQ(on.alarms, 0);
  EXPECT_GE(on.counts.h_accepted, 40);
  EXPECT_EQ(on.counts.h_rejected, 0);
  EXPECT_GT(on.bias_m, 3.0);  // the sphere's curvature under a slanted beam (header)
  EXPECT_LT(std::fabs(on.bias_rate_mps), 1e-3);
  EXPECT_NEAR(on.nav_alt_err_m, on.bias_m, 0.3);
  Case bypassed;
  bypassed.lr_enabled = false;
  const Result off = run(bypassed);
  std::printf("LR bypassed: altitude error %.3f m; readings %d\n", off.nav_alt_err_m, off.counts.h_read);
  EXPECT_EQ(off.counts.h_read, 0);
  EXPECT_NEAR(off.nav_alt_err_m, 100.0, 0.1);
}


// The velocity beams: a LEM falling from 5 km at rest over the Moon (|V| < 300 fps: below LRVF,
// weight LRWVF = 0.1), the LGC's velocity 2 m/s off across the track (MCI z). VX, VY, VZ are
// orthonormal and read in turn, so each reading of an axis takes 10 % of the error's component
// along it: after n readings of each axis the error is 0.9^n of what it was. The LR's count
// quantum (VX 0.644 ft/s = 0.2 m/s per count) leaves about 0.1 m/s per axis.
TEST(LrnavClosedLoop, AVelocityErrorShrinksAlongTheBeamsReadInTurn) {
  Case k;
  k.falling = true;
  k.duration_s = 60.0;
  k.altitude_error_m = 0.0;
  k.velocity_error_mps = Eigen::Vector3d(0.0, 0.0, 2.0);
  const Result on = run(k);
  std::printf("LR on: velocity error %.3f m/s; velocity readings %d, accepted %d, bad %d, rejected %d, DELTAV "
              "%.3f m/s; altitude accepted %d\n",
              on.nav_v_err_mps, on.counts.v_read, on.counts.v_accepted, on.counts.v_bad, on.counts.v_rejected,
              on.counts.deltav_mps, on.counts.h_accepted);
  EXPECT_EQ(on.alarms, 0);
  EXPECT_EQ(on.counts.v_rejected, 0);
  EXPECT_GE(on.counts.v_accepted, 20);
  const double n_each = on.counts.v_accepted / 3.0;
  EXPECT_LT(on.nav_v_err_mps, 2.0 * std::pow(0.9, n_each - 1) + 0.2);
  k.lr_enabled = false;
  const Result off = run(k);
  std::printf("LR bypassed: velocity error %.3f m/s\n", off.nav_v_err_mps);
  EXPECT_NEAR(off.nav_v_err_mps, 2.0, 0.05);
}

}  // namespace
