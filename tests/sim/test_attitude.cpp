// Kinematic attitude: eigen-axis slews at the R-446 rate limit (10 deg/s), and thrust follows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim_test_util.hpp"

using namespace simtest;

namespace {
constexpr double kPi = 3.14159265358979323846;
}

TEST(Attitude, NinetyDegreeSlewTakesNineSecondsAtTenDegPerSecond) {
  sim::TruthSim sim(lem_ascent_in_orbit(), 2);
  lgcb::effector_cmd_t c = idle_cmd();
  c.attitude_cmd_valid = true;
  // 90 deg about body/MCI z: body +X goes to MCI +y.
  c.q_cmd_body_to_mci[0] = std::cos(kPi / 4);
  c.q_cmd_body_to_mci[3] = std::sin(kPi / 4);
  sim.command(sim::Vehicle::lem, c);
  sim.advance_to(sim::from_seconds(4.5));
  lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
  // Half way: 45 deg about z, turning at 10 deg/s about +z.
  EXPECT_NEAR(s.q_body_to_mci[0], std::cos(kPi / 8), 1e-12);
  EXPECT_NEAR(s.q_body_to_mci[3], std::sin(kPi / 8), 1e-12);
  EXPECT_NEAR(s.omega_body_radps[2], 10.0 * kPi / 180.0, 1e-15);
  sim.advance_to(sim::from_seconds(9.0));
  s = truth(sim, sim::Vehicle::lem);
  EXPECT_NEAR(s.q_body_to_mci[0], std::cos(kPi / 4), 1e-12);
  EXPECT_NEAR(s.q_body_to_mci[3], std::sin(kPi / 4), 1e-12);
  EXPECT_EQ(s.omega_body_radps[2], 0.0);
}

TEST(Attitude, ThrustFollowsTheSlewingAxis) {
  // Burn while slewing 90 deg about z at 10 deg/s for 9 s: the sensed velocity of a thrust
  // a(t) along (cos wt, sin wt, 0) with a = F / m(t) integrates to (integral of a cos, a sin).
  sim::TruthSim sim(lem_ascent_in_orbit(), 2);
  lgcb::effector_cmd_t c = idle_cmd();
  c.attitude_cmd_valid = true;
  c.q_cmd_body_to_mci[0] = std::cos(kPi / 4);
  c.q_cmd_body_to_mci[3] = std::sin(kPi / 4);
  c.ascent_engine_on = true;
  sim.command(sim::Vehicle::lem, c);
  for (sim::time_ns t = sim::kDefaultFrameNs; t <= sim::from_seconds(9.0); t += sim::kDefaultFrameNs)
    sim.advance_to(t);
  const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
  const double f = 3500.0 * kLbf, mdot = f / (306.0 * kG0), m0 = 10500.0 * kLbToKg;
  const double w = 10.0 * kPi / 180.0;
  const int n = 20000;
  double ix = 0.0, iy = 0.0;
  for (int i = 0; i <= n; ++i) {  // Simpson's rule
    const double t = 9.0 * i / n;
    const double a = f / (m0 - mdot * t);
    const double k = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    ix += k * a * std::cos(w * t);
    iy += k * a * std::sin(w * t);
  }
  ix *= 9.0 / (3.0 * n);
  iy *= 9.0 / (3.0 * n);
  EXPECT_NEAR(s.dv_sensed_mci_mps[0], ix, 1e-8);
  EXPECT_NEAR(s.dv_sensed_mci_mps[1], iy, 1e-8);
  EXPECT_NEAR(s.dv_sensed_mci_mps[2], 0.0, 1e-12);
}

namespace {

// Attitude command: a rotation of angle_rad about MCI z (body starts aligned with MCI).
lgcb::effector_cmd_t about_z(double angle_rad, bool engine_on) {
  lgcb::effector_cmd_t c = idle_cmd();
  c.attitude_cmd_valid = true;
  c.ascent_engine_on = engine_on;
  c.q_cmd_body_to_mci[0] = std::cos(angle_rad / 2);
  c.q_cmd_body_to_mci[3] = std::sin(angle_rad / 2);
  return c;
}

}  // namespace

// Reported bug: a slew of ~1e-12 rad commanded while thrusting ends 6e-12 s later, a stop time
// CVODE cannot step to once 2 ulp of t exceed it (t > ~13,000 s; flag -27, "tout too close to
// t0"). A slew shorter than the bench's 1 ns time quantum is now taken at once; the thrust
// direction is then the target's (exact to that 1 ns).
TEST(Attitude, APicoradianSlewWhileThrustingIsTakenAtOnce) {
  for (const char* method : {"auto", "erk", "adams"}) {
    sim::SimConfig cfg = lem_ascent_in_orbit();
    cfg::parse_enum(method, cfg.integrator.burn_method);
    sim::TruthSim sim(cfg, 2);
    const double t_burn = 20000.0;  // coast first: 2 ulp of 20,000 s is 9e-12 s
    sim.advance_to(sim::from_seconds(t_burn));
    sim.command(sim::Vehicle::lem, about_z(0.0, true));
    sim.advance_to(sim::from_seconds(t_burn + 1.0));
    for (const double angle : {1e-12, 2e-12, 1e-11, 1e-13}) {
      sim.command(sim::Vehicle::lem, about_z(angle, true));
      ASSERT_NO_THROW(sim.advance_to(sim.now() + sim::kDefaultFrameNs)) << method << " " << angle;
      const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
      EXPECT_NEAR(s.q_body_to_mci[3], std::sin(angle / 2), 1e-16) << method;
      EXPECT_EQ(s.omega_body_radps[2], 0.0) << method;
    }
    ASSERT_NO_THROW(sim.advance_to(sim::from_seconds(t_burn + 2.0)));
    // Still the rocket equation (the picoradians turn the thrust by < 1e-11 m/s).
    const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
    const double f = 3500.0 * kLbf, mdot = f / (306.0 * kG0), m0 = 10500.0 * kLbToKg;
    const double ve = 306.0 * kG0;
    EXPECT_NEAR(norm(dvs_of(s)), ve * std::log(m0 / (m0 - mdot * 2.0)), 1e-8) << method;
  }
}

// The LGC's CDU drive pattern: while thrusting the command steps by a fraction of a degree
// every few frames (R-446 Sec. 6.3 pitch-over at up to 10 deg/s), so the truth restarts its
// integrator at each command and each slew end. Independent truth: the attitude angle about z
// is piecewise linear in time (slew at 10 deg/s, then hold), and Simpson's rule on each piece
// integrates F/m(t) (cos theta, sin theta). Both burn integrators must meet it.
TEST(Attitude, ManySmallSlewsWhileThrustingFollowTheCommandedSteps) {
  const double kDeg = kPi / 180.0, w = 10.0 * kDeg;
  const double f = 3500.0 * kLbf, mdot = f / (306.0 * kG0), m0 = 10500.0 * kLbToKg;
  const int frames_per_cmd = 13, n_cmds = 150;  // a command every 0.13 s for 19.5 s
  const double step_rad = 0.3 * kDeg;           // each slew lasts 0.03 s
  const double t_cmd = frames_per_cmd * 0.01, t_slew = step_rad / w;
  // Simpson's rule of a(t) (cos, sin)(theta(t)) over [t0, t1] with theta linear on it.
  auto simpson = [&](double t0, double t1, double th0, double rate, double& ix, double& iy) {
    const int n = 400;
    double sx = 0.0, sy = 0.0;
    for (int i = 0; i <= n; ++i) {
      const double t = t0 + (t1 - t0) * i / n;
      const double th = th0 + rate * (t - t0), a = f / (m0 - mdot * t);
      const double k = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
      sx += k * a * std::cos(th);
      sy += k * a * std::sin(th);
    }
    ix += sx * (t1 - t0) / (3.0 * n);
    iy += sy * (t1 - t0) / (3.0 * n);
  };
  double ix = 0.0, iy = 0.0;
  for (int k = 0; k < n_cmds; ++k) {
    const double t0 = k * t_cmd;
    simpson(t0, t0 + t_slew, k * step_rad, w, ix, iy);
    simpson(t0 + t_slew, t0 + t_cmd, (k + 1) * step_rad, 0.0, ix, iy);
  }
  for (const char* method : {"auto", "erk", "adams"}) {
    sim::SimConfig cfg = lem_ascent_in_orbit();
    cfg::parse_enum(method, cfg.integrator.burn_method);
    sim::TruthSim sim(cfg, 2);
    long frame = 0;
    for (int k = 0; k < n_cmds; ++k) {
      sim.command(sim::Vehicle::lem, about_z((k + 1) * step_rad, true));
      for (int j = 0; j < frames_per_cmd; ++j) sim.advance_to(++frame * sim::kDefaultFrameNs);
    }
    const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
    std::printf("%d small slews while thrusting (%s): dv_sensed error (%.2e, %.2e) m/s, %ld steps, %ld "
                "integrator restarts\n",
                n_cmds, method, s.dv_sensed_mci_mps[0] - ix, s.dv_sensed_mci_mps[1] - iy,
                sim.integrator_steps(sim::Vehicle::lem), sim.integrator_resets(sim::Vehicle::lem));
    EXPECT_NEAR(s.dv_sensed_mci_mps[0], ix, 1e-8) << method;
    EXPECT_NEAR(s.dv_sensed_mci_mps[1], iy, 1e-8) << method;
    EXPECT_NEAR(s.dv_sensed_mci_mps[2], 0.0, 1e-12) << method;
  }
}

// R-446 Fig. 6.17's IMU errors make the LGC re-command the attitude by ~1e-8 rad nearly every
// frame (gyro drift through the platform). The truth carries such steps in closed form instead
// of restarting for each (sim/truth/vehicle_truth.cpp, "small attitude steps"). Independent truth:
// with the attitude R_k x constant on frame k, the sensed velocity is exactly the sum of
// v_e ln(m_k / m_k+1) R_k x (rocket equation per frame). Position and velocity are held against
// the exact restart at every step (defer_small_steps false, on the one-step integrator, whose
// restarts add no error). The old path (Adams restarting at every step) is printed beside:
// its 3000 order-1 restarts cost it 1.4e-4 m and 3e-7 m/s.
TEST(Attitude, DriftLikeStepsWhileThrustingMatchTheExactRestart) {
  const double f = 3500.0 * kLbf, ve = 306.0 * kG0, mdot = f / ve, m0 = 10500.0 * kLbToKg;
  const double step_rad = 1.5e-8;  // per frame; below the 1 us slew, so each is a step
  const V3 axis{0.3 / 1.0173495, 0.5 / 1.0173495, 0.8 / 1.0173495};  // |(.3,.5,.8)| = 1.0173495
  const int frames = 4000, drifting = 3000;  // 30 s of steps, then 10 s holding the last
  auto theta = [&](int k) { return std::min(k, drifting - 1) * step_rad; };
  auto rotate_x = [&](double th) {  // Rodrigues: R(axis, th) applied to body +X = MCI x
    const V3 x{1.0, 0.0, 0.0};
    return std::cos(th) * x + std::sin(th) * cross(axis, x) + (1.0 - std::cos(th)) * dot(axis, x) * axis;
  };
  auto cmd_at = [&](double th) {
    lgcb::effector_cmd_t c = idle_cmd();
    c.attitude_cmd_valid = true;
    c.ascent_engine_on = true;
    c.q_cmd_body_to_mci[0] = std::cos(th / 2);
    c.q_cmd_body_to_mci[1] = std::sin(th / 2) * axis.x;
    c.q_cmd_body_to_mci[2] = std::sin(th / 2) * axis.y;
    c.q_cmd_body_to_mci[3] = std::sin(th / 2) * axis.z;
    return c;
  };
  V3 dv_exact{0.0, 0.0, 0.0};
  for (int k = 0; k < frames; ++k) {
    const double ma = m0 - mdot * 0.01 * k, mb = m0 - mdot * 0.01 * (k + 1);
    dv_exact = dv_exact + (ve * std::log(ma / mb)) * rotate_x(theta(k));
  }
  struct Case {
    const char* method;
    bool defer;
  };
  const Case cases[4] = {{"auto", true}, {"erk", true}, {"erk", false}, {"adams", false}};
  lgcb::truth_state_t out[4];
  long resets[4];
  for (int i = 0; i < 4; ++i) {
    sim::SimConfig cfg = lem_ascent_in_orbit();
    cfg::parse_enum(cases[i].method, cfg.integrator.burn_method);
    cfg.integrator.defer_small_steps = cases[i].defer;
    sim::TruthSim sim(cfg, 2);
    for (int k = 0; k < frames; ++k) {
      sim.command(sim::Vehicle::lem, cmd_at(theta(k)));
      sim.advance_to((k + 1) * sim::kDefaultFrameNs);
    }
    out[i] = truth(sim, sim::Vehicle::lem);
    resets[i] = sim.integrator_resets(sim::Vehicle::lem);
  }
  for (int i = 0; i < 4; ++i) {
    const double e = norm(dvs_of(out[i]) - dv_exact);
    const double dr = norm(r_of(out[i]) - r_of(out[2])), dv = norm(v_of(out[i]) - v_of(out[2]));
    std::printf("drift-like steps (%s, %s): dv_sensed error %.2e m/s; against the exact restart |dr| %.2e m, "
                "|dv| %.2e m/s; %ld integrator restarts in %d frames\n",
                cases[i].method, cases[i].defer ? "closed form" : "restart each", e, dr, dv, resets[i], frames);
    // The reported attitude is the last command.
    EXPECT_NEAR(out[i].q_body_to_mci[1], std::sin(theta(frames) / 2) * axis.x, 1e-15);
    EXPECT_NEAR(out[i].mass_kg, out[2].mass_kg, 1e-9);
    if (i == 3) continue;  // the old path: printed only (its error is the restarts')
    EXPECT_LT(e, 1e-8) << cases[i].method;  // test_attitude's sensed-delta-v accuracy
    if (i == 1) {
      // The closed form alone: same integrator, restarting once a second instead of each frame.
      EXPECT_LT(dr, 1e-7);
      EXPECT_LT(dv, 1e-9);
    } else {
      // The default: Adams for the 1 s segments, each restart ~1e-10 m/s (the old path: 3e-7).
      EXPECT_LT(dr, 1e-5) << cases[i].method;
      EXPECT_LT(dv, 1e-8) << cases[i].method;
    }
  }
  EXPECT_GE(resets[2], drifting);       // the exact path restarts at every step
  EXPECT_LT(resets[0], drifting / 50);  // the closed form about once a second
}
