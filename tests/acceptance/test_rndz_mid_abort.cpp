// R-446 Sec. 8.5 (rendezvous trajectories from aborted landings, Figs. 8.17, 8.18) and Fig. 7.23:
// the abort trajectories D-2 and D-8 (test_rndz_mid_abort.hpp) built from R-446's injection
// conditions, checked as trajectories, then flown through the midcourse phase
// (test_rndz_mid_support.hpp). Fig. 7.40 items 4-5 (the same trajectories in the statistical
// setting) are in test_rndz_mid_fig7_40.cpp.
//
// 1. InjectionState: the two-point solution against the case file, the geometry the harness
//    builds from it against R-446's phi and phasing, and R-446's trajectory statements: the
//    closing velocity at the terminal phase (D-2: 336 fps; D-8: below 7.6's 100 fps), the
//    perilune above 8.3.1/8.4.1's 30,000 ft minimum.
// 2. Fig8_6: the same construction on R-446's own Fig. 8.6 (free-fall central angle and time of
//    the staged Hohmann-descent aborts) gives its V1, Delta V2 and h_per: a check of the method and
//    of the r446 Moon on R-446's abort data, independent of D-2 and D-8.
// 3. SingleTrajectory: Figs. 8.17/8.18 flown with fixed injection errors over 100 draws of the
//    radar noise and pointing (as test_rndz_mid_cases does Figs. 7.30/7.32): R-446's single value
//    inside our 95 % for the total; the number of corrections our most frequent; the uncorrected
//    miss within 10 %; the ranges of the first and last corrections.
// 4. Fig7_23: D-8 without midcourse corrections, the average Delta-V at 25 nm (74 fps).
#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <ostream>

#include "tests/acceptance/r446_registry.hpp"
#include "test_rndz_mid_abort.hpp"

using namespace rndz_mid;

namespace {

std::string id_of(const AbortSpec& a) { return a.name == std::string("D-2") ? "fig8_17" : "fig8_18"; }

class RndzMidAbort : public ::testing::TestWithParam<AbortSpec> {};

TEST_P(RndzMidAbort, InjectionState) {
  const AbortSpec& a = GetParam();
  const MidcourseCaseSpec spec = load_case(case_path(a.file));
  const double mu = spec.mu.lgc_mu_m3ps2;
  const TwoPointSolution s = solve_abort(a, spec.geometry, mu);
  const Geometry geo = make_geometry(spec.geometry, mu);
  const NominalCrossing c5 = nominal_crossing(geo, 5.0, mu), c25 = nominal_crossing(geo, 25.0, mu);
  std::printf("%s: two-point solution h %.0f ft, phasing %+.2f deg, phi %.2f deg: V_co %.6f fps, alpha_co %+.8f deg, "
              "T_A %.1f s, perilune %.0f ft, apolune %.2f nm, arrival radial %+.1f fps, |dV| at the aim point %.1f fps\n",
              a.name, a.injection_altitude_ft, a.phasing_deg, a.phi_deg, s.v_fps, s.gamma_deg, s.t_flight_s,
              s.perilune_ft, s.apolune_nm, s.arrival_radial_fps, s.closing_at_aim_fps);
  std::printf("%s: harness geometry from the file: phi %.4f deg, phasing %+.4f deg, T_A %.1f s, perilune %.0f ft; "
              "nominal 25 nm at %.0f s, 5 nm at %.0f s (Rdot %.1f fps)\n",
              a.name, geo.phi_deg, phasing_deg(geo), geo.t_arrival_s, geo.perilune_ft, c25.t_s, c5.t_s,
              c5.range_rate_fps);
  // The file holds this solution (to its printed digits), and the harness turns it back into
  // R-446's conditions.
  EXPECT_NEAR(spec.geometry.injection_velocity_fps, s.v_fps, 1e-5);
  EXPECT_NEAR(spec.geometry.flight_path_angle_deg, s.gamma_deg, 1e-7);
  EXPECT_EQ(spec.geometry.out_of_plane_deg, 0.0);
  EXPECT_EQ(spec.geometry.arrival, s.arrival_radial_fps < 0 ? "descending" : "ascending");
  EXPECT_NEAR(geo.phi_deg, a.phi_deg, 1e-3);
  EXPECT_NEAR(phasing_deg(geo), a.phasing_deg, 1e-3);
  EXPECT_NEAR(geo.t_arrival_s, s.t_flight_s, 0.05);
  EXPECT_NEAR(geo.perilune_ft, s.perilune_ft, 1.0);
  // 8.3.1 / 8.4.1: "a minimum perilune altitude criterion of 30,000 feet".
  EXPECT_GT(s.perilune_ft, 30000.0);
  ASSERT_GT(c5.t_s, 0.0);
  if (a.phasing_deg < 0) {
    // D-2, 8.5: "a high initial closing velocity at the terminal rendezvous phase of 336 ft/sec",
    // read as -Rdot at 5 nm (the start of the terminal phase, 7.6) on the nominal. Tolerance: the
    // printed "7 degrees" phasing (+/-0.5 deg) moves it by +/-5.6 fps, and the construction's
    // Delta V2 on Fig. 8.6 (Fig8_6 below) is within 4 fps of R-446's: 10 fps (3 %).
    r446::check("fig8_17.closing_velocity_5nm", -c5.range_rate_fps, 336.0, 10.0);
  } else {
    // D-8, 8.5: "the first terminal rendezvous thrust maneuver would not be applied since the
    // closing velocity is lower than the desired or prescribed 100 ft/sec": -Rdot at 5 nm within
    // (0, 100] fps, written as 50 +/- 50.
    r446::check("fig8_18.closing_velocity_5nm_below_100", -c5.range_rate_fps, 50.0, 50.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Fig8_17_8_18, RndzMidAbort, ::testing::Values(kAbortD2, kAbortD8),
                         [](const auto& info) { return std::string(info.param.name == std::string("D-2") ? "D2" : "D8"); });

// Fig. 8.6 (aborts from the Hohmann descent, LEM staged at the abort, injection at 50,000 ft):
// given R-446's free-fall central angle phi and free-fall time t, the two-point solution to the
// CSM's 80 nm orbit must give R-446's V1, Delta V2 (the impulsive closing velocity at the aim
// point) and perilune. Tolerances: V1 0.1 % and h_per 0.5 nm (the r446 Moon is a two-body fit of
// R-446's Table 9.1 to 0.5 nm, DESIGN.md); Delta V2, the difference of two ~5400 fps velocities,
// 5 %.
TEST(RndzMidAbortFig8_6, TwoPointSolutionsGiveV1DeltaV2Perilune) {
  struct Row {
    const char* abort;
    double phi_deg, t_s, v1_fps, dv2_fps, hper_ft;
  } rows[] = {{"150", 265.0, 5613.0, 5676.0, 384.0, 49650.0},
              {"250", 258.5, 5412.0, 5660.0, 348.0, 49300.0},
              {"354", 236.8, 4802.0, 5618.0, 246.0, 48670.0},
              {"459", 206.9, 4088.0, 5589.0, 145.0, 48920.0}};
  const GeometrySpec g;  // r446 Moon, 80 nm CSM
  const double mu = MuSpec{}.lgc_mu_m3ps2;
  for (const auto& r : rows) {
    TwoPointSolution s = solve_two_point(g.moon_radius_m + 50000.0 * kFtToM, g.moon_radius_m + g.csm_altitude_nm * kNmToM,
                                         r.phi_deg, r.t_s, mu);
    const double hper_ft = (s.perilune_ft - g.moon_radius_m) / kFtToM;
    std::printf("Fig. 8.6 abort %s s*: V1 %.1f fps (R-446 %.0f), Delta V2 %.1f fps (%.0f), h_per %.0f ft (%.0f), "
                "alpha %+.3f deg\n",
                r.abort, s.v_fps, r.v1_fps, s.closing_at_aim_fps, r.dv2_fps, hper_ft, r.hper_ft, s.gamma_deg);
    const std::string id = std::string("fig8_6.abort") + r.abort + "_staged";
    r446::check(id + ".v1", s.v_fps, r.v1_fps, 0.001 * r.v1_fps);
    r446::check(id + ".dv2", s.closing_at_aim_fps, r.dv2_fps, 0.05 * r.dv2_fps);
    r446::check(id + ".hper", hper_ft, r.hper_ft, 0.5 * kNmToM / kFtToM);
  }
}

// ---- the single trajectories of Figs. 8.17 / 8.18 ---------------------------------------------
constexpr int kSeeds = 100;

const Ensemble& ensemble(const AbortSpec& a, const std::vector<std::string>& sets = {}) {
  static std::map<std::string, Ensemble> cache;
  std::string key = a.file;
  for (const auto& s : sets) key += " " + s;
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, run_ensemble(load_case(case_path(a.file), sets), kSeeds)).first;
  return it->second;
}

// Over the runs with the modal count: the median true range at correction k.
double median_range_nm(const Ensemble& e, int k) {
  std::vector<double> v;
  const std::size_t m = static_cast<std::size_t>(e.modal_corrections());
  for (const auto& r : e.runs)
    if (r.corrections.size() == m) v.push_back(r.corrections[static_cast<std::size_t>(k)].true_range_nm);
  std::sort(v.begin(), v.end());
  return Ensemble::quantile(v, 0.5);
}

struct SingleCase {
  AbortSpec abort;
  int corrections;            // R-446's count
  double total_dv_fps, uncorrected_nm;
  double first_range_nm, last_range_nm;  // < 0: not given
};
const SingleCase kSingle[] = {
    // 8.5, Fig. 8.17: "a total of 17.3 ft/sec in three midcourse corrections", "a point of closest
    // approach to the CM of 12.2 nm", "a very good first midcourse correction was made at a range
    // of 219 miles", "the final or third midcourse correction was applied at a range of 105 miles".
    {kAbortD2, 3, 17.3, 12.2, 219.0, 105.0},
    // Fig. 8.18: "an uncorrected point of closest approach of 10.8 nm", "plotted from the first
    // midcourse guidance correction point at 125 nm", "four midcourse corrections ... 48.4 ft/sec".
    {kAbortD8, 4, 48.4, 10.8, 125.0, -1.0},
};
void PrintTo(const SingleCase& c, std::ostream* os) { *os << c.abort.name; }

class RndzMidAbortSingle : public ::testing::TestWithParam<SingleCase> {};

TEST_P(RndzMidAbortSingle, Trajectory) {
  const SingleCase& c = GetParam();
  const Ensemble& e = ensemble(c.abort);
  const std::string id = id_of(c.abort);
  const RunResult& r0 = e.runs.front();
  const int m = e.modal_corrections();
  std::printf("%s single trajectory: uncorrected miss %.2f nm at T_A %+.0f s (R-446 %.1f); |dV|_0 %.1f fps; "
              "%d corrections (%.0f%% of runs; R-446 %d):",
              c.abort.name, r0.uncorrected_miss_nm, r0.uncorrected_ca_from_arrival_s, c.uncorrected_nm, r0.dv0_fps, m,
              100 * e.fraction_with(m), c.corrections);
  for (int k = 0; k < m; ++k)
    std::printf(" %.0f s %.0f nm %.1f fps rms", e.median_time_s(k), median_range_nm(e, k), e.rms_dv_fps(k));
  const auto dv = e.total_dv_fps(), miss = e.final_miss_ft();
  std::printf("; total median %.1f fps [%.1f, %.1f] (R-446 %.1f); final miss median %.0f ft [%.0f, %.0f]\n",
              Ensemble::quantile(dv, 0.5), Ensemble::quantile(dv, 0.025), Ensemble::quantile(dv, 0.975), c.total_dv_fps,
              Ensemble::quantile(miss, 0.5), Ensemble::quantile(miss, 0.025), Ensemble::quantile(miss, 0.975));
  // As Figs. 7.30/7.32 (test_rndz_mid_cases): the uncorrected miss involves no draw, within 10 %.
  r446::check(id + ".uncorrected_miss", r0.uncorrected_miss_nm, c.uncorrected_nm, 0.1 * c.uncorrected_nm);
  r446::check(id + ".corrections", m, c.corrections, 0.0);
  r446::check_inside(id + ".total_dv", Ensemble::quantile(dv, 0.5), c.total_dv_fps, Ensemble::quantile(dv, 0.025),
                     Ensemble::quantile(dv, 0.975));
  // The ranges of the corrections: within the range closed in one mark interval (60 s, the SVC
  // times' quantum) at that point of the nominal.
  const Geometry& geo = r0.geo;
  const double mu = load_case(case_path(c.abort.file)).mu.lgc_mu_m3ps2;
  auto tol_nm = [&](double t) { return std::abs(nominal_range_nm(geo, t - 30.0, mu) - nominal_range_nm(geo, t + 30.0, mu)); };
  r446::check(id + ".first_range", median_range_nm(e, 0), c.first_range_nm, tol_nm(e.median_time_s(0)));
  if (c.last_range_nm > 0) {
    // Fig. 8.17's "final or third" correction at 105 nm: the last correction before 25 nm.
    int last = m - 1;
    for (const auto& r : e.runs)
      if (static_cast<int>(r.corrections.size()) == m) {
        if (r.corrections.back().kind == rv::CorrectionKind::final_range) last = m - 2;
        break;
      }
    r446::check(id + ".last_range", median_range_nm(e, last), c.last_range_nm, tol_nm(e.median_time_s(last)));
  }
  if (c.abort.phasing_deg < 0) {
    // Fig. 8.17: "resulted in a miss distance of less than 500 feet": our median within (0, 500].
    r446::check(id + ".final_miss_below_500ft", Ensemble::quantile(miss, 0.5), 250.0, 250.0);
  }
}

INSTANTIATE_TEST_SUITE_P(Fig8_17_8_18, RndzMidAbortSingle, ::testing::ValuesIn(kSingle), [](const auto& info) {
  return std::string(info.param.abort.name == std::string("D-2") ? "D2" : "D8");
});

// 8.5 on D-8: "An alternate technique for reducing the midcourse correction Delta V requirement for
// trajectories of this type has been presented in Section 7.5 [the projection of R-hat into the
// original plane inside the band]. This technique can essentially reduce the Delta V requirement
// from 48.4 ft/sec to 40 ft/sec." R-446's 40 fps inside our 95 % with the projection.
TEST(RndzMidAbortProjection, D8ReducesTo40fps) {
  const Ensemble& held = ensemble(kAbortD8);
  const Ensemble& proj = ensemble(kAbortD8, {"midcourse.band_policy=project"});
  const auto dv = proj.total_dv_fps();
  std::printf("D-8 with the projection: %d corrections, first at %.0f s; total median %.1f fps [%.1f, %.1f] (R-446 40), "
              "held in the band: %.1f fps (48.4)\n",
              proj.modal_corrections(), proj.median_time_s(0), Ensemble::quantile(dv, 0.5), Ensemble::quantile(dv, 0.025),
              Ensemble::quantile(dv, 0.975), Ensemble::quantile(held.total_dv_fps(), 0.5));
  r446::check_inside("fig8_18.projection_total_dv", Ensemble::quantile(dv, 0.5), 40.0, Ensemble::quantile(dv, 0.025),
                     Ensemble::quantile(dv, 0.975));
}

// Fig. 7.23 (D-8), first row: "a total average velocity correction of 74 fps would have been
// required in the absence of any midcourse correction at a range of 25 nm" (7.3). The Fig. 7.22
// setting (200 draws, as the ascent's 70 fps in test_rndz_mid_fig7_22), within 10 %.
TEST(RndzMidAbortFig7_23, NoMidcourseCorrectionAverage74fps) {
  auto sets = monte_carlo_sets(1.0, 0.33);
  sets.push_back("midcourse.ratio=0.0");
  const Ensemble e = run_ensemble(load_case(case_path(kAbortD8.file), sets), 200);
  const auto v = e.total_dv_fps();
  std::printf("D-8, no midcourse correction: Delta-V at 25 nm (%.0f s) mean %.1f fps (R-446 average 74), rms %.1f\n",
              e.median_time_s(0), Ensemble::mean(v), e.rms_dv_fps(0));
  ASSERT_EQ(e.modal_corrections(), 1);
  r446::check("fig7_23.no_midcourse_mean_dv", Ensemble::mean(v), 74.0, 7.4);
}

}  // namespace
