// Exact events: commanded cutoff inside a frame, staging, impact, lift-off, the surface rest
// state on the rotating Moon, thrust-termination dispersion, and seeded reproducibility.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "sim_test_util.hpp"

using namespace simtest;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMu = 4.904e12;       // r446 profile (DESIGN.md)
constexpr double kRadius = 1741.6e3;   // r446 profile (DESIGN.md)
constexpr double kOmega = 2.0 * kPi / (27.321661 * 86400.0);  // sidereal month (IAU)

const sim::Event* find(const sim::AdvanceResult& r, sim::EventKind k) {
  for (int i = 0; i < r.count; ++i)
    if (r.events[static_cast<std::size_t>(i)].kind == k) return &r.events[static_cast<std::size_t>(i)];
  return nullptr;
}

}  // namespace

TEST(Events, EngineOffInsideAFrameLandsExactly) {
  sim::TruthSim sim(lem_ascent_in_orbit(), 11);
  const lgcb::truth_state_t s0 = truth(sim, sim::Vehicle::lem);
  lgcb::effector_cmd_t on = idle_cmd(sim::from_seconds(1.0));
  on.ascent_engine_on = true;
  sim.command(sim::Vehicle::lem, on);
  const sim::time_ns t_off = 1'234'567'800;  // inside the frame [1.23 s, 1.24 s)
  sim.command(sim::Vehicle::lem, idle_cmd(t_off));
  bool off_seen = false;
  for (sim::time_ns t = sim::kDefaultFrameNs; t <= sim::from_seconds(2.0); t += sim::kDefaultFrameNs) {
    const sim::AdvanceResult r = sim.advance_to(t);
    if (const sim::Event* e = find(r, sim::EventKind::engine_off)) {
      off_seen = true;
      EXPECT_EQ(e->t_ns, t_off);
      EXPECT_EQ(t, 1'240'000'000);
    }
  }
  EXPECT_TRUE(off_seen);
  const lgcb::truth_state_t s1 = truth(sim, sim::Vehicle::lem);
  const double burn = sim::to_seconds(t_off) - 1.0;
  const double ve = 306.0 * kG0, m0 = 10500.0 * kLbToKg;
  const double mf = m0 - 3500.0 * kLbf / ve * burn;
  // A cutoff smeared over the frame would be off by up to 10 ms of flow (1.3e-1 kg) here.
  EXPECT_NEAR(s1.mass_kg, mf, 1e-9);
  EXPECT_NEAR(norm(dvs_of(s1) - dvs_of(s0)), ve * std::log(m0 / mf), 1e-9);
}

TEST(Events, StagingDropsTheDescentStageExactly) {
  sim::SimConfig cfg = lem_ascent_in_orbit();
  cfg.lem.staged = false;
  sim::TruthSim sim(cfg, 11);
  const double total_lb = 5100.0 + 4900.0 + 500.0 + 4700.0 + 1000.0;
  EXPECT_NEAR(truth(sim, sim::Vehicle::lem).mass_kg, total_lb * kLbToKg, 1e-9);
  sim.advance_to(sim::from_seconds(5.0));
  lgcb::effector_cmd_t st = idle_cmd();
  st.stage = true;
  sim.command(sim::Vehicle::lem, st);
  const sim::AdvanceResult r = sim.advance_to(sim::from_seconds(5.01));
  const sim::Event* e = find(r, sim::EventKind::staged);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->t_ns, sim::from_seconds(5.0));
  EXPECT_NEAR(e->value, (4700.0 + 1000.0) * kLbToKg, 1e-9);
  const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
  EXPECT_TRUE(s.staged);
  EXPECT_NEAR(s.mass_kg, (5100.0 + 4900.0 + 500.0) * kLbToKg, 1e-9);
  // The descent engine is gone with its stage.
  lgcb::effector_cmd_t de = idle_cmd();
  de.descent_engine_on = true;
  sim.command(sim::Vehicle::lem, de);
  sim.advance_to(sim::from_seconds(6.0));
  EXPECT_EQ(truth(sim, sim::Vehicle::lem).descent_engine_on, 0);
  EXPECT_NEAR(truth(sim, sim::Vehicle::lem).mass_kg, (5100.0 + 4900.0 + 500.0) * kLbToKg, 1e-9);
}

// Radial free fall from rest at r0 to r: t = sqrt(r0^3 / 2mu) (sqrt(x(1-x)) + acos(sqrt x)),
// x = r / r0 (the degenerate Kepler ellipse).
TEST(Events, ImpactIsReportedAtTheRadialFreeFallTime) {
  sim::SimConfig cfg = lem_ascent_in_orbit();
  cfg.lem.initial = sim::LemInitial::state;
  cfg.lem.site.altitude_ft = 1000.0;
  const double r_site = kRadius + 1000.0 * kFtToM;
  const double r0 = r_site + 500.0;
  const double dir[3] = {0.6, 0.0, 0.8};
  cfg.lem.state.r_mci_m = {r0 * dir[0], r0 * dir[1], r0 * dir[2]};
  cfg.lem.state.v_mci_mps = {0.0, 0.0, 0.0};
  sim::TruthSim sim(cfg, 11);
  const double x = r_site / r0;
  const double t_fall = std::sqrt(r0 * r0 * r0 / (2.0 * kMu)) *
                        (std::sqrt(x * (1.0 - x)) + std::acos(std::sqrt(x)));
  const sim::Event* hit = nullptr;
  sim::AdvanceResult r;
  sim::time_ns t = 0;
  while (!hit && t < sim::from_seconds(60.0)) {
    t += sim::kDefaultFrameNs;
    r = sim.advance_to(t);
    hit = find(r, sim::EventKind::impact);
  }
  ASSERT_NE(hit, nullptr);
  EXPECT_TRUE(r.ended);
  const double v_expected = std::sqrt(2.0 * kMu * (1.0 / r_site - 1.0 / r0));
  std::printf("impact: t %.9f s (radial Kepler %.9f s), speed %.6f m/s (energy %.6f m/s)\n",
              sim::to_seconds(hit->t_ns), t_fall, hit->value, v_expected);
  EXPECT_NEAR(sim::to_seconds(hit->t_ns), t_fall, 1e-6);
  EXPECT_NEAR(hit->value, v_expected, 1e-6);
  // The run ends cleanly: the state stays finite, at the surface, flagged as an impact.
  sim.advance_to(t + sim::from_seconds(10.0));
  const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
  EXPECT_EQ(s.phase, 2);
  for (double c : s.r_mci_m) EXPECT_TRUE(std::isfinite(c));
  EXPECT_NEAR(norm(r_of(s)), r_site, 1e-6);
}

TEST(Events, SurfaceLemMovesWithTheMoonAndSensesOneLunarG) {
  sim::SimConfig cfg;
  cfg.csm.enabled = false;
  cfg.lem.site = {20.0, 30.0, 1000.0, 0.0};
  sim::TruthSim sim(cfg, 11);
  const double lat = 20.0 * kPi / 180.0, lon = 30.0 * kPi / 180.0;
  const double rs = kRadius + 1000.0 * kFtToM;
  auto site_at = [&](double t) {
    return V3{rs * std::cos(lat) * std::cos(lon + kOmega * t),
              rs * std::cos(lat) * std::sin(lon + kOmega * t), rs * std::sin(lat)};
  };
  const double t_end = 3.0 * 3600.0;
  sim.advance_to(sim::from_seconds(t_end));
  const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
  EXPECT_EQ(s.phase, 0);
  EXPECT_LT(norm(r_of(s) - site_at(t_end)), 1e-6);
  // It has moved: 3 h of rotation at this latitude is about 2.3 km.
  EXPECT_GT(norm(r_of(s) - site_at(0.0)), 2000.0);
  EXPECT_NEAR(norm(v_of(s)), kOmega * rs * std::cos(lat), 1e-9);
  // A perfect accelerometer at rest senses a - g: integrate it here by Simpson's rule.
  const int n = 2000;
  V3 acc{0, 0, 0};
  for (int i = 0; i <= n; ++i) {
    const double t = t_end * i / n;
    const V3 r = site_at(t);
    const V3 a_kin = (-kOmega * kOmega) * V3{r.x, r.y, 0.0};
    const V3 f = a_kin + (kMu / (rs * rs * rs)) * r;
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    acc = acc + w * f;
  }
  acc = (t_end / (3.0 * n)) * acc;
  EXPECT_LT(norm(dvs_of(s) - acc), 1e-6);
  EXPECT_NEAR(norm(dvs_of(s)) / t_end, kMu / (rs * rs), 0.001);  // about 1.62 m/s^2 upward
  // Body +X is the local vertical, and the body turns with the Moon.
  const double w = s.q_body_to_mci[0], qx = s.q_body_to_mci[1], qy = s.q_body_to_mci[2],
               qz = s.q_body_to_mci[3];
  const V3 x_mci{1 - 2 * (qy * qy + qz * qz), 2 * (qx * qy + w * qz), 2 * (qx * qz - w * qy)};
  EXPECT_LT(norm(x_mci - (1.0 / rs) * site_at(t_end)), 1e-12);
  EXPECT_NEAR(std::sqrt(s.omega_body_radps[0] * s.omega_body_radps[0] +
                        s.omega_body_radps[1] * s.omega_body_radps[1] +
                        s.omega_body_radps[2] * s.omega_body_radps[2]),
              kOmega, 1e-15);
}

TEST(Events, LiftOffWhenThrustExceedsWeight) {
  sim::SimConfig cfg;
  cfg.csm.enabled = false;
  cfg.lem.site = {0.0, 0.0, 0.0, 0.0};
  sim::TruthSim sim(cfg, 11);
  const double m0 = (5100.0 + 4900.0 + 500.0 + 4700.0 + 1000.0) * kLbToKg;
  // Weight less the centripetal relief at the equator, computed here.
  const double g_eff = kMu / (kRadius * kRadius) - kOmega * kOmega * kRadius;
  // Throttle to 99 % of the weight: the LEM stays down until burning 1 % of its mass.
  const double thr = 0.99 * m0 * g_eff / (10500.0 * kLbf);
  lgcb::effector_cmd_t on = idle_cmd();
  on.descent_engine_on = true;
  on.descent_throttle = thr;
  sim.command(sim::Vehicle::lem, on);
  const double f = thr * 10500.0 * kLbf, mdot = f / (301.0 * kG0);
  const double t_lift = (m0 - f / g_eff) / mdot;
  const sim::Event* e = nullptr;
  sim::AdvanceResult r;
  for (sim::time_ns t = sim::kDefaultFrameNs; !e && t < sim::from_seconds(60.0); t += sim::kDefaultFrameNs) {
    r = sim.advance_to(t);
    e = find(r, sim::EventKind::liftoff);
    if (!e) {
      EXPECT_EQ(truth(sim, sim::Vehicle::lem).phase, 0);
    }
  }
  ASSERT_NE(e, nullptr);
  std::printf("lift-off at %.9f s (expected %.9f s)\n", sim::to_seconds(e->t_ns), t_lift);
  EXPECT_NEAR(sim::to_seconds(e->t_ns), t_lift, 1e-6);
  sim.advance_to(sim.now() + sim::from_seconds(5.0));
  const lgcb::truth_state_t s = truth(sim, sim::Vehicle::lem);
  EXPECT_EQ(s.phase, 1);
  EXPECT_GT(norm(r_of(s)), kRadius);
}

TEST(Events, ThrustTerminationDispersionIsSeededAndHalfAFootPerSecond) {
  // R-446 Fig. 6.17 item 8: 0.5 fps. One cutoff per seed, 400 seeds.
  const int n = 400;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    sim::SimConfig cfg = lem_ascent_in_orbit();
    cfg.lem.thrust_termination_sigma_fps = 0.5;
    sim::TruthSim sim(cfg, static_cast<std::uint64_t>(1000 + k));
    lgcb::effector_cmd_t on = idle_cmd();
    on.ascent_engine_on = true;
    sim.command(sim::Vehicle::lem, on);
    sim.advance_to(sim::from_seconds(0.5));
    sim.command(sim::Vehicle::lem, idle_cmd());
    const sim::AdvanceResult r = sim.advance_to(sim::from_seconds(0.51));
    const sim::Event* e = find(r, sim::EventKind::engine_off);
    ASSERT_NE(e, nullptr);
    sum += e->value / kFtToM;
    sum2 += (e->value / kFtToM) * (e->value / kFtToM);
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  std::printf("thrust termination: mean %.4f fps, sigma %.4f fps over %d cutoffs\n", mean, sd, n);
  EXPECT_NEAR(mean, 0.0, 4.0 * 0.5 / std::sqrt(n));  // 4 standard errors
  EXPECT_NEAR(sd, 0.5, 4.0 * 0.5 / std::sqrt(2.0 * n));
}

TEST(Events, TheImpulseLandsAlongTheThrustAxis) {
  auto run = [](double sigma_fps) {
    sim::SimConfig cfg = lem_ascent_in_orbit();
    cfg.lem.thrust_termination_sigma_fps = sigma_fps;
    sim::TruthSim sim(cfg, 5);
    lgcb::effector_cmd_t on = idle_cmd();
    on.ascent_engine_on = true;
    sim.command(sim::Vehicle::lem, on);
    sim.advance_to(sim::from_seconds(2.0));
    sim.command(sim::Vehicle::lem, idle_cmd());
    const sim::AdvanceResult r = sim.advance_to(sim::from_seconds(2.0) + 1);
    return std::make_pair(truth(sim, sim::Vehicle::lem), find(r, sim::EventKind::engine_off)->value);
  };
  const auto [ideal, zero] = run(0.0);
  const auto [disp, dv] = run(0.5);
  EXPECT_EQ(zero, 0.0);
  EXPECT_NE(dv, 0.0);
  const V3 d = dvs_of(disp) - dvs_of(ideal);
  EXPECT_NEAR(d.x, dv, 1e-9);  // identity attitude: body +X is MCI +x
  EXPECT_NEAR(d.y, 0.0, 1e-9);
  EXPECT_NEAR(d.z, 0.0, 1e-9);
}

TEST(Events, SameSeedSameBytes) {
  auto run = [](std::uint64_t seed) {
    sim::SimConfig cfg;
    cfg.lem.staged = true;
    sim::TruthSim sim(cfg, seed);
    lgcb::effector_cmd_t on = idle_cmd();
    on.ascent_engine_on = true;
    sim.command(sim::Vehicle::lem, on);
    for (sim::time_ns t = sim::kDefaultFrameNs; t <= sim::from_seconds(20.0); t += sim::kDefaultFrameNs) {
      if (t == sim::from_seconds(10.0)) sim.command(sim::Vehicle::lem, idle_cmd());
      sim.advance_to(t);
    }
    return std::make_pair(truth(sim, sim::Vehicle::lem), truth(sim, sim::Vehicle::csm));
  };
  const auto a = run(42), b = run(42), c = run(43);
  EXPECT_EQ(std::memcmp(a.first.r_mci_m, b.first.r_mci_m, sizeof a.first.r_mci_m), 0);
  EXPECT_EQ(std::memcmp(a.first.v_mci_mps, b.first.v_mci_mps, sizeof a.first.v_mci_mps), 0);
  EXPECT_EQ(std::memcmp(a.second.r_mci_m, b.second.r_mci_m, sizeof a.second.r_mci_m), 0);
  EXPECT_NE(std::memcmp(a.first.v_mci_mps, c.first.v_mci_mps, sizeof a.first.v_mci_mps), 0);
}
