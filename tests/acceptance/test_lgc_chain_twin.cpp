// P20's navigation on the LGC's words against its double twin over the whole chain
// (scenarios/r446/chain_fig7_34.yaml: P12's ascent, P20's marks and its midcourse corrections to
// 25 nm), 8 seeds. The flight WordNavigator<FlightArith> and the twin WordNavigator<RefArith>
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
// (EIGMIN > 2^-40). The midcourse decisions are compared with their own double twin (below).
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
  double worst_r = 0, worst_v = 0, worst_dr_ft = 0, worst_dv_fps = 0, worst_dec = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    bench::Scenario sc = bench::load_scenario(kScenario, {"log.enabled=false", "duration_s=2520", "lem.lgc.rendezvous.terminal.enabled=false",
                                                          "lem.lgc.rendezvous.twin=true"});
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
    // sqrt(DELU / DELV): a relative error e of C* moves it by about e (DELU and DELV each take C*
    // twice; docs/lgc-rendezvous.md), so 2 x the measured C* difference, plus X' (4.2e-7 of its
    // blocks a minute on the words, tests/lgc/test_rndz_svc_words.cpp, over at most 50 minutes:
    // 2.1e-5, halved in the ratio's square root) and the test's own roundings (below 1e-6:
    // RndzSvcWords.DecisionAgainstDoubleAndItsCost): 2 e + 2e-5. The decisions are the same
    // unless the twin's ratio is within that allowance of 0.3.
    int tested = 0, fed = 0;
    double worst_ratio = 0, worst_cs = 0;
    for (const auto& d : r["decisions"]) {
      ++tested;
      if (d[3].is_null()) continue;
      ++fed;
      const double rf = d[1], rt = d[3], e_cs = d[5];
      if (rt >= 100.0) continue;  // saturated (DELV not positive): no ratio to compare
      const double allow = rt * (2.0 * e_cs + 2e-5);
      EXPECT_LE(std::abs(rf - rt), allow) << "ratio at " << d[0] << " s, seed " << seed;
      if (std::abs(rt - 0.3) > allow) EXPECT_EQ(d[2].get<bool>(), d[4].get<bool>()) << "decision at " << d[0] << " s, seed " << seed;
      worst_ratio = std::max(worst_ratio, std::abs(rf - rt) / allow);
      worst_cs = std::max(worst_cs, e_cs);
    }
    EXPECT_GE(fed, 10) << seed;
    EXPECT_EQ(fed, tested) << seed;
    std::printf("  decisions %d, twin fed %d: |ratio - twin| at most %.2f of the allowance; C* flight - twin up to %.2e\n", tested, fed,
                worst_ratio, worst_cs);
    worst_dec = std::max(worst_dec, worst_ratio);
    worst_r = std::max(worst_r, wr);
    worst_v = std::max(worst_v, wv);
    worst_dr_ft = std::max(worst_dr_ft, dr_max);
    worst_dv_fps = std::max(worst_dv_fps, dv_max);
  }
  std::printf("worst over 8 seeds: |twin - flight| %.4f ft, %.2e fps; %.2f, %.2f of the allowance; decisions' ratio %.2f of its\n",
              worst_dr_ft, worst_dv_fps, worst_r, worst_v, worst_dec);
}

}  // namespace
