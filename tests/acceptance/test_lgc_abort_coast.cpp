// R-446 Fig. 8.2 flown in the LGC: an abort at point B of the Hohmann descent's coast, phi_1 from
// the DOI (point A), by P70 with R-446 8.2's aim point search on the LGC's own words
// (abort_program.hpp, lem.lgc.abort.coast_search; the search is lgc/targeting/abort_aimpoint.hpp's,
// run as a background Executive job below SERVICER) and the E guidance's short burn. Scenarios
// scenarios/r446/abort_coast_hohmann_<phi_1>.yaml (tools/proto/abort_coast_scenarios.py): the
// crew presses ABORT 90 s (the search's lead) before B, so that the planned injection is at B.
//
// Truths:
//   - R-446 Fig. 8.2's columns, with the tolerances of the library's own Fig. 8.2 test
//     (test_abort_fig8_2: phi_2 5 deg, Delta V 15 fps, h_per 2 nm): phi_2 and h_per of the flown
//     trajectory (the truth: the LEM at B to the CSM at t_A, the conic after the cutoff), Delta V1
//     of the flown burn (the truth's velocity change against the coast it left), Delta V2 as the
//     LGC planned it (DV2ABT: the flown coast misses the CSM by miles before P20's corrections, so
//     its relative speed at t_A is not Fig. 8.2's impulsive Delta V2);
//   - a second method: the same search in double (the reference instance) from the truth's states
//     at B, outside the LGC. The LGC's plan comes from its navigated state, 90 s earlier, in fixed
//     point: Delta V_T within 0.5 fps (the search's flight-reference 0.1 fps of
//     docs/lgc-abort-targeting.md plus the navigation error: 30-310 ft, 0.02-0.3 fps at these
//     injections), t_A within 60 s (the library's bound: Delta V_T is flat in t_A).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lgc/targeting/abort_aimpoint.hpp"
#include "sim/core/units.hpp"
#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

namespace lt = lgc::targeting;
using sim::units::kFtToM;
using sim::units::kNmToM;

struct Row {
  const char* id;
  const char* file_tag;
  double phi1_deg, phi2_deg, dv1_fps, dv2_fps, h_per_nm;  // R-446 Fig. 8.2
};
constexpr Row kRows[] = {
    {"row1", "28_9", 28.9, 292, 124, 22, 74.1},   {"row2", "58_4", 58.4, 295, 145, 94, 58.8},
    {"row3", "88_9", 88.9, 298, 119, 207, 37.1},  {"row4", "120_5", 120.5, 287, 104, 293, 21.1},
    {"row5", "153_3", 153.3, 275, 96, 354, 11.1}, {"row6", "175_5", 175.5, 265, 98, 377, 8.3},
};

nlohmann::ordered_json fly(const std::string& file, std::vector<std::string> sets = {}) {
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file, sets);
  return bench::run_scenario(sc, bench::RunOptions{}).summary;
}

std::array<double, 3> vec3(const nlohmann::ordered_json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }

std::string id(const Row& row, const char* quantity) { return std::string("fig8_2.lgc.") + row.id + "." + quantity; }

class LgcAbortCoast : public ::testing::TestWithParam<Row> {};

TEST_P(LgcAbortCoast, Fig8_2RowFlownByP70) {
  const Row& row = GetParam();
  const nlohmann::ordered_json s = fly(std::string("abort_coast_hohmann_") + row.file_tag + ".yaml");
  const auto& a = s["lem_abort"];
  ASSERT_TRUE(a["aborted"].get<bool>());
  EXPECT_EQ(a["major_mode"].get<int>(), 70);
  ASSERT_TRUE(a.contains("coast_search")) << "no search on the downlink";
  const auto& cs = a["coast_search"];
  ASSERT_EQ(cs["state"].get<std::string>(), "found");
  ASSERT_TRUE(a["cut_off"].get<bool>());
  EXPECT_EQ(s["lem_lgc"]["alarms"].size(), 0u);
  // The burn starts at t1 (B) or later: the search must finish within its lead.
  EXPECT_LT(cs["found_after_abort_s"].get<double>(), 90.0);

  const double phi2 = a["phi_from_t1_deg"].get<double>();
  const double dv1 = a["delta_v1_fps"].get<double>();
  const double dv2_plan = cs["delta_v2_fps"].get<double>();
  const double h_per_nm = a["perilune_altitude_ft"].get<double>() * kFtToM / kNmToM;
  std::printf("phi1 %5.1f: search %.0f s, phi2 %.2f (R-446 %.0f), dV1 flown %.2f / planned %.2f (%.0f), dV2 planned %.2f "
              "(%.0f), h_per %.2f nm (%.1f); miss at t_A before P20 %.0f ft\n",
              row.phi1_deg, cs["found_after_abort_s"].get<double>(), phi2, row.phi2_deg, dv1, cs["delta_v1_fps"].get<double>(),
              row.dv1_fps, dv2_plan, row.dv2_fps, h_per_nm, row.h_per_nm, a["miss_at_arrival_ft"].get<double>());
  EXPECT_GE(a["perilune_altitude_ft"].get<double>(), 30000.0);  // Fig. 8.2's restriction
  r446::check(id(row, "phi2"), phi2, row.phi2_deg, 5.0);
  r446::check(id(row, "dv1"), dv1, row.dv1_fps, 15.0);
  r446::check(id(row, "dv2"), dv2_plan, row.dv2_fps, 15.0);
  r446::check(id(row, "h_per"), h_per_nm, row.h_per_nm, 2.0);

  // Second method: the reference search from the truth at B.
  lt::AbortAimInputs in;
  in.r_lem_mci_m = vec3(cs["lem_at_t1"]["r_mci_m"]);
  in.v_lem_mci_mps = vec3(cs["lem_at_t1"]["v_mci_mps"]);
  in.t1_s = cs["lem_at_t1"]["t_s"].get<double>();
  in.r_csm_mci_m = vec3(cs["csm_at_t1"]["r_mci_m"]);
  in.v_csm_mci_mps = vec3(cs["csm_at_t1"]["v_mci_mps"]);
  in.t_csm_s = cs["csm_at_t1"]["t_s"].get<double>();
  in.moon_radius_m = 1741.6e3;
  in.mu_m3ps2 = 4.904e12;
  lt::AbortAimConfig cfg;
  cfg.phi_step_deg = 5.0;  // the scenario's (lem.lgc.abort.coast_search.aim's default)
  const lt::AbortAimResult ref = lt::abort_aimpoint(in, cfg, lt::Arithmetic::reference);
  ASSERT_TRUE(ref.found) << ref.status;
  const double dvt_lgc = cs["delta_v1_fps"].get<double>() + dv2_plan;
  const double t_a_lgc = a["t_arrival_s"].get<double>() - cs["t_injection_s"].get<double>();
  std::printf("  reference search from the truth at B: dVT %.2f (LGC %.2f), t_A %.1f s (LGC %.1f s), phi2 %.2f\n", ref.dvt_fps,
              dvt_lgc, ref.t_a_s, t_a_lgc, ref.phi2_deg);
  EXPECT_NEAR(dvt_lgc, ref.dvt_fps, 0.5);
  EXPECT_NEAR(t_a_lgc, ref.t_a_s, 60.0);
}

// A GOJAM while the search runs drops its job (a step's effects are released at its end, and a
// restart drops every pending step); the restart group (4, phase 3) sees an abort not yet targeted
// and starts the search again, on the same t1. The plan then comes from a later SERVICER state:
// Delta V_T within 0.1 fps of the uninterrupted run's (the library's flight-reference bound).
TEST(LgcAbortCoastRestart, GojamDuringTheSearchSearchesAgain) {
  const char* file = "abort_coast_hohmann_120_5.yaml";
  const nlohmann::ordered_json clean = fly(file);
  // ABORT at 2,340.8 s; the search runs for about 42 s from the next 0.5 s sample.
  const nlohmann::ordered_json s = fly(file, {"lem.lgc.gojam_at_s=[2361.0]"});
  EXPECT_EQ(s["lem_lgc"]["restarts_hardware"].get<int>(), 1);
  const auto& a = s["lem_abort"];
  const auto& c = clean["lem_abort"];
  ASSERT_EQ(a["coast_search"]["state"].get<std::string>(), "found");
  ASSERT_TRUE(a["cut_off"].get<bool>());
  std::printf("search found %.0f s after the abort (uninterrupted %.0f s); dVT %.3f (%.3f) fps\n",
              a["coast_search"]["found_after_abort_s"].get<double>(), c["coast_search"]["found_after_abort_s"].get<double>(),
              a["coast_search"]["delta_v1_fps"].get<double>() + a["coast_search"]["delta_v2_fps"].get<double>(),
              c["coast_search"]["delta_v1_fps"].get<double>() + c["coast_search"]["delta_v2_fps"].get<double>());
  EXPECT_GT(a["coast_search"]["found_after_abort_s"].get<double>(), c["coast_search"]["found_after_abort_s"].get<double>());
  EXPECT_EQ(a["coast_search"]["t_injection_s"].get<double>(), c["coast_search"]["t_injection_s"].get<double>());
  EXPECT_NEAR(a["coast_search"]["delta_v1_fps"].get<double>() + a["coast_search"]["delta_v2_fps"].get<double>(),
              c["coast_search"]["delta_v1_fps"].get<double>() + c["coast_search"]["delta_v2_fps"].get<double>(), 0.1);
  EXPECT_NEAR(a["delta_v1_fps"].get<double>(), c["delta_v1_fps"].get<double>(), 1.0);
}

// With the search off (or no aim point found, or no CSM state) a coast abort makes no burn: the
// descent orbit is the parking orbit (perilune 50,000 ft, above R-446's 30,000 ft), P63 is ended.
TEST(LgcAbortCoastRestart, SearchOffStaysOnTheDescentOrbit) {
  const nlohmann::ordered_json s =
      fly("abort_coast_hohmann_120_5.yaml", {"lem.lgc.abort.coast_search.enabled=false", "duration_s=3600.0"});
  const auto& a = s["lem_abort"];
  EXPECT_FALSE(a.contains("coast_search"));
  EXPECT_FALSE(a["cut_off"].get<bool>());
  // Past the landing's TIG (3,516 s) no engine lit: the lowest altitude is the descent's perilune.
  const double h_min_ft = a["h_abort_ft"].get<double>() - a["altitude_loss_ft"].get<double>();
  EXPECT_NEAR(h_min_ft, 50000.0, 1000.0);
}

// The search's keys are checked at load, naming the key.
TEST(LgcAbortCoastRestart, BadSearchKeysAreRefusedByName) {
  const std::string file = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/abort_coast_hohmann_120_5.yaml";
  for (const char* bad : {"lem.lgc.abort.coast_search.lead_s=5.0", "lem.lgc.abort.coast_search.priority=25",
                          "lem.lgc.abort.coast_search.aim.phi_step_deg=0.0", "lem.lgc.abort.coast_burn_s=0.1"}) {
    const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
    try {
      bench::load_scenario(file, {bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Fig8_2, LgcAbortCoast, ::testing::ValuesIn(kRows),
                         [](const ::testing::TestParamInfo<Row>& i) { return std::string(i.param.id); });

}  // namespace
