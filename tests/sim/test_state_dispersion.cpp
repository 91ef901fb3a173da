// The seeded initial-state dispersion (sim.<vehicle>.state.dispersion, sim/truth/initial_state.hpp):
// many draws reproduce the covariance they are drawn from (the truth: the configured blocks,
// sample covariance within its own sampling error), zero is off (the state exactly as given),
// the same seed gives the same state and bad input names its field.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/truth/initial_state.hpp"
#include "sim_test_util.hpp"

namespace {

using namespace simtest;

// R-446 Fig. 7.27's (E_LEM)_0: variances on local X (downrange), Y (up), Z (r x v).
sim::StateDispersion fig7_27() {
  sim::StateDispersion d;
  d.position_ft2 = {6.66e6, 3.28e6, 7.43e6};
  d.velocity_fps2 = {12.25, 42.25, 43.56};
  d.cross_ft_fps = {2010.0, 5938.0, 6451.0};
  return d;
}

sim::SimConfig lem_state(const sim::StateDispersion& d) {
  sim::SimConfig c = lem_ascent_in_orbit();
  c.lem.initial = sim::LemInitial::state;
  c.lem.state.r_mci_m = {1741.6e3 + 15423.0, 0.0, 0.0};
  c.lem.state.v_mci_mps = {12.0, 1700.0, 30.0};
  c.lem.state.dispersion = d;
  return c;
}

std::string error_of(const sim::SimConfig& cfg) {
  try {
    sim::TruthSim sim(cfg, 1);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(StateDispersion, DrawsHaveTheConfiguredCovarianceOnTheLocalAxes) {
  const sim::StateDispersion d = fig7_27();
  const sim::CartesianState nom{{1741.6e3 + 15423.0, 0.0, 0.0}, {12.0, 1700.0, 30.0}};
  // Local axes built here from their definition: Y up, X the horizontal part of v, Z along r x v.
  const V3 r{nom.r_mci_m.x(), nom.r_mci_m.y(), nom.r_mci_m.z()}, v{nom.v_mci_mps.x(), nom.v_mci_mps.y(), nom.v_mci_mps.z()};
  const V3 y = (1.0 / norm(r)) * r;
  const V3 vh = v - dot(v, y) * y;
  const V3 x = (1.0 / norm(vh)) * vh;
  const V3 h = cross(r, v), z = (1.0 / norm(h)) * h;
  const V3 ax[3] = {x, y, z};
  constexpr int kN = 40000;
  double pp[3] = {}, vv[3] = {}, pv[3] = {}, mp[3] = {}, off_axis = 0;
  sim::Rng rng(7, "test");
  for (int n = 0; n < kN; ++n) {
    const sim::CartesianState s = sim::disperse(nom, d, rng);
    const V3 dr{s.r_mci_m.x() - r.x, s.r_mci_m.y() - r.y, s.r_mci_m.z() - r.z};
    const V3 dv{s.v_mci_mps.x() - v.x, s.v_mci_mps.y() - v.y, s.v_mci_mps.z() - v.z};
    double p[3], w[3];
    for (int k = 0; k < 3; ++k) p[k] = dot(dr, ax[k]) / kFtToM, w[k] = dot(dv, ax[k]) / kFtToM;
    for (int k = 0; k < 3; ++k) pp[k] += p[k] * p[k] / kN, vv[k] += w[k] * w[k] / kN, pv[k] += p[k] * w[k] / kN, mp[k] += p[k] / kN;
    off_axis += p[0] * p[1] / kN;  // independent axes: no X-Y position covariance
  }
  for (int k = 0; k < 3; ++k) {
    // A sample variance's sd is sqrt(2/N) of it (0.7 %); a covariance's about
    // sqrt((s_r^2 s_v^2 + c^2) / N). 4 sd.
    EXPECT_NEAR(pp[k], d.position_ft2[k], 4 * std::sqrt(2.0 / kN) * d.position_ft2[k]) << k;
    EXPECT_NEAR(vv[k], d.velocity_fps2[k], 4 * std::sqrt(2.0 / kN) * d.velocity_fps2[k]) << k;
    const double sd_pv = std::sqrt((d.position_ft2[k] * d.velocity_fps2[k] + d.cross_ft_fps[k] * d.cross_ft_fps[k]) / kN);
    EXPECT_NEAR(pv[k], d.cross_ft_fps[k], 4 * sd_pv) << k;
    EXPECT_NEAR(mp[k], 0.0, 4 * std::sqrt(d.position_ft2[k] / kN)) << k;
  }
  EXPECT_NEAR(off_axis, 0.0, 4 * std::sqrt(d.position_ft2[0] * d.position_ft2[1] / kN));
}

TEST(StateDispersion, ZeroIsOffAndTheSeedFixesTheDraw) {
  sim::SimConfig off = lem_state({});
  sim::TruthSim a(off, 1);
  const auto t = truth(a, sim::Vehicle::lem);
  EXPECT_EQ(t.r_mci_m[0], off.lem.state.r_mci_m[0]);
  EXPECT_EQ(t.v_mci_mps[1], off.lem.state.v_mci_mps[1]);
  const sim::SimConfig on = lem_state(fig7_27());
  sim::TruthSim b(on, 1), c(on, 1), d(on, 2);
  const auto tb = truth(b, sim::Vehicle::lem), tc = truth(c, sim::Vehicle::lem), td = truth(d, sim::Vehicle::lem);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(tb.r_mci_m[i], tc.r_mci_m[i]);
    EXPECT_EQ(tb.v_mci_mps[i], tc.v_mci_mps[i]);
  }
  EXPECT_GT(norm(r_of(tb) - r_of(t)), 1.0);    // a draw of a few thousand ft
  EXPECT_GT(norm(r_of(tb) - r_of(td)), 1.0);   // another seed, another draw
}

TEST(StateDispersion, BadInputNamesTheField) {
  sim::StateDispersion d = fig7_27();
  d.position_ft2[1] = -1.0;
  EXPECT_EQ(error_of(lem_state(d)).rfind("sim.lem.state.dispersion.position_ft2: variances must not be negative", 0), 0u)
      << error_of(lem_state(d));
  d = fig7_27();
  d.cross_ft_fps[2] = 1e6;  // |rho| > 1
  EXPECT_EQ(error_of(lem_state(d)).rfind("sim.lem.state.dispersion.cross_ft_fps: |cross| must not exceed", 0), 0u)
      << error_of(lem_state(d));
  sim::SimConfig orbit = lem_state(fig7_27());
  orbit.lem.initial = sim::LemInitial::orbit;
  EXPECT_EQ(error_of(orbit).rfind("sim.lem.state.dispersion: applies to initial: state only", 0), 0u) << error_of(orbit);
}

}  // namespace
