// R-446 Sec. 9.3.2, second case (Fig. 9.9, Fig. 9.10): CSM retrieval after an aborted terminal
// rendezvous, by the CSM's own aim point (the 5.4/8.2 search with the roles swapped), flown on the
// bench: scenarios/r446/retrieval_fig9_9.yaml. The LEM on the standard ascent's nominal trajectory
// (standing for "LEM controlled launch and midcourse corrections") passes B with no terminal phase;
// the CMC searches from B, burns Delta V1 on the SPS at C (B + 5 min), runs the midcourse logic and
// the Fig. 9.8 terminal phase (cmc_retrieval with retrieval.aim_point). summary.json
// `csm_retrieval.aim_point`, judged from the truth.
//
// R-446's figures (9.3.2's text: Figs. 9.9 and 9.10 are not in our copy) and the truths:
//   - "This new CSM trajectory covered a central angle of 297 degrees with apolune and perilune
//     altitudes of 81.4 nm and 17.25 nm respectively": the test's own conic of the CSM truth 1 s
//     after the SPS cutoff, and the central angle from the CSM truth at ignition to the truth's
//     point of closest approach by the test's own two-body RK4 (no later burn);
//   - "An initial velocity correction of 220 fps": the truth's sensed velocity over the burn;
//   - "a terminal closing velocity of 130 fps at point D on the LEM ascent trajectory of 53.9 nm
//     altitude": the relative speed and the LEM's altitude at that RK4 closest approach, and the
//     truth's range rate at 5 nm;
//   - "the two vehicles never separated in range over 38 nm, and ... no mid-course correction
//     was required";
//   - "The total Delta V requirement for the retrieval case of Fig. 9.9 was 350 fps. The maximum
//     CSM Delta V allocated for retrieval assumed in this study was 455 fps in the SPS."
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

std::string scenario_file() { return std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/retrieval_fig9_9.yaml"; }

Json fly(const std::vector<std::string>& sets = {}) { return fly_file(scenario_file(), sets); }

TEST(CsmRetrievalFig9_9, AimPointRetrieval) {
  const Json s = fly();
  ASSERT_TRUE(s.contains("csm_retrieval")) << s.dump();
  const Json& j = s["csm_retrieval"];
  std::printf("csm_retrieval: %s\n", j.dump(1).c_str());
  ASSERT_TRUE(s.contains("csm_cmc"));
  EXPECT_TRUE(s["csm_cmc"]["alarms"].empty()) << s["csm_cmc"].dump();
  EXPECT_EQ(num(s["csm_cmc"], "restarts_software"), 0.0);
  ASSERT_TRUE(j.contains("aim_point")) << j.dump();
  const Json& a = j["aim_point"];
  ASSERT_TRUE(a["found"].get<bool>()) << a.dump();
  const Json& burn = a["burn"];
  ASSERT_TRUE(burn.contains("dv_fps")) << a.dump();

  // The case: the LEM passed B with no terminal phase (the nominal trajectory's 8 m miss).
  EXPECT_LT(num(a, "min_range_before_ft"), 0.1 * kNm / kFt) << a.dump();
  // Delta V1 at C as planned: the search (both walks, ~190 trials on the CMC's cycles) done inside
  // the five minutes from B, the ignition not before t1 and within 5 s of it (the search ends
  // inside the orientation lead: the attitude is taken when it ends, then settled).
  EXPECT_GT(num(a, "t_search_done_s"), num(a, "t_ignition_planned_s") - 300.0) << a.dump();
  EXPECT_LT(num(a, "t_search_done_s"), num(a, "t_ignition_planned_s")) << a.dump();
  EXPECT_GE(num(burn, "t_ignition_s"), num(a, "t_ignition_planned_s") - 0.01) << burn.dump();
  EXPECT_LE(num(burn, "t_ignition_s"), num(a, "t_ignition_planned_s") + 5.0) << burn.dump();
  // The burn against the CMC: the truth's sensed Delta V within 1.5 fps (3 x the SPS cutoff's 0.5
  // fps sigma) of what the CMC commanded at ignition, and its PIPA sum within 1 fps of the truth.
  EXPECT_NEAR(num(burn, "dv_fps"), num(burn, "dv_commanded_fps"), 1.5) << burn.dump();
  EXPECT_NEAR(num(burn, "dv_sensed_cmc_fps"), num(burn, "dv_fps"), 1.0) << burn.dump();
  // The re-solve at ignition is the search's Delta V1 within 2 fps (the same CSM state, one
  // SERVICER period of navigation later; the LEM's estimate unchanged).
  EXPECT_NEAR(num(burn, "dv_commanded_fps"), num(a, "dv1_fps"), 2.0) << a.dump();

  // "An initial velocity correction of 220 fps" (+/- 10 fps: R-446 gives two digits of its case,
  // whose C and LEM trajectory are not printed; a 5 % band on the one number).
  r446::check("sec9_3_2_fig9_9.dv1_fps", num(burn, "dv_fps"), 220.0, 10.0);
  // The new CSM trajectory, the test's own conic of the CSM truth after the burn: apolune 81.4 nm
  // (+/- 1 nm: the CSM's own 80 nm orbit's altitude at C bounds it), perilune 17.25 nm (+/- 2 nm:
  // R-446 prints 4 digits; 2 nm is 10 fps of Delta V1 near this geometry).
  double ha = 0, hp = 0;
  apsides_nm(vec(burn, "r_csm_after_mci_m"), vec(burn, "v_csm_after_mci_mps"), ha, hp);
  EXPECT_NEAR(ha, num(burn, "apolune_alt_nm"), 0.05);  // the report's conic is the same
  EXPECT_NEAR(hp, num(burn, "perilune_alt_nm"), 0.05);
  r446::check("sec9_3_2_fig9_9.apolune_nm", ha, 81.4, 1.0);
  r446::check("sec9_3_2_fig9_9.perilune_nm", hp, 17.25, 2.0);
  // The CMC's own perilune (Sec. 5.4's a and e on the words) against the truth's conic: 0.5 nm
  // (the LEM estimate's and the burn's errors move the transfer little).
  EXPECT_NEAR(num(a, "perilune_alt_nm"), hp, 0.5) << a.dump();
  EXPECT_GE(hp, 4.6 - 0.1);  // the search's perilune limit (Fig. 9.12's 4.6 nm)

  // Delta V1's coast to the intercept by the test's own RK4 (no later burn): the miss the burn
  // left, the central angle, the closing speed and D's altitude.
  const Coast k = coast(burn, num(a, "t_arrival_s") + 600.0);
  const V3 r_ign = vec(burn, "r_csm_ignition_mci_m");
  const V3 n = cross(vec(burn, "r_csm_after_mci_m"), vec(burn, "v_csm_after_mci_mps"));
  const double phi_truth = central_angle_deg(r_ign, k.r_csm, n);
  std::printf("coast: closest %.3f nm at %.1f s (CMC T_A %.1f s), relative %.1f fps, LEM at %.2f nm, central angle %.2f deg, max range %.2f nm\n",
              k.miss_nm, k.t_s, num(a, "t_arrival_s"), k.rel_speed_fps, k.lem_alt_nm, phi_truth, k.max_range_nm);
  // Delta V1 alone intercepts, within what R-446's "no mid-course correction was required" allows:
  // below the 1.5 nm a 10 fps correction (the SPS minimum) moves the arrival in the ~900 s from
  // the final correction's 25 nm to D; at the CMC's T_A +/- 60 s.
  EXPECT_LT(k.miss_nm, 1.5);
  EXPECT_NEAR(k.t_s, num(a, "t_arrival_s"), 60.0);
  // The CMC's central angle (from r1 at t1 to D at T_A) against the truth's (from the CSM at its
  // ignition to the closest approach): 1 deg, the ignition up to 5 s after t1 and the closest
  // approach up to 60 s from T_A at the CSM's 0.05 deg/s.
  EXPECT_NEAR(num(a, "central_angle_deg"), phi_truth, 1.0);
  // "covered a central angle of 297 degrees" (+/- 3 deg: one digit past R-446's, whose search
  // stepped t_A; Fig. 5.7's step is 1 deg).
  r446::check("sec9_3_2_fig9_9.central_angle_deg", phi_truth, 297.0, 3.0);
  // "a terminal closing velocity of 130 fps" (+/- 10 fps, the terminal figures' band in the first
  // case) and D "of 53.9 nm altitude" (+/- 1 nm).
  r446::check("sec9_3_2_fig9_9.closing_fps", k.rel_speed_fps, 130.0, 10.0);
  r446::check("sec9_3_2_fig9_9.d_altitude_nm", k.lem_alt_nm, 53.9, 1.0);
  EXPECT_NEAR(num(a, "dv2_fps"), k.rel_speed_fps, 5.0);  // the CMC's Delta V2 against the truth's coast

  // "never separated in range over 38 nm" (+/- 2 nm: R-446 reads it off Fig. 9.10's plot).
  r446::check("sec9_3_2_fig9_9.max_range_nm", num(a, "max_range_after_nm"), 38.0, 2.0);
  // "no mid-course correction was required": none made (the 10 fps minimum held what was called).
  r446::check("sec9_3_2_fig9_9.midcourse_corrections", num(j, "midcourse_count"), 0.0, 0.0);
  EXPECT_GT(num(j, "decisions"), 0.0);  // the midcourse logic ran on the new target

  // Terminal phase (Fig. 9.8's two SPS thrust periods) at 5 nm with the closing rate of D.
  const Json& t = j["terminal"];
  const Json& tp = t["thrust_periods"];
  ASSERT_EQ(tp.size(), 2u) << t.dump();
  r446::check("sec9_3_2_fig9_9.rdot_5nm_fps", -num(t, "rdot_5nm_fps"), 130.0, 10.0);
  ASSERT_GT(num(t, "t_500ft_s"), 0.0) << t.dump();
  // 500 ft at -5 +/- 1 fps (9.3.2: "The terminal rendezvous would be performed by the technique
  // presented in Section 7.6, with the modifications described for Fig. 9.8"; 7.6.1's tolerance).
  r446::check("sec9_3_2_fig9_9.rdot_500ft_fps", num(t, "rdot_500ft_fps"), -5.0, 1.0);

  // "The total Delta V requirement ... was 350 fps" (+/- 20 fps: the Delta V1 and closing bands
  // added) within the 455 fps retrieval budget.
  r446::check("sec9_3_2_fig9_9.total_dv_fps", num(j, "total_dv_fps"), 350.0, 20.0);
  EXPECT_LE(num(j, "total_dv_fps"), 455.0);
  std::printf("total %.1f fps of the 455 fps budget; closest approach %.0f ft at %.1f s\n", num(j, "total_dv_fps"),
              num(j, "min_range_ft"), num(j, "min_range_t_s"));
}

// R-446's other reading of point C: the 24 nm range (460 s after B on our trajectory) rather than
// "an additional five minutes". The search and Delta V1 only (the run ends after the burn).
TEST(CsmRetrievalFig9_9, PointCAt24Nm) {
  // The search from B as in the primary (lead 460 s): its two walks take about 250 s of the CMC.
  const Json s = fly({"csm.cmc.retrieval.aim_point.t_ignition_s=3000.0", "csm.cmc.retrieval.aim_point.lead_s=460.0", "duration_s=3100"});
  const Json& a = s["csm_retrieval"]["aim_point"];
  std::printf("aim_point (C at 24 nm): %s\n", a.dump(1).c_str());
  ASSERT_TRUE(a["found"].get<bool>()) << a.dump();
  const Json& burn = a["burn"];
  // The range at C: 24 nm (+/- 0.5 nm: the truth at the ignition).
  EXPECT_NEAR(num(burn, "range_at_ignition_ft") * kFt / kNm, 24.0, 0.5);
  r446::check("sec9_3_2_fig9_9.c24.dv1_fps", num(burn, "dv_fps"), 220.0, 10.0);
  r446::check("sec9_3_2_fig9_9.c24.central_angle_deg", num(a, "central_angle_deg"), 297.0, 3.0);
  double ha = 0, hp = 0;
  apsides_nm(vec(burn, "r_csm_after_mci_m"), vec(burn, "v_csm_after_mci_mps"), ha, hp);
  r446::check("sec9_3_2_fig9_9.c24.perilune_nm", hp, 17.25, 2.0);
}

// The reference arithmetic (the search in double from the same words) gives the flight's aim
// point: the same minimum Delta V_T within 0.2 fps (the flight's trial noise is 0.05 fps). Its
// place is loose: Delta V_T is within 0.1 fps over +/- 10 s of T_A about the minimum (flat: 325 to
// 340 fps over 304-332 deg), so T_A within 15 s, Delta V1 within 4 fps, the angle within 1 deg.
TEST(CsmRetrievalFig9_9, ReferenceArithmeticAgrees) {
  const std::vector<std::string> common{"duration_s=2950"};
  auto with = [&](const char* arith) {
    std::vector<std::string> sets = common;
    sets.push_back(std::string("csm.cmc.retrieval.aim_point.arithmetic=") + arith);
    return fly(sets)["csm_retrieval"]["aim_point"];
  };
  const Json f = with("flight"), r = with("reference");
  ASSERT_TRUE(f["found"].get<bool>() && r["found"].get<bool>()) << f.dump() << r.dump();
  EXPECT_NEAR(num(f, "dvt_fps"), num(r, "dvt_fps"), 0.2);
  EXPECT_NEAR(num(f, "t_arrival_s"), num(r, "t_arrival_s"), 15.0);
  EXPECT_NEAR(num(f, "dv1_fps"), num(r, "dv1_fps"), 4.0);
  EXPECT_NEAR(num(f, "central_angle_deg"), num(r, "central_angle_deg"), 1.0);
}

// A GOJAM with the SPS on for Delta V1 (restart group 6, phase 3): the SPS is cut off, what was
// burned kept, and the rest burned again at once (Lambert to D from the state then); the
// retrieval goes on to 500 ft within the 455 fps budget.
TEST(CsmRetrievalFig9_9, RestartDuringDeltaV1IsCarriedThrough) {
  const Json s = fly({"csm.cmc.gojam_at_s=[2846.0]"});
  const Json& j = s["csm_retrieval"];
  EXPECT_EQ(num(s["csm_cmc"], "restarts_hardware"), 1.0);
  EXPECT_TRUE(s["csm_cmc"]["alarms"].empty()) << s["csm_cmc"].dump();
  const Json& a = j["aim_point"];
  const Json& burn = a["burn"];
  ASSERT_TRUE(j["midcourse"].is_array() && !j["midcourse"].empty()) << j.dump();
  const Json& rest = j["midcourse"][0];  // the report counts the rest of Delta V1 as the next burn
  EXPECT_LT(num(burn, "dv_fps"), num(a, "dv1_fps") - 50.0);  // cut off 2.6 s into 8.8 s
  EXPECT_LT(num(rest, "t_ignition_s"), 2846.0 + 30.0);       // the rest at once: oriented, settled
  // The two parts make the search's Delta V1 within 5 fps (the rest solved 7 s further along).
  EXPECT_NEAR(num(burn, "dv_fps") + num(rest, "dv_fps"), num(a, "dv1_fps"), 5.0);
  EXPECT_GT(num(j["terminal"], "t_500ft_s"), 0.0) << j["terminal"].dump();
  EXPECT_LE(num(j, "total_dv_fps"), 455.0);
}

// A GOJAM during the search (phase 1): the search is made again from its words; Delta V1 follows.
TEST(CsmRetrievalFig9_9, RestartDuringTheSearchSearchesAgain) {
  const Json s = fly({"csm.cmc.gojam_at_s=[2600.0]", "duration_s=3000"});
  const Json& a = s["csm_retrieval"]["aim_point"];
  EXPECT_EQ(num(s["csm_cmc"], "restarts_hardware"), 1.0);
  ASSERT_TRUE(a["found"].get<bool>()) << a.dump();
  EXPECT_GT(num(a, "t_search_done_s"), 2600.0);
  EXPECT_GE(num(a["burn"], "t_ignition_s"), num(a, "t_ignition_planned_s") - 0.01);
  EXPECT_NEAR(num(a["burn"], "dv_fps"), num(a["burn"], "dv_commanded_fps"), 1.5);
}

// Same scenario and seed, same bytes out (through the search and Delta V1).
TEST(CsmRetrievalFig9_9, Deterministic) {
  const std::vector<std::string> sets{"duration_s=2950"};
  EXPECT_EQ(fly(sets).dump(), fly(sets).dump());
}

// Bad input: a clear error naming the key and what is wrong.
TEST(CsmRetrievalFig9_9, BadInputIsRefused) {
  const auto refused = [](const std::vector<std::string>& sets, const std::string& reason) {
    expect_load_refused(scenario_file(), sets, reason);
  };
  refused({"csm.cmc.retrieval.aim_point.t_ignition_s=0.0"}, "csm.cmc.retrieval.aim_point.t_ignition_s: must be within (0, 40000) s");
  refused({"csm.cmc.retrieval.aim_point.lead_s=3000.0"}, "csm.cmc.retrieval.aim_point.lead_s: must be positive and less than t_ignition_s");
  refused({"csm.cmc.retrieval.aim_point.orient_lead_s=400.0"}, "csm.cmc.retrieval.aim_point.orient_lead_s: must be less than lead_s");
  refused({"csm.cmc.retrieval.aim_point.search.perilune_min_ft=-600000.0"}, "csm.cmc.retrieval.aim_point.search.perilune_min_ft: must be within +/-500,000");
  refused({"csm.cmc.retrieval.aim_point.arithmetic=double"}, "csm.cmc.retrieval.aim_point.arithmetic");
  refused({"csm.cmc.retrieval.aim_point.priority=20"}, "csm.cmc.retrieval.aim_point.priority: must be within 1..14");
  refused({"csm.cmc.rendezvous.midcourse.enabled=false"}, "cmc_retrieval's aim point is followed by the midcourse logic");
}

}  // namespace
