// The prelaunch aim point program (R-446 Sec. 5.4, Figs. 5.6/5.7) run by the emulated LGC on the
// bench: scenarios/r446/fig5_7_lgc.yaml, the Fig. 5.7 geometry of scenarios/r446/fig5_7.yaml with
// the LGC running [servicer, aimpoint] on the surface (lgc/programs/aimpoint_program.hpp). What
// the LGC said is read from summary.json's lem_lgc.values (the last LEM_DOWNLINK). Truths:
//  - lgc-calc's path (lgc::targeting::run_aimpoint, flight) on the inputs the LGC's program
//    stored (RCSMAIM, VCSMAIM, RLSAIM, TREFAIM): the same fixed-point search, so every result word
//    equals it to half an LSB of the word;
//  - the inputs the program stored against the scenario's own geometry (they are its load);
//  - lgc-calc's scenario path on fig5_7.yaml (exact doubles in, no load words): within the
//    flight-versus-reference bounds of tests/acceptance/test_aimpoint_fig5_7.cpp, since the only
//    difference is one LSB of input rounding, which moves the flat minimum like fixed-point noise;
//  - R-446's prose about Fig. 5.7, with test_aimpoint_fig5_7.cpp's expectations and tolerances;
//  - completion-time release: no result before the search's own cycles have run.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "lgc/mct.hpp"
#include "lgc/targeting/aimpoint.hpp"
#include "sim/core/config.hpp"
#include "sim/truth/moon.hpp"
#include "sim/core/units.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"
#include "tools/ground/aimpoint_scenario.hpp"

namespace {

namespace lt = lgc::targeting;
using json = nlohmann::ordered_json;

using sim::units::kFtToM;
const std::string kDir = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/";

// Half an LSB of each result word, in the downlink's units (aimpoint_program.hpp's scales), with
// room for the double conversions on either side (1e-9 relative).
double half_lsb(int scale_b, double factor) { return 0.5 * std::ldexp(1.0, scale_b - 28) * factor * (1 + 1e-9); }
const double kPosFt = half_lsb(27, 1 / kFtToM);          // 0.82 ft
const double kTimeS = half_lsb(28, 0.01);             // 0.005 s
const double kAngleDeg = half_lsb(0, 360.0);          // 6.7e-7 deg
const double kVelFps = half_lsb(7, 100 / kFtToM);        // 7.8e-5 fps
const double kPeriluneFt = half_lsb(22, 1 / kFtToM);     // 0.026 ft

struct LgcRun {
  bench::Scenario sc;
  json summary;
  json values;
};

LgcRun fly(std::vector<std::string> sets = {}) {
  LgcRun r;
  r.sc = bench::load_scenario(kDir + "fig5_7_lgc.yaml", sets);
  bench::RunOptions opt;  // in memory, no output directory
  r.summary = bench::run_scenario(r.sc, opt).summary;
  r.values = r.summary["lem_lgc"]["values"];
  return r;
}

const LgcRun& fig57_lgc() {
  static const LgcRun r = fly();
  return r;
}

double val(const json& v, const std::string& k) {
  EXPECT_TRUE(v.contains(k)) << k << " is not on the downlink";
  return v.contains(k) ? v[k].get<double>() : std::nan("");
}
std::array<double, 3> vec(const json& v, const std::string& name, const char* unit) {
  return {val(v, name + ".x_" + unit), val(v, name + ".y_" + unit), val(v, name + ".z_" + unit)};
}

// The program's inputs as it stored them, in lgc/targeting's terms (what `lgc-calc aimpoint`
// takes as r_csm_mci_m, v_csm_mci_mps, r_site_mci_m, t_ref_s, moon_radius_m, mu_m3ps2).
lt::AimpointInputs stored_inputs(const LgcRun& r) {
  lt::AimpointInputs in;
  const auto rc = vec(r.values, "RCSMAIM", "ft"), vc = vec(r.values, "VCSMAIM", "fps"), rs = vec(r.values, "RLSAIM", "ft");
  for (std::size_t i = 0; i < 3; ++i) {
    in.r_csm_mci_m[i] = rc[i] * kFtToM;
    in.v_csm_mci_mps[i] = vc[i] * kFtToM;
    in.r_site_mci_m[i] = rs[i] * kFtToM;
  }
  in.t_ref_s = val(r.values, "TREFAIM_s");
  in.mu_m3ps2 = r.sc.lem.lgc.moon.mu_m3ps2;
  in.moon_radius_m = r.sc.lem.lgc.aimpoint.moon_radius_m;
  return in;
}

struct Reference {
  lt::AimpointResult result;
  lgc::mct_t mct = 0;
};
const Reference& same_words() {
  static const Reference ref = [] {
    Reference x;
    const LgcRun& r = fig57_lgc();
    x.result = lt::run_aimpoint(stored_inputs(r), r.sc.lem.lgc.aimpoint.search, lt::Arithmetic::flight, &x.mct);
    return x;
  }();
  return ref;
}

// One family's words from the downlink (suffix A above 180 deg, B below).
struct Family {
  std::array<double, 3> aim_ft{};
  double t_arr_s, t_inj_s, phi_deg, th0_deg, th0min_deg, th0max_deg, v1_fps, dv2_fps, dvt_fps, hper_ft, tndl_s,
      tldl_s, tlpo_s;
};
Family family(const json& v, const std::string& x) {
  Family f;
  f.aim_ft = vec(v, "RAIM" + x, "ft");
  f.t_arr_s = val(v, "TARR" + x + "_s");
  f.t_inj_s = val(v, "TINJ" + x + "_s");
  f.phi_deg = val(v, "PHI" + x + "_deg");
  f.th0_deg = val(v, "TH0" + x + "_deg");
  f.th0min_deg = val(v, "TH0MIN" + x + "_deg");
  f.th0max_deg = val(v, "TH0MAX" + x + "_deg");
  f.v1_fps = val(v, "V1" + x + "_fps");
  f.dv2_fps = val(v, "DV2" + x + "_fps");
  f.dvt_fps = val(v, "DVT" + x + "_fps");
  f.hper_ft = val(v, "HPER" + x + "_ft");
  f.tndl_s = val(v, "TNDL" + x + "_s");
  f.tldl_s = val(v, "TLDL" + x + "_s");
  f.tlpo_s = val(v, "TLPO" + x + "_s");
  return f;
}

// The CSM's time per degree of theta_0 from the scenario's circular orbit (Kepler's third law).
double seconds_per_deg(const bench::Scenario& sc) {
  const sim::MoonProfile moon = sim::moon_profile(sc.sim.profile);
  const double a = moon.radius_m + sim::units::nm_to_m(sc.sim.csm.orbit.altitude_nm);
  return 2 * std::numbers::pi * std::sqrt(a * a * a / moon.mu_m3ps2) / 360.0;
}

TEST(LgcAimpoint, ProgramCompletesAndReportsBothFamilies) {
  const LgcRun& r = fig57_lgc();
  const json& lgc = r.summary["lem_lgc"];
  EXPECT_EQ(val(r.values, "AIMFLAG"), 1 + 2 + 4 + 8);  // inputs stored, done, above found, below found
  EXPECT_EQ(val(r.values, "AIMSEL"), 1);               // choose: above (R-446's worked example)
  EXPECT_EQ(lgc["alarms"].size(), 0u);
  EXPECT_EQ(lgc["restarts_software"].get<int>() + lgc["restarts_hardware"].get<int>(), 0);
  const double t0 = val(r.values, "TAIMSTRT_s"), t1 = val(r.values, "TAIMDONE_s");
  const double own_s = static_cast<double>(same_words().mct) * lgc::kMctSeconds;
  std::printf("aim point program: AIMSETUP at %.2f s, result released at %.2f s (%.2f s emulated); the search's "
              "own %lld MCT are %.2f s of CPU: %.1f%% of the CPU over the job's life, the rest SERVICER, READACCS, "
              "the timers and stolen cycles; run duty mean %.1f%% max %.1f%% (stolen %.2f%%) over %.0f s\n",
              t0, t1, t1 - t0, static_cast<long long>(same_words().mct), own_s, 100 * own_s / (t1 - t0),
              100 * lgc["duty_mean"].get<double>(), 100 * lgc["duty_max"].get<double>(),
              100 * lgc["stolen_mean"].get<double>(), r.sc.duration_s);
  EXPECT_EQ(t0, 0.0);
  // Not before its own cycles; the run is long enough for it to finish.
  EXPECT_GE(t1 - t0, own_s);
  EXPECT_LT(t1, r.sc.duration_s);
}

// Completion-time release: a run shorter than the search's own cycles sees no result words.
TEST(LgcAimpoint, NoResultBeforeItsCycles) {
  const double own_s = static_cast<double>(same_words().mct) * lgc::kMctSeconds;
  const LgcRun early = fly({"duration_s=" + std::to_string(std::floor(own_s) - 1.0)});
  std::printf("run ending at %.0f s (the search needs %.2f s of CPU): AIMFLAG %.0f\n", early.sc.duration_s, own_s,
              val(early.values, "AIMFLAG"));
  EXPECT_EQ(val(early.values, "AIMFLAG"), 1);  // inputs stored, searching
  EXPECT_EQ(val(early.values, "TARRA_s"), 0.0);
  EXPECT_EQ(val(early.values, "PHIA_deg"), 0.0);
}

// The inputs the program stored are the LGC's pre-launch load: the scenario's CSM at t = 0 and its
// site, each within the roundings on its way (load word, shift to the search's scale; for the
// site also SERVICER's surface rotation at B25).
TEST(LgcAimpoint, InputsAreTheLoad) {
  const LgcRun& r = fig57_lgc();
  const lt::AimpointInputs in = stored_inputs(r);
  const ground::AimpointScenario calc_sc = ground::load_aimpoint_scenario(kDir + "fig5_7.yaml");
  const lt::AimpointInputs exact = ground::prelaunch_load(calc_sc);
  EXPECT_EQ(in.t_ref_s, 0.0);
  const double lsb_r = 0.5, lsb_v = std::ldexp(1.0, -21) * 100;  // B27 m; B7 m/cs in m/s
  for (std::size_t i = 0; i < 3; ++i) {
    const double dr = in.r_csm_mci_m[i] - exact.r_csm_mci_m[i], dv = in.v_csm_mci_mps[i] - exact.v_csm_mci_mps[i];
    const double ds = in.r_site_mci_m[i] - exact.r_site_mci_m[i];
    std::printf("input %c: R_CM %+.3f m (%+.2f LSB), V_CM %+.3e m/s (%+.2f LSB), R_LEM %+.3f m (%+.2f LSB)\n",
                "xyz"[i], dr, dr / lsb_r, dv, dv / lsb_v, ds, ds / lsb_r);
    EXPECT_LE(std::abs(dr), 0.5 * lsb_r + 1e-6);                                  // B27 load word
    EXPECT_LE(std::abs(dv), 0.5 * lsb_v + 0.5 * std::ldexp(1.0, -23) * 100 + 1e-12);  // B5 word, then B7
    EXPECT_LE(std::abs(ds), 0.5 * lsb_r + 0.0625 + 0.03125 + 1e-6);                // B24, B25, then B27
  }
  // The LGC's MUM (B36 m^3/cs^2) holds the configured mu exactly when it is on that grid.
  const double mu_lsb = std::ldexp(1.0, 36 - 28) * 1e4;
  EXPECT_EQ(std::fmod(r.sc.lem.lgc.moon.mu_m3ps2, mu_lsb), 0.0);
  EXPECT_EQ(r.sc.lem.lgc.moon.mu_m3ps2, exact.mu_m3ps2);
  EXPECT_EQ(r.sc.lem.lgc.aimpoint.moon_radius_m, exact.moon_radius_m);
}

// The same fixed-point search on the same words: every downlinked result equals lgc-calc's path to
// half an LSB of its word.
TEST(LgcAimpoint, DownlinkEqualsLgcCalcOnTheSameWords) {
  const LgcRun& r = fig57_lgc();
  const lt::AimpointResult& ref = same_words().result;
  for (const auto& [x, fr] : {std::pair<std::string, const lt::FamilyResult*>{"A", &ref.above}, {"B", &ref.below}}) {
    ASSERT_TRUE(fr->found) << fr->reason;
    const Family d = family(r.values, x);
    double worst_pos = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_NEAR(d.aim_ft[i], fr->aim_point_mci_ft[i], kPosFt) << x << " RAIM " << i;
      worst_pos = std::max(worst_pos, std::abs(d.aim_ft[i] - fr->aim_point_mci_ft[i]));
    }
    std::printf("%s (%s): phi %.4f deg, t_A arrival %.2f s, theta0 %.3f..%.3f deg, V1 %.2f dV2 %.2f dVT %.2f fps, "
                "h_p %.0f ft, t_ndl %.2f t_ldl %.2f t_lpo %.2f s; largest |LGC - lgc-calc| on the aim point %.3g ft\n",
                x.c_str(), fr->family.c_str(), d.phi_deg, d.t_arr_s, d.th0min_deg, d.th0max_deg, d.v1_fps, d.dv2_fps,
                d.dvt_fps, d.hper_ft, d.tndl_s, d.tldl_s, d.tlpo_s, worst_pos);
    EXPECT_NEAR(d.t_arr_s, fr->t_arrival_s, kTimeS);
    EXPECT_NEAR(d.t_inj_s, fr->t_injection_s, kTimeS);
    EXPECT_NEAR(d.phi_deg, fr->aim.phi_deg, kAngleDeg);
    EXPECT_NEAR(d.th0_deg, fr->aim.theta0_deg, kAngleDeg);
    EXPECT_NEAR(d.th0min_deg, fr->theta0_min_deg, kAngleDeg);
    EXPECT_NEAR(d.th0max_deg, fr->theta0_max_deg, kAngleDeg);
    EXPECT_NEAR(d.v1_fps, fr->aim.v1_fps, kVelFps);
    EXPECT_NEAR(d.dv2_fps, fr->aim.dv2_fps, kVelFps);
    EXPECT_NEAR(d.dvt_fps, fr->aim.dvt_fps, kVelFps);
    EXPECT_NEAR(d.hper_ft, fr->aim.perilune_ft, kPeriluneFt);
    EXPECT_NEAR(d.tndl_s, fr->t_ndl_s, kTimeS);
    EXPECT_NEAR(d.tldl_s, fr->t_ldl_s, kTimeS);
    EXPECT_NEAR(d.tlpo_s, fr->t_lpo_s, kTimeS);
  }
}

// lgc-calc's scenario path (`lgc-calc aimpoint` on fig5_7.yaml: the world's exact doubles, scaled
// once) against the LGC (the same world through its load words). One input differs by an LSB of
// the search's scale (V_CM's B5 word shifted to B7 rounds the other way at a tie; InputsAreTheLoad
// prints it), and the flat minimum (Delta V_T changes by hundredths of a fps over a tenth of a
// degree of phi) moves as it does under fixed-point noise: the bounds are FlightMatchesReference's
// in test_aimpoint_fig5_7.cpp.
TEST(LgcAimpoint, NearLgcCalcScenarioPath) {
  const LgcRun& r = fig57_lgc();
  ground::AimpointScenario calc_sc = ground::load_aimpoint_scenario(kDir + "fig5_7.yaml");
  // Same geometry and search settings in both scenario files.
  bench::Scenario sc = r.sc;
  EXPECT_EQ(cfg::dump(calc_sc.aimpoint), cfg::dump(sc.lem.lgc.aimpoint.search));
  EXPECT_EQ(cfg::dump(calc_sc.sim.csm.orbit), cfg::dump(sc.sim.csm.orbit));
  EXPECT_EQ(cfg::dump(calc_sc.sim.lem.site), cfg::dump(sc.sim.lem.site));
  EXPECT_EQ(calc_sc.sim.profile, r.sc.sim.profile);
  EXPECT_EQ(calc_sc.t_ref_s, 0.0);
  lgc::mct_t mct = 0;
  const lt::AimpointResult c = lt::run_aimpoint(ground::prelaunch_load(calc_sc), calc_sc.aimpoint, lt::Arithmetic::flight, &mct);
  for (const auto& [x, fr] : {std::pair<std::string, const lt::FamilyResult*>{"A", &c.above}, {"B", &c.below}}) {
    ASSERT_TRUE(fr->found) << fr->reason;
    const Family d = family(r.values, x);
    double miss2 = 0;
    for (std::size_t i = 0; i < 3; ++i) miss2 += std::pow(d.aim_ft[i] - fr->aim_point_mci_ft[i], 2);
    std::printf("%s: LGC - lgc-calc scenario path: phi %+.4f deg, arrival %+.2f s, aim point %.0f ft apart, dVT %+.4f "
                "fps, t_ndl %+.2f s, t_ldl %+.2f s, window %+.2f s (lgc-calc %lld MCT)\n",
                x.c_str(), d.phi_deg - fr->aim.phi_deg, d.t_arr_s - fr->t_arrival_s, std::sqrt(miss2),
                d.dvt_fps - fr->aim.dvt_fps, d.tndl_s - fr->t_ndl_s, d.tldl_s - fr->t_ldl_s,
                (d.tldl_s - d.tndl_s) - fr->window_s, static_cast<long long>(mct));
    EXPECT_NEAR(d.phi_deg, fr->aim.phi_deg, 1.0);
    EXPECT_NEAR(d.dvt_fps, fr->aim.dvt_fps, 0.1);
    EXPECT_NEAR(d.tldl_s - d.tndl_s, fr->window_s, 3.0);
    // The window's ends, each within that window bound.
    EXPECT_NEAR(d.tndl_s, fr->t_ndl_s, 3.0);
    EXPECT_NEAR(d.tldl_s, fr->t_ldl_s, 3.0);
  }
  // The whole difference is V_CM's rounding: the scenario path's exact inputs with the LGC's V_CM
  // words alone give the LGC's result, word for word.
  lt::AimpointInputs mixed = ground::prelaunch_load(calc_sc);
  mixed.v_csm_mci_mps = stored_inputs(r).v_csm_mci_mps;
  const lt::AimpointResult m = lt::run_aimpoint(mixed, calc_sc.aimpoint, lt::Arithmetic::flight);
  for (const auto& [x, fr] : {std::pair<std::string, const lt::FamilyResult*>{"A", &m.above}, {"B", &m.below}}) {
    const Family d = family(r.values, x);
    EXPECT_NEAR(d.phi_deg, fr->aim.phi_deg, kAngleDeg) << x;
    EXPECT_NEAR(d.t_arr_s, fr->t_arrival_s, kTimeS) << x;
    EXPECT_NEAR(d.tndl_s, fr->t_ndl_s, kTimeS) << x;
    EXPECT_NEAR(d.tldl_s, fr->t_ldl_s, kTimeS) << x;
    EXPECT_NEAR(d.dvt_fps, fr->aim.dvt_fps, kVelFps) << x;
  }
}

// R-446 Sec. 5.4 on Fig. 5.7, with test_aimpoint_fig5_7.cpp's expectations and tolerances (the
// issue's +/-20 s on windows, 4 deg on "near 209 deg", 1 deg on Point 4's theta_0):
// "The central angle corresponding to Point 3 is then fixed (209 degrees)"; Points 4 and 5: "a
// possible launch window of 184 seconds", "Point 4 ... theta_0 of 3.2 deg", Point 5 on perilune.
TEST(LgcAimpoint, NearR446Fig5_7) {
  const LgcRun& r = fig57_lgc();
  const Family a = family(r.values, "A");
  const double window = a.tldl_s - a.tndl_s;
  std::printf("LGC, above 180: Point 3 phi %.2f deg (R-446 209, %+.2f); Points 4-5 window %.1f s (R-446 184, %+.1f); "
              "Point 4 theta0 %.2f deg (R-446 3.2, %+.2f)\n",
              a.phi_deg, a.phi_deg - 209.0, window, window - 184.0, a.th0min_deg, a.th0min_deg - 3.2);
  EXPECT_NEAR(a.phi_deg, 209.0, 4.0);
  EXPECT_NEAR(window, 184.0, 20.0);
  EXPECT_NEAR(a.th0min_deg, 3.2, 1.0);
  // Fig. 5.4: t_ndl and t_ldl are the window limits' injection times less the ascent time, so
  // their difference is the theta_0 range at the CSM's rate (from the scenario's orbit); t_lpo
  // "about 12 minutes after t_ndl" (the configured 720 s).
  EXPECT_NEAR(window, (a.th0max_deg - a.th0min_deg) * seconds_per_deg(r.sc), 0.5);
  EXPECT_NEAR(a.tlpo_s - a.tndl_s, 720.0, 2 * kTimeS);
  // Time of arrival: on the circular CSM orbit, the CSM covers phi - theta_0 between injection and
  // arrival (theta_0 is its lead at injection, phi the aim point's angle from R'_LEM). theta_0 is
  // measured from R'_LEM's projection into the CSM plane and phi from R'_LEM itself, I_0 out of
  // that plane: cos phi = cos I_0 cos phi_projected, a difference of (1 - cos I_0)|cot phi| rad
  // (0.004 deg here). Bound: that plus 0.001 deg.
  for (const auto& x : {std::string("A"), std::string("B")}) {
    const Family f = family(r.values, x);
    const double i0 = r.sc.sim.lem.site.latitude_deg * std::numbers::pi / 180, phi = f.phi_deg * std::numbers::pi / 180;
    const double travel_deg = (f.t_arr_s - f.t_inj_s) / seconds_per_deg(r.sc);
    const double bound_deg = (1 - std::cos(i0)) * std::abs(1 / std::tan(phi)) * 180 / std::numbers::pi + 0.001;
    std::printf("%s: CSM travel injection -> arrival %.4f deg, phi - theta0 %.4f deg (%+.4f, bound %.4f)\n", x.c_str(),
                travel_deg, f.phi_deg - f.th0_deg, travel_deg - (f.phi_deg - f.th0_deg), bound_deg);
    EXPECT_NEAR(travel_deg, f.phi_deg - f.th0_deg, bound_deg) << x;
  }
  // Point 5 lies on the perilune criterion, the aim point is a free minimum: flags of the same
  // search (DownlinkEqualsLgcCalcOnTheSameWords shows it is the LGC's).
  const lt::FamilyResult& same = same_words().result.above;
  EXPECT_EQ(same.limit_high, "perilune");
  EXPECT_FALSE(same.aim_constrained);
  EXPECT_TRUE(same.aim.dv_ok && same.aim.perilune_ok);
}

}  // namespace
