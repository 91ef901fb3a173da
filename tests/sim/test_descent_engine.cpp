// The throttleable descent engine (sim.lem.descent, sim/truth/throttle_lag.hpp) against analytic
// truths: the rocket equation at a constant setting, the first-order lag's step response and the
// propellant it draws, the throttle's stops, the depletion time inside a transient, the config's
// checks. Constants are the test's own (R-446 8.3.2: 10,500 lbf, Isp 301 s; 10 %; 0.2 s).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim_test_util.hpp"

using namespace simtest;

namespace {

constexpr double kFull_n = 10500.0 * kLbf;
constexpr double kVe = 301.0 * kG0;
constexpr double kTau = 0.2;

// The LEM unstaged in its 60,000 ft orbit, its descent tank holding descent_propellant_lb.
sim::SimConfig unstaged(double descent_propellant_lb = 3000.0) {
  sim::SimConfig c = lem_ascent_in_orbit();
  c.lem.staged = false;
  c.lem.mass.descent_propellant_lb = descent_propellant_lb;
  return c;
}

lgcb::effector_cmd_t dps(double throttle, double t_s) {
  lgcb::effector_cmd_t c = idle_cmd(sim::from_seconds(t_s));
  c.descent_engine_on = true;
  c.descent_throttle = throttle;
  return c;
}

// Steps 10 ms frames to t_s.
void run_to(sim::TruthSim& sim, double t_s) {
  const sim::time_ns end = sim::from_seconds(t_s);
  for (sim::time_ns t = sim.now() + sim::kDefaultFrameNs; t < end; t += sim::kDefaultFrameNs)
    sim.advance_to(t);
  sim.advance_to(end);
}

// The truth validates its config when built (as tests/sim/test_config.cpp's error_of).
std::string config_error(const sim::SimConfig& c) {
  try {
    sim::TruthSim sim(c, 1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(DescentEngine, ConstantThrottleFollowsRocketEquation) {
  sim::TruthSim sim(unstaged(), 5);
  const lgcb::truth_state_t s0 = truth(sim, sim::Vehicle::lem);
  sim.command(sim::Vehicle::lem, dps(0.6, 0.0));  // lights at its setting: no lag from 0
  run_to(sim, 40.0);
  const lgcb::truth_state_t s1 = truth(sim, sim::Vehicle::lem);
  const double m0 = s0.mass_kg, mf = m0 - 0.6 * kFull_n / kVe * 40.0;
  const double dv = norm(dvs_of(s1) - dvs_of(s0));
  std::printf("DPS 60 %% for 40 s: mass %.6f kg (rocket eq. %.6f), dv %.6f m/s (v_e ln m0/mf %.6f)\n",
              s1.mass_kg, mf, dv, kVe * std::log(m0 / mf));
  EXPECT_NEAR(s1.thrust_n, 0.6 * kFull_n, 1e-6);
  EXPECT_NEAR(s1.mass_kg, mf, 1e-6);
  EXPECT_NEAR(dv, kVe * std::log(m0 / mf), 0.01 * kFtToM);  // as the other rocket-equation tests
}

TEST(DescentEngine, ThrottleStepFollowsFirstOrderLag) {
  sim::TruthSim sim(unstaged(), 5);
  sim.command(sim::Vehicle::lem, dps(1.0, 0.0));
  run_to(sim, 10.0);
  const lgcb::truth_state_t a = truth(sim, sim::Vehicle::lem);
  sim.command(sim::Vehicle::lem, dps(0.4, 10.0));
  // F(s) = 0.4 F + 0.6 F e^(-s/tau); propellant drawn = [0.4 F s + 0.6 F tau (1 - e^(-s/tau))] / v_e.
  // Isp is the same at every setting, so dv = v_e ln(m_a / m) whatever the thrust history.
  double worst_f = 0.0, worst_m = 0.0, worst_dv = 0.0;
  for (int k = 1; k <= 40; ++k) {
    const double s = 0.05 * k;
    run_to(sim, 10.0 + s);
    const lgcb::truth_state_t b = truth(sim, sim::Vehicle::lem);
    const double f = 0.4 * kFull_n + 0.6 * kFull_n * std::exp(-s / kTau);
    const double m = a.mass_kg - (0.4 * kFull_n * s + 0.6 * kFull_n * kTau * (1.0 - std::exp(-s / kTau))) / kVe;
    const double dv = norm(dvs_of(b) - dvs_of(a));
    worst_f = std::max(worst_f, std::abs(b.thrust_n - f));
    worst_m = std::max(worst_m, std::abs(b.mass_kg - m));
    worst_dv = std::max(worst_dv, std::abs(dv - kVe * std::log(a.mass_kg / b.mass_kg)));
    EXPECT_NEAR(b.thrust_n, f, 1e-6) << "s = " << s;
    EXPECT_NEAR(b.mass_kg, m, 1e-6) << "s = " << s;
  }
  std::printf("lag step 100 %% -> 40 %%: worst |F - analytic| %.3e N, |m - analytic| %.3e kg, "
              "|dv - v_e ln| %.3e m/s over 2 s\n", worst_f, worst_m, worst_dv);
  EXPECT_LT(worst_dv, 1e-4);
  // After 28 tau (5.6 s) the transient is over: the setting exactly.
  run_to(sim, 16.0);
  EXPECT_EQ(truth(sim, sim::Vehicle::lem).thrust_n, 0.4 * kFull_n);
}

TEST(DescentEngine, LagCarriesThroughAttitudeCommands) {
  // A segment restarted mid-transient (a new attitude target) continues the same exponential.
  sim::TruthSim sim(unstaged(), 5);
  sim.command(sim::Vehicle::lem, dps(0.2, 0.0));
  run_to(sim, 5.0);
  sim.command(sim::Vehicle::lem, dps(0.9, 5.0));
  lgcb::effector_cmd_t turn = dps(0.9, 5.1);
  turn.attitude_cmd_valid = true;
  turn.q_cmd_body_to_mci[0] = std::cos(0.05);
  turn.q_cmd_body_to_mci[3] = std::sin(0.05);
  sim.command(sim::Vehicle::lem, turn);
  for (double s : {0.05, 0.1, 0.15, 0.3, 0.5}) {
    run_to(sim, 5.0 + s);
    EXPECT_NEAR(truth(sim, sim::Vehicle::lem).thrust_n,
                0.9 * kFull_n - 0.7 * kFull_n * std::exp(-s / kTau), 1e-6) << "s = " << s;
  }
}

TEST(DescentEngine, ThrottleOutsideRangeIsClampedToTheStops) {
  // The throttle's stops: a command below 10 % gives 1,050 lbf, above 100 % 10,500 lbf, each
  // through the lag; a non-finite command leaves the setting as it was.
  sim::TruthSim sim(unstaged(), 5);
  sim.command(sim::Vehicle::lem, dps(0.5, 0.0));
  run_to(sim, 1.0);
  sim.command(sim::Vehicle::lem, dps(0.02, 1.0));
  run_to(sim, 1.2);
  EXPECT_NEAR(truth(sim, sim::Vehicle::lem).thrust_n, 0.1 * kFull_n + 0.4 * kFull_n * std::exp(-1.0), 1e-6);
  run_to(sim, 8.0);
  EXPECT_EQ(truth(sim, sim::Vehicle::lem).thrust_n, 0.1 * kFull_n);
  sim.command(sim::Vehicle::lem, dps(1.7, 8.0));
  run_to(sim, 15.0);
  EXPECT_EQ(truth(sim, sim::Vehicle::lem).thrust_n, kFull_n);
  sim.command(sim::Vehicle::lem, dps(-3.0, 15.0));
  run_to(sim, 22.0);
  EXPECT_EQ(truth(sim, sim::Vehicle::lem).thrust_n, 0.1 * kFull_n);
  sim.command(sim::Vehicle::lem, dps(std::numeric_limits<double>::quiet_NaN(), 22.0));
  run_to(sim, 23.0);
  EXPECT_EQ(truth(sim, sim::Vehicle::lem).thrust_n, 0.1 * kFull_n);
}

TEST(DescentEngine, TankEmptiesAtTheLaggedFlowsTime) {
  // 100 lb in the tank at 10 %, then full throttle: the tank empties inside the transient, at the
  // s where [F s - 0.9 F tau (1 - e^(-s/tau))] / v_e = what was left (found here by bisection).
  sim::TruthSim sim(unstaged(100.0), 5);
  sim.command(sim::Vehicle::lem, dps(0.1, 0.0));
  run_to(sim, 1.0);
  const double left = 100.0 * kLbToKg - 0.1 * kFull_n / kVe * 1.0;
  sim.command(sim::Vehicle::lem, dps(1.0, 1.0));
  const auto drawn = [](double s) { return (kFull_n * s - 0.9 * kFull_n * kTau * (1.0 - std::exp(-s / kTau))) / kVe; };
  double lo = 0.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) (drawn(0.5 * (lo + hi)) < left ? lo : hi) = 0.5 * (lo + hi);
  const double t_empty = 1.0 + lo;
  ASSERT_LT(lo, 5.6);  // inside the transient
  double t_event = -1.0;
  for (sim::time_ns t = sim.now() + sim::kDefaultFrameNs; t < sim::from_seconds(10.0) && t_event < 0;
       t += sim::kDefaultFrameNs) {
    const sim::AdvanceResult r = sim.advance_to(t);
    for (int i = 0; i < r.count; ++i)
      if (const sim::Event& e = r.events[static_cast<std::size_t>(i)]; e.kind == sim::EventKind::propellant_depleted && e.engine == sim::Engine::descent)
        t_event = sim::to_seconds(e.t_ns);
  }
  std::printf("descent tank empty at %.9f s (analytic %.9f s)\n", t_event, t_empty);
  EXPECT_NEAR(t_event, t_empty, 2e-9);  // the event's time is rounded to the ns
}

TEST(DescentEngine, ConfigRefusesARangeOutOfOrder) {
  sim::SimConfig c;
  c.lem.descent.thrust_min_lbf = 12000.0;
  EXPECT_EQ(config_error(c).rfind("sim.lem.descent.thrust_min_lbf: must be within 0 .. thrust_max_lbf", 0), 0u)
      << config_error(c);
  c = sim::SimConfig{};
  c.lem.descent.thrust_min_lbf = 0.0;
  EXPECT_EQ(config_error(c).rfind("sim.lem.descent.thrust_min_lbf:", 0), 0u) << config_error(c);
  c = sim::SimConfig{};
  c.lem.descent.throttle_lag_s = -0.1;
  EXPECT_EQ(config_error(c).rfind("sim.lem.descent.throttle_lag_s: must be within 0 .. 10 s", 0), 0u)
      << config_error(c);
  c = sim::SimConfig{};
  c.lem.descent.thrust_max_lbf = -1.0;
  EXPECT_EQ(config_error(c).rfind("sim.lem.descent.thrust_max_lbf:", 0), 0u) << config_error(c);
}

TEST(DescentEngine, LiftOffDuringAThrottleTransient) {
  // On the surface at 90 % of the weight, then throttled to 110 %: the LEM lifts off when the
  // lagged thrust F(s) = F_2 - (F_2 - F_1) e^(-s/tau) first exceeds m(s) g_eff (found here by
  // bisection on the closed forms; g_eff is the weight less the centripetal relief at the equator).
  constexpr double kMu = 4.904e12, kRadius = 1741.6e3;  // r446 profile (DESIGN.md)
  const double omega = 2.0 * std::acos(-1.0) / (27.321661 * 86400.0);
  sim::SimConfig c;
  c.csm.enabled = false;
  c.lem.site = {0.0, 0.0, 0.0, 0.0};
  sim::TruthSim sim(c, 11);
  const double m0 = (5100.0 + 4900.0 + 500.0 + 4700.0 + 1000.0) * kLbToKg;
  const double g_eff = kMu / (kRadius * kRadius) - omega * omega * kRadius;
  const double f1 = 0.9 * m0 * g_eff, f2 = 1.1 * m0 * g_eff;
  sim.command(sim::Vehicle::lem, dps(f1 / kFull_n, 0.0));
  run_to(sim, 1.0);
  const double m1 = m0 - f1 / kVe;
  sim.command(sim::Vehicle::lem, dps(f2 / kFull_n, 1.0));
  const auto h = [&](double s) {
    const double m = m1 - (f2 * s - (f2 - f1) * kTau * (1.0 - std::exp(-s / kTau))) / kVe;
    return f2 - (f2 - f1) * std::exp(-s / kTau) - m * g_eff;
  };
  double lo = 0.0, hi = 5.0;
  for (int i = 0; i < 100; ++i) (h(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  double t_lift = -1.0;
  for (sim::time_ns t = sim.now() + sim::kDefaultFrameNs; t < sim::from_seconds(10.0) && t_lift < 0;
       t += sim::kDefaultFrameNs) {
    const sim::AdvanceResult r = sim.advance_to(t);
    for (int i = 0; i < r.count; ++i)
      if (r.events[static_cast<std::size_t>(i)].kind == sim::EventKind::liftoff)
        t_lift = sim::to_seconds(r.events[static_cast<std::size_t>(i)].t_ns);
  }
  std::printf("lift-off in the transient at %.9f s (analytic %.9f s)\n", t_lift, 1.0 + lo);
  EXPECT_NEAR(t_lift, 1.0 + lo, 2e-9);
}
