// R-446 Sec. 9.2.3.1, Figs. 9.3 and 9.4 flown in the loop: each row is a bench run of
// scenarios/r446/backup_abort_fig9_{3,4}.yaml with R-446's alpha_co, INCL and t_phi1 set. The LEM
// is injected (no LGC: its back-up G&N flies); the CMC navigates it from its RR's marks
// (cmc_monitor), at t_phi1 - 240 s runs the aim point search on its own words in the flight
// arithmetic (cmc_backup_targeting) and shows the pad; the crew reads it to the LEM (voice_pad);
// the back-up G&N burns Delta V1 along the pad's vector. summary.json `lem_backup_abort`.
//
// Two references:
//   1. R-446's printed cells (ids figN_M.<row>.<cell>.loop, the scheme of test_backup_abort_fig9_3
//      with the suffix .loop): phi_1 and H_P2/H_A2 from the truth, Delta V1, phi_2 and Delta V_T
//      from the CMC's pad; the flown Delta V_T (sensed Delta V1 + the truth's Delta V2 at t_A);
//      the miss at t_A against R-446's "maximum miss distances ... about 3 to 4 nm".
//   2. The double harness (test_backup_abort_fig9_3's computation, written again here: the exact
//      injection coasted by Kepler to t_phi1, abort_aimpoint in double, both families): the loop
//      must give the harness's numbers to within what the CMC's navigation and the flight
//      arithmetic leave (bounds below, measured against the CMC's own sigmas).
//
// Tolerances against R-446 are the harness's (test_backup_abort_fig9_3.cpp's header): Delta V
// +-15 fps, phi_2 +-5 deg, phi_1 +-1 deg, heights +-1.0 nm.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "lgc/targeting/abort_aimpoint.hpp"
#include "sim/backup_gn/backup_gn.hpp"
#include "sim/core/config.hpp"
#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

namespace lt = lgc::targeting;
using V3 = std::array<double, 3>;
using Json = nlohmann::ordered_json;

constexpr double kPi = std::numbers::pi;
constexpr double kFt = 0.3048, kNm = 1852.0;
constexpr double kR = 1741.6e3, kMu = 4.904e12;  // profile r446 (DESIGN.md), typed here
constexpr double kHco = 50000.0 * kFt, kVco = 5500.0 * kFt, kRcsm = kR + 80.0 * kNm;
constexpr double kDvTol = 15.0, kPhi2Tol = 5.0, kPhi1Tol = 1.0, kHTol = 1.0;

V3 add(V3 a, V3 b, double k = 1.0) { return {a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]}; }
V3 mul(V3 a, double k) { return {a[0] * k, a[1] * k, a[2] * k}; }
double dot(V3 a, V3 b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(V3 a) { return std::sqrt(dot(a, a)); }

// One row of Fig. 9.3 / 9.4 as printed.
struct Row {
  const char* fig;
  double theta0_deg;
  int alpha_co_deg, incl_deg;
  double h_p1, h_a1, phi_1, t_phi1, dv1, h_p2, h_a2, phi_2, dvt;
};
constexpr Row kRows[] = {
    {"9_3", 1.4, 0, 0, 8.2, 21, 43, 780, 146, 8.6, 125, 241, 450},
    {"9_3", 1.4, 3, 0, 3.5, 65, 62, 1200, 126, 2.5, 92, 140, 275},
    {"9_3", 1.4, 6, 0, -8.5, 115, 59, 1200, 270, 5.4, 107, 313, 408},
    {"9_3", 1.4, 6, 2, -8.4, 116, 31, 600, 431, 1.5, 81, 52, 563},
    {"9_4", 13.9, 0, 0, 8.2, 21, 75, 1380, 96, 9.7, 80, 159, 189},
    {"9_4", 13.9, 3, 0, -35, 65, 121, 2400, 130, 39.5, 80, 267, 184},
    {"9_4", 13.9, 6, 0, -85, 115, 40, 800, 506, 33.8, 80, 327, 568},
    {"9_4", 13.9, 6, 2, -84, 116, 59, 1200, 286, 15, 109, 311, 578},
};

void PrintTo(const Row& r, std::ostream* os) {
  *os << "Fig. " << r.fig << " alpha_co " << r.alpha_co_deg << " INCL " << r.incl_deg;
}

std::string id(const Row& r, const std::string& q) {
  return std::string("fig") + r.fig + ".aco" + std::to_string(r.alpha_co_deg) + "_incl" + std::to_string(r.incl_deg) +
         "." + q + ".loop";
}

std::vector<std::string> sets_of(const Row& r) {
  return {"sim.lem.injection.flight_path_deg=" + std::to_string(r.alpha_co_deg),
          "sim.lem.injection.out_of_plane_deg=" + std::to_string(r.incl_deg),
          "csm.cmc.backup_targeting.t1_s=" + std::to_string(r.t_phi1)};
}

std::string file_of(const Row& r) {
  return std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/backup_abort_fig" + r.fig + ".yaml";
}

Json fly(const Row& r, std::vector<std::string> extra = {}) {
  std::vector<std::string> sets = sets_of(r);
  sets.insert(sets.end(), extra.begin(), extra.end());
  bench::Scenario sc = bench::load_scenario(file_of(r), sets);
  return bench::run_scenario(sc, bench::RunOptions{}).summary;
}

double num(const Json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_number()) {
    ADD_FAILURE() << "summary lacks " << key << ": " << j.dump();
    return NAN;
  }
  return j[key].get<double>();
}

// ---- the double harness: the injection coasted by Kepler, abort_aimpoint in double ----
void kepler(V3 r0, V3 v0, double dt, V3& r1, V3& v1) {
  const double r0m = norm(r0), a = 1.0 / (2.0 / r0m - dot(v0, v0) / kMu), n = std::sqrt(kMu / (a * a * a));
  const double sig = dot(r0, v0) / std::sqrt(kMu * a), c0 = 1.0 - r0m / a;
  double de = n * dt;
  for (int i = 0; i < 60; ++i) {
    const double f = de + sig * (1.0 - std::cos(de)) - c0 * std::sin(de) - n * dt;
    de -= f / (1.0 + sig * std::sin(de) - c0 * std::cos(de));
  }
  const double f = 1.0 - a / r0m * (1.0 - std::cos(de)), g = dt - (de - std::sin(de)) / n;
  r1 = add(mul(r0, f), v0, g);
  const double r1m = norm(r1);
  const double fd = -std::sqrt(kMu * a) / (r1m * r0m) * std::sin(de), gd = 1.0 - a / r1m * (1.0 - std::cos(de));
  v1 = add(mul(r0, fd), v0, gd);
}

void apsides_nm(V3 r, V3 v, double& hp, double& ha) {
  const double rm = norm(r), v2 = dot(v, v);
  const double a = 1.0 / (2.0 / rm - v2 / kMu);
  const double e = norm(mul(add(mul(r, v2 - kMu / rm), v, -dot(r, v)), 1.0 / kMu));
  hp = (a * (1.0 - e) - kR) / kNm;
  ha = (a * (1.0 + e) - kR) / kNm;
}

struct Harness {
  bool found = false;
  double dv1, dvt, phi2, t_a, h_p2, h_a2;
  V3 dv1_mci_fps;
};

// The LEM at t_phi1 on the exact injection's coast (the truth's gravity is a point mass).
void exact_at_t1(const Row& row, V3& r1, V3& v1) {
  const double al = row.alpha_co_deg * kPi / 180.0, in = row.incl_deg * kPi / 180.0;
  const V3 r0{kR + kHco, 0.0, 0.0};
  const V3 v0{kVco * std::sin(al), kVco * std::cos(al), kVco * std::cos(al) * std::tan(in)};
  kepler(r0, v0, row.t_phi1, r1, v1);
}

// The search at t_phi1 in double from the LEM's (r1, v1) and the CSM's exact orbit.
Harness harness(const Row& row, V3 r1, V3 v1) {
  const double u = row.theta0_deg * kPi / 180.0, vc = std::sqrt(kMu / kRcsm);
  lt::AbortAimInputs ai;
  ai.r_lem_mci_m = r1;
  ai.v_lem_mci_mps = v1;
  ai.t1_s = row.t_phi1;
  ai.r_csm_mci_m = {kRcsm * std::cos(u), kRcsm * std::sin(u), 0.0};
  ai.v_csm_mci_mps = {-vc * std::sin(u), vc * std::cos(u), 0.0};
  ai.t_csm_s = 0.0;
  ai.moon_radius_m = kR;
  ai.mu_m3ps2 = kMu;
  Harness h;
  for (const auto& fam : {std::array<double, 2>{340.0, 185.0}, std::array<double, 2>{10.0, 175.0}}) {
    lt::AbortAimConfig cfg;
    cfg.dv_limit_fps = 630.0;
    cfg.perilune_min_ft = 50000.0;
    cfg.phi_start_deg = fam[0];
    cfg.phi_stop_deg = fam[1];
    const lt::AbortAimResult r = lt::abort_aimpoint(ai, cfg, lt::Arithmetic::reference);
    if (!r.found || (h.found && r.dvt_fps >= h.dvt)) continue;
    h.found = true;
    h.dv1 = r.dv1_fps;
    h.dvt = r.dvt_fps;
    h.phi2 = r.phi2_deg;
    h.t_a = r.t_a_s;
    h.dv1_mci_fps = mul(r.dv1_mci_mps, 1.0 / kFt);
    apsides_nm(r1, r.v1_mci_mps, h.h_p2, h.h_a2);
  }
  return h;
}

class BackupAbortFig9_3Loop : public ::testing::TestWithParam<Row> {};

TEST_P(BackupAbortFig9_3Loop, FirstCorrectionFromTheCsm) {
  const Row& row = GetParam();
  const Json s = fly(row);
  ASSERT_TRUE(s.contains("lem_backup_abort")) << s.dump();
  const Json& j = s["lem_backup_abort"];
  ASSERT_TRUE(j.value("pad_ready", false)) << j.dump();
  ASSERT_TRUE(j.value("dv1_applied", false)) << j.dump();
  ASSERT_TRUE(j.value("arrived", false)) << j.dump();
  EXPECT_EQ(num(j, "pads_refused"), 0.0);
  const double phi1 = num(j, "phi_1_deg"), dv1 = num(j, "cmc_dv1_fps"), hp2 = num(j, "H_P2_nm"), ha2 = num(j, "H_A2_nm");
  const double phi2 = num(j, "cmc_phi_2_deg"), dvt = num(j, "cmc_dvt_fps"), dvt_flown = num(j, "dvt_fps");
  const double miss = num(j, "miss_at_t_a_nm");
  std::printf("Fig. %s aco %d incl %d, t_phi1 %.0f s (loop): phi_1 %.2f (%.0f), Delta V1 %.2f (%.0f), H_P2 %.2f (%.1f), "
              "H_A2 %.2f (%.0f), phi_2 %.2f (%.0f), Delta V_T %.2f (%.0f), flown %.2f; miss at t_A %.3f nm, "
              "closest %.3f nm; CMC trials %.0f, pad shown %.2f s\n",
              row.fig, row.alpha_co_deg, row.incl_deg, row.t_phi1, phi1, row.phi_1, dv1, row.dv1, hp2, row.h_p2, ha2,
              row.h_a2, phi2, row.phi_2, dvt, row.dvt, dvt_flown, miss, num(j, "closest_approach_nm"),
              num(j, "cmc_trials"), num(j, "cmc_pad_shown_s"));
  // 1. R-446.
  r446::check(id(row, "phi_1_deg"), phi1, row.phi_1, kPhi1Tol);
  r446::check(id(row, "dv1_fps"), dv1, row.dv1, kDvTol);
  r446::check(id(row, "h_p2_nm"), hp2, row.h_p2, kHTol);
  r446::check(id(row, "h_a2_nm"), ha2, row.h_a2, kHTol);
  r446::check(id(row, "phi_2_deg"), phi2, row.phi_2, kPhi2Tol);
  r446::check(id(row, "dvt_fps"), dvt, row.dvt, kDvTol);
  r446::check(id(row, "flown_dvt_fps"), dvt_flown, row.dvt, kDvTol);
  // R-446: "The maximum miss distances encountered after application of Delta V1 were found to be
  // about 3 to 4 nm": ours within that (0 +/- 4 nm).
  r446::check(id(row, "miss_at_t_a_nm"), miss, 0.0, 4.0);
  // R-446 9.2.3's constraints, on what was flown.
  EXPECT_LE(dvt, 630.0);
  EXPECT_GE(hp2, 50000.0 * kFt / kNm - 0.05);  // 0.05 nm: the finite burn against the impulse

  // 2. The double harness at the same t_phi1, on the exact injection.
  V3 r1x, v1x;
  exact_at_t1(row, r1x, v1x);
  const Harness h = harness(row, r1x, v1x);
  ASSERT_TRUE(h.found);
  std::printf("  harness: Delta V1 %.2f, phi_2 %.2f, Delta V_T %.2f, t_A %.1f, H_P2 %.2f, H_A2 %.2f; loop - harness: "
              "%+.2f fps, %+.2f deg, %+.2f fps, %+.1f s, %+.3f nm, %+.3f nm\n",
              h.dv1, h.phi2, h.dvt, h.t_a, h.h_p2, h.h_a2, dv1 - h.dv1, phi2 - h.phi2, dvt - h.dvt,
              num(j, "cmc_t_a_s") - h.t_a, hp2 - h.h_p2, ha2 - h.h_a2);
  const auto vec3 = [&](const char* key, double k) {
    const Json& a = j[key];
    return V3{a[0].get<double>() * k, a[1].get<double>() * k, a[2].get<double>() * k};
  };
  const V3 dv_loop = vec3("cmc_dv1_mci_fps", 1.0);
  const V3 r1c = vec3("cmc_r1_mci_ft", kFt), v1c = vec3("cmc_v1_mci_fps", kFt);
  // 2a. The flight arithmetic: the double search on the CMC's own LEM state at t1 (its words, as
  // it predicted them) gives the CMC's pad to what the fixed point leaves (Fig. 8.2's flight minus
  // reference, docs/lgc-abort-targeting.md: a few tenths of fps on Delta V_T). The minimum's
  // place along the flat Delta V_T curve moves more, and Delta V1 with it: measured 0.46 deg of
  // phi_2 and 1.46 fps of Delta V1 (Fig. 9.3 alpha_co 6) for 0.05 fps of Delta V_T. Bounds: Delta
  // V_T 0.5 fps, the Delta V1 vector 2 fps, phi_2 1 deg.
  const Harness hc = harness(row, r1c, v1c);
  ASSERT_TRUE(hc.found);
  EXPECT_LT(norm(add(dv_loop, hc.dv1_mci_fps, -1.0)), 2.0) << "Delta V1 vector, fps";
  EXPECT_NEAR(dvt, hc.dvt, 0.5);
  EXPECT_NEAR(phi2, hc.phi2, 1.0);
  // 2b. The navigation: the CMC's LEM at t1 against the exact coast, within 3 sigma of the
  // filter's own (CMSIGP, CMSIGV at its last marks, grown linearly to t1: the conic's spread).
  const double dr_ft = norm(add(r1c, r1x, -1.0)) / kFt, dv_fps = norm(add(v1c, v1x, -1.0)) / kFt;
  const double lead_s = row.t_phi1 - num(j, "cmc_t_nav_s");
  const double sig_r = num(j, "cmc_sigma_pos_ft") + num(j, "cmc_sigma_vel_fps") * lead_s, sig_v = num(j, "cmc_sigma_vel_fps");
  std::printf("  CMC's LEM at t1 - exact: %.0f ft (3 sigma %.0f), %.2f fps (3 sigma %.2f); the double search on it: "
              "Delta V1 %.2f, phi_2 %.2f, Delta V_T %.2f\n",
              dr_ft, 3.0 * sig_r, dv_fps, 3.0 * sig_v, hc.dv1, hc.phi2, hc.dvt);
  EXPECT_LT(dr_ft, 3.0 * sig_r);
  EXPECT_LT(dv_fps, 3.0 * sig_v);
  // 2c. The burn: the orbit flown after Delta V1 is the exact coast's state plus the pad's impulse,
  // to the finite burn centred on t1 (docs/emergency-launch.md, "Finite burn": 0.01 nm measured
  // at 200 fps; the bound 0.1 nm for bursts up to 506 fps) and the pad's 0.1 fps digits.
  double hp_i, ha_i;
  apsides_nm(r1x, add(v1x, mul(dv_loop, kFt)), hp_i, ha_i);
  EXPECT_NEAR(hp2, hp_i, 0.1);
  EXPECT_NEAR(ha2, ha_i, 0.1);
  // The burn as flown: the sensed Delta V1 is the pad's (to the pad's 0.1 fps digits and the
  // cut-off's frame), along the pad's vector.
  EXPECT_NEAR(num(j, "dv1_sensed_fps"), dv1, 0.2);
  EXPECT_LT(num(j, "dv1_off_pad_deg"), 0.05);
}

INSTANTIATE_TEST_SUITE_P(Rows, BackupAbortFig9_3Loop, ::testing::ValuesIn(kRows), [](const auto& info) {
  const Row& r = info.param;
  return std::string("fig") + r.fig + "_aco" + std::to_string(r.alpha_co_deg) + "_incl" + std::to_string(r.incl_deg);
});

// Same scenario and seed, the same summary to the byte.
TEST(BackupAbortFig9_3LoopRuns, Deterministic) {
  const Json a = fly(kRows[0], {"duration_s=900"});
  const Json b = fly(kRows[0], {"duration_s=900"});
  EXPECT_EQ(a.dump(), b.dump());
}

// A bad pad is refused with its reason, never flown (the back-up G&N's check, R-446 9.2.3's budget).
TEST(BackupAbortFig9_3LoopRuns, PadOverTheBudgetIsRefused) {
  const Json s = fly(kRows[0], {"duration_s=900", "lem.backup_gn.pad.budget_fps=100"});
  const Json& j = s["lem_backup_abort"];
  EXPECT_EQ(num(j, "pads_refused"), 1.0);
  EXPECT_NE(j.value("pad_refused_reason", std::string()).find("over the budget"), std::string::npos) << j.dump();
  EXPECT_FALSE(j.value("dv1_applied", true));
}

TEST(BackupAbortFig9_3LoopRuns, PadReadTooLateIsRefused) {
  const Json s = fly(kRows[0], {"duration_s=1000", "voice_pad.read_s=300"});
  const Json& j = s["lem_backup_abort"];
  EXPECT_EQ(num(j, "pads_refused"), 1.0);
  EXPECT_NE(j.value("pad_refused_reason", std::string()).find("less than 20 s after the pad"), std::string::npos)
      << j.dump();
  EXPECT_FALSE(j.value("dv1_applied", true));
}

TEST(BackupAbortFig9_3LoopRuns, RefusePadReasons) {
  namespace bg = sim::backup_gn;
  const bg::VoicePadBurn cfg;
  lgcb::voice_pad_t p{};
  p.seq = 1;
  p.t_ig_s = 780.0;
  p.t_arrival_s = 3000.0;
  p.dvt_fps = 450.0;
  p.dv_mci_fps[0] = 100.0;
  p.dv_mci_fps[1] = 100.0;
  EXPECT_EQ(bg::refuse_pad(p, 600.0, cfg, 0, false), "");
  lgcb::voice_pad_t q = p;
  q.dv_mci_fps[2] = NAN;
  EXPECT_EQ(bg::refuse_pad(q, 600.0, cfg, 0, false), "a value is not a number");
  EXPECT_NE(bg::refuse_pad(p, 775.0, cfg, 0, false).find("less than"), std::string::npos);   // a time in the past
  EXPECT_NE(bg::refuse_pad(p, 600.0, cfg, 1, false).find("not after pad 1"), std::string::npos);
  EXPECT_EQ(bg::refuse_pad(p, 600.0, cfg, 0, true), "the burn of an earlier pad has started");
  q = p;
  q.dv_mci_fps[0] = 700.0;
  EXPECT_NE(bg::refuse_pad(q, 600.0, cfg, 0, false).find("over the budget of 630.0 fps"), std::string::npos);
  q = p;
  q.t_arrival_s = 700.0;
  EXPECT_EQ(bg::refuse_pad(q, 600.0, cfg, 0, false), "the arrival is not after Delta V1");
  // The burn time on the checklist: 200 fps on the 5,970 lb stage is 10.50 s (docs/emergency-launch.md).
  EXPECT_NEAR(bg::pad_burn_time_s(200.0, cfg), 10.496, 0.002);
}

TEST(BackupAbortFig9_3LoopRuns, BadConfigurationNamesTheKey) {
  const auto refused = [](std::vector<std::string> sets, const std::string& key) {
    try {
      bench::load_scenario(file_of(kRows[0]), sets);
      ADD_FAILURE() << "accepted: " << sets[0];
    } catch (const cfg::Error& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  refused({"csm.cmc.backup_targeting.lead_s=900"}, "csm.cmc.backup_targeting.lead_s");
  refused({"csm.cmc.programs=[cmc_monitor]"}, "cmc_backup_targeting");
  refused({"csm.cmc.programs=[cmc_backup_targeting]"}, "cmc_monitor");
  refused({"lem.backup_gn.pad.budget_fps=-1"}, "lem.backup_gn.pad.budget_fps");
  refused({"sim.lem.injection.out_of_plane_deg=60"}, "sim.lem.injection.out_of_plane_deg");
  refused({"csm.cmc.backup_targeting.t1_s=9500"}, "csm.cmc.backup_targeting.t1_s: the pad");
}

}  // namespace
