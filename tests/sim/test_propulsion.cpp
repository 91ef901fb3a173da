// Propulsion against the rocket equation and R-446 Fig. 6.12.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "sim/truth/rcs.hpp"
#include "sim_test_util.hpp"

using namespace simtest;

namespace {

// Burns from t_on to t_off with the attitude held, stepping 10 ms frames; returns end truth.
lgcb::truth_state_t burn(sim::TruthSim& sim, sim::Vehicle v, lgcb::effector_cmd_t on,
                         double t_on_s, double t_off_s, double t_end_s) {
  const sim::time_ns t_on = sim::from_seconds(t_on_s), t_off = sim::from_seconds(t_off_s),
                     t_end = sim::from_seconds(t_end_s);
  on.t_ns = t_on;
  sim.command(v, on);
  sim.command(v, idle_cmd(t_off));
  for (sim::time_ns t = sim.now() + sim::kDefaultFrameNs; t < t_end; t += sim::kDefaultFrameNs)
    sim.advance_to(t);
  sim.advance_to(t_end);
  return truth(sim, v);
}

}  // namespace

TEST(Propulsion, AscentBurnDeltaVMatchesRocketEquation) {
  sim::SimConfig cfg = lem_ascent_in_orbit();
  sim::TruthSim sim(cfg, 7);
  const lgcb::truth_state_t s0 = truth(sim, sim::Vehicle::lem);
  lgcb::effector_cmd_t on = idle_cmd();
  on.ascent_engine_on = true;
  const double burn_s = 300.0;
  const lgcb::truth_state_t s1 = burn(sim, sim::Vehicle::lem, on, 2.0, 2.0 + burn_s, 310.0);
  // Independent truth: m0 from the configured masses, mdot = F / (Isp g0), v_e = Isp g0.
  const double m0 = (5100.0 + 4900.0 + 500.0) * kLbToKg;
  const double ve = 306.0 * kG0;
  const double mf = m0 - 3500.0 * kLbf / ve * burn_s;
  const double dv_expected = ve * std::log(m0 / mf);
  const double dv = norm(dvs_of(s1) - dvs_of(s0));
  std::printf("ascent 300 s burn: dv_sensed %.6f m/s, v_e ln(m0/mf) %.6f m/s, error %.3e fps\n",
              dv, dv_expected, (dv - dv_expected) / kFtToM);
  EXPECT_NEAR(s0.mass_kg, m0, 1e-9);
  EXPECT_NEAR(s1.mass_kg, mf, 1e-6);
  EXPECT_NEAR(dv, dv_expected, 0.01 * kFtToM);
}

TEST(Propulsion, RcsPlusXBurnDeltaVMatchesRocketEquation) {
  sim::SimConfig cfg = lem_ascent_in_orbit();
  sim::TruthSim sim(cfg, 7);
  const lgcb::truth_state_t s0 = truth(sim, sim::Vehicle::lem);
  lgcb::effector_cmd_t on = idle_cmd();
  on.rcs_jets = (1 << 0) | (1 << 4) | (1 << 8) | (1 << 12);  // the four +X jets, one per quad
  const lgcb::truth_state_t s1 = burn(sim, sim::Vehicle::lem, on, 0.0, 30.0, 31.0);
  const double m0 = 10500.0 * kLbToKg;
  const double ve = 270.0 * kG0;
  const double mf = m0 - 4.0 * 100.0 * kLbf / ve * 30.0;
  const double dv = norm(dvs_of(s1) - dvs_of(s0));
  std::printf("RCS 4-jet 30 s: dv %.6f m/s, rocket equation %.6f m/s\n", dv,
              ve * std::log(m0 / mf));
  EXPECT_NEAR(s1.mass_kg, mf, 1e-6);
  EXPECT_NEAR(dv, ve * std::log(m0 / mf), 0.01 * kFtToM);
  // Thrust along body +X with the identity attitude: along MCI +x.
  const V3 d = dvs_of(s1) - dvs_of(s0);
  EXPECT_NEAR(d.x / dv, 1.0, 1e-12);
}

TEST(Propulsion, RcsGeometryHasFourQuadsOfFourJets) {
  const auto& dirs = sim::rcs_jet_directions();
  int px = 0, mx = 0, py = 0, my = 0, pz = 0, mz = 0;
  double sum[3] = {0, 0, 0};
  for (const auto& d : dirs) {
    EXPECT_NEAR(d[0] * d[0] + d[1] * d[1] + d[2] * d[2], 1.0, 1e-15);
    px += d[0] > 0.5;
    mx += d[0] < -0.5;
    py += d[1] > 0.5;
    my += d[1] < -0.5;
    pz += d[2] > 0.5;
    mz += d[2] < -0.5;
    for (int i = 0; i < 3; ++i) sum[i] += d[static_cast<std::size_t>(i)];
  }
  // Four up, four down, two along each lateral direction: all jets together cancel.
  EXPECT_EQ(px, 4);
  EXPECT_EQ(mx, 4);
  EXPECT_EQ(py, 2);
  EXPECT_EQ(my, 2);
  EXPECT_EQ(pz, 2);
  EXPECT_EQ(mz, 2);
  for (double s : sum) EXPECT_NEAR(s, 0.0, 1e-15);
}

// R-446 Fig. 6.12: powered ascent 421.5 s, initial weight 10,500 lb, Isp 306 s, 3500 lb thrust
// (Sec. 6.3); "initial acceleration 10.8 fps^2, final acceleration 19.8 fps^2". From F/m the
// initial value is 3500/10500 g0 = 10.725 fps^2, which R-446 prints as 10.8; the final is
// 3500/(10500 - 3500/306 * 421.5) g0 = 19.83 fps^2. The figure gives one decimal, and its own
// initial value differs from F/m by 0.075 fps^2, so the check against it is +-0.1 fps^2; the
// check against F/m itself is tight.
TEST(Propulsion, AscentFig612Accelerations) {
  sim::SimConfig cfg;
  cfg.csm.enabled = false;
  cfg.lem.initial = sim::LemInitial::on_surface;
  cfg.lem.staged = true;  // lift-off weight is the ascent stage alone
  cfg.lem.thrust_termination_sigma_fps = 0.0;
  cfg.lem.mass = {5100.0, 4900.0, 500.0, 4700.0, 0.0};
  sim::TruthSim sim(cfg, 3);
  const double frame_s = 0.01;
  const lgcb::truth_state_t s0 = truth(sim, sim::Vehicle::lem);
  EXPECT_NEAR(s0.mass_kg / kLbToKg, 10500.0, 1e-9);
  lgcb::effector_cmd_t on = idle_cmd();
  on.ascent_engine_on = true;
  sim.command(sim::Vehicle::lem, on);
  sim.command(sim::Vehicle::lem, idle_cmd(sim::from_seconds(421.5)));
  sim.advance_to(sim::from_seconds(frame_s));
  const lgcb::truth_state_t s1 = truth(sim, sim::Vehicle::lem);
  EXPECT_EQ(s1.phase, 1);  // lifted off at once: 3500 lbf against ~1730 lbf of lunar weight
  const double a0_fps2 = norm(dvs_of(s1) - dvs_of(s0)) / frame_s / kFtToM;
  for (sim::time_ns t = sim.now() + sim::kDefaultFrameNs; t <= sim::from_seconds(421.49);
       t += sim::kDefaultFrameNs)
    sim.advance_to(t);
  const lgcb::truth_state_t s2 = truth(sim, sim::Vehicle::lem);
  sim.advance_to(sim::from_seconds(421.5));
  const lgcb::truth_state_t s3 = truth(sim, sim::Vehicle::lem);
  const double af_fps2 = norm(dvs_of(s3) - dvs_of(s2)) / frame_s / kFtToM;
  const double mf_lb = 10500.0 - 3500.0 / 306.0 * 421.5;
  std::printf("Fig. 6.12: initial %.3f fps^2 (R-446 10.8), final %.3f fps^2 (R-446 19.8), "
              "burnout mass %.1f lb, dv_sensed %.1f fps\n",
              a0_fps2, af_fps2, s3.mass_kg / kLbToKg, norm(dvs_of(s3)) / kFtToM);
  EXPECT_NEAR(s3.mass_kg / kLbToKg, mf_lb, 1e-6);
  // Over one frame the mean of F/m(t), which is F/m at mid-frame to first order.
  EXPECT_NEAR(a0_fps2, 3500.0 / (10500.0 - 3500.0 / 306.0 * 0.005) * kG0 / kFtToM, 1e-6);
  EXPECT_NEAR(af_fps2, 3500.0 / (mf_lb + 3500.0 / 306.0 * 0.005) * kG0 / kFtToM, 1e-6);
  EXPECT_NEAR(a0_fps2, 10.8, 0.1);
  EXPECT_NEAR(af_fps2, 19.8, 0.1);
  // The engine stopped exactly at 421.5 s: no more thrust.
  EXPECT_EQ(s3.ascent_engine_on, 0);
  EXPECT_EQ(s3.thrust_n, 0.0);
}

TEST(Propulsion, DescentThrottleScalesThrustAndFlow) {
  sim::SimConfig cfg = lem_ascent_in_orbit();
  cfg.lem.staged = false;
  sim::TruthSim sim(cfg, 3);
  const lgcb::truth_state_t s0 = truth(sim, sim::Vehicle::lem);
  lgcb::effector_cmd_t on = idle_cmd();
  on.descent_engine_on = true;
  on.descent_throttle = 0.4;
  sim.command(sim::Vehicle::lem, on);
  sim.advance_to(sim::from_seconds(10.0));
  const lgcb::truth_state_t s1 = truth(sim, sim::Vehicle::lem);
  EXPECT_NEAR(s1.thrust_n, 0.4 * 10500.0 * kLbf, 1e-6);
  EXPECT_NEAR(s0.mass_kg - s1.mass_kg, 0.4 * 10500.0 * kLbf / (301.0 * kG0) * 10.0, 1e-6);
  // Below the 10 % floor the throttle is held at 10 % (reached through the 0.2 s lag, whose
  // transient is over after 28 time constants: test_descent_engine.cpp).
  on.descent_throttle = 0.02;
  sim.command(sim::Vehicle::lem, on);
  sim.advance_to(sim::from_seconds(16.0));
  EXPECT_NEAR(truth(sim, sim::Vehicle::lem).thrust_n, 0.1 * 10500.0 * kLbf, 1e-6);
}

TEST(Propulsion, SpsBurnDeltaVMatchesRocketEquation) {
  sim::SimConfig cfg = csm_only();
  sim::TruthSim sim(cfg, 3);
  const lgcb::truth_state_t s0 = truth(sim, sim::Vehicle::csm);
  lgcb::effector_cmd_t on = idle_cmd();
  on.sps_on = true;
  const lgcb::truth_state_t s1 = burn(sim, sim::Vehicle::csm, on, 1.0, 11.0, 12.0);
  const double m0 = 36000.0 * kLbToKg, ve = 314.0 * kG0;
  const double mf = m0 - 20500.0 * kLbf / ve * 10.0;
  EXPECT_NEAR(s1.mass_kg, mf, 1e-6);
  EXPECT_NEAR(norm(dvs_of(s1) - dvs_of(s0)), ve * std::log(m0 / mf), 0.01 * kFtToM);
}

TEST(Propulsion, PropellantDepletionStopsTheEngineExactly) {
  sim::SimConfig cfg = lem_ascent_in_orbit();
  cfg.lem.mass.ascent_propellant_lb = 100.0;
  sim::TruthSim sim(cfg, 3);
  lgcb::effector_cmd_t on = idle_cmd();
  on.ascent_engine_on = true;
  sim.command(sim::Vehicle::lem, on);
  const double t_empty = 100.0 / (3500.0 / 306.0);  // 8.743 s: inside a frame
  bool seen = false;
  for (sim::time_ns t = sim::kDefaultFrameNs; t <= sim::from_seconds(12.0);
       t += sim::kDefaultFrameNs) {
    const sim::AdvanceResult r = sim.advance_to(t);
    for (int i = 0; i < r.count; ++i) {
      if (r.events[static_cast<std::size_t>(i)].kind != sim::EventKind::propellant_depleted)
        continue;
      seen = true;
      EXPECT_NEAR(sim::to_seconds(r.events[static_cast<std::size_t>(i)].t_ns), t_empty, 1e-9);
    }
  }
  EXPECT_TRUE(seen);
  const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
  EXPECT_EQ(s.ascent_engine_on, 0);
  EXPECT_NEAR(s.mass_kg / kLbToKg, 5100.0 + 500.0, 1e-6);  // ascent tank dry, RCS untouched
}

namespace {

// The sensed delta-V of two +X RCS firing episodes (0-5 s and 10-15 s), identity attitude.
struct TwoEpisodes {
  V3 first, second;
};
TwoEpisodes two_rcs_episodes(double misalignment_mr, double end_s, std::uint64_t seed) {
  sim::SimConfig cfg = lem_ascent_in_orbit();
  cfg.lem.rcs.thrust_misalignment_mr = misalignment_mr;
  cfg.lem.rcs.thrust_misalignment_end_s = end_s;
  sim::TruthSim sim(cfg, seed);
  lgcb::effector_cmd_t on = idle_cmd();
  on.rcs_jets = (1 << 0) | (1 << 4) | (1 << 8) | (1 << 12);
  const V3 d0 = dvs_of(truth(sim, sim::Vehicle::lem));
  const V3 d1 = dvs_of(burn(sim, sim::Vehicle::lem, on, 0.0, 5.0, 6.0));
  const V3 d2 = dvs_of(burn(sim, sim::Vehicle::lem, on, 10.0, 15.0, 16.0));
  return {d1 - d0, d2 - d1};
}
double angle_rad(V3 a, V3 b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

}  // namespace

// The RCS thrust misalignment (sim.lem.rcs.thrust_misalignment_mr, R-446 Fig. 7.27's 10 mr as an
// effector error of the truth): each firing episode turns the jets' net thrust by its own two
// normal angles about the axes normal to it, keeps its size, is the same for the same seed, and
// is gone for episodes that start after thrust_misalignment_end_s.
TEST(Propulsion, RcsThrustMisalignmentTurnsEachEpisodeNotItsSize) {
  const TwoEpisodes exact = two_rcs_episodes(0.0, -1.0, 7);
  const TwoEpisodes turned = two_rcs_episodes(10.0, -1.0, 7);
  const TwoEpisodes again = two_rcs_episodes(10.0, -1.0, 7);
  const TwoEpisodes other_seed = two_rcs_episodes(10.0, -1.0, 8);
  const TwoEpisodes ended = two_rcs_episodes(10.0, 8.0, 7);
  const double a1 = angle_rad(exact.first, turned.first), a2 = angle_rad(exact.second, turned.second);
  std::printf("episode angles off +X: %.3f mr, %.3f mr (sigma 10 mr per axis)\n", a1 * 1e3, a2 * 1e3);
  // Along +X when exact; turned by a Rayleigh-distributed angle of sigma 10 mr (P(< 1 urad) ~ 5e-9,
  // P(> 60 mr) ~ 2e-8); the two episodes' angles differ.
  EXPECT_NEAR(exact.first.x / norm(exact.first), 1.0, 1e-12);
  for (double a : {a1, a2}) {
    EXPECT_GT(a, 1e-6);
    EXPECT_LT(a, 60e-3);
  }
  EXPECT_GT(std::abs(a1 - a2), 1e-9);
  // The size is the jets' (only the direction is in error): rocket equation as in the exact case.
  EXPECT_NEAR(norm(turned.first), norm(exact.first), 1e-9 * norm(exact.first));
  EXPECT_NEAR(norm(turned.second), norm(exact.second), 1e-9 * norm(exact.second));
  // Reproducible from the seed, and another seed draws other angles.
  EXPECT_EQ(turned.first.y, again.first.y);
  EXPECT_EQ(turned.second.z, again.second.z);
  EXPECT_GT(angle_rad(turned.first, other_seed.first), 1e-9);
  // The first episode started before end_s (8 s): turned as before; the second, after it: exact.
  EXPECT_EQ(ended.first.y, turned.first.y);
  EXPECT_NEAR(angle_rad(exact.second, ended.second), 0.0, 1e-12);
}
