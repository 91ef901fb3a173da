// P20 on the LGC's words against its double twins over the whole chain
// (scenarios/r446/chain_fig7_34.yaml: P12's ascent, P20's marks, its midcourse corrections to
// 25 nm and the terminal phase to 500 ft), 8 seeds. The flight WordNavigator<FlightArith> and the twin WordNavigator<RefArith>
// (the same template, lgc/rendezvous/word_navigator.hpp) take at every mark cycle the same
// pre-mark words and the same measured words (lem.lgc.rendezvous.twin,
// lgc/programs/rendezvous_instruments.hpp).
//
// Truth: the twin is the second method; its post-mark estimate minus the flight's must lie within
// what the flight words' scales allow per cycle (TWBNDR/TWBNDV: the gain chain's roundings as
// rendezvous_instruments.hpp derives them, plus the geometry's, which tests/lgc/test_rndz_words.cpp
// measures). Held at every mark the twin takes (the midcourse phase: the terminal phase is off
// here), at any range: the measurement scale of each mark is chosen from its b-vector, so the
// 42 km limit of the fixed angle scale no longer applies. The flight E stays positive definite
// (EIGMIN > 2^-40). The midcourse decisions are compared with their own double twin (below), each
// correction's Delta-V-hat at ignition with the same Lambert in double on the same words, and the
// terminal phase's decisions and cutoffs with TerminalProgramOn<RefArith> riding behind the
// flight program (lgc/programs/terminal_twin.hpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "tools/lgc-bench/run.hpp"
#include "tools/lgc-bench/scenario.hpp"

namespace {

const std::string kScenario = std::string(LGCB_SOURCE_DIR) + "/scenarios/r446/chain_fig7_34.yaml";

TEST(LgcChainTwin, FlightNavigationAgainstItsDoubleTwinOverTheChain) {
  double worst_r = 0, worst_v = 0, worst_dr_ft = 0, worst_dv_fps = 0, worst_dec = 0, worst_mc_fps = 0, worst_cut = 0, worst_cut_s = 0;
  int straddles = 0, stopped = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    bench::Scenario sc = bench::load_scenario(kScenario, {"log.enabled=false", "lem.lgc.rendezvous.twin=true"});
    sc.seed = seed;
    const auto s = bench::run_scenario(sc, bench::RunOptions{}).summary;
    const auto& r = s["lem_rendezvous"];
    const auto& tw = r["twin"];
    ASSERT_GE(tw.size(), 25u) << seed;
    double wr = 0, wv = 0, dr_max = 0, dv_max = 0, dw_max = 0;
    for (const auto& m : tw) {
      const double t = m[0], dr = m[1], dv = m[2], br = m[10], bv = m[11];
      EXPECT_GT(m[5].get<double>(), -40.0) << "flight E not positive definite at " << t << " s, seed " << seed;
      EXPECT_LE(dr, br) << "position at " << t << " s, seed " << seed;
      EXPECT_LE(dv, bv) << "velocity at " << t << " s, seed " << seed;
      wr = std::max(wr, dr / br);
      wv = std::max(wv, dv / bv);
      dr_max = std::max(dr_max, dr);
      dv_max = std::max(dv_max, dv);
      dw_max = std::max(dw_max, m[9].get<double>());
    }
    std::printf("seed %llu: %zu marks, max |twin - flight| %.4f ft, %.2e fps, max dW %.0f LSB; worst / allowed %.2f, %.2f; "
                "corrections %zu, %.2f fps\n",
                static_cast<unsigned long long>(seed), tw.size(), dr_max, dv_max, dw_max, wr, wv, r["corrections"].size(),
                r["midcourse_total_dv_fps"].get<double>());
    // The midcourse decisions (lgc/programs/midcourse_svc.hpp) against their double twin, which
    // carries its own X and C* rows in double from the same target load and W_0 and takes the
    // flight's W and estimate after each mark cycle's marks. Allowance on the ratio
    // sqrt(DELU / DELV), first order in the differences measured at the decision (C*'s relative
    // e, the step's; X's relative x as the two carried it into the step, over its diagonal):
    // with B = [C* -I], DELU = tr(B E B^T) and DELV = tr(B (X' - E) B^T) (Fig. 7.13),
    //   DELU moves by 2 e DELU,
    //   DELV by 2 e (DELV + 2 DELU) (B enters twice; tr(B X' B^T) = DELV + DELU) and by
    //   x (DELV + DELU) (X' enters DELV alone),
    // so the ratio rt moves by rt [e (2 + 2 rt^2) + x (1 + rt^2) / 2]: right after a correction,
    // where X' is near E and the ratio large, X's difference is amplified (the chain's first
    // decision after its first correction, rt 2.6: 4.4e-5 of the ratio from x = 1.1e-5). Plus X'
    // over the step itself (4.2e-7 of its blocks a minute on the words,
    // tests/lgc/test_rndz_svc_words.cpp: below 1e-6 for the two minutes between decisions), in x,
    // and the test's own roundings (below 1e-6: RndzSvcWords.DecisionAgainstDoubleAndItsCost). X's
    // own difference (printed) is what the chain's operations left: each is held to its budget on
    // the words by the unit tests (RndzSvcWords.XAfterCorrectionAgainstDouble and the
    // extrapolation's). The decisions are the same unless the twin's ratio is within that
    // allowance of 0.3.
    int tested = 0, fed = 0;
    double worst_ratio = 0, worst_cs = 0, worst_x = 0;
    for (const auto& d : r["decisions"]) {
      ++tested;
      if (d[3].is_null()) continue;
      ++fed;
      const double rf = d[1], rt = d[3], e_cs = d[5], e_x = d[6];
      worst_x = std::max(worst_x, e_x);
      if (rt >= 100.0) continue;  // saturated (DELV not positive): no ratio to compare
      const double allow = rt * (e_cs * (2.0 + 2.0 * rt * rt) + (e_x + 1e-6) * (1.0 + rt * rt) / 2.0 + 1e-6);
      EXPECT_LE(std::abs(rf - rt), allow) << "ratio at " << d[0] << " s, seed " << seed;
      if (std::abs(rt - 0.3) > allow) {
        EXPECT_EQ(d[2].get<bool>(), d[4].get<bool>()) << "decision at " << d[0] << " s, seed " << seed;
      }
      worst_ratio = std::max(worst_ratio, std::abs(rf - rt) / allow);
      worst_cs = std::max(worst_cs, e_cs);
    }
    EXPECT_GE(fed, 10) << seed;
    EXPECT_EQ(fed, tested) << seed;
    std::printf("  decisions %d, twin fed %d: |ratio - twin| at most %.2f of the allowance; C* flight - twin up to %.2e, X up to %.2e\n",
                tested, fed, worst_ratio, worst_cs, worst_x);
    worst_dec = std::max(worst_dec, worst_ratio);
    // Each correction's Delta-V-hat, re-solved at ignition on the words, against the same
    // Lambert in double on the same words: within the flight Lambert's budget, 5 mm/s
    // (OrbitLambert.FlightAgainstReferenceSweep).
    const double lambert_budget_fps = 0.005 / 0.3048;
    double mc_max = 0;
    for (const auto& c : r["corrections"]) {
      ASSERT_FALSE(c[6].is_null()) << "no twin Lambert for the correction at " << c[1] << " s, seed " << seed;
      EXPECT_LE(c[6].get<double>(), lambert_budget_fps) << "correction at " << c[1] << " s, seed " << seed;
      mc_max = std::max(mc_max, c[6].get<double>());
    }
    worst_mc_fps = std::max(worst_mc_fps, mc_max);
    // The terminal phase: the same decisions cycle for cycle but at a threshold the twin stands
    // within the words' allowance of (terminal_twin.hpp), each cutoff within its allowance.
    const auto& t = r["terminal"];
    ASSERT_TRUE(t.contains("twin")) << seed;
    const auto& tt = t["twin"];
    EXPECT_GE(tt["cycles"].get<int>(), 200) << seed;
    EXPECT_EQ(tt["mismatches"].get<int>(), 0) << "first at " << tt["first_mismatch_t_s"] << " s, seed " << seed;
    EXPECT_LE(tt["worst_cutoff_over_allowance"].get<double>(), 1.0) << seed;
    straddles += tt["straddles"].get<int>();
    if (tt["stopped_t_s"].get<double>() >= 0) ++stopped;
    worst_cut = std::max(worst_cut, tt["worst_cutoff_over_allowance"].get<double>());
    worst_cut_s = std::max(worst_cut_s, tt["worst_cutoff_diff_s"].get<double>());
    std::printf("  corrections: |Delta-V-hat - twin| up to %.5f fps (budget %.4f); terminal: %d cycles, %d mismatched, %d at a "
                "threshold%s, worst cutoff %.4f s (%.2f of its allowance), 5 nm -> 500 ft %.1f s\n",
                mc_max, lambert_budget_fps, tt["cycles"].get<int>(), tt["mismatches"].get<int>(), tt["straddles"].get<int>(),
                tt["stopped_t_s"].get<double>() >= 0 ? " (compared to there)" : "", tt["worst_cutoff_diff_s"].get<double>(),
                tt["worst_cutoff_over_allowance"].get<double>(), t["truth_5nm_to_500ft_s"].get<double>());
    worst_r = std::max(worst_r, wr);
    worst_v = std::max(worst_v, wv);
    worst_dr_ft = std::max(worst_dr_ft, dr_max);
    worst_dv_fps = std::max(worst_dv_fps, dv_max);
  }
  std::printf("worst over 8 seeds: |twin - flight| %.4f ft, %.2e fps; %.2f, %.2f of the allowance; decisions' ratio %.2f of its;\n"
              "  corrections' Delta-V-hat %.5f fps; terminal cutoffs %.4f s, %.2f of their allowance; %d decisions at a threshold, "
              "%d runs compared to there\n",
              worst_dr_ft, worst_dv_fps, worst_r, worst_v, worst_dec, worst_mc_fps, worst_cut_s, worst_cut, straddles, stopped);
}

}  // namespace
