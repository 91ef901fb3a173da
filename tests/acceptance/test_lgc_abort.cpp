// R-446 Figs. 8.4, 8.5 and 8.12 flown on the bench: aborts from the Hohmann (and equal-period) landing (landing_hohmann.yaml,
// P63 in the LGC) by P70/P71 (lgc/programs/abort_program.cpp) with R-446 8.3.2's precomputed aim
// point (the pad's time-of-arrival polynomial, tools/proto/abort_polynomial.py), the crew's
// pushbuttons through channel 30 (scenarios/r446/abort_hohmann_*.yaml). Truth: R-446's tables,
// summary.json lem_abort from the truth. Tolerances, fixed by what the tables resolve and by
// R-446's own spread: theta_f +/-1 deg (R-446 8.3.2: the phasing "does not vary over one degree"
// between its staged and unstaged cases), theta_T +/-2 deg, t_T +/-30 s, Delta h +/-1,000 ft (the
// altitude loss depends on the reorientation R-446 does not tabulate; a tenth of the landing's
// altitude change over 150 s).
//
// Not here: Fig. 8.3 (the aim point search in flight).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lgc/programs/abort_program.hpp"
#include "sim/core/units.hpp"
#include "tests/acceptance/r446_registry.hpp"
#include "tools/ground/scenario_load.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

nlohmann::ordered_json fly(const std::string& file, std::vector<std::string> sets = {}) {
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file, sets);
  bench::RunOptions opt;
  return bench::run_scenario(sc, opt).summary;
}

struct Row {
  const char* file;
  const char* id;
  double dh_ft, theta_t_deg, t_t_s, theta_f_deg;
  double t_stage_s;  // R-446's staging time; < 0: staged at the abort, or never (ends_on_ascent)
  bool ends_on_ascent = true;  // false: the descent engine flies the whole abort (R-446's "-")
};

void judge(const Row& r, double burnout_ft = 50000.0) {
  const nlohmann::ordered_json s = fly(r.file);
  const auto& a = s["lem_abort"];
  ASSERT_TRUE(a["aborted"].get<bool>()) << r.file;
  ASSERT_TRUE(a["cut_off"].get<bool>()) << r.file << ": no injection";
  EXPECT_EQ(a["major_mode"].get<int>(), r.ends_on_ascent ? 71 : 70) << r.file << ": the engine the abort ends on";
  std::printf("%s: t_T %.1f s, dh %.0f ft, theta_T %.2f, theta_f %.2f deg, V_co %.1f fps, perilune %.0f ft\n", r.file,
              a["injection_s"].get<double>(), a["altitude_loss_ft"].get<double>(), a["theta_t_deg"].get<double>(),
              a["theta_f_deg"].get<double>(), a["v_co_fps"].get<double>(), a["perilune_altitude_ft"].get<double>());
  const std::string id = r.id;
  r446::check(id + ".dh_ft", a["altitude_loss_ft"], r.dh_ft, 1000.0);
  r446::check(id + ".theta_t_deg", a["theta_t_deg"], r.theta_t_deg, 2.0);
  r446::check(id + ".t_t_s", a["injection_s"], r.t_t_s, 30.0);
  r446::check(id + ".theta_f_deg", a["theta_f_deg"], r.theta_f_deg, 1.0);
  if (r.t_stage_s > 0) r446::check(id + ".t_stage_s", a["staging_s"], r.t_stage_s, 30.0);
  // The burnout at R-446's 50,000 ft (8.3.1; 60,000 ft from the equal-period landing, 8.4.1),
  // above the 30,000 ft minimum perilune.
  EXPECT_NEAR(a["injection_altitude_ft"].get<double>(), burnout_ft, 500.0) << r.file;
  EXPECT_GT(a["perilune_altitude_ft"].get<double>(), 30000.0) << r.file;
}

// R-446 Fig. 8.4 (LEM staged at the abort): cases 2-5.
TEST(LgcAbort, Fig8_4StagedAborts) {
  judge({"abort_hohmann_0.yaml", "fig8_4.case1", 0, 0.6, 11, -9.5, -1});
  judge({"abort_hohmann_150.yaml", "fig8_4.case2", 850, 15.1, 304, -9.64, -1});
  judge({"abort_hohmann_300.yaml", "fig8_4.case3", 4000, 21.7, 585, -2.43, -1});
  judge({"abort_hohmann_459.yaml", "fig8_4.case4", 0, 22.2, 810, 8.04, -1});
  judge({"abort_hohmann_519.yaml", "fig8_4.case5", 0, 22.1, 870, 10.76, -1});
}

// R-446 Fig. 8.5: the starred 354 s case (staged at the abort) and the descent stage used to its
// capacity (staged at 11,000 lb).
TEST(LgcAbort, Fig8_5StagingEffects) {
  judge({"abort_hohmann_354.yaml", "fig8_5.t354_staged", 3100, 22.4, 678, 1.3, -1});
  judge({"abort_hohmann_150_unstaged.yaml", "fig8_5.t150", 770, 14.6, 292, -9.71, -1, false});
  judge({"abort_hohmann_250_unstaged.yaml", "fig8_5.t250", 2100, 18.8, 444, -6.57, -1, false});
  judge({"abort_hohmann_354_unstaged.yaml", "fig8_5.t354", 1300, 21.1, 600, -1.17, 548});
  judge({"abort_hohmann_459_unstaged.yaml", "fig8_5.t459", 0, 22.9, 762, 4.9, 603});
}

// R-446 Fig. 8.12 (the equal-period landing, staged at the abort; burnout at 60,000 ft, 8.4.1):
// cases 2-5. Case 1 (at perilune, t_T 0) is the equal-period orbit's own abort: no burn.
TEST(LgcAbort, Fig8_12EqualPeriodAborts) {
  judge({"abort_equal_period_150.yaml", "fig8_12.case2", 1015, 14.2, 306, -7.0, -1}, 60000.0);
  judge({"abort_equal_period_300.yaml", "fig8_12.case3", 4207, 20.2, 596, 1.1, -1}, 60000.0);
  judge({"abort_equal_period_447.yaml", "fig8_12.case4", 0, 20.0, 800, 10.9, -1}, 60000.0);
  judge({"abort_equal_period_507.yaml", "fig8_12.case5", 0, 20.0, 860, 13.9, -1}, 60000.0);
}

// R-446 Fig. 8.6 (the precomputed aim point's trajectories, staged and not): t_A (the polynomial's
// output, from TIG), phi_T, phi, t (the free fall), V1, Delta V2 and the perilune. R-446's columns
// (8.3.2's text and the table's own arithmetic): phi_T, the same in both rows of a pair (ditto
// marks), is "the central angle of the powered and free fall trajectory", from the abort point to
// the aim point (our `phi_deg`); phi is the free fall's central angle, injection to the aim point
// (our `phi_free_fall_deg`): its delta-phi column, "the free fall trajectory central angle ...
// compared", is the unstaged row's phi less the staged row's (0.5, 1.9, 1.2, -0.7), positive "in
// all cases except that of the hover condition", as its delta-t is the same difference of t
// (12, 50, 48; 82 against 78 at 354 s). Tolerances: V1 and Delta V2 +-15 fps, phi and phi_T +-5
// deg, the perilune +-1 nm (issue 15's for Figs. 8.2/8.3); t_A and t +-60 s (chosen as about the
// cubic's worst residual, 50 s, when it ended at 440 s; kept now that it reaches the hover with 100
// s; R-446 does not say how well its polynomial fitted). The polynomial is carried to the hover
// (460 s; tools/proto/abort_polynomial.py, docs/lgc-abort.md), so the 459 s aborts fly to an aim
// point too.
struct Fig86 {
  const char* file;
  const char* id;
  double t_a_s, phi_t_deg, phi_deg, t_ff_s, v1_fps, dv2_fps, h_per_ft;
};

void judge86(const Fig86& r) {
  const nlohmann::ordered_json s = fly(r.file);
  const auto& a = s["lem_abort"];
  ASSERT_TRUE(a["cut_off"].get<bool>()) << r.file;
  const std::string id = r.id;
  r446::check(id + ".v1_fps", a["v_co_fps"], r.v1_fps, 15.0);
  r446::check(id + ".h_per_nm", a["perilune_altitude_ft"].get<double>() * sim::units::kFtToM / sim::units::kNmToM,
              r.h_per_ft * sim::units::kFtToM / sim::units::kNmToM, 1.0);
  ASSERT_TRUE(a.contains("t_arrival_s")) << r.file;
  r446::check(id + ".t_a_s", a["t_arrival_s"], r.t_a_s, 60.0);
  r446::check(id + ".phi_t_deg", a["phi_deg"], r.phi_t_deg, 5.0);           // abort point to the aim point
  r446::check(id + ".phi_deg", a["phi_free_fall_deg"], r.phi_deg, 5.0);     // injection to the aim point
  r446::check(id + ".t_ff_s", a["free_fall_s"], r.t_ff_s, 60.0);
  r446::check(id + ".dv2_fps", a["delta_v2_fps"], r.dv2_fps, 15.0);
}

TEST(LgcAbort, Fig8_6PrecomputedAimPointTrajectories) {
  judge86({"abort_hohmann_150.yaml", "fig8_6.t150_staged", 5917, 272, 265, 5613, 5676, 384, 49650});
  judge86({"abort_hohmann_150_unstaged.yaml", "fig8_6.t150", 5917, 272, 265.5, 5625, 5677, 384, 49750});
  judge86({"abort_hohmann_250_unstaged.yaml", "fig8_6.t250", 5906, 268, 260.4, 5462, 5663, 355, 49600});
  judge86({"abort_hohmann_354.yaml", "fig8_6.t354_staged", 5480, 246, 236.8, 4802, 5618, 246, 48670});
  // R-446 prints phi "2380" for this row: 238.0 (between the staged 236.8 and the delta phi 1.2).
  judge86({"abort_hohmann_354_unstaged.yaml", "fig8_6.t354", 5480, 246, 238.0, 4880, 5628, 275, 45350});
  judge86({"abort_hohmann_459.yaml", "fig8_6.t459_staged", 4897, 215, 206.9, 4088, 5589, 145, 48920});
  judge86({"abort_hohmann_459_unstaged.yaml", "fig8_6.t459", 4897, 215, 206.2, 4136, 5596, 187, 36650});
}

// An abort after touchdown is refused with the program alarm: that is a launch (P12).
TEST(LgcAbort, AbortAfterTouchdownIsRefused) {
  const std::vector<std::string> with_abort = {"lem.lgc.programs=[servicer, p63, abort]"};
  nlohmann::ordered_json s = fly("landing_hohmann.yaml", with_abort);
  ASSERT_TRUE(s.contains("lem_touchdown"));
  const double t_td = s["lem_touchdown"]["t_s"].get<double>();
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/landing_hohmann.yaml", with_abort);
  sc.crew.push_back({bench::CrewButton::abort, bench::CrewCue::time, t_td + 5.0});
  sc.duration_s = t_td + 10.0;
  const nlohmann::ordered_json s2 = bench::run_scenario(sc, bench::RunOptions{}).summary;
  bool alarmed = false;
  for (const auto& al : s2["lem_lgc"]["alarms"]) alarmed = alarmed || al["code"] == lgc::programs::abort_alarm::kLanded;
  EXPECT_TRUE(alarmed) << "no alarm " << lgc::programs::abort_alarm::kLanded;
  EXPECT_EQ(s2["lem_abort"]["major_mode"].get<int>(), 0) << "the abort was flown from the surface";
}

// P70 on a LEM loaded as its ascent stage alone: refused, alarm 1631.
TEST(LgcAbort, AbortWithNoDescentStageIsRefused) {
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/abort_hohmann_150_unstaged.yaml",
                                            {"lem.lgc.bus.ascent_stage=true", "lem.lgc.bus.auto_throttle=false",
                                             "lem.lgc.programs=[servicer, abort]", "duration_s=200"});
  const nlohmann::ordered_json s = bench::run_scenario(sc, bench::RunOptions{}).summary;
  bool alarmed = false;
  for (const auto& al : s["lem_lgc"]["alarms"]) alarmed = alarmed || al["code"] == lgc::programs::abort_alarm::kNoDescentStage;
  EXPECT_TRUE(alarmed);
}

// No CSM state loaded: alarm 1632, and the abort still injects, into a parking orbit at the
// burnout altitude (R-446 8.3.2's fallback).
TEST(LgcAbort, AbortWithNoCsmStateFliesToAParkingOrbit) {
  // The ground's load as always, then the CSM's state taken out of it.
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/abort_hohmann_150.yaml", {});
  ground::apply_scenario_load(sc.lem.lgc, sc.sim, sc.lem.imu.initial_q_sm_to_mci);
  sc.lem.lgc.load.from_scenario = false;
  sc.lem.lgc.load.csm = {};
  const nlohmann::ordered_json s = bench::run_scenario(sc, bench::RunOptions{}).summary;
  bool alarmed = false;
  for (const auto& al : s["lem_lgc"]["alarms"]) alarmed = alarmed || al["code"] == lgc::programs::abort_alarm::kNoCsmState;
  EXPECT_TRUE(alarmed);
  ASSERT_TRUE(s["lem_abort"]["cut_off"].get<bool>());
  EXPECT_NEAR(s["lem_abort"]["injection_altitude_ft"].get<double>(), 50000.0, 500.0);
  EXPECT_GT(s["lem_abort"]["perilune_altitude_ft"].get<double>(), 30000.0);
}

// A GOJAM during the abort burn: the restart group re-lights the engine and the abort injects.
TEST(LgcAbort, RestartDuringTheAbortBurnStillInjects) {
  const nlohmann::ordered_json s = fly("abort_hohmann_150.yaml", {"lem.lgc.gojam_at_s=[230.0, 300.0]"});
  EXPECT_EQ(s["lem_lgc"]["restarts_hardware"].get<int>(), 2);
  const auto& a = s["lem_abort"];
  ASSERT_TRUE(a["cut_off"].get<bool>());
  EXPECT_NEAR(a["injection_altitude_ft"].get<double>(), 50000.0, 500.0);
  EXPECT_GT(a["perilune_altitude_ft"].get<double>(), 30000.0);
}

}  // namespace
