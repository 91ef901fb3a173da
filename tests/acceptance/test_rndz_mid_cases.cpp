// R-446 Figs. 7.30 and 7.32, the long-range rendezvous summaries (cases 1-14): each case file of
// scenarios/r446/rendezvous/ flown closed loop (test_rndz_mid_support.hpp) and compared with
// R-446's table.
//
// Tolerances. R-446's cases are single simulations: the injection errors are given, the draw of
// the radar noise and of the pointing errors is not. We fly each case over kSeeds draws with the
// case's injection errors, and R-446's single value must lie in the central 95% of our ensemble
// (2.5% .. 97.5% quantiles) for the total Delta-V and the final miss; the number of corrections
// must equal our most frequent count (the SVC times follow from the covariances, not the draw);
// the uncorrected miss (no draw at all) must be within 10% of R-446's (the case geometry is
// rebuilt from Fig. 7.26's few numbers on the r446 Moon). Every check goes through r446::check
// with an id of tests/acceptance/disagreements.yaml: one that fails for a traced reason is a
// registered disagreement whose measured value the test guards (docs/disagreements.md);
// docs/lgc-rendezvous.md, "Midcourse", explains each.
//
// The per-case interval check is what a single draw supports and cannot be narrowed case by case
// (a 50 % interval would fail a correct model in half the cases). What the table does support
// beyond it is collective: if R-446's 14 runs were draws from our distributions, the rank of
// each of R-446's values within our ensemble would be uniform on 0..1, so the mean rank over the
// cases is 0.5 within its own sampling error (MeanRankOfR446InOurEnsembles).
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <map>

#include "tests/acceptance/r446_registry.hpp"
#include "test_rndz_mid_support.hpp"

using namespace rndz_mid;

namespace {

constexpr int kSeeds = 100;

struct R446Case {
  const char* file;
  int corrections;
  double final_miss_ft, total_dv_fps, uncorrected_nm, dv0_fps;
};

const R446Case kCases[] = {
    {"fig7_30_case01", 3, 225, 27.0, 8.4, 9.9},
    {"fig7_30_case02", 3, 150, 13.4, 0.0, 0.0},
    {"fig7_30_case03", 3, 3720, 90.4, 8.4, 9.9},
    {"fig7_30_case04", 3, 220, 30.6, 8.4, 9.9},
    {"fig7_30_case05", 3, 395, 78.0, 22.7, 29.7},
    {"fig7_30_case06", 3, 390, 80.0, 22.7, 29.7},
    {"fig7_30_case07", 4, 425, 60.6, 8.4, 9.9},
    {"fig7_30_case08", 3, 600, 43.7, 8.4, 9.9},
    {"fig7_30_case09", 3, 200, 28.3, 8.4, 9.9},
    {"fig7_32_case10", 3, 170, 32.0, 8.8, 9.9},
    {"fig7_32_case11", 3, 900, 51.3, 16.1, 18.1},
    {"fig7_32_case12", 3, 850, 54.8, 16.4, 18.1},
    {"fig7_32_case13", 3, 170, 53.4, 8.4, 9.9},
    {"fig7_32_case14", 3, 570, 96.1, 8.4, 9.9},
};

const Ensemble& ensemble(const std::string& file, const std::vector<std::string>& sets = {}) {
  static std::map<std::string, Ensemble> cache;
  std::string key = file;
  for (const auto& s : sets) key += " " + s;
  auto it = cache.find(key);
  if (it == cache.end()) it = cache.emplace(key, run_ensemble(load_case(case_path(file), sets), kSeeds)).first;
  return it->second;
}

double median(const std::vector<double>& v) { return Ensemble::quantile(v, 0.5); }

void PrintTo(const R446Case& c, std::ostream* os) { *os << c.file; }

class RndzMidCase : public ::testing::TestWithParam<R446Case> {};

TEST_P(RndzMidCase, NumberOfCorrections) {
  const auto& c = GetParam();
  const Ensemble& e = ensemble(c.file);
  std::printf("%s: corrections %d (R-446 %d); %.0f%% of the runs; times", c.file, e.modal_corrections(), c.corrections,
              100 * e.fraction_with(e.modal_corrections()));
  for (int k = 0; k < e.modal_corrections(); ++k) std::printf(" %.0f s (%.1f fps rms)", e.median_time_s(k), e.rms_dv_fps(k));
  std::printf("\n");
  r446::check(std::string(c.file) + ".corrections", e.modal_corrections(), c.corrections, 0.0);
}

TEST_P(RndzMidCase, TotalDeltaV) {
  const auto& c = GetParam();
  const auto v = ensemble(c.file).total_dv_fps();
  const double lo = Ensemble::quantile(v, 0.025), hi = Ensemble::quantile(v, 0.975);
  std::printf("%s: total Delta-V median %.1f fps, 95%% %.1f .. %.1f (R-446 %.1f)\n", c.file, median(v), lo, hi,
              c.total_dv_fps);
  r446::check_inside(std::string(c.file) + ".total_dv", median(v), c.total_dv_fps, lo, hi);
}

TEST_P(RndzMidCase, FinalMiss) {
  const auto& c = GetParam();
  const auto v = ensemble(c.file).final_miss_ft();
  const double lo = Ensemble::quantile(v, 0.025), hi = Ensemble::quantile(v, 0.975);
  std::printf("%s: final miss median %.0f ft, 95%% %.0f .. %.0f (R-446 %.0f)\n", c.file, median(v), lo, hi,
              c.final_miss_ft);
  r446::check_inside(std::string(c.file) + ".final_miss", median(v), c.final_miss_ft, lo, hi);
}

TEST_P(RndzMidCase, UncorrectedMissAndInjectionError) {
  const auto& c = GetParam();
  const Ensemble& e = ensemble(c.file);
  const RunResult& r = e.runs.front();
  const auto spec = load_case(case_path(c.file));
  const auto& ce = spec.csm_ephemeris_error.velocity_fps;
  const double dv0 = r.dv0_fps + std::sqrt(ce[0] * ce[0] + ce[1] * ce[1] + ce[2] * ce[2]);  // [dV_LEM + dV_CM]_0
  std::printf("%s: uncorrected miss %.2f nm at T_A %+.0f s (R-446 %.1f nm); [dV]_0 %.1f fps (R-446 %.1f)\n", c.file,
              r.uncorrected_miss_nm, r.uncorrected_ca_from_arrival_s, c.uncorrected_nm, dv0, c.dv0_fps);
  EXPECT_NEAR(dv0, c.dv0_fps, 0.1);
  r446::check(std::string(c.file) + ".uncorrected_miss", r.uncorrected_miss_nm, c.uncorrected_nm,
              std::max(0.1 * c.uncorrected_nm, 0.05));
}

INSTANTIATE_TEST_SUITE_P(Fig7_30_7_32, RndzMidCase, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.file); });

// The collective check (see the head of this file). Rank of R-446's value = the fraction of our
// draws below it (ties count half). Under the hypothesis, each rank is uniform on 0..1 (sd
// 1/sqrt(12) = 0.289), and the mean of n ranks has sd 0.289/sqrt(n): the tolerance is 1.96 of
// that (a 95 % test). Case 3 is left out: its bias signs are not given by R-446, so its ensemble
// is not R-446's distribution (registered). Caveat: if R-446 flew its cases with one noise draw,
// its ranks are correlated and the test is stricter than 95 %; a failure is then still a finding
// (our ensembles sit to one side of R-446's values), to be read with that in mind.
double rank_of(double x, const std::vector<double>& v) {
  double below = 0;
  for (double y : v) below += y < x ? 1.0 : (y == x ? 0.5 : 0.0);
  return below / static_cast<double>(v.size());
}
TEST(RndzMidRelations, MeanRankOfR446InOurEnsembles) {
  double dv_sum = 0, miss_sum = 0;
  int n = 0;
  for (const auto& c : kCases) {
    if (std::string(c.file) == "fig7_30_case03") continue;
    const Ensemble& e = ensemble(c.file);
    const double rd = rank_of(c.total_dv_fps, e.total_dv_fps()), rm = rank_of(c.final_miss_ft, e.final_miss_ft());
    std::printf("%s: rank of R-446's total Delta-V %.2f, of its final miss %.2f\n", c.file, rd, rm);
    dv_sum += rd, miss_sum += rm, ++n;
  }
  const double tol = 1.96 / std::sqrt(12.0 * n);
  r446::check("fig7_30_7_32.total_dv.mean_rank", dv_sum / n, 0.5, tol);
  r446::check("fig7_30_7_32.final_miss.mean_rank", miss_sum / n, 0.5, tol);
}

// Case 1's uncorrected trajectory arrives "approximately 100 seconds sooner than the reference"
// (7.4.2). (The sign of the Z axis of the injection errors was read from the 8.4 nm, so the miss
// itself is not an independent check for case 1; the timing and cases 5, 10-12 are.)
TEST(RndzMidRelations, Case1UncorrectedArrivesAbout100sEarly) {
  const RunResult& r = ensemble("fig7_30_case01").runs.front();
  EXPECT_NEAR(r.uncorrected_ca_from_arrival_s, -100.0, 30.0);
}

// 7.4.2: "The importance of estimating the tracking angle biases is illustrated by comparing the
// results of Cases 3 and 4" (90.4 against 30.6 fps, 3720 against 220 ft).
TEST(RndzMidRelations, Case3BiasNotEstimatedMuchWorseThanCase4) {
  const double dv3 = median(ensemble("fig7_30_case03").total_dv_fps()), dv4 = median(ensemble("fig7_30_case04").total_dv_fps());
  const double m3 = median(ensemble("fig7_30_case03").final_miss_ft()), m4 = median(ensemble("fig7_30_case04").final_miss_ft());
  std::printf("case 3 / case 4: Delta-V %.1f / %.1f fps (R-446 90.4 / 30.6), final miss %.0f / %.0f ft (3720 / 220)\n",
              dv3, dv4, m3, m4);
  EXPECT_GT(dv3, 2.0 * dv4);
  EXPECT_GT(m3, 3.0 * m4);
}

// Case 3 under the four sign readings of the 15 mr biases (beta, theta): R-446's values lie inside
// the span of our medians.
TEST(RndzMidRelations, Case3BiasSignReadings) {
  double dv_lo = 1e9, dv_hi = 0, m_lo = 1e9, m_hi = 0;
  for (const char* b : {"[15.0, 15.0]", "[15.0, -15.0]", "[-15.0, 15.0]", "[-15.0, -15.0]"}) {
    const Ensemble& e = ensemble("fig7_30_case03", {std::string("tracking.actual.angle_bias_mr=") + b});
    const double dv = median(e.total_dv_fps()), m = median(e.final_miss_ft());
    std::printf("case 3, biases %s mr: %d corrections, Delta-V %.1f fps, final miss %.0f ft\n", b, e.modal_corrections(),
                dv, m);
    dv_lo = std::min(dv_lo, dv), dv_hi = std::max(dv_hi, dv), m_lo = std::min(m_lo, m), m_hi = std::max(m_hi, m);
  }
  EXPECT_GE(90.4, dv_lo);
  EXPECT_LE(90.4, dv_hi);
  EXPECT_GE(3720.0, m_lo);
  EXPECT_LE(3720.0, m_hi);
}

// Fig. 7.33 (case 12's errors): "the reference trajectory for the ascent and rendezvous phase does
// not intersect the CM, but has a point of closest approach of 6.5 nm due to the CM ephemeris
// uncertainties" (and the mu error, "in a minor manner"): the nominal LEM against the actual CSM,
// within 10% as the other uncorrected misses.
TEST(RndzMidRelations, Fig7_33ReferenceTrajectoryMiss) {
  const RunResult& r = ensemble("fig7_32_case12", {"injection_errors.scale=0.0"}).runs.front();
  std::printf("Fig. 7.33: reference trajectory against the actual CSM: closest approach %.2f nm (R-446 6.5)\n",
              r.uncorrected_miss_nm);
  r446::check("fig7_33.reference_miss", r.uncorrected_miss_nm, 6.5, 0.65);
}

// Case 9: perfect corrections give "negligible Delta-V improvement" (28.3 against 27 fps).
TEST(RndzMidRelations, Case9PointingErrorNegligible) {
  const double dv1 = median(ensemble("fig7_30_case01").total_dv_fps()), dv9 = median(ensemble("fig7_30_case09").total_dv_fps());
  EXPECT_LT(std::abs(dv9 - dv1), 2.0);
}

// Case 8: 3 mr tracking "required an additional 17 fps" over case 1 (within +/-50%).
TEST(RndzMidRelations, Case8DegradedAnglesAddAbout17fps) {
  const double d = median(ensemble("fig7_30_case08").total_dv_fps()) - median(ensemble("fig7_30_case01").total_dv_fps());
  std::printf("case 8 - case 1: %+.1f fps (R-446 +17)\n", d);
  EXPECT_NEAR(d, 17.0, 8.5);
}

}  // namespace
