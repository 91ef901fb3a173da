// CVODE against analytic two-body motion: a circular 80 nm orbit closes after one period, and an
// eccentric orbit follows the Kepler-equation solution written here as the independent truth.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sim/core/time.hpp"
#include "sim_test_util.hpp"

using namespace simtest;

namespace {

constexpr double kPi = 3.14159265358979323846;
// The r446 profile's constants, restated from DESIGN.md ("Units and constants").
constexpr double kMuR446 = 4.904e12;
constexpr double kRadiusR446 = 1741.6e3;

// Two-body position at time t from (r0, v0) at t = 0, by Kepler's equation (elliptic orbits).
V3 kepler_position(V3 r0, V3 v0, double mu, double t) {
  const double r0n = norm(r0);
  const double v2 = dot(v0, v0);
  const double a = 1.0 / (2.0 / r0n - v2 / mu);
  const V3 h = cross(r0, v0);
  const V3 evec = (1.0 / mu) * (cross(v0, h)) - (1.0 / r0n) * r0;
  const double e = norm(evec);
  const V3 p = (1.0 / e) * evec;
  const V3 q = (1.0 / norm(h)) * cross(h, p);
  const double cos_e0 = (1.0 - r0n / a) / e;
  const double sin_e0 = dot(r0, v0) / (e * std::sqrt(mu * a));
  const double e0 = std::atan2(sin_e0, cos_e0);
  const double n = std::sqrt(mu / (a * a * a));
  const double m = e0 - e * std::sin(e0) + n * t;
  double ea = m;
  for (int i = 0; i < 50; ++i) {  // Newton on E - e sin E = M
    const double f = ea - e * std::sin(ea) - m;
    ea -= f / (1.0 - e * std::cos(ea));
    if (std::fabs(f) < 1e-15) break;
  }
  const double b = a * std::sqrt(1.0 - e * e);
  return (a * (std::cos(ea) - e)) * p + (b * std::sin(ea)) * q;
}

double energy(const lgcb::truth_state_t& s, double mu) {
  return 0.5 * dot(v_of(s), v_of(s)) - mu / norm(r_of(s));
}

// Advances frame by frame (10 ms) to t_end, as the bench does.
void run_frames(sim::TruthSim& sim, sim::time_ns t_end) {
  for (sim::time_ns t = sim.now() + sim::kDefaultFrameNs; t < t_end; t += sim::kDefaultFrameNs)
    sim.advance_to(t);
  sim.advance_to(t_end);
}

}  // namespace

TEST(TwoBody, CircularOrbitClosesAfterOnePeriod) {
  sim::SimConfig cfg = csm_only();
  cfg.csm.orbit.altitude_nm = 80.0;
  cfg.csm.orbit.inclination_deg = 1.5;
  cfg.csm.orbit.node_deg = 30.0;
  cfg.csm.orbit.phase_deg = 10.0;
  sim::TruthSim sim(cfg, 1);
  const lgcb::truth_state_t s0 = truth(sim, sim::Vehicle::csm);
  const double a = kRadiusR446 + 80.0 * 1852.0;
  EXPECT_NEAR(norm(r_of(s0)), a, 1e-6);
  const double period = 2.0 * kPi * std::sqrt(a * a * a / kMuR446);
  run_frames(sim, sim::from_seconds(period));
  const lgcb::truth_state_t s1 = truth(sim, sim::Vehicle::csm);
  const double closure = norm(r_of(s1) - r_of(s0));
  const double dv = norm(v_of(s1) - v_of(s0));
  const double de = (energy(s1, kMuR446) - energy(s0, kMuR446)) / std::fabs(energy(s0, kMuR446));
  const double dh = norm(cross(r_of(s1), v_of(s1)) - cross(r_of(s0), v_of(s0))) /
                    norm(cross(r_of(s0), v_of(s0)));
  std::printf("80 nm circular (r446): period %.3f s, closure %.4f m, velocity %.3e m/s, "
              "energy drift %.3e, |h| drift %.3e, CVODE steps %ld\n",
              period, closure, dv, de, dh, sim.integrator_steps(sim::Vehicle::csm));
  EXPECT_LT(closure, 1.0);
  // A 1 m change in semi-major axis is a relative energy change of 1/a: hold energy to that.
  EXPECT_LT(std::fabs(de), 1.0 / a);
  EXPECT_LT(dh, 1.0 / a);
}

TEST(TwoBody, EccentricOrbitMatchesKepler) {
  sim::SimConfig cfg = csm_only();
  const double rp = kRadiusR446 + 100e3, ra = kRadiusR446 + 2000e3;
  const double a = 0.5 * (rp + ra);
  const double vp = std::sqrt(kMuR446 * (2.0 / rp - 1.0 / a));
  const double inc = 0.3;
  cfg.csm.initial = sim::CsmInitial::state;
  cfg.csm.state.r_mci_m = {rp, 0.0, 0.0};
  cfg.csm.state.v_mci_mps = {0.0, vp * std::cos(inc), vp * std::sin(inc)};
  sim::TruthSim sim(cfg, 1);
  const V3 r0{rp, 0.0, 0.0}, v0{0.0, vp * std::cos(inc), vp * std::sin(inc)};
  const lgcb::truth_state_t s0 = truth(sim, sim::Vehicle::csm);
  const double period = 2.0 * kPi * std::sqrt(a * a * a / kMuR446);
  double worst = 0.0;
  for (double frac : {0.1, 0.25, 0.5, 0.77, 1.0, 2.0}) {
    const sim::time_ns t = sim::from_seconds(frac * period);
    run_frames(sim, t);
    const lgcb::truth_state_t s = truth(sim, sim::Vehicle::csm);
    const double err = norm(r_of(s) - kepler_position(r0, v0, kMuR446, sim::to_seconds(t)));
    std::printf("eccentric e=%.4f: t = %.3f periods, |r - r_kepler| = %.4f m\n",
                (ra - rp) / (ra + rp), frac, err);
    worst = std::max(worst, err);
    EXPECT_LT(err, 1.0) << "at " << frac << " periods";
  }
  const lgcb::truth_state_t s1 = truth(sim, sim::Vehicle::csm);
  const double de = (energy(s1, kMuR446) - energy(s0, kMuR446)) / std::fabs(energy(s0, kMuR446));
  const double dh = norm(cross(r_of(s1), v_of(s1)) - cross(r_of(s0), v_of(s0))) /
                    norm(cross(r_of(s0), v_of(s0)));
  std::printf("eccentric after 2 periods: worst %.4f m, energy drift %.3e, |h| drift %.3e, "
              "CVODE steps %ld\n", worst, de, dh, sim.integrator_steps(sim::Vehicle::csm));
  EXPECT_LT(std::fabs(de), 1.0 / a);
  EXPECT_LT(dh, 1.0 / a);
}

TEST(TwoBody, ModernProfileUsesItsOwnConstants) {
  sim::SimConfig cfg = csm_only();
  cfg.profile = sim::LunarProfile::modern;
  sim::TruthSim sim(cfg, 1);
  const lgcb::truth_state_t s0 = truth(sim, sim::Vehicle::csm);
  const double a = 1737.4e3 + 80.0 * 1852.0;  // IAU mean radius
  EXPECT_NEAR(norm(r_of(s0)), a, 1e-6);
  EXPECT_NEAR(norm(v_of(s0)), std::sqrt(4.9028e12 / a), 1e-9);  // GRAIL-era GM
}
