// The CSM's monitoring navigation (issue 16 item 2; R-446 7.7, 9.2; docs/csm-computer.md): on
// R-446 Fig. 7.30 case 1's standard ascent (scenarios/r446/cmc_monitor_case01.yaml: the LGC's P20
// and the CMC's cmc_monitor, no corrections), the CMC's estimate of the LEM and the LGC's agree
// within their navigation sigmas (each filter's own sqrt(trace E_rr), RSS), and each is within its
// sigmas of the truth. The truth (LEM_TRUTH) is read here only, never by the computers. The two
// computers mark at their own times: the LGC's estimate is carried to the CMC's mark time by a
// textbook two-body RK4 written here (a different integrator from either computer's Kepler), over
// less than a mark interval.
#include <gtest/gtest.h>

#include <lgcb/lgc_downlink_t.hpp>
#include <lgcb/truth_state_t.hpp>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "sim/core/units.hpp"
#include "tests/tools/cmc_monitor_truths.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

using namespace cmc_monitor_truths;
using sim::units::kFtToM;


TEST(CmcMonitor, TheTwoComputersAgreeWithinTheirSigmasAndEachWithTheTruth) {
  auto sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/cmc_monitor_case01.yaml", {});
  std::map<std::int64_t, std::pair<V3, V3>> truth;  // LEM, by frame time
  std::vector<Estimate> lgc, cmc;
  bench::RunOptions ro;
  ro.on_bus = [&](bus::Bus& b) {
    b.subscribe<lgcb::truth_state_t>("LEM_TRUTH", [&](const lgcb::truth_state_t& m) {
      truth[m.t_ns] = {V3(m.r_mci_m[0], m.r_mci_m[1], m.r_mci_m[2]), V3(m.v_mci_mps[0], m.v_mci_mps[1], m.v_mci_mps[2])};
    });
    b.subscribe<lgcb::lgc_downlink_t>("LEM_DOWNLINK", [&](const lgcb::lgc_downlink_t& m) {
      if (value(m, "MARKCNT") < 1) return;
      const Estimate e = estimate(m, "RNMARK", "VNMARK", "TMARK", "SIGPOS", "SIGVEL");
      if (lgc.empty() || lgc.back().t_s != e.t_s) lgc.push_back(e);
    });
    b.subscribe<lgcb::lgc_downlink_t>("CSM_DOWNLINK", [&](const lgcb::lgc_downlink_t& m) {
      if (value(m, "CMMARKS") < 1) return;
      const Estimate e = estimate(m, "CMRLEM", "CMVLEM", "CMTMARK", "CMSIGP", "CMSIGV");
      if (cmc.empty() || cmc.back().t_s != e.t_s) cmc.push_back(e);
    });
  };
  const auto s = bench::run_scenario(sc, ro).summary;
  ASSERT_GE(cmc.size(), 25u) << s["csm_cmc"].dump(2);
  ASSERT_GE(lgc.size(), 25u);
  EXPECT_EQ(s["csm_cmc"]["values"]["CMMISS"].get<double>(), 0);
  const auto truth_at = [&](double t_s) { return truth.at(sim::from_seconds(t_s)); };
  int compared = 0;
  double worst_agree = 0, worst_cmc = 0, worst_lgc = 0;
  for (const Estimate& c : cmc) {
    // The CMC's estimate against the truth at its mark, within 3 of its own sigmas.
    const auto [rt, vt] = truth_at(c.t_s);
    const double e_c = (c.r_m - rt).norm();
    EXPECT_LT(e_c, 3 * c.sigma_pos_m) << "CMC at " << c.t_s << " s";
    worst_cmc = std::max(worst_cmc, e_c / c.sigma_pos_m);
    // The LGC's latest estimate before it, carried to the CMC's mark time.
    const Estimate* l = nullptr;
    for (const Estimate& x : lgc)
      if (x.t_s <= c.t_s) l = &x;
    if (l == nullptr) continue;
    const auto [rl, vl] = rk4(l->r_m, l->v_mps, c.t_s - l->t_s);
    const double sig = std::hypot(c.sigma_pos_m, l->sigma_pos_m);
    const double d = (rl - c.r_m).norm();
    EXPECT_LT(d, 3 * sig) << "CMC - LGC at " << c.t_s << " s";
    worst_agree = std::max(worst_agree, d / sig);
    ++compared;
    std::printf("t %7.1f  CMC-truth %8.1f ft (sigma %8.1f)  LGC-truth %8.1f ft (sigma %8.1f)  CMC-LGC %8.1f ft\n", c.t_s,
                e_c / kFtToM, c.sigma_pos_m / kFtToM, (rl - rt).norm() / kFtToM, l->sigma_pos_m / kFtToM, d / kFtToM);
  }
  for (const Estimate& l : lgc) {
    const auto [rt, vt] = truth_at(l.t_s);
    const double e_l = (l.r_m - rt).norm();
    EXPECT_LT(e_l, 3 * l.sigma_pos_m) << "LGC at " << l.t_s << " s";
    worst_lgc = std::max(worst_lgc, e_l / l.sigma_pos_m);
  }
  EXPECT_GE(compared, 25);
  std::printf("worst |CMC - LGC| / sigma %.2f, CMC / its sigma %.2f, LGC / its sigma %.2f over %d marks\n", worst_agree,
              worst_cmc, worst_lgc, compared);
  // The summary's judgement of the CMC is the same figure as the test's at its last mark.
  const auto [rt, vt] = truth_at(cmc.back().t_s);
  EXPECT_NEAR(s["csm_cmc"]["lem_position_error_ft"].get<double>(), (cmc.back().r_m - rt).norm() / kFtToM, 0.01);
}

TEST(CmcMonitor, TheLemIsTheSameWithOrWithoutTheCsmMonitoringIt) {
  // The second method for the LEM's side: the same run without the CSM's computer and sensors.
  // The CMC turns the CSM to track the LEM; the LEM's radar sees the CSM's transponder, not its
  // attitude, and the computers share no words, so the LGC's downlink is unchanged to the bit.
  const std::string f = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/cmc_monitor_case01.yaml";
  auto with = bench::load_scenario(f, {"duration_s=600"});
  auto without = bench::load_scenario(f, {"duration_s=600", "csm.cmc.enabled=false", "csm.rr.enabled=false", "csm.cdu.enabled=false",
                                          "csm.imu.enabled=false"});
  bench::RunOptions ro;
  const auto a = bench::run_scenario(with, ro).summary;
  const auto b = bench::run_scenario(without, ro).summary;
  ASSERT_TRUE(a.contains("csm_cmc"));
  EXPECT_FALSE(b.contains("csm_cmc"));
  EXPECT_EQ(a["lem_lgc"].dump(), b["lem_lgc"].dump());
}

// ---- the disagreement flag (item 3) ----

struct FlagRun {
  nlohmann::ordered_json summary;
  double first_cmc_flag_s = -1, first_lgc_flag_s = -1;  // first downlink showing MONFLAG = 1
  double last_cmc_compare_s = -1;
  struct Compared {
    double t_s, dist_ft, report_t_s;  // TMONFLAG, MONDIST, and the LGC report's epoch (TLEM) it used
    double threshold_ft;              // CMDISTH
  };
  std::vector<Compared> cmc_dist;
  std::vector<Estimate> lgc, cmc;
};

FlagRun flag_run(std::vector<std::string> sets) {
  auto sc = bench::load_scenario(std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/cmc_monitor_flag_case01.yaml", sets);
  FlagRun f;
  bench::RunOptions ro;
  ro.on_bus = [&](bus::Bus& b) {
    b.subscribe<lgcb::lgc_downlink_t>("LEM_DOWNLINK", [&](const lgcb::lgc_downlink_t& m) {
      if (value(m, "MONFLAG") == 1 && f.first_lgc_flag_s < 0) f.first_lgc_flag_s = sim::to_seconds(m.t_ns);
      if (value(m, "MARKCNT") < 1) return;
      const Estimate e = estimate(m, "RNMARK", "VNMARK", "TMARK", "SIGPOS", "SIGVEL");
      if (f.lgc.empty() || f.lgc.back().t_s != e.t_s) f.lgc.push_back(e);
    });
    b.subscribe<lgcb::lgc_downlink_t>("CSM_DOWNLINK", [&](const lgcb::lgc_downlink_t& m) {
      if (value(m, "MONFLAG") == 1 && f.first_cmc_flag_s < 0) f.first_cmc_flag_s = sim::to_seconds(m.t_ns);
      const double t = value(m, "TMONFLAG");
      if (t > 0 && (f.cmc_dist.empty() || f.cmc_dist.back().t_s != t)) f.cmc_dist.push_back({t, value(m, "MONDIST"), value(m, "TLEM"), value(m, "CMDISTH")});
      if (value(m, "CMMARKS") < 1) return;
      const Estimate e = estimate(m, "CMRLEM", "CMVLEM", "CMTMARK", "CMSIGP", "CMSIGV");
      if (f.cmc.empty() || f.cmc.back().t_s != e.t_s) f.cmc.push_back(e);
    });
  };
  f.summary = bench::run_scenario(sc, ro).summary;
  return f;
}

TEST(CmcMonitorFlag, TheNominalCoastIsNeverFlaggedAndTheCmcsDistanceIsTheTestsOwn) {
  const FlagRun f = flag_run({});
  const auto& c = f.summary["csm_cmc"]["values"];
  EXPECT_GE(c["CMCMPCNT"].get<double>(), 30);
  EXPECT_EQ(c["CMDISCNT"].get<double>(), 0);
  EXPECT_LT(f.first_cmc_flag_s, 0);
  EXPECT_LT(f.first_lgc_flag_s, 0);
  // The flags reached the LGC: its downlink carries the CMC's last judgement.
  const auto& l = f.summary["lem_lgc"]["values"];
  EXPECT_GT(l["TMONFLAG_s"].get<double>(), 2100 - 60 - 25);
  EXPECT_EQ(l["UPRJCCC"].get<double>() + l["UPRJFMT"].get<double>() + l["UPRJTRN"].get<double>() + l["UPRJSUM"].get<double>() +
                l["UPRJSEQ"].get<double>(),
            0);
  // The CMC's distance (its words: the LGC's last report carried by Kepler) against the test's
  // (the LGC's last mark-time estimate before that report, carried by RK4 in double to the CMC's
  // mark): the report is that estimate carried on by SERVICER (2 s Average-G steps, RLEM's B27
  // words: half a metre), so the two are the same distance to within a few feet.
  int checked = 0;
  double worst_ft = 0;
  double worst_ratio = 0;
  for (const auto& [t, dist_ft, report_t, thr_ft] : f.cmc_dist) {
    worst_ratio = std::max(worst_ratio, dist_ft / thr_ft);
    const Estimate* cm = nullptr;
    for (const Estimate& x : f.cmc)
      if (std::fabs(x.t_s - t) < 1e-6) cm = &x;
    const Estimate* lg = nullptr;
    for (const Estimate& x : f.lgc)
      if (x.t_s <= report_t) lg = &x;
    if (cm == nullptr || lg == nullptr) continue;
    const auto [rl, vl] = rk4(lg->r_m, lg->v_mps, t - lg->t_s);
    const double d_ft = (rl - cm->r_m).norm() / kFtToM;
    EXPECT_NEAR(dist_ft, d_ft, 10.0) << "comparison at " << t << " s";
    worst_ft = std::max(worst_ft, std::fabs(d_ft - dist_ft));
    ++checked;
  }
  std::printf("worst |MONDIST - test's distance| %.2f ft over %d comparisons; largest MONDIST / CMDISTH %.2f\n", worst_ft,
              checked, worst_ratio);
  EXPECT_GE(checked, 20);
}

TEST(CmcMonitorFlag, AWrongLgcStateIsFlaggedOnBothDownlinksWithinTwoMarkCycles) {
  // 10 km added to the LGC's LEM position once at 900 s (about 4 of the LGC's sigmas there); the
  // run ends at 1200 s.
  const FlagRun f = flag_run({"duration_s=1200", "lem.lgc.state_fault.at_s=900", "lem.lgc.state_fault.dr_m=[10000,0,0]"});
  const double cycle_s = 60.0;
  ASSERT_GT(f.first_cmc_flag_s, 900.0) << "no flag before the fault";
  EXPECT_LE(f.first_cmc_flag_s - 900.0, 2 * cycle_s);
  ASSERT_GT(f.first_lgc_flag_s, 900.0);
  EXPECT_LE(f.first_lgc_flag_s - 900.0, 2 * cycle_s);
  std::printf("fault at 900 s: flagged by the CMC at %.2f s, on the LGC's downlink at %.2f s\n", f.first_cmc_flag_s,
              f.first_lgc_flag_s);
  for (const auto& c : f.cmc_dist)
    if (c.t_s > 840) std::printf("  compared at %.2f s (report of %.2f s): MONDIST %.0f ft, threshold %.0f ft\n", c.t_s, c.report_t_s, c.dist_ft, c.threshold_ft);
  EXPECT_GE(f.summary["csm_cmc"]["values"]["CMDISCNT"].get<double>(), 1);
}

}  // namespace
