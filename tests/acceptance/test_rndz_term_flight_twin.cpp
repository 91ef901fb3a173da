// The terminal phase's flight instance against its double twin (issue 13): the harness flies the
// reference TerminalProgram (test_rndz_term_support.hpp) and, each 2 s cycle, runs
// TerminalProgramOn<FlightArith> open loop on the same inputs rounded to the LGC's words. The
// decisions (coast / orient / thrust, engine on, cutoff) must be the same cycle for cycle, except
// at a threshold the reference stands within the words' allowance of (FlightTwin::straddles), and
// each cutoff within its allowance: the flight aim point's Delta-V-hat error (0.015 m/s,
// RndzTermAimPoint.FlightAgreesWithReference) over the thruster's a_T, plus the 1 cs of the B28 cs
// time word. Worst case over 8 seeds of noisy navigation (Fig. 7.27's radar, 10 mr execution
// error) for each steering mode, Fig. 7.43 (RCS) and Fig. 7.45 cases 1 and 3 (ascent engine).
#include <gtest/gtest.h>

#include "test_rndz_term_support.hpp"

namespace {
using namespace term_test;

constexpr int kSeeds = 8;

struct Worst {
  int runs = 0, mismatches = 0, period_count_differs = 0, straddles = 0, stopped = 0;
  double cut_s = 0, cut_ratio = 0, dv_fps = 0;
};

Worst campaign(const CaseSpec& kase, const char* steering, const char* plan) {
  Worst w;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    RunSetup su;
    su.kase = kase;
    cfg::parse_enum(steering, su.cfg.burn.steering);
    cfg::parse_enum(plan, su.cfg.engines.high_rate_plan);
    su.perfect_nav = false;
    su.exec_error_mr = 10.0;
    su.seed = static_cast<std::uint64_t>(seed);
    su.flight_twin = true;
    const RunResult r = run(su);
    ++w.runs;
    w.mismatches += r.twin.mismatches;
    if (r.twin.mismatches > 0) std::printf("  seed %d: %d mismatches, first %s\n", seed, r.twin.mismatches, r.twin.first_mismatch.c_str());
    w.straddles += r.twin.straddles;
    if (r.twin.stopped) ++w.stopped;
    if (r.twin.straddles > 0) std::printf("  seed %d: %d at a threshold, first %s%s\n", seed, r.twin.straddles, r.twin.first_straddle.c_str(),
                                          r.twin.stopped ? " (compared to there)" : "");
    if (!r.twin.stopped && r.twin.periods != static_cast<int>(r.periods.size())) ++w.period_count_differs;
    w.cut_s = std::max(w.cut_s, r.twin.worst_cut_s);
    w.cut_ratio = std::max(w.cut_ratio, r.twin.worst_cut_ratio);
    w.dv_fps = std::max(w.dv_fps, r.twin.worst_dv_fps);
  }
  std::printf("%s %s %s: %d seeds, decision mismatches %d, at a threshold %d (%d runs compared to there), period "
              "counts differ %d; worst cutoff %.4f s (%.2f of allowance), worst sensed dV of a period %.5f fps\n",
              kase.name, steering, plan, w.runs, w.mismatches, w.straddles, w.stopped, w.period_count_differs, w.cut_s,
              w.cut_ratio, w.dv_fps);
  return w;
}

void expect_twin(const Worst& w) {
  EXPECT_EQ(w.mismatches, 0);
  EXPECT_LE(w.stopped, w.runs / 4);  // most runs compared to the end
  EXPECT_EQ(w.period_count_differs, 0);
  EXPECT_LE(w.cut_ratio, 1.0);
  // The sensed Delta-V of a period differs by what the cutoff difference lets the thruster add
  // (a_T up to 7.7 m/s^2 for the ascent engine at 4480 lb) and the B7 sum's rounding.
  EXPECT_LE(w.dv_fps, 0.1);
}

TEST(RndzTermFlightTwin, Fig743RcsBothSteerings) {
  expect_twin(campaign(kFig743, "delta_v", "ascent"));
  expect_twin(campaign(kFig743, "explicit", "ascent"));
}

TEST(RndzTermFlightTwin, Fig745AscentEngineCases1And3) {
  expect_twin(campaign(kFig745, "delta_v", "ascent"));
  expect_twin(campaign(kFig745, "delta_v", "ascent_rcs_z"));
}

}  // namespace
