// R-446 Sec. 9.3.3.1, Fig. 9.11: the limiting direct retrieval after a LEM abort on the Hohmann
// descent, by the CSM's own aim point (the 5.4/8.2 search with the roles swapped; the capability
// of test_csm_retrieval_fig9_9.cpp), flown on the bench: scenarios/r446/retrieval_fig9_11.yaml.
// The LEM is injected at A on the Hohmann descent and makes no maneuver; the CMC tracks it from A,
// searches lead_s before B' (600 s before the LEM's perilune, the LEM 5.6 deg ahead), burns Delta
// V1 on the SPS at B', then the midcourse logic and the Fig. 9.8 terminal phase. summary.json
// `csm_retrieval.aim_point`, judged from the truth.
//
// R-446's figures (9.3.3.1's text; Fig. 9.11 is not in our copy) and the truths:
//   - "the retrieval trajectory required a 106.5 fps initial CSM velocity maneuver": the truth's
//     sensed velocity over the burn;
//   - "a trajectory that covered 280 deg with a perilune of 10.7 nm and an apolune of 81.5 nm":
//     the test's own conic of the CSM truth after the burn, the central angle from the CSM truth at
//     ignition to the test's own two-body RK4 closest approach;
//   - "The terminal rendezvous would occur at Point C and require 346 fps terminal maneuver Delta
//     V": the RK4 closing speed at C, and the truth's terminal SPS Delta V;
//   - "The total CSM Delta V for this retrieval case was very close to the 455 fps limit".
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

std::string scenario_file() { return std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/retrieval_fig9_11.yaml"; }

Json fly(const std::vector<std::string>& sets = {}) { return fly_file(scenario_file(), sets); }

TEST(CsmRetrievalFig9_11, LimitingDirectRetrieval) {
  const Json s = fly();
  ASSERT_TRUE(s.contains("csm_retrieval")) << s.dump();
  const Json& j = s["csm_retrieval"];
  std::printf("csm_retrieval: %s\n", j.dump(1).c_str());
  EXPECT_TRUE(s["csm_cmc"]["alarms"].empty()) << s["csm_cmc"].dump();
  EXPECT_EQ(num(s["csm_cmc"], "restarts_software"), 0.0);
  const Json& a = j["aim_point"];
  ASSERT_TRUE(a["found"].get<bool>()) << a.dump();
  const Json& burn = a["burn"];
  ASSERT_TRUE(burn.contains("dv_fps")) << a.dump();

  // The case's geometry (R-446's, set in the scenario): the LEM 5.6 deg ahead of the CSM at B'.
  const V3 r_ign = vec(burn, "r_csm_ignition_mci_m");
  const V3 r_lem = vec(burn, "r_lem_after_mci_m");
  const V3 n = cross(vec(burn, "r_csm_after_mci_m"), vec(burn, "v_csm_after_mci_mps"));
  const double lead_deg = central_angle_deg(r_ign, r_lem, n);
  EXPECT_NEAR(lead_deg, 5.6, 0.5) << "the LEM's lead at B' (0.5 deg: its 11 s from ignition to 1 s after the cutoff)";

  // The search within the lead, Delta V1 at B' (within 5 s of t1), as commanded.
  EXPECT_LT(num(a, "t_search_done_s"), num(a, "t_ignition_planned_s")) << a.dump();
  EXPECT_GE(num(burn, "t_ignition_s"), num(a, "t_ignition_planned_s") - 0.01);
  EXPECT_LE(num(burn, "t_ignition_s"), num(a, "t_ignition_planned_s") + 5.0);
  EXPECT_NEAR(num(burn, "dv_fps"), num(burn, "dv_commanded_fps"), 1.5);  // 3 x the SPS cutoff's 0.5 fps sigma
  // The limit: the CMC's Delta V_T within the 455 fps budget (the search's limit).
  EXPECT_LE(num(a, "dvt_fps"), 455.0);

  // "a 106.5 fps initial CSM velocity maneuver" (+/- 5 fps: Fig. 9.9's 5 % band on R-446's one
  // number of the case).
  r446::check("sec9_3_3_1_fig9_11.dv1_fps", num(burn, "dv_fps"), 106.5, 5.0);
  // "perilune of 10.7 nm and an apolune of 81.5 nm" (+/- 2 nm and +/- 1 nm, Fig. 9.9's bands).
  double ha = 0, hp = 0;
  apsides_nm(vec(burn, "r_csm_after_mci_m"), vec(burn, "v_csm_after_mci_mps"), ha, hp);
  r446::check("sec9_3_3_1_fig9_11.apolune_nm", ha, 81.5, 1.0);
  r446::check("sec9_3_3_1_fig9_11.perilune_nm", hp, 10.7, 2.0);
  EXPECT_GE(hp, 4.6 - 0.1);  // the search's perilune limit

  // Delta V1's coast by the test's own RK4: the intercept, the central angle, the closing speed.
  const Coast k = coast(burn, num(a, "t_arrival_s") + 600.0);
  const double phi_truth = central_angle_deg(r_ign, k.r_csm, n);
  std::printf("coast: closest %.3f nm at %.1f s (CMC T_A %.1f s), relative %.1f fps, LEM at %.2f nm, central angle %.2f deg\n",
              k.miss_nm, k.t_s, num(a, "t_arrival_s"), k.rel_speed_fps, k.lem_alt_nm, phi_truth);
  EXPECT_LT(k.miss_nm, 1.5);  // below what a 10 fps correction moves in the last ~900 s (Fig. 9.9's bound)
  EXPECT_NEAR(k.t_s, num(a, "t_arrival_s"), 60.0);
  EXPECT_NEAR(num(a, "central_angle_deg"), phi_truth, 1.0);
  // "covered 280 deg" (+/- 3 deg, Fig. 9.9's band).
  r446::check("sec9_3_3_1_fig9_11.central_angle_deg", phi_truth, 280.0, 3.0);
  // "require 346 fps terminal maneuver Delta V": the closing speed at C on Delta V1's coast
  // (+/- 10 fps, Fig. 9.9's), and the terminal phase's SPS Delta V as flown (the same band).
  r446::check("sec9_3_3_1_fig9_11.closing_fps", k.rel_speed_fps, 346.0, 10.0);
  const Json& t = j["terminal"];
  ASSERT_EQ(t["thrust_periods"].size(), 2u) << t.dump();
  r446::check("sec9_3_3_1_fig9_11.terminal_dv_fps", num(t, "dv_fps"), 346.0, 10.0);
  ASSERT_GT(num(t, "t_500ft_s"), 0.0) << t.dump();
  r446::check("sec9_3_3_1_fig9_11.rdot_500ft_fps", num(t, "rdot_500ft_fps"), -5.0, 1.0);
  // "very close to the 455 fps limit": R-446's own figures summed, 106.5 + 346 = 452.5 fps
  // (+/- 15 fps: the Delta V1 and terminal bands), and within it.
  r446::check("sec9_3_3_1_fig9_11.total_dv_fps", num(j, "total_dv_fps"), 452.5, 15.0);
  EXPECT_LE(num(j, "total_dv_fps"), 455.0);
  std::printf("total %.1f fps of the 455 fps budget\n", num(j, "total_dv_fps"));
}

// Same scenario and seed, same bytes out (through the search and Delta V1).
TEST(CsmRetrievalFig9_11, Deterministic) {
  const std::vector<std::string> sets{"duration_s=2950"};
  EXPECT_EQ(fly(sets).dump(), fly(sets).dump());
}

}  // namespace
