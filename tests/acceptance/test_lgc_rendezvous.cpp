// P20 in the emulated LGC on the bench (scenarios/r446/p20_standard_ascent.yaml): R-446's standard
// ascent injection (Fig. 7.26) with Fig. 7.27's injection errors in the truth, the nominal state in
// the LGC, the RR designated and tracked through the CDUs, range-rate and angle marks every 60 s,
// no midcourse corrections. Truths:
//  - the scenario's initial states: the Fig. 7.26 geometry rebuilt by the midcourse harness
//    (make_geometry, tests/acceptance/test_rndz_mid_support.hpp) plus Fig. 7.27's errors;
//  - the LGC's estimate against the truth simulation at each mark (summary.json lem_rendezvous);
//  - the filter's position sigma against the double harness's own navigator (lgc::rendezvous
//    Navigator<RefArith>, W form) flown on the nominal geometry with marks at the same times.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/acceptance/test_rndz_mid_support.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

using namespace rndz_mid;

const std::string kScenario = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/p20_standard_ascent.yaml";
const std::string kCase = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/rendezvous/fig7_30_case01.yaml";

nlohmann::ordered_json fly(std::vector<std::string> sets = {}) {
  bench::Scenario sc = bench::load_scenario(kScenario, sets);
  return bench::run_scenario(sc, bench::RunOptions{}).summary;
}

// The double harness's filter sigma sqrt(trace E_rr) [ft] after the marks at each of `times_s`.
// Its measurements are the noise-free ones of the truth LEM (nominal + Fig. 7.27's errors, as the
// scenario flies it), so its estimate, and with it the geometry its covariance sees, follows the
// truth the way the LGC's does (the truth passes the CSM 8.4 nm off, the nominal intercepts).
std::vector<double> harness_sigma_ft(const MidcourseCaseSpec& c, const Geometry& geo, const S6& truth0,
                                     const std::vector<double>& times_s) {
  const double mu = c.mu.lgc_mu_m3ps2;
  rv::M3<R> e_bias;
  const double b = c.tracking.estimated.angle_bias_sd_mr * kMr / (2 * kPi);
  e_bias(1, 1) = e_bias(2, 2) = b * b;
  rv::Navigator<R> nav({mu, rv::CovForm::W, 10.0}, rv::NavState<R>{to_vec(geo.lem0.r), to_vec(geo.lem0.v), {0, 0, 0}},
                       e_lem0_inertial(c.e_lem0, geo.lem_axes, 1.0), e_bias);
  const CsmEphemeris eph{geo.csm0, mu};
  std::vector<double> out;
  double t = 0;
  S6 lem = truth0;
  for (double tm : times_s) {
    nav.extrapolate(tm - t);
    fly(lem, tm - t, mu);
    t = tm;
    const auto cm = eph.at(t);
    const S6 csm{from_vec(cm.r_cm_m), from_vec(cm.v_cm_mps)};
    const V3 i = unit(sub(csm.r, from_vec(nav.state().r_lem_m)));
    const V3 n = unit(cross(csm.r, csm.v));
    const V3 j = unit(sub(n, mul(i, dot(n, i))));
    const std::array<V3, 3> ax{i, j, cross(i, j)};
    const rv::MeasFrame<R> frame{to_vec(ax[0]), to_vec(ax[1]), to_vec(ax[2])};
    const TrueMeas m = measure(lem, csm, ax);
    const double sd_rdot = std::hypot(0.0033 * m.range_rate_mps, 1.0 * kFtToM), sd_ang = kMr / (2 * kPi);
    nav.mark(rv::Meas::RangeRate, m.range_rate_mps, sd_rdot * sd_rdot, cm, frame, 0);
    nav.mark(rv::Meas::Beta, m.beta_rad / (2 * kPi), sd_ang * sd_ang, cm, frame, 1);
    nav.mark(rv::Meas::Theta, m.theta_rad / (2 * kPi), sd_ang * sd_ang, cm, frame, 2);
    const auto e = nav.covariance();
    out.push_back(std::sqrt(e(0, 0) + e(1, 1) + e(2, 2)) / kFtToM);
  }
  return out;
}

TEST(LgcRendezvous, ScenarioIsTheFig7_26GeometryWithFig7_27Errors) {
  const MidcourseCaseSpec c = load_case(kCase);
  const Geometry geo = make_geometry(c.geometry, c.mu.lgc_mu_m3ps2);
  const bench::Scenario sc = bench::load_scenario(kScenario, {});
  const auto& load = sc.lem.lgc.load;
  V3 truth_r{}, truth_v{};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(load.lem.r_mci_m[k], geo.lem0.r[k], 0.01);
    EXPECT_NEAR(load.lem.v_mci_mps[k], geo.lem0.v[k], 1e-5);
    EXPECT_NEAR(load.csm.r_mci_m[k], geo.csm0.r[k], 0.01);
    EXPECT_NEAR(sc.sim.csm.state.v_mci_mps[k], geo.csm0.v[k], 1e-5);
    truth_r[k] = sc.sim.lem.state.r_mci_m[k];
    truth_v[k] = sc.sim.lem.state.v_mci_mps[k];
  }
  const V3 dr = sub(truth_r, geo.lem0.r), dv = sub(truth_v, geo.lem0.v);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(dot(dr, geo.lem_axes[a]) / kFtToM, c.injection_errors.position_ft[a], 0.01);
    EXPECT_NEAR(dot(dv, geo.lem_axes[a]) / kFtToM, c.injection_errors.velocity_fps[a], 1e-4);
  }
}

void check_navigation(const char* name, const nlohmann::ordered_json& s) {
  const auto& r = s["lem_rendezvous"];
  const auto& h = r["history"];
  ASSERT_GE(r["marks_taken"].get<int>(), 33) << name << ": the RR did not lock and mark every 60 s";
  EXPECT_EQ(r["mark_cycles_missed"].get<int>(), 0);
  ASSERT_EQ(h.size(), static_cast<std::size_t>(r["marks_taken"].get<int>()));
  const MidcourseCaseSpec c = load_case(kCase);
  const Geometry geo = make_geometry(c.geometry, c.mu.lgc_mu_m3ps2);
  std::vector<double> times;
  for (const auto& m : h) times.push_back(m[0].get<double>());
  const bench::Scenario sc = bench::load_scenario(kScenario, {});
  S6 truth0;
  for (int k = 0; k < 3; ++k) truth0.r[k] = sc.sim.lem.state.r_mci_m[k], truth0.v[k] = sc.sim.lem.state.v_mci_mps[k];
  const std::vector<double> harness = harness_sigma_ft(c, geo, truth0, times);
  std::printf("%s: t_s, |dr| ft, |dv| fps, LGC sigma_r ft, sigma_v fps, harness sigma_r ft\n", name);
  for (std::size_t k = 0; k < h.size(); k += 3)
    std::printf("  %7.1f %7.0f %6.2f %7.0f %6.2f %7.0f\n", h[k][0].get<double>(), h[k][1].get<double>(),
                h[k][2].get<double>(), h[k][3].get<double>(), h[k][4].get<double>(), harness[k]);
  const auto& last = h.back();
  const double er = last[1], ev = last[2], sr = last[3], sv = last[4];
  std::printf("  last mark %.1f s: |dr| %.0f ft (sigma %.0f, harness %.0f), |dv| %.2f fps (sigma %.2f)\n",
              last[0].get<double>(), er, sr, harness.back(), ev, sv);
  // The injection errors (4170 ft, 10.0 fps) shrink: by 2040 s R-446's navigation (and the
  // harness) have the position sigma near 630 ft.
  EXPECT_LT(er, 0.35 * 4170.0);
  EXPECT_LT(ev, 0.3 * 10.0);
  // The error is consistent with the filter's own sigma (sqrt of the trace: |error| ~ sigma; 3
  // sigma bound), and that sigma with the double harness's at the same marks (the LGC's reference
  // trajectory is its estimate, the harness's its own noise-free estimate: 5 %).
  EXPECT_LT(er, 3.0 * sr);
  EXPECT_LT(ev, 3.0 * sv);
  for (std::size_t k = 0; k < h.size(); ++k) EXPECT_NEAR(h[k][3].get<double>(), harness[k], 0.05 * harness[k]) << k;
  EXPECT_EQ(s["lem_lgc"]["alarms"].size(), 0u);
  EXPECT_EQ(s["lem_lgc"]["restarts_software"].get<int>(), 0);
  EXPECT_EQ(s["lem_lgc"]["restarts_hardware"].get<int>(), 0);
}

TEST(LgcRendezvous, StandardAscentFlight) { check_navigation("P20 flight (fixed-point W)", fly()); }

TEST(LgcRendezvous, StandardAscentReference) {
  check_navigation("P20 reference (double)", fly({"lem.lgc.rendezvous.arithmetic=reference"}));
}

}  // namespace
