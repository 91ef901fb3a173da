// R-446 Sec. 9.3.2, retrieval after a normal LEM ascent (Fig. 9.6 retrieval case 2, Figs. 9.7 and
// 9.8), flown on the bench: scenarios/r446/retrieval_standard_ascent.yaml. The LEM is injected on
// the standard ascent with Fig. 7.27's injection errors and makes no maneuver (its RCS failed);
// the CMC tracks it (cmc_monitor), computes the LEM's corrections to intercept the CSM at T_A by
// P20's statistical logic and applies them reversed with the SPS, none below 10 fps; then the
// two-thrust-period terminal phase of Fig. 9.8 on the SPS to 500 ft (cmc_retrieval). summary.json
// `csm_retrieval`, judged from the truth (the SPS burns by the CSM truth's sensed velocity, the
// relative range and range rate).
//
// R-446's figures (9.3.2, the text: Figs. 9.7 and 9.8 are not in our copy) and the truths:
//   - the uncorrected closest approach, 8.4 nm: the test's own two-body RK4 of the scenario's
//     injection states (a second method, not the bench);
//   - "two CSM midcourse corrections ... a total velocity of 28 fps";
//   - "The terminal rendezvous initial closing velocity for this trajectory was 319 fps";
//   - "The first velocity correction reduced the closing velocity to 80 fps";
//   - "The second and final velocity correction reduced the relative velocity to -5 fps at a range
//     of 1000 to 1500 feet ... purposely kept in the range of 75 fps, so that at least 3 seconds of
//     thrust would be required of the SPS";
//   - "5 to 6 minutes from 5 nm to 500 feet";
//   - "The maximum CSM Delta V allocated for retrieval ... was 455 fps in the SPS".
// Each r446::check names its tolerance and why; the ids are in tests/acceptance/disagreements.yaml.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "sim/core/config.hpp"
#include "tests/acceptance/csm_retrieval_truths.hpp"
#include "tests/acceptance/r446_registry.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

using namespace retrieval_truths;

std::string scenario_file() { return std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/retrieval_standard_ascent.yaml"; }

Json fly(const std::vector<std::string>& sets = {}) { return fly_file(scenario_file(), sets); }

// The closest approach of the two injection states coasting (no correction), nm.
double uncorrected_miss_nm(const bench::Scenario& sc) {
  const auto& l = sc.sim.lem.state;
  const auto& c = sc.sim.csm.state;
  V6 a{l.r_mci_m[0], l.r_mci_m[1], l.r_mci_m[2], l.v_mci_mps[0], l.v_mci_mps[1], l.v_mci_mps[2]};
  V6 b{c.r_mci_m[0], c.r_mci_m[1], c.r_mci_m[2], c.v_mci_mps[0], c.v_mci_mps[1], c.v_mci_mps[2]};
  double best = 1e30;
  for (double t = 0; t < 3200.0; t += 0.5) {
    const double d = std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    best = std::min(best, d);
    a = rk4(a, 0.5);
    b = rk4(b, 0.5);
  }
  return best / kNm;
}

TEST(CsmRetrieval, StandardAscentFig9_7) {
  bench::Scenario sc = bench::load_scenario(scenario_file(), {});
  const Json s = bench::run_scenario(sc, bench::RunOptions{}).summary;
  ASSERT_TRUE(s.contains("csm_retrieval")) << s.dump();
  const Json& j = s["csm_retrieval"];
  const Json& t = j["terminal"];
  std::printf("csm_retrieval: %s\n", j.dump(1).c_str());
  ASSERT_TRUE(s.contains("csm_cmc"));
  EXPECT_TRUE(s["csm_cmc"]["alarms"].empty()) << s["csm_cmc"].dump();
  EXPECT_EQ(num(s["csm_cmc"], "restarts_software"), 0.0);

  // The case: the injection errors put the uncorrected LEM 8.4 nm from the CSM (9.3.2, "Point A'").
  // +/- 0.1 nm: the injection state is the same one Figs. 7.30 case 1 and 9.7 name; one digit.
  r446::check("sec9_3_2.uncorrected_miss_nm", uncorrected_miss_nm(sc), 8.4, 0.1);

  // Midcourse (9.3.2 with Fig. 7.27's statistical criteria): each correction the CSM made is over
  // the SPS's 10 fps minimum (the rule itself); the count; the total. The total's +/- 7 fps is one
  // draw's spread: the double harness's 95 % interval of the same case's total (the LEM flying it,
  // 22.9-36.8 fps about 27.9, docs/lgc-rendezvous.md "Midcourse corrections flown by P20").
  const Json& mid = j["midcourse"];
  for (const Json& b : mid) EXPECT_GE(b["dv_fps"].get<double>(), 10.0 - 1.5) << b.dump();  // 3 x the 0.5 fps cutoff sigma
  r446::check("sec9_3_2.midcourse_corrections", num(j, "midcourse_count"), 2.0, 0.0);
  r446::check("sec9_3_2.midcourse_dv_fps", num(j, "midcourse_dv_fps"), 28.0, 7.0);
  EXPECT_NEAR(num(j, "midcourse_dv_sensed_fps"), num(j, "midcourse_dv_fps"), 1.0);  // the CMC's PIPAs against the truth
  EXPECT_GT(num(j, "corrections_held_below_minimum"), 0.0);  // the minimum acted

  // Terminal phase (Fig. 9.8): two SPS thrust periods.
  const Json& tp = t["thrust_periods"];
  ASSERT_EQ(tp.size(), 2u) << t.dump();
  EXPECT_EQ(num(t, "thrust_periods_cmc"), 2.0);
  // The closing velocity at 5 nm, "319 fps, as before" (Fig. 7.28's, at point A): +/- 10 fps, the
  // CSM's corrections moved the arrival to the LEM's point B.
  r446::check("sec9_3_2.rdot_5nm_fps", -num(t, "rdot_5nm_fps"), 319.0, 10.0);
  // The first period to 80 fps: +/- 3 fps, three times the SPS cutoff's 0.5 fps sigma RSS the CMC's
  // LEM velocity sigma at 5 nm (about 0.8 fps).
  r446::check("sec9_3_2.terminal1_closing_after_fps", -tp[0]["rdot_after_fps"].get<double>(), 80.0, 3.0);
  // The second about 75 fps (+/- 5 fps: "in the range of 75 fps"), at least 3 s of SPS.
  r446::check("sec9_3_2.terminal2_dv_fps", tp[1]["dv_fps"].get<double>(), 75.0, 5.0);
  EXPECT_GE(tp[1]["burn_s"].get<double>(), 3.0) << tp[1].dump();
  // ... to -5 fps (+/- 1 fps, 7.6.1's docking tolerance) at 1000-1500 ft (the truth 1 s after it).
  r446::check("sec9_3_2.terminal2_range_after_ft", tp[1]["range_after_ft"].get<double>(), 1250.0, 250.0);
  r446::check("sec9_3_2.terminal2_rdot_after_fps", tp[1]["rdot_after_fps"].get<double>(), -5.0, 1.0);
  // 500 ft at -5 +/- 1 fps (7.6.1), and the time from 5 nm, "5 to 6 minutes" (330 +/- 30 s).
  ASSERT_GT(num(t, "t_500ft_s"), 0.0) << t.dump();
  r446::check("sec9_3_2.rdot_500ft_fps", num(t, "rdot_500ft_fps"), -5.0, 1.0);
  r446::check("sec9_3_2.time_5nm_to_500ft_s", num(t, "time_5nm_to_500ft_s"), 330.0, 30.0);
  // Second method for that time (the schedule's own arithmetic): a coast at the first period's
  // closing rate from its end to the second's ignition, the burns, and the last stretch at the
  // second's: within 10 s of the flown time.
  const double t1 = tp[0]["burn_s"].get<double>(), t2 = tp[1]["burn_s"].get<double>();
  const double coast1 = (tp[0]["range_after_ft"].get<double>() - tp[1]["range_at_ignition_ft"].get<double>()) /
                        -tp[0]["rdot_after_fps"].get<double>();
  const double last = (tp[1]["range_after_ft"].get<double>() - 500.0) / -tp[1]["rdot_after_fps"].get<double>();
  const double lead = tp[0]["t_ignition_s"].get<double>() - num(t, "t_5nm_s");
  const double schedule_s = lead + t1 + 1.0 + coast1 + t2 + 1.0 + last;
  std::printf("5 nm -> 500 ft: flown %.1f s, the schedule's arithmetic %.1f s (coast at %.1f fps %.1f s, last %.0f ft at %.2f fps %.1f s)\n",
              num(t, "time_5nm_to_500ft_s"), schedule_s, -tp[0]["rdot_after_fps"].get<double>(), coast1,
              tp[1]["range_after_ft"].get<double>() - 500.0, -tp[1]["rdot_after_fps"].get<double>(), last);
  EXPECT_NEAR(num(t, "time_5nm_to_500ft_s"), schedule_s, 10.0);

  // The whole retrieval against R-446's own figures summed (28 + (319 - 80) + 75 = 342 fps; the
  // three tolerances above added: +/- 15 fps) and within the SPS's 455 fps retrieval budget.
  r446::check("sec9_3_2.total_dv_fps", num(j, "total_dv_fps"), 28.0 + (319.0 - 80.0) + 75.0, 15.0);
  EXPECT_LE(num(j, "total_dv_fps"), 455.0);
  std::printf("total %.1f fps of the 455 fps budget; closest approach %.0f ft at %.1f s\n", num(j, "total_dv_fps"),
              num(j, "min_range_ft"), num(j, "min_range_t_s"));
}

// A GOJAM in the midcourse room (restart group 4, cmc_retrieval_program.hpp): during the first
// correction's orientation (phase 2: the burn job started again from RTDVCMD, oriented again) and
// during its SPS burn (phase 3: the SPS cut off, the part burned counted as a correction, the rest
// solved again and burned if over the 10 fps minimum). The retrieval still closes to 500 ft at
// -5 fps, and its midcourse total stays within 10 fps of the unrestarted run's: the SPS's minimum
// (R-446 9.3.2: "a velocity correction was not made by the CSM unless it was over 10 fps"). A
// restart moves the later decisions' times and estimates a little, and a correction called for
// near the minimum is then made or held on the other side of it: at most one minimum correction
// moves between the runs (the corrections made and held are the same errors corrected sooner or
// later), plus the cutoff's 3 x 0.5 fps on the extra burn.
struct Restarted {
  Json s;
  double t_gojam_s = 0;
};
Restarted fly_restarted(double frac_of_wait, bool during_sps) {
  const Json base = fly();
  const Json& mid = base["csm_retrieval"]["midcourse"];
  const Json& called = base["csm_retrieval"]["corrections_called"];
  EXPECT_FALSE(mid.empty());
  double t_dec = -1;
  for (const Json& c : called)
    if (c["made"].get<bool>()) {
      t_dec = c["t_decision_s"].get<double>();
      break;
    }
  const double t_ign = mid[0]["t_ignition_s"].get<double>(), burn_s = mid[0]["burn_s"].get<double>();
  EXPECT_GT(t_ign, t_dec);
  Restarted r;
  r.t_gojam_s = during_sps ? t_ign + 0.5 * burn_s : t_dec + frac_of_wait * (t_ign - t_dec);
  char set[64];
  std::snprintf(set, sizeof set, "csm.cmc.gojam_at_s=[%.2f]", r.t_gojam_s);
  r.s = fly({set});
  std::printf("GOJAM at %.2f s (decision %.1f s, ignition %.2f s, burn %.2f s): midcourse %.2f fps unrestarted, %.2f restarted\n",
              r.t_gojam_s, t_dec, t_ign, burn_s, num(base["csm_retrieval"], "midcourse_dv_fps"),
              num(r.s["csm_retrieval"], "midcourse_dv_fps"));
  EXPECT_NEAR(num(r.s["csm_retrieval"], "midcourse_dv_fps"), num(base["csm_retrieval"], "midcourse_dv_fps"), 10.0);
  return r;
}
void expect_closed(const Restarted& r) {
  const Json& j = r.s["csm_retrieval"];
  EXPECT_EQ(num(r.s["csm_cmc"], "restarts_hardware"), 1.0);  // the restart counted
  EXPECT_TRUE(r.s["csm_cmc"]["alarms"].empty()) << r.s["csm_cmc"].dump();
  const Json& t = j["terminal"];
  ASSERT_GT(num(t, "t_500ft_s"), 0.0) << t.dump();
  EXPECT_NEAR(num(t, "rdot_500ft_fps"), -5.0, 1.0);  // 7.6.1's docking tolerance
  EXPECT_LE(num(j, "total_dv_fps"), 455.0);
  for (const Json& b : j["midcourse"]) EXPECT_LT(b["t_ignition_s"].get<double>(), num(t, "t_500ft_s"));
}

TEST(CsmRetrieval, RestartDuringAPendingCorrectionResumes) {
  const Restarted r = fly_restarted(0.5, false);
  expect_closed(r);
  // The correction pending at the restart was made after it (oriented again).
  bool after = false;
  for (const Json& b : r.s["csm_retrieval"]["midcourse"]) after = after || b["t_ignition_s"].get<double>() > r.t_gojam_s;
  EXPECT_TRUE(after) << r.s["csm_retrieval"].dump();
}

TEST(CsmRetrieval, RestartDuringTheSpsBurnResumes) {
  const Restarted r = fly_restarted(0.0, true);
  expect_closed(r);
  // The burn was cut off at the restart (the cutoff task lost, GOJAM's channel 11): its
  // measured part ends within a frame and the PIPAs' reading of the restart.
  const Json& b0 = r.s["csm_retrieval"]["midcourse"][0];
  EXPECT_LE(b0["t_ignition_s"].get<double>() + b0["burn_s"].get<double>(), r.t_gojam_s + 0.1) << b0.dump();
}

// Same scenario and seed, same bytes out.
TEST(CsmRetrieval, Deterministic) {
  const std::vector<std::string> sets{"duration_s=700"};
  EXPECT_EQ(fly(sets).dump(), fly(sets).dump());
}

// Bad input: a clear error naming the key and what is wrong.
TEST(CsmRetrieval, BadInputIsRefused) {
  const auto refused = [](const std::vector<std::string>& sets, const std::string& reason) {
    expect_load_refused(scenario_file(), sets, reason);
  };
  refused({"csm.cmc.programs=[servicer, cmc_retrieval]"},
          "csm.cmc.programs: cmc_retrieval runs in cmc_monitor: list cmc_monitor before cmc_retrieval");
  refused({"csm.cmc.programs=[cmc_monitor, cmc_retrieval]"},
          "csm.cmc.programs: cmc_retrieval flies the CSM on its own IMU: list servicer (servicer.vehicle csm) before cmc_retrieval");
  refused({"csm.cmc.servicer.vehicle=lem"}, "csm.cmc: the CMC's SERVICER navigates the CSM: set servicer.vehicle csm");
  refused({"csm.cmc.load.lem.r_mci_m=[0.0, 0.0, 0.0]"}, "csm.cmc: cmc_retrieval needs the LEM's state as the CMC knows it");
  refused({"sim.csm.mass.sps_propellant_lb=0.0"}, "sim.csm.mass.sps_propellant_lb: cmc_retrieval flies every correction on the SPS");
  refused({"csm.cmc.rendezvous.terminal.mass_lb=0.0"}, "csm.cmc: cmc_retrieval needs the CSM's mass as the CMC believes it");
  refused({"csm.cmc.rendezvous.terminal.program.engines.rcs_capability_fps=-1.0"}, "must not be negative");
}

}  // namespace
