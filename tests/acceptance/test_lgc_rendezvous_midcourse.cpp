// R-446 Fig. 7.30 case 1 on the bench (scenarios/r446/p20_case01.yaml): P20 in the emulated LGC
// navigates with the RR after the standard ascent injection (Fig. 7.26, Fig. 7.27's errors, 5 mr
// actual angle bias), decides the midcourse corrections after every mark cycle (SVC ratio 0.3, the
// 180 +/- 20 deg band, the final correction at 25 nm) and flies them with the +X RCS jets; the
// truth's RCS model applies them.
//
// Truths:
//  - the target section against the Fig. 7.26 geometry rebuilt by the double harness
//    (make_geometry, tests/acceptance/test_rndz_mid_support.hpp);
//  - R-446's case 1 (3 corrections, 27 fps total, final miss 225 ft) and the double harness's
//    case-1 ensemble (100 draws of the radar noise and pointing errors, the same as
//    test_rndz_mid_cases.cpp flies): decision times, total Delta-V, final miss;
//  - the final miss measured on the truth: both truth states at the end of the run flown on by the
//    harness's own two-body RK4 to the closest approach (not the LGC's or the truth sim's code).
// Tolerances. One bench run is one draw of the radar noise and the pointing errors, like R-446's
// single simulation. The harness test holds R-446's value to the central 95 % of the harness
// ensemble; the bench run is held to the same band (if the bench flies what the harness flies, it
// is one more sample of that distribution). The number of corrections must be the harness's modal
// count and R-446's; SVC can fire only at a mark, so each SVC decision must fall within one mark
// interval (60 s) of the harness's median time, and the final within 10 s of its 25 nm crossing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/acceptance/test_rndz_mid_support.hpp"
#include "tests/acceptance/test_summary_state.hpp"
#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

using namespace rndz_mid;

const std::string kScenario = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/p20_case01.yaml";
const std::string kCase = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/rendezvous/fig7_30_case01.yaml";

// R-446 Fig. 7.30 case 1.
constexpr int kR446Corrections = 3;
constexpr double kR446TotalDvFps = 27.0, kR446MissFt = 225.0;
constexpr int kHarnessSeeds = 100;

nlohmann::ordered_json fly(std::vector<std::string> sets = {}) {
  bench::Scenario sc = bench::load_scenario(kScenario, sets);
  return bench::run_scenario(sc, bench::RunOptions{}).summary;
}

const Ensemble& harness() {
  static const Ensemble e = run_ensemble(load_case(kCase), kHarnessSeeds);
  return e;
}

TEST(LgcRendezvousMidcourse, TargetIsTheFig7_26Reference) {
  const MidcourseCaseSpec c = load_case(kCase);
  const Geometry geo = make_geometry(c.geometry, c.mu.lgc_mu_m3ps2);
  const bench::Scenario sc = bench::load_scenario(kScenario, {});
  const auto& tg = sc.lem.lgc.rendezvous.midcourse.target;
  EXPECT_NEAR(tg.t_arrival_s, geo.t_arrival_s, 1e-3);
  EXPECT_EQ(tg.t_injection_s, 0.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(tg.r_ref0_mci_m[k], geo.lem0.r[k], 0.01);
    EXPECT_NEAR(tg.v_ref0_mci_mps[k], geo.lem0.v[k], 1e-5);
  }
  // The aim point comes from the CSM ephemeris: the loaded CSM state at T_A is Fig. 7.26's aim
  // point (80 nm on +x).
  ASSERT_EQ(tg.aim_point, lgc::programs::AimPointSource::csm_ephemeris);
  const auto& load = sc.lem.lgc.load;
  const CsmEphemeris eph{{{load.csm.r_mci_m[0], load.csm.r_mci_m[1], load.csm.r_mci_m[2]},
                          {load.csm.v_mci_mps[0], load.csm.v_mci_mps[1], load.csm.v_mci_mps[2]}},
                         c.mu.lgc_mu_m3ps2};
  const V3 aim = from_vec(eph.at(tg.t_arrival_s).r_cm_m);
  EXPECT_LT(norm(sub(aim, geo.r_aim)), 1.0);
  const auto& mc = sc.lem.lgc.rendezvous.midcourse;
  EXPECT_TRUE(mc.enabled);
  EXPECT_EQ(mc.logic.schedule, lgc::rendezvous::MidcourseSchedule::svc);
  EXPECT_EQ(mc.logic.ratio, c.midcourse.ratio);
  EXPECT_EQ(mc.logic.band_deg, c.midcourse.band_deg);
  EXPECT_EQ(mc.logic.final_range_nm, c.midcourse.final_range_nm);
  EXPECT_EQ(sc.sim.lem.rcs.thrust_misalignment_mr, c.execution.pointing_error_mr);  // the truth's, Fig. 7.27
  EXPECT_EQ(mc.rcs_jets, 0x1111);  // jets 0, 4, 8, 12: thrust +X (sim/truth/rcs.hpp)
}

void check_case1(const char* name, const nlohmann::ordered_json& s) {
  const auto& r = s["lem_rendezvous"];
  const auto& cs = r["corrections"];
  const Ensemble& h = harness();
  const int modal = h.modal_corrections();

  // The truth's closest approach after the last correction (the run ends after it).
  const Approach ca = closest_approach(final_state(s, "lem"), final_state(s, "csm"), 4.904e12, 1500.0, 2.0);
  const double t_end = s["vehicles"]["lem"]["final"]["t_s"].get<double>();
  const double miss_ft = ca.miss_m / kFtToM;

  const auto dv = h.total_dv_fps(), miss = h.final_miss_ft();
  std::printf("R-446 Fig. 7.30 case 1 on the bench (%s):\n", name);
  std::printf("  correction  decision_s  ignition_s  kind         commanded_fps  measured_fps  pointing_mr   harness t_s, rms fps\n");
  double total = 0;
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const auto& c = cs[k];
    total += c[4].get<double>();
    const bool in_h = static_cast<int>(k) < modal;
    std::printf("  %zu           %8.1f    %8.1f    %-12s %8.2f       %8.2f     %6.1f        %7.0f  %5.1f\n", k + 1,
                c[0].get<double>(), c[1].get<double>(), c[2].get<std::string>().c_str(), c[3].get<double>(),
                c[4].get<double>(), c[5].get<double>(), in_h ? h.median_time_s(static_cast<int>(k)) : 0.0,
                in_h ? h.rms_dv_fps(static_cast<int>(k)) : 0.0);
  }
  std::printf("  corrections %zu (R-446 %d, harness modal %d)\n", cs.size(), kR446Corrections, modal);
  std::printf("  total Delta-V %.1f fps (R-446 %.1f; harness median %.1f, 95%% %.1f..%.1f)\n", total, kR446TotalDvFps,
              Ensemble::quantile(dv, 0.5), Ensemble::quantile(dv, 0.025), Ensemble::quantile(dv, 0.975));
  std::printf("  final miss %.0f ft at %.1f s (R-446 %.0f; harness median %.0f, 95%% %.0f..%.0f)\n", miss_ft,
              t_end + ca.t_s, kR446MissFt, Ensemble::quantile(miss, 0.5), Ensemble::quantile(miss, 0.025),
              Ensemble::quantile(miss, 0.975));
  std::printf("  marks %d, mark cycles skipped for a correction %d\n", r["marks_taken"].get<int>(),
              r["midcourse_marks_skipped"].get<int>());

  ASSERT_EQ(static_cast<int>(cs.size()), modal);
  EXPECT_EQ(modal, kR446Corrections);
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const bool last = k + 1 == cs.size();
    EXPECT_EQ(cs[k][2].get<std::string>(), last ? "final_range" : "svc") << k;
    EXPECT_NEAR(cs[k][0].get<double>(), h.median_time_s(static_cast<int>(k)), last ? 10.0 : 60.0) << k;
    // The Waitlist cutoff from the measured acceleration: one centisecond at 1.2 fps^2 plus the
    // PIPAs' 1 cm/s per axis (0.06 fps RSS over three axes).
    EXPECT_NEAR(cs[k][4].get<double>(), cs[k][3].get<double>(), 0.1) << k;
  }
  EXPECT_LT(t_end, ca.t_s + t_end);  // the closest approach is ahead of the run's end
  EXPECT_GT(total, Ensemble::quantile(dv, 0.025));
  EXPECT_LT(total, Ensemble::quantile(dv, 0.975));
  EXPECT_GT(miss_ft, Ensemble::quantile(miss, 0.025));
  EXPECT_LT(miss_ft, Ensemble::quantile(miss, 0.975));
  EXPECT_EQ(r["mark_cycles_missed"].get<int>(), 0);
  EXPECT_EQ(s["lem_lgc"]["alarms"].size(), 0u);
  EXPECT_EQ(s["lem_lgc"]["restarts_software"].get<int>(), 0);
  EXPECT_EQ(s["lem_lgc"]["restarts_hardware"].get<int>(), 0);
}

TEST(LgcRendezvousMidcourse, Case1OnTheBench) { check_case1("P20 in the LGC, flight arithmetic", fly()); }

// The same with the navigator's W in double (ScaledNavigator<RefArith>): the mark times, and so
// the RR noise, differ by the time of lock; the same bands apply.
TEST(LgcRendezvousMidcourse, Case1OnTheBenchReference) {
  check_case1("P20 in the LGC, reference arithmetic", fly({"lem.lgc.rendezvous.arithmetic=reference"}));
}

// Without the truth's 10 mr thrust misalignment: what the attitude path itself leaves (CALCGA in fixed point, the CDU
// drive and its count, the settle threshold), seen by the PIPAs. Bound: the 1 mr settle threshold
// and CALCGA's rounding (2 mr together), plus the direction's quantisation by the PIPA counts:
// a burn's counts on an axis are the difference of two floors of the integrated velocity
// (imu_model/pipa.hpp keeps the remainder), so each axis errs by less than one 1 cm/s count,
// sqrt(3) / N rad for a change of N counts. (This bound read half a count per axis, 0.87 / N,
// which is a rounding's; the final correction of 1.84 fps, 56 counts, showed 18.1 mr against it.)
TEST(LgcRendezvousMidcourse, AttitudePathPointing) {
  const nlohmann::ordered_json s = fly({"sim.lem.rcs.thrust_misalignment_mr=0"});
  const auto& cs = s["lem_rendezvous"]["corrections"];
  ASSERT_GE(cs.size(), 2u);
  for (std::size_t k = 0; k < cs.size(); ++k) {
    const double counts = cs[k][4].get<double>() * kFtToM * 100.0;
    const double bound_mr = 2.0 + 1000.0 * std::sqrt(3.0) / counts;
    std::printf("  correction %zu: %.2f fps, pointing %.2f mr (bound %.1f mr)\n", k + 1, cs[k][4].get<double>(),
                cs[k][5].get<double>(), bound_mr);
    EXPECT_LT(cs[k][5].get<double>(), bound_mr) << k;
  }
}

}  // namespace
