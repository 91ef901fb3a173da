// R-446 Sec. 9.3.3.3, Figs. 9.13-9.15: the CSM's retrieval of the LEM in a low-altitude parking
// orbit (15.2 x 3.4 nm) inclined 2 deg to the CSM's plane, by the CSM's own aim point (the 5.4/8.2
// search with the roles swapped; the capability of test_csm_retrieval_fig9_9.cpp and
// test_csm_retrieval_fig9_11.cpp), flown on the bench: scenarios/r446/retrieval_fig9_13.yaml. At
// Point 1 the CSM is 109 deg before the node of the two planes and 8.5 deg ahead of the LEM; the CMC
// starts with the LEM's state 10 fps off (R-446's "orbital and injection velocity uncertainties"),
// marks, searches, burns Delta V1 on the SPS at Point 1, then the midcourse logic and the Fig. 9.8
// terminal phase. summary.json `csm_retrieval.aim_point`, judged from the truth.
//
// R-446's figures (9.3.3.3's text; Figs. 9.13-9.15 are not in our copy) and the truths:
//   - "A retrieval trajectory was initiated at Point 1 ... with a velocity correction of 121 fps":
//     the truth's sensed velocity over Delta V1;
//   - "Two CSM midcourse corrections were required": the SPS burns between Delta V1 and the
//     terminal phase (none below 10 fps);
//   - "The uncorrected point of closest approach for this trajectory was 7.7 nm": the test's own
//     two-body RK4 of both truths from 1 s after Delta V1's cutoff, no later burn;
//   - "the CSM retrieval orbit ... does not intersect the LEM orbit at its node with the original
//     CSM orbit, but 13 degrees beyond this point": the LEM truth (it coasts: the RK4 from the same
//     state) at the CMC's T_A, its angle from the ascending node of its plane on the CSM's original
//     plane (the MCI x-y plane, checked from the scenario);
//   - "The perilune altitude of this retrieval orbit is very low (3400 feet)": the test's conic of
//     the CSM truth after Delta V1;
//   - "the CSM achieved the terminal rendezvous at Points 4 and 5 ... at an altitude of 15.1 nm":
//     the LEM's altitude at the two terminal thrust periods' ignitions (the RK4);
//   - "two thrust periods (#4 and #5 of the overall retrieval operation)";
//   - "The overall retrieval Delta V requirement was 434 fps": the truth's SPS burns summed;
//   - the terminal phase to 500 ft at -5 fps (7.6.1, as Figs. 9.9 and 9.11).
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

std::string scenario_file() { return std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/retrieval_fig9_13.yaml"; }

Json fly(const std::vector<std::string>& sets = {}) { return fly_file(scenario_file(), sets); }

// The LEM truth at t (it makes no maneuver): the test's RK4 from its state 1 s after Delta V1.
V6 lem_at(const Json& burn, double t_s) {
  const V3 r = vec(burn, "r_lem_after_mci_m"), v = vec(burn, "v_lem_after_mci_mps");
  V6 s{r[0], r[1], r[2], v[0], v[1], v[2]};
  double t = num(burn, "t_after_s");
  while (t < t_s) {
    const double h = std::min(0.5, t_s - t);
    s = rk4(s, h);
    t += h;
  }
  return s;
}

double alt_nm(const V6& s) { return (norm(pos(s)) - kRadius) / kNm; }

TEST(CsmRetrievalFig9_13, ParkingOrbitRetrieval) {
  bench::Scenario sc = bench::load_scenario(scenario_file(), {});
  const Json s = bench::run_scenario(sc, bench::RunOptions{}).summary;
  ASSERT_TRUE(s.contains("csm_retrieval")) << s.dump();
  const Json& j = s["csm_retrieval"];
  std::printf("csm_retrieval: %s\n", j.dump(1).c_str());
  EXPECT_TRUE(s["csm_cmc"]["alarms"].empty()) << s["csm_cmc"].dump();
  EXPECT_EQ(num(s["csm_cmc"], "restarts_software"), 0.0);
  const Json& a = j["aim_point"];
  ASSERT_TRUE(a["found"].get<bool>()) << a.dump();
  const Json& burn = a["burn"];
  ASSERT_TRUE(burn.contains("dv_fps")) << a.dump();

  // The case's geometry (R-446's, set in the scenario): the CSM's original orbit is the MCI x-y
  // plane (the node below is taken on it), the LEM's 2 deg to it.
  const auto& c0 = sc.sim.csm.state;
  ASSERT_LT(std::abs(c0.r_mci_m[2]) + std::abs(c0.v_mci_mps[2]), 1e-6) << "the CSM's plane is the x-y plane";
  const V3 n_lem = cross(vec(burn, "r_lem_after_mci_m"), vec(burn, "v_lem_after_mci_mps"));
  const double incl_deg = std::acos(n_lem[2] / norm(n_lem)) * 180.0 / kPi;
  EXPECT_NEAR(incl_deg, 2.0, 0.01) << "the LEM's plane to the CSM's";
  const V3 node = cross(V3{0, 0, 1}, n_lem);  // the ascending node of the LEM's plane on the CSM's
  const auto beyond_node_deg = [&](const V3& r) {
    double u = std::atan2(dot(cross(node, r), n_lem) / norm(n_lem), dot(node, r)) * 180.0 / kPi;
    return u > 180.0 ? u - 360.0 : u;
  };
  // At Point 1: the CSM 109 deg before the node, the LEM 8.5 deg behind it (0.5 deg: the truths'
  // 8 s from ignition to 1 s after the cutoff, the CSM at 0.0488 deg/s, the LEM at 0.0544).
  const V3 r_ign = vec(burn, "r_csm_ignition_mci_m");
  EXPECT_NEAR(std::atan2(dot(cross(node, r_ign), V3{0, 0, 1}), dot(node, r_ign)) * 180.0 / kPi, -109.0, 0.1);
  EXPECT_NEAR(central_angle_deg(vec(burn, "r_lem_after_mci_m"), vec(burn, "r_csm_after_mci_m"), V3{0, 0, 1}), 8.5, 0.5);

  // The search: done before Point 1, Delta V1 at Point 1 (within 5 s of t1), as commanded; the
  // search's perilune above its floor (1000 ft: R-446's 3400 ft retrieval orbit must pass it).
  EXPECT_LT(num(a, "t_search_done_s"), num(a, "t_ignition_planned_s")) << a.dump();
  EXPECT_GE(num(burn, "t_ignition_s"), num(a, "t_ignition_planned_s") - 0.01);
  EXPECT_LE(num(burn, "t_ignition_s"), num(a, "t_ignition_planned_s") + 5.0);
  EXPECT_NEAR(num(burn, "dv_fps"), num(burn, "dv_commanded_fps"), 1.5);  // 3 x the SPS cutoff's 0.5 fps sigma
  EXPECT_GE(num(a, "perilune_alt_nm") * kNm / kFt, 1000.0 - 1.0);
  EXPECT_LE(num(a, "dvt_fps"), 455.0);

  // "a velocity correction of 121 fps" (+/- 5 fps: the band of Figs. 9.9 and 9.11's Delta V1).
  r446::check("sec9_3_3_3_fig9_13.dv1_fps", num(burn, "dv_fps"), 121.0, 5.0);
  // "very low (3400 feet)": the CSM truth's conic after Delta V1 (+/- 2000 ft: still "very low",
  // below 1 nm; the perilune's change over +/- 2.5 deg of the LEM's orientation, which R-446 does
  // not print: 4000 ft per 5 deg there, tools/proto/fig9_13_parking_retrieval.py). The scenario's
  // orientation was chosen so that the minimum-Delta V_T transfer on the true conics has 3449 ft:
  // what is measured here is how far the CMC's 10 fps LEM error moves it.
  double ha = 0, hp = 0;
  apsides_nm(vec(burn, "r_csm_after_mci_m"), vec(burn, "v_csm_after_mci_mps"), ha, hp);
  r446::check("sec9_3_3_3_fig9_13.perilune_ft", hp * kNm / kFt, 3400.0, 2000.0);

  // "The uncorrected point of closest approach for this trajectory was 7.7 nm": Delta V1's coast
  // by the test's own RK4 (+/- 1 nm: R-446's one draw of a 10 fps error; 1 nm is the miss of
  // 1.6 fps of ours, 6.2 nm per 10 fps).
  const Coast k = coast(burn, num(a, "t_arrival_s") + 600.0);
  std::printf("coast: closest %.3f nm at %.1f s (CMC T_A %.1f s), relative %.1f fps, LEM at %.2f nm\n", k.miss_nm, k.t_s,
              num(a, "t_arrival_s"), k.rel_speed_fps, k.lem_alt_nm);
  r446::check("sec9_3_3_3_fig9_13.uncorrected_miss_nm", k.miss_nm, 7.7, 1.0);
  EXPECT_NEAR(k.t_s, num(a, "t_arrival_s"), 120.0);

  // "not ... at its node ... but 13 degrees beyond this point": the LEM at the CMC's T_A (+/- 3
  // deg, the band of Figs. 9.9 and 9.11's central angles).
  const double u_deg = beyond_node_deg(pos(lem_at(burn, num(a, "t_arrival_s"))));
  std::printf("the LEM at T_A: %.2f deg beyond the node\n", u_deg);
  r446::check("sec9_3_3_3_fig9_13.intercept_beyond_node_deg", u_deg, 13.0, 3.0);

  // "Two CSM midcourse corrections were required" (exactly: a count).
  const double n_mid = static_cast<double>(j["midcourse"].size());
  EXPECT_EQ(n_mid, num(j, "corrections_made"));
  r446::check("sec9_3_3_3_fig9_13.midcourse_corrections", n_mid, 2.0, 0.0);

  // "two thrust periods (#4 and #5 ...) ... at an altitude of 15.1 nm": the LEM at each ignition
  // (+/- 0.3 nm: the LEM's altitude changes 0.3 nm over +/- 10 deg about its apolune, 15.2 nm).
  const Json& t = j["terminal"];
  const double n_term = static_cast<double>(t["thrust_periods"].size());
  r446::check("sec9_3_3_3_fig9_13.terminal_thrust_periods", n_term, 2.0, 0.0);
  ASSERT_EQ(t["thrust_periods"].size(), 2u) << t.dump();
  const double h4 = alt_nm(lem_at(burn, num(t["thrust_periods"][0], "t_ignition_s")));
  const double h5 = alt_nm(lem_at(burn, num(t["thrust_periods"][1], "t_ignition_s")));
  std::printf("terminal: the LEM at %.3f nm (#4), %.3f nm (#5)\n", h4, h5);
  r446::check("sec9_3_3_3_fig9_13.terminal4_alt_nm", h4, 15.1, 0.3);
  r446::check("sec9_3_3_3_fig9_13.terminal5_alt_nm", h5, 15.1, 0.3);
  // The first period at 5 nm (the schedule's first point, 0.1 nm: a SERVICER period at ~300 fps).
  EXPECT_NEAR(num(t["thrust_periods"][0], "range_at_ignition_ft") / (kNm / kFt), 5.0, 0.3);

  // The terminal phase to 500 ft at -5 fps (+/- 1 fps, 7.6.1).
  ASSERT_GT(num(t, "t_500ft_s"), 0.0) << t.dump();
  r446::check("sec9_3_3_3_fig9_13.rdot_500ft_fps", num(t, "rdot_500ft_fps"), -5.0, 1.0);
  // "The overall retrieval Delta V requirement was 434 fps" (+/- 15 fps: the Delta V1 and
  // terminal bands of Fig. 9.11), within the 455 fps budget.
  r446::check("sec9_3_3_3_fig9_13.total_dv_fps", num(j, "total_dv_fps"), 434.0, 15.0);
  EXPECT_LE(num(j, "total_dv_fps"), 455.0);
  std::printf("total %.1f fps: Delta V1 %.1f, midcourse %.1f, terminal %.1f\n", num(j, "total_dv_fps"), num(burn, "dv_fps"),
              num(j, "midcourse_dv_fps"), num(t, "dv_fps"));
}

// Same scenario and seed, same bytes out (through the search and Delta V1).
TEST(CsmRetrievalFig9_13, Deterministic) {
  const std::vector<std::string> sets{"duration_s=650"};
  EXPECT_EQ(fly(sets).dump(), fly(sets).dump());
}

}  // namespace
