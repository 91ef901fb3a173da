// R-446 Fig. 7.22 (ascent trajectory, midcourse phase: statistical performance) and the
// angles-only rows of Fig. 7.24, as Monte Carlo ensembles of the closed loop
// (test_rndz_mid_support.hpp) on the standard ascent (scenarios/r446/rendezvous/fig7_30_case01.yaml)
// in the statistical setting: injection errors drawn from (E_LEM)_0, angle biases drawn from the
// filter's 10 mr prior, the row's random angle error and range-rate accuracy on both the truth and
// the filter (monte_carlo_sets).
//
// R-446's table gives per correction its time and its rms magnitude, and a "total Delta-V
// requirement" that is the sum of the three rms values on every row (13.8 + 7.7 + 5.5 = 27,
// 15.1 + 9.1 + 5.9 = 30.1, ...). We compare those: every row with 200 seeds (one row runs in
// about 0.2 s, so the trend rows need no fewer).
// Tolerances: an rms over 200 runs has a sampling sd of about 5%: per-correction rms within 15%
// (3 sd), the sum within 10%; SVC times within one mark interval (60 s, their quantum); the final
// correction's time, set by where the estimated range reaches 25 nm on our rebuilt geometry,
// within 30 s of R-446's 2050 s.
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>

#include "test_rndz_mid_support.hpp"

using namespace rndz_mid;

namespace {

constexpr int kSeeds = 200;

struct Row {
  double angle_mr, range_rate_pct;
  double t_s[3], rms_fps[3], total_fps;
};
// Fig. 7.22.
const Row kRows[] = {
    {1.0, 0.33, {540, 1380, 2050}, {13.8, 7.7, 5.5}, 27.0},  {2.0, 0.33, {660, 1440, 2050}, {15.1, 9.1, 5.9}, 30.1},
    {4.0, 0.33, {900, 1680, 2050}, {18.8, 11.5, 4.6}, 34.9}, {1.0, 1.0, {600, 1440, 2052}, {14.4, 8.9, 5.5}, 28.8},
    {2.0, 1.0, {720, 1560, 2052}, {15.9, 10.6, 5.7}, 32.2},  {4.0, 1.0, {900, 1740, 2050}, {18.7, 13.7, 4.7}, 37.1},
};

Ensemble monte_carlo(double angle_mr, double rdot_pct, std::vector<std::string> extra = {}) {
  auto sets = monte_carlo_sets(angle_mr, rdot_pct);
  sets.insert(sets.end(), extra.begin(), extra.end());
  return run_ensemble(load_case(case_path("fig7_30_case01"), sets), kSeeds);
}

void print(const char* what, const Ensemble& e) {
  std::printf("%s: %d corrections (%.0f%%):", what, e.modal_corrections(), 100 * e.fraction_with(e.modal_corrections()));
  for (int k = 0; k < e.modal_corrections(); ++k) std::printf(" %.0f s %.1f fps", e.median_time_s(k), e.rms_dv_fps(k));
  std::printf("; sum of rms %.1f fps, mean total per run %.1f fps, final miss median %.0f ft\n", e.sum_rms_dv_fps(),
              Ensemble::mean(e.total_dv_fps()), Ensemble::quantile(e.final_miss_ft(), 0.5));
}

void PrintTo(const Row& c, std::ostream* os) { *os << c.range_rate_pct << "% Rdot, " << c.angle_mr << " mr"; }

class RndzMidFig7_22 : public ::testing::TestWithParam<Row> {};

TEST_P(RndzMidFig7_22, Row) {
  const Row& r = GetParam();
  const Ensemble e = monte_carlo(r.angle_mr, r.range_rate_pct);
  char what[80];
  std::snprintf(what, sizeof what, "Fig. 7.22 %.2f%% Rdot, %.0f mr", r.range_rate_pct, r.angle_mr);
  print(what, e);
  ASSERT_EQ(e.modal_corrections(), 3);
  EXPECT_GT(e.fraction_with(3), 0.95);
  for (int k = 0; k < 2; ++k) EXPECT_NEAR(e.median_time_s(k), r.t_s[k], 60.0) << "SVC correction " << k + 1;
  EXPECT_NEAR(e.median_time_s(2), r.t_s[2], 30.0) << "final correction (25 nm)";
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(e.rms_dv_fps(k), r.rms_fps[k], 0.15 * r.rms_fps[k]) << "correction " << k + 1;
  EXPECT_NEAR(e.sum_rms_dv_fps(), r.total_fps, 0.10 * r.total_fps);
}

INSTANTIATE_TEST_SUITE_P(Rows, RndzMidFig7_22, ::testing::ValuesIn(kRows), [](const auto& info) {
  return "rdot" + std::to_string(static_cast<int>(info.param.range_rate_pct * 100)) + "_angle" +
         std::to_string(static_cast<int>(info.param.angle_mr)) + "mr";
});

// The trend of Fig. 7.22: the total grows with the angle error at both range-rate accuracies, and
// 1% range rate costs more than 0.33% at every angle accuracy.
TEST(RndzMidFig7_22Trend, TotalGrowsWithAngleAndRangeRateError) {
  double total[2][3];
  for (int p = 0; p < 2; ++p)
    for (int a = 0; a < 3; ++a) total[p][a] = monte_carlo(kRows[3 * p + a].angle_mr, kRows[3 * p + a].range_rate_pct).sum_rms_dv_fps();
  std::printf("sum of rms Delta-V, fps: 0.33%%: %.1f %.1f %.1f (R-446 27 30.1 34.9); 1%%: %.1f %.1f %.1f (28.8 32.2 37.1)\n",
              total[0][0], total[0][1], total[0][2], total[1][0], total[1][1], total[1][2]);
  for (int p = 0; p < 2; ++p) {
    EXPECT_LT(total[p][0], total[p][1]);
    EXPECT_LT(total[p][1], total[p][2]);
  }
  for (int a = 0; a < 3; ++a) EXPECT_LT(total[0][a], total[1][a]);
}

// Fig. 7.22's first row (threshold 0): "The average velocity correction required to establish an
// intercept course at range of 25 nm, in the absence of any midcourse corrections, was 70 fps".
TEST(RndzMidFig7_22, NoMidcourseCorrectionAverage70fps) {
  const Ensemble e = monte_carlo(1.0, 0.33, {"midcourse.ratio=0.0"});
  const auto v = e.total_dv_fps();
  std::printf("no midcourse correction: Delta-V at 25 nm mean %.1f fps (R-446 average 70), rms %.1f, median %.1f\n",
              Ensemble::mean(v), e.rms_dv_fps(0), Ensemble::quantile(v, 0.5));
  ASSERT_EQ(e.modal_corrections(), 1);
  EXPECT_NEAR(Ensemble::mean(v), 70.0, 7.0);
}

// Fig. 7.24, angles only (no range rate), 1 and 2 mr: times and the sum of the rms corrections,
// same tolerances. (These support the reading of Fig. 7.32 cases 13/14, test_rndz_mid_cases.)
TEST(RndzMidFig7_24, AnglesOnly) {
  struct AnglesRow {
    double angle_mr, t_s[2], total_fps;
  } rows[] = {{1.0, {840, 1440}, 34.3}, {2.0, {1020, 1680}, 39.5}};
  for (const auto& r : rows) {
    const Ensemble e = monte_carlo(r.angle_mr, 0.33, {"tracking.kind=optics"});
    char what[64];
    std::snprintf(what, sizeof what, "Fig. 7.24 angles only, %.0f mr", r.angle_mr);
    print(what, e);
    ASSERT_EQ(e.modal_corrections(), 3);
    EXPECT_NEAR(e.median_time_s(0), r.t_s[0], 60.0);
    EXPECT_NEAR(e.sum_rms_dv_fps(), r.total_fps, 0.10 * r.total_fps);
  }
}

}  // namespace
