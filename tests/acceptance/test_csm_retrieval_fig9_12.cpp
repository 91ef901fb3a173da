// R-446 Sec. 9.3.3.1, Fig. 9.12: the catch-up (phasing) orbit retrieval after a LEM abort at the
// start of its landing maneuver, flown on the bench: scenarios/r446/retrieval_fig9_12.yaml. The
// LEM, injected at A on the Hohmann descent, makes no maneuver (its propulsion failed at its
// perilune B); the CSM, 9.4 deg behind at B', is injected by the CMC on a Hohmann descent orbit of
// its own (cmc_retrieval's catch_up, 50,000 ft perilune), and at its perilune C the CMC's own aim
// point (the 5.4/8.2 search with the roles swapped, the 4.6 nm perilune limit) gives the direct
// retrieval orbit to D; then the midcourse logic and the Fig. 9.8 terminal phase on the SPS.
// summary.json `csm_retrieval.catch_up` and `.aim_point`, judged from the truth.
//
// R-446's figures (9.3.3.1's text; Fig. 9.12 is not in our copy) and the truths:
//   - the LEM "at the descent perilune, Point B, and the CSM was 9.4 degrees behind at Point B'":
//     the truths at the catch-up injection (the scenario's phasing, checked);
//   - "inject the CSM on a Hohmann descent orbit at Point B'": R-446 gives no Delta V; the test's
//     own vis-viva from the CSM truth at ignition to the 50,000 ft perilune, and the conic of the
//     CSM truth after it (its perilune) and its perilune time (C);
//   - "At Point C, the CSM initiated its direct retrieval orbit (Delta V = 101 fps)": the truth's
//     sensed velocity over Delta V1;
//   - "an apolune (h_ap) of 12.3 nm, and perilune (h_per) of 4.6 nm": the test's own conic of the
//     CSM truth 1 s after Delta V1;
//   - "The final rendezvous was made at Point D on the LEM orbit (altitude of 8.37 nm)": the LEM at
//     the test's two-body RK4 closest approach after Delta V1;
//   - "for a total Delta V requirement of 298 fps independent of nominal midcourse corrections":
//     the truth's SPS burns, the catch-up, Delta V1 and the terminal phase.
// Each r446::check names its tolerance and why; the ids are in tests/acceptance/disagreements.yaml.
#include <gtest/gtest.h>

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

std::string scenario_file() { return std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/retrieval_fig9_12.yaml"; }

Json fly(const std::vector<std::string>& sets = {}) { return fly_file(scenario_file(), sets); }

constexpr double kCatchUpPeriluneFt = 50000.0;  // the scenario's catch_up.perilune_ft, typed here

// The test's own Hohmann injection: at r (m) on a circular orbit of speed v_circ (m/s), the speed
// change to the apolune velocity of the conic of perilune radius r_p (vis-viva), fps.
double hohmann_dv_fps(double r_m, double v_circ_mps, double rp_m) {
  const double va = std::sqrt(2.0 * kMu * rp_m / (r_m * (r_m + rp_m)));
  return (v_circ_mps - va) / kFt;
}

// The time from the state (r, v) to the next perilune by the test's RK4 (the radius' minimum), s.
double time_to_perilune_s(const V3& r, const V3& v, double t_max_s) {
  V6 s{r[0], r[1], r[2], v[0], v[1], v[2]};
  const double h = 0.5;
  double best = norm(r), t_best = 0;
  for (double t = 0; t < t_max_s; t += h) {
    s = rk4(s, h);
    const double rr = norm(pos(s));
    if (rr < best) {
      best = rr;
      t_best = t + h;
    }
  }
  return t_best;
}

TEST(CsmRetrievalFig9_12, CatchUpOrbitRetrieval) {
  const Json s = fly();
  ASSERT_TRUE(s.contains("csm_retrieval")) << s.dump();
  const Json& j = s["csm_retrieval"];
  std::printf("csm_retrieval: %s\n", j.dump(1).c_str());
  EXPECT_TRUE(s["csm_cmc"]["alarms"].empty()) << s["csm_cmc"].dump();
  EXPECT_EQ(num(s["csm_cmc"], "restarts_software"), 0.0);
  ASSERT_TRUE(j.contains("catch_up")) << j.dump();
  const Json& cu = j["catch_up"]["burn"];
  ASSERT_TRUE(cu.contains("dv_fps")) << j["catch_up"].dump();
  const Json& a = j["aim_point"];
  ASSERT_TRUE(a["found"].get<bool>()) << a.dump();
  const Json& burn = a["burn"];
  ASSERT_TRUE(burn.contains("dv_fps")) << a.dump();

  // The case's geometry (R-446's, set in the scenario): the LEM at its perilune B, 9.4 deg ahead of
  // the CSM at B' (0.6 deg: the LEM's 0.055 deg/s at perilune over the ~8 s from ignition to 1 s
  // after the cutoff).
  const V3 r_b = vec(cu, "r_csm_ignition_mci_m");
  const V3 n_cu = cross(vec(cu, "r_csm_after_mci_m"), vec(cu, "v_csm_after_mci_mps"));
  EXPECT_NEAR(central_angle_deg(r_b, vec(cu, "r_lem_after_mci_m"), n_cu), 9.4, 0.6);
  EXPECT_NEAR(num(cu, "t_ignition_s"), num(j["catch_up"], "t_ignition_planned_s"), 5.0);

  // The catch-up injection against the test's own Hohmann (vis-viva at the CSM truth's radius on
  // its 80 nm circular orbit): +/- 2 fps, 3 x the SPS cutoff's 0.5 fps sigma and the 5.5 s burn's
  // arc (its thrust turns by 0.2 deg from the horizontal at the impulse's point, under 0.1 fps).
  const double r_ign = norm(r_b), v_circ = std::sqrt(kMu / r_ign);
  const double dv_hohmann = hohmann_dv_fps(r_ign, v_circ, kRadius + kCatchUpPeriluneFt * kFt);
  std::printf("catch-up: flown %.2f fps (commanded %.2f, CMC sensed %.2f), the test's Hohmann %.2f fps\n", num(cu, "dv_fps"),
              num(cu, "dv_commanded_fps"), num(cu, "dv_sensed_cmc_fps"), dv_hohmann);
  EXPECT_NEAR(num(cu, "dv_fps"), dv_hohmann, 2.0);
  // Its conic: the perilune at 50,000 ft (+/- 0.3 nm: 2 fps at the apolune moves the perilune by
  // 0.25 nm) and the apolune the CSM's 80 nm (+/- 0.3 nm, the burn's arc).
  double ha_cu = 0, hp_cu = 0;
  apsides_nm(vec(cu, "r_csm_after_mci_m"), vec(cu, "v_csm_after_mci_mps"), ha_cu, hp_cu);
  std::printf("catch-up orbit: %.2f x %.2f nm\n", ha_cu, hp_cu);
  EXPECT_NEAR(hp_cu, kCatchUpPeriluneFt * kFt / kNm, 0.3);
  EXPECT_NEAR(ha_cu, 80.0, 0.3);
  // C: Delta V1 at the catch-up orbit's perilune (the test's RK4 from 1 s after the cutoff), within
  // 20 s (the CSM moves 0.1 deg/s there, its altitude 3 m in 20 s).
  const double t_c = num(cu, "t_after_s") + time_to_perilune_s(vec(cu, "r_csm_after_mci_m"), vec(cu, "v_csm_after_mci_mps"), 5000.0);
  std::printf("C: the catch-up perilune at %.1f s (the test's RK4); Delta V1 at %.1f s\n", t_c, num(burn, "t_ignition_s"));
  EXPECT_NEAR(num(burn, "t_ignition_s"), t_c, 20.0);

  // The search within its lead, Delta V1 as commanded, within the 455 fps budget and the
  // perilune limit (4.6 nm, the search's).
  EXPECT_LT(num(a, "t_search_done_s"), num(a, "t_ignition_planned_s")) << a.dump();
  EXPECT_NEAR(num(burn, "dv_fps"), num(burn, "dv_commanded_fps"), 1.5);  // 3 x the SPS cutoff's 0.5 fps sigma
  EXPECT_LE(num(a, "dvt_fps"), 455.0);

  // "At Point C, the CSM initiated its direct retrieval orbit (Delta V = 101 fps)" (+/- 5 fps: the
  // 5 % band of Figs. 9.9/9.11 on R-446's one number of the maneuver).
  r446::check("sec9_3_3_1_fig9_12.dv_c_fps", num(burn, "dv_fps"), 101.0, 5.0);
  // "an apolune (h_ap) of 12.3 nm, and perilune (h_per) of 4.6 nm" (+/- 1 nm and +/- 2 nm, Figs.
  // 9.9/9.11's bands), and the search's limit held.
  double ha = 0, hp = 0;
  apsides_nm(vec(burn, "r_csm_after_mci_m"), vec(burn, "v_csm_after_mci_mps"), ha, hp);
  std::printf("retrieval orbit: %.2f x %.2f nm (the CMC's perilune %.2f nm)\n", ha, hp, num(a, "perilune_alt_nm"));
  r446::check("sec9_3_3_1_fig9_12.apolune_nm", ha, 12.3, 1.0);
  r446::check("sec9_3_3_1_fig9_12.perilune_nm", hp, 4.6, 2.0);
  // The search's limit binds (R-446: "4.6 nm which is the minimum perilune altitude allowed by the
  // aim point determination program"): the CMC's perilune on its words at the limit (0.01 nm, a few
  // B22 m LSBs of the walk's bisection); the truth's within 0.3 nm of it (seed 1: 0.13 nm): the
  // impulse at t1 flown as a 5.4 s SPS burn from t1 on a fixed attitude (its centroid 2.7 s late,
  // 0.27 deg of arc) and the cutoff's 0.5 fps sigma, at 1 fps about 0.1 nm of perilune here.
  EXPECT_NEAR(num(a, "perilune_alt_nm"), 4.6, 0.01);
  EXPECT_NEAR(hp, num(a, "perilune_alt_nm"), 0.3);

  // Delta V1's coast by the test's own RK4: the intercept and D's altitude.
  const Coast k = coast(burn, num(a, "t_arrival_s") + 600.0);
  const V3 n = cross(vec(burn, "r_csm_after_mci_m"), vec(burn, "v_csm_after_mci_mps"));
  const double phi_truth = central_angle_deg(vec(burn, "r_csm_ignition_mci_m"), k.r_csm, n);
  std::printf("coast: closest %.3f nm at %.1f s (CMC T_A %.1f s), relative %.1f fps, LEM at %.2f nm, central angle %.2f deg\n",
              k.miss_nm, k.t_s, num(a, "t_arrival_s"), k.rel_speed_fps, k.lem_alt_nm, phi_truth);
  EXPECT_LT(k.miss_nm, 1.5);  // below what a 10 fps correction moves in the last ~900 s (Fig. 9.9's bound)
  EXPECT_NEAR(k.t_s, num(a, "t_arrival_s"), 60.0);
  // The CMC's central angle is to its T_A, the truth's to the closest approach: the two orbits
  // close at 114 fps nearly along the track, so the closest approach falls up to 60 s from T_A
  // (above); the angles agree within 1 deg plus the CSM's angular rate over that interval.
  const double rate_deg_s = 360.0 / (2.0 * kPi * std::sqrt(std::pow(norm(k.r_csm), 3) / kMu));
  EXPECT_NEAR(num(a, "central_angle_deg"), phi_truth, 1.0 + rate_deg_s * std::fabs(k.t_s - num(a, "t_arrival_s")));
  // "Point D on the LEM orbit (altitude of 8.37 nm)" (+/- 1 nm, Fig. 9.9's band).
  r446::check("sec9_3_3_1_fig9_12.d_altitude_nm", k.lem_alt_nm, 8.37, 1.0);

  // The terminal phase to 500 ft at -5 fps (7.6.1's +/- 1 fps).
  const Json& t = j["terminal"];
  ASSERT_EQ(t["thrust_periods"].size(), 2u) << t.dump();
  ASSERT_GT(num(t, "t_500ft_s"), 0.0) << t.dump();
  r446::check("sec9_3_3_1_fig9_12.rdot_500ft_fps", num(t, "rdot_500ft_fps"), -5.0, 1.0);
  // "a total Delta V requirement of 298 fps independent of nominal midcourse corrections": the
  // catch-up, Delta V1 and the terminal phase (+/- 15 fps, Fig. 9.11's: the Delta V1 and terminal
  // bands), within the 455 fps budget.
  const double total = num(cu, "dv_fps") + num(burn, "dv_fps") + num(t, "dv_fps");
  std::printf("total %.1f fps (catch-up %.1f + Delta V1 %.1f + terminal %.1f; midcourse %.1f)\n", total, num(cu, "dv_fps"),
              num(burn, "dv_fps"), num(t, "dv_fps"), num(j, "midcourse_dv_fps"));
  r446::check("sec9_3_3_1_fig9_12.total_dv_fps", total, 298.0, 15.0);
  EXPECT_NEAR(num(j, "total_dv_fps"), total + num(j, "midcourse_dv_fps"), 0.01);
  EXPECT_LE(num(j, "total_dv_fps"), 455.0);
}

// R-446: "the CSM retrieval orbit could have been initiated prior to the perilune Point C within a
// time interval of 10 minutes and still have kept the total Delta V requirement below 455 fps".
// The same flight with the aim point's t1 600 s before C (the search lead_s before it, after the
// catch-up injection): whether the CMC's search finds a retrieval orbit (1) within its limits
// (Delta V_T 455 fps, perilune 4.6 nm) and the total stays within 455 fps.
TEST(CsmRetrievalFig9_12, StartTenMinutesBeforeC) {
  const Json s = fly({"csm.cmc.retrieval.aim_point.t_ignition_s=6385.4"});
  const Json& j = s["csm_retrieval"];
  const bool found = j["aim_point"]["found"].get<bool>();
  std::printf("t1 = C - 600 s: aim point %s, total %.1f fps\n", found ? "found" : "not found", num(j, "total_dv_fps"));
  r446::check("sec9_3_3_1_fig9_12.start_c_minus_600s_found", found ? 1.0 : 0.0, 1.0, 0.0);
  if (found) {
    EXPECT_LE(num(j, "total_dv_fps"), 455.0);
  }
}

// A GOJAM at the catch-up injection (restart group 6): while it orients (phase 5: scheduled again,
// oriented again) and 2.3 s into its 5.3 s SPS burn (phase 6: the SPS cut off, the tail measured,
// the rest solved from the state that holds the part burned). The CMC's sensed injection stays the
// unrestarted one's within 1.5 fps (3 x the SPS cutoff's 0.5 fps sigma, the rest being one more
// cutoff), and the retrieval still closes to 500 ft within the 455 fps budget. (The report counts
// the rest of a cut injection as the next SPS burn: the sum is the CMC's RTCUDVM.)
TEST(CsmRetrievalFig9_12, RestartAtTheCatchUpInjection) {
  const Json base = fly();
  const double dv_cmc = num(base["csm_retrieval"]["catch_up"]["burn"], "dv_sensed_cmc_fps");
  for (const char* set : {"csm.cmc.gojam_at_s=[3470.0]", "csm.cmc.gojam_at_s=[3495.5]"}) {
    const Json s = fly({set});
    const Json& j = s["csm_retrieval"];
    EXPECT_EQ(num(s["csm_cmc"], "restarts_hardware"), 1.0) << set;
    EXPECT_TRUE(s["csm_cmc"]["alarms"].empty()) << set << s["csm_cmc"].dump();
    const double dv = num(j["catch_up"]["burn"], "dv_sensed_cmc_fps");
    std::printf("%s: the CMC's catch-up %.2f fps (unrestarted %.2f), total %.1f fps\n", set, dv, dv_cmc, num(j, "total_dv_fps"));
    EXPECT_NEAR(dv, dv_cmc, 1.5) << set;
    EXPECT_TRUE(j["aim_point"]["found"].get<bool>()) << set;
    ASSERT_GT(num(j["terminal"], "t_500ft_s"), 0.0) << set << j["terminal"].dump();
    EXPECT_LE(num(j, "total_dv_fps"), 455.0) << set;
  }
}

// Same scenario and seed, same bytes out (through the catch-up injection).
TEST(CsmRetrievalFig9_12, Deterministic) {
  const std::vector<std::string> sets{"duration_s=3560"};
  EXPECT_EQ(fly(sets).dump(), fly(sets).dump());
}

// Bad input: a clear error naming the key and what is wrong.
TEST(CsmRetrievalFig9_12, BadInputIsRefused) {
  const auto refused = [](const std::vector<std::string>& sets, const std::string& reason) {
    expect_load_refused(scenario_file(), sets, reason);
  };
  refused({"csm.cmc.retrieval.catch_up.perilune_ft=-5000.0"}, "csm.cmc.retrieval.catch_up.perilune_ft: must be within 10,000..300,000 ft");
  refused({"csm.cmc.retrieval.catch_up.t_ignition_s=0.0"}, "csm.cmc.retrieval.catch_up.t_ignition_s: must be within (0, 40000) s");
  refused({"csm.cmc.retrieval.catch_up.t_ignition_s=6700.0"}, "catch_up.t_ignition_s must come before the aim point's search");
  refused({"csm.cmc.retrieval.aim_point.enabled=false"}, "catch_up is followed by the aim point's search at C: enable aim_point");
}

}  // namespace
