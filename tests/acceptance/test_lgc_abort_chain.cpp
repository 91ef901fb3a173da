// R-446 8.5: after the abort's injection P20 takes over, the midcourse corrections and the
// terminal phase to 500 ft. Flown whole on the bench (every unit in the loop, the LGC on its
// words): scenarios/r446/abort_chain_hohmann_300.yaml from separation (DOI, coast, P63, abort at
// 300 s staged, P71, P20), abort_chain_hohmann_459.yaml (D-8, the hover abort) and
// abort_chain_equal_period_150.yaml (Fig. 8.17's D-2 setting: the
// equal-period landing, abort at 150 s). Truths: R-446 7.6's terminal schedule (the closing speed
// at 500 ft on the -5 fps line), R-446 8.5's "less than 500 feet" final miss after the midcourse
// corrections (the coasting LEM's closest approach once P20's last correction is made), the
// abort's own injection criteria (8.3.1: burnout at 50,000 / 60,000 ft, perilune above 30,000 ft).
// Also the abort in the double instance against the flight one (the same program source).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

nlohmann::ordered_json fly(const std::string& file, std::vector<std::string> sets = {}) {
  bench::Scenario sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/" + file, sets);
  return bench::run_scenario(sc, bench::RunOptions{}).summary;
}

void print_rendezvous(const char* name, const nlohmann::ordered_json& s) {
  const auto& a = s["lem_abort"];
  const auto& r = s["lem_rendezvous"];
  const auto& t = r["terminal"];
  std::printf("%s: injection %.1f s, theta_f %.2f deg, free-fall phi %.1f deg, Delta V2 %.0f fps, miss at t_A %.0f ft\n",
              name, a["injection_s"].get<double>(), a["theta_f_deg"].get<double>(), a["phi_free_fall_deg"].get<double>(),
              a["delta_v2_fps"].get<double>(), a["miss_at_arrival_ft"].get<double>());
  std::printf("  P20: %d marks, %zu corrections, %.2f fps; 5 nm at %.1f fps; terminal %.1f fps; closest %.0f ft\n",
              r["marks_taken"].get<int>(), r["corrections"].size(), r["midcourse_total_dv_fps"].get<double>(),
              t["truth_range_rate_at_5nm_fps"].get<double>(), t["total_dv_fps"].get<double>(),
              t["truth_closest_ft"].get<double>());
}

// Separation to 500 ft with an abort at 300 s of the landing.
TEST(LgcAbortChain, Hohmann300FromSeparationTo500Ft) {
  const nlohmann::ordered_json s = fly("abort_chain_hohmann_300.yaml");
  const auto& a = s["lem_abort"];
  ASSERT_TRUE(a["cut_off"].get<bool>());
  EXPECT_EQ(a["major_mode"].get<int>(), 71);
  EXPECT_NEAR(a["injection_altitude_ft"].get<double>(), 50000.0, 500.0);
  EXPECT_GT(a["perilune_altitude_ft"].get<double>(), 30000.0);
  ASSERT_TRUE(s.contains("lem_rendezvous"));
  print_rendezvous("abort_chain_hohmann_300", s);
  const auto& r = s["lem_rendezvous"];
  EXPECT_GT(r["marks_taken"].get<int>(), 20) << "P20 did not navigate after the abort";
  EXPECT_GE(r["corrections"].size(), 1u);
  const auto& t = r["terminal"];
  ASSERT_TRUE(t["ended"].get<bool>()) << "the terminal phase never reached 500 ft";
  // R-446 7.6's schedule ends on the -5 fps line at 500 ft (+-1 fps, as test_lgc_chain_dock).
  r446::check("abort_chain_hohmann_300.rdot_500ft_fps", t["truth_range_rate_at_500ft_fps"], -5.0, 1.0);
  EXPECT_NEAR(t["truth_range_at_end_ft"].get<double>(), 500.0, 100.0);
  EXPECT_EQ(s["lem_lgc"]["alarms"].size(), 0u);
}

// R-446 8.5's abort D-8 (Fig. 8.18; Fig. 7.40 item 4), from separation: the abort staged at the
// hover, 459 s into the landing (Fig. 8.4 case 4), P71 on the precomputed aim point (the polynomial
// carried to the hover), P20's corrections and the terminal phase to 500 ft on R-446 7.6's
// schedule. R-446 8.5: a "relatively low closing velocity ... could be handled by the LEM-RCS
// system": every terminal thrust period is the RCS's.
TEST(LgcAbortChain, D8HoverAbortFromSeparationTo500Ft) {
  const nlohmann::ordered_json s = fly("abort_chain_hohmann_459.yaml", {"log.enabled=false"});
  const auto& a = s["lem_abort"];
  ASSERT_TRUE(a["cut_off"].get<bool>());
  EXPECT_EQ(a["major_mode"].get<int>(), 71);
  ASSERT_TRUE(a.contains("t_arrival_s")) << "the hover abort flew to the parking orbit: no aim point";
  EXPECT_NEAR(a["injection_altitude_ft"].get<double>(), 50000.0, 500.0);
  EXPECT_GT(a["perilune_altitude_ft"].get<double>(), 30000.0);
  print_rendezvous("abort_chain_hohmann_459", s);
  const auto& r = s["lem_rendezvous"];
  EXPECT_GE(r["corrections"].size(), 1u);
  const auto& t = r["terminal"];
  ASSERT_TRUE(t["ended"].get<bool>()) << "the terminal phase never reached 500 ft";
  for (const auto& p : t["thrust_periods"]) EXPECT_NE(p[2].get<std::string>(), "ascent") << "braked by the ascent engine";
  r446::check("abort_chain_hohmann_459.rdot_500ft_fps", t["truth_range_rate_at_500ft_fps"], -5.0, 1.0);
  EXPECT_NEAR(t["truth_range_at_end_ft"].get<double>(), 500.0, 100.0);
  EXPECT_LT(t["truth_t_500ft_s"].get<double>(), t["truth_t_closest_s"].get<double>()) << "passed the CSM before 500 ft";
  EXPECT_EQ(s["lem_lgc"]["alarms"].size(), 0u);
}

// R-446 8.2 end to end: the DOI, an abort in the coast at Fig. 8.2's phi_1 = 120.5 deg staged
// (P71), the LGC's own aim point search, the burn, P20's corrections and the terminal phase to
// 500 ft on R-446 7.6's schedule.
TEST(LgcAbortChain, HohmannCoastAbortSearchedThenTo500Ft) {
  const nlohmann::ordered_json s = fly("abort_chain_hohmann_coast.yaml");
  const auto& a = s["lem_abort"];
  ASSERT_TRUE(a["cut_off"].get<bool>());
  EXPECT_EQ(a["major_mode"].get<int>(), 71);
  ASSERT_EQ(a["coast_search"]["state"].get<std::string>(), "found");
  EXPECT_GT(a["perilune_altitude_ft"].get<double>(), 30000.0);
  print_rendezvous("abort_chain_hohmann_coast", s);
  const auto& r = s["lem_rendezvous"];
  EXPECT_GT(r["marks_taken"].get<int>(), 20) << "P20 did not navigate after the abort";
  EXPECT_GE(r["corrections"].size(), 1u);
  const auto& t = r["terminal"];
  ASSERT_TRUE(t["ended"].get<bool>()) << "the terminal phase never reached 500 ft";
  r446::check("abort_chain_hohmann_coast.rdot_500ft_fps", t["truth_range_rate_at_500ft_fps"], -5.0, 1.0);
  EXPECT_NEAR(t["truth_range_at_end_ft"].get<double>(), 500.0, 100.0);
  EXPECT_EQ(s["lem_lgc"]["alarms"].size(), 0u);
}

// Fig. 8.17's D-2 setting: R-446's midcourse corrections leave "a miss distance of less than 500
// feet". The coast's closest approach after P20's last correction is that miss.
TEST(LgcAbortChain, D2EqualPeriod150MidcourseMissUnder500Ft) {
  // The run ends after the final (25 nm) correction and before the LEM reaches the CSM (t_A at
  // 5,942 s): the miss is the coast's closest approach from there.
  const nlohmann::ordered_json s =
      fly("abort_chain_equal_period_150.yaml", {"lem.lgc.rendezvous.terminal.enabled=false", "duration_s=5700"});
  const auto& a = s["lem_abort"];
  ASSERT_TRUE(a["cut_off"].get<bool>());
  EXPECT_NEAR(a["injection_altitude_ft"].get<double>(), 60000.0, 500.0);
  // R-446 8.5: "the LEM was ahead of the CSM by 7 degrees central angle at injection".
  EXPECT_NEAR(a["theta_f_deg"].get<double>(), -7.0, 1.0);
  const auto& r = s["lem_rendezvous"];
  std::printf("D-2 setting: %zu corrections, %.2f fps, final miss %.0f ft\n", r["corrections"].size(),
              r["midcourse_total_dv_fps"].get<double>(), r.value("final_miss_ft", -1.0));
  ASSERT_TRUE(r.contains("final_miss_ft")) << "no final correction";
  EXPECT_LT(r["final_miss_ft"].get<double>(), 500.0);
}

// Fig. 8.17's D-2 setting flown on through the terminal phase. R-446 8.5: "a high initial closing
// velocity at the terminal rendezvous phase of 336 ft/sec resulted with a relatively heavy LEM
// vehicle ... the descent stage or the ascent stage main propulsion system would have to reduce
// the closing terminal velocity within the capability of the LEM-RCS system during the first
// velocity correction". Truths: the closing rate at 5 nm beyond the RCS's 200 fps (7.2.4.2), so
// the first thrust period is the ascent engine's; R-446 7.6's schedule to 500 ft on the -5 fps
// line (+-1 fps, as the other chains); the 500 ft reached before the LEM passes the CSM.
TEST(LgcAbortChain, D2EqualPeriod150TerminalFrom360FpsTo500Ft) {
  const nlohmann::ordered_json s = fly("abort_chain_equal_period_150.yaml", {"log.enabled=false"});
  print_rendezvous("abort_chain_equal_period_150", s);
  const auto& t = s["lem_rendezvous"]["terminal"];
  ASSERT_TRUE(t["ended"].get<bool>()) << "the terminal phase never reached 500 ft";
  EXPECT_LT(t["truth_range_rate_at_5nm_fps"].get<double>(), -200.0) << "not beyond the RCS capability";
  const auto& periods = t["thrust_periods"];
  ASSERT_GE(periods.size(), 2u);
  EXPECT_EQ(periods[0][2].get<std::string>(), "ascent") << "the first braking is not the ascent engine's";
  r446::check("abort_chain_equal_period_150.rdot_500ft_fps", t["truth_range_rate_at_500ft_fps"], -5.0, 1.0);
  EXPECT_NEAR(t["truth_range_at_end_ft"].get<double>(), 500.0, 100.0);
  EXPECT_LT(t["truth_t_500ft_s"].get<double>(), t["truth_t_closest_s"].get<double>()) << "passed the CSM before 500 ft";
  EXPECT_EQ(s["lem_lgc"]["alarms"].size(), 0u);
}

// R-446 8.2, the equal-period descent's natural abort: "the powered landing maneuver would not be
// initiated and the LEM would be allowed to free fall to the initial injection point ... Small
// midcourse corrections may be required." The crew's ABORT 295 s before TIG: no burn, P20 from
// then on to the return to the injection point (descent_case's free_fall_arrival_s); the final
// miss after the 25 nm correction under R-446 8.5's 500 ft for abort trajectories.
TEST(LgcAbortChain, EqualPeriodNaturalAbortMakesNoBurn) {
  const nlohmann::ordered_json s =
      fly("abort_equal_period_coast.yaml", {"lem.lgc.rendezvous.terminal.enabled=false", "duration_s=7200"});
  const auto& a = s["lem_abort"];
  EXPECT_TRUE(a["aborted"].get<bool>());
  EXPECT_TRUE(a["free_fall"].get<bool>());
  EXPECT_FALSE(a["cut_off"].get<bool>()) << "the natural abort burned";
  EXPECT_LT(a["t_abort_s"].get<double>(), 0.0) << "the abort was not in the coast";
  const auto& r = s["lem_rendezvous"];
  std::printf("natural abort: %d marks, %zu corrections, %.2f fps, final miss %.0f ft\n", r["marks_taken"].get<int>(),
              r["corrections"].size(), r["midcourse_total_dv_fps"].get<double>(), r.value("final_miss_ft", -1.0));
  EXPECT_LT(r["midcourse_total_dv_fps"].get<double>(), 20.0) << "not small corrections";
  ASSERT_TRUE(r.contains("final_miss_ft"));
  EXPECT_LT(r["final_miss_ft"].get<double>(), 500.0);
}

// The abort program in the double instance (P63 and SERVICER on the flight words in both): the
// injection of the flight instance against the double one's.
TEST(LgcAbortChain, AbortFixedAgainstDouble) {
  const nlohmann::ordered_json f = fly("abort_hohmann_300.yaml");
  const nlohmann::ordered_json d = fly("abort_hohmann_300.yaml", {"lem.lgc.abort.arithmetic=reference"});
  const auto& af = f["lem_abort"];
  const auto& ad = d["lem_abort"];
  ASSERT_TRUE(af["cut_off"].get<bool>() && ad["cut_off"].get<bool>());
  const double dt = af["injection_s"].get<double>() - ad["injection_s"].get<double>();
  const double dv = af["v_co_fps"].get<double>() - ad["v_co_fps"].get<double>();
  const double dth = af["theta_f_deg"].get<double>() - ad["theta_f_deg"].get<double>();
  const double dmiss = af["miss_at_arrival_ft"].get<double>() - ad["miss_at_arrival_ft"].get<double>();
  std::printf("abort at 300 s, flight - double: t_T %+.2f s, V_co %+.3f fps, theta_f %+.4f deg, miss at t_A %+.0f ft\n",
              dt, dv, dth, dmiss);
  // Bounds: a cutoff is on the Waitlist to the centisecond, one 2 s guidance cycle apart at most;
  // the E guidance's words are DP (fractions of a fps): a fps of V_co is a hundred times that; the
  // phase at injection within a tenth of the +-1 deg the acceptance judges it by (test_lgc_abort):
  // the arithmetic must not move an R-446 check.
  EXPECT_LT(std::abs(dt), 2.0);
  EXPECT_LT(std::abs(dv), 1.0);
  EXPECT_LT(std::abs(dth), 0.1);
}

}  // namespace
