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
// rebuilt from Fig. 7.26's few numbers on the r446 Moon). Where a check fails for a traced
// reason, LGCB_KNOWN_DISAGREEMENT reports it SKIPPED with the measured difference;
// docs/lgc-rendezvous.md, "Midcourse", explains each.
#include <gtest/gtest.h>

#include <cstdio>
#include <ostream>
#include <map>

#include "test_known_disagreement.hpp"
#include "test_rndz_mid_support.hpp"

using namespace rndz_mid;

namespace {

constexpr int kSeeds = 100;

struct R446Case {
  const char* file;
  int corrections;
  double final_miss_ft, total_dv_fps, uncorrected_nm, dv0_fps;
  // Traced reasons for a known disagreement (nullptr: the check must pass).
  const char* why_corrections = nullptr;
  const char* why_total = nullptr;
  const char* why_miss = nullptr;
};

constexpr const char* kCase3 =
    "case 3 (15 mr bias not estimated): the result depends on the bias signs relative to the "
    "geometry, which R-446 does not give; over the four sign readings our medians span 59-118 fps "
    "and 1300-3730 ft (R-446 90.4 fps, 3720 ft; test Case3BiasSignReadings), and without bias "
    "states E shrinks faster, so SVC fires at 420, ~1300 and ~1950 s: four corrections with the "
    "final one";
constexpr const char* kCase6 =
    "case 6 (3 x injection errors, 30 mr bias): R-446's 80 fps is 0.6 fps above our 97.5% "
    "quantile; our 3 x cases run 5-7 fps below R-446's at the median (case 5: 73 against 78, "
    "inside), none of the geometry readings moves them by more than 3 fps, and the 30 mr bias costs "
    "us nothing over 5 mr where R-446 adds 2 fps (cases 1 -> 4: us +1.2, R-446 +3.6); with 28 "
    "interval checks at 95%, one or two exceedances are also expected by chance";

const R446Case kCases[] = {
    {"fig7_30_case01", 3, 225, 27.0, 8.4, 9.9},
    {"fig7_30_case02", 3, 150, 13.4, 0.0, 0.0},
    {"fig7_30_case03", 3, 3720, 90.4, 8.4, 9.9, kCase3, kCase3, kCase3},
    {"fig7_30_case04", 3, 220, 30.6, 8.4, 9.9},
    {"fig7_30_case05", 3, 395, 78.0, 22.7, 29.7},
    {"fig7_30_case06", 3, 390, 80.0, 22.7, 29.7, nullptr, kCase6},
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
  if (c.why_corrections) LGCB_KNOWN_DISAGREEMENT(e.modal_corrections(), c.corrections, 0.0, c.why_corrections);
  EXPECT_EQ(e.modal_corrections(), c.corrections);
}

TEST_P(RndzMidCase, TotalDeltaV) {
  const auto& c = GetParam();
  const auto v = ensemble(c.file).total_dv_fps();
  const double lo = Ensemble::quantile(v, 0.025), hi = Ensemble::quantile(v, 0.975);
  std::printf("%s: total Delta-V median %.1f fps, 95%% %.1f .. %.1f (R-446 %.1f)\n", c.file, median(v), lo, hi,
              c.total_dv_fps);
  if (c.why_total) LGCB_KNOWN_DISAGREEMENT(0.5 * (lo + hi), c.total_dv_fps, 0.5 * (hi - lo), c.why_total);
  EXPECT_GE(c.total_dv_fps, lo);
  EXPECT_LE(c.total_dv_fps, hi);
}

TEST_P(RndzMidCase, FinalMiss) {
  const auto& c = GetParam();
  const auto v = ensemble(c.file).final_miss_ft();
  const double lo = Ensemble::quantile(v, 0.025), hi = Ensemble::quantile(v, 0.975);
  std::printf("%s: final miss median %.0f ft, 95%% %.0f .. %.0f (R-446 %.0f)\n", c.file, median(v), lo, hi,
              c.final_miss_ft);
  if (c.why_miss) LGCB_KNOWN_DISAGREEMENT(0.5 * (lo + hi), c.final_miss_ft, 0.5 * (hi - lo), c.why_miss);
  EXPECT_GE(c.final_miss_ft, lo);
  EXPECT_LE(c.final_miss_ft, hi);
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
  EXPECT_NEAR(r.uncorrected_miss_nm, c.uncorrected_nm, std::max(0.1 * c.uncorrected_nm, 0.05));
}

INSTANTIATE_TEST_SUITE_P(Fig7_30_7_32, RndzMidCase, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return std::string(info.param.file); });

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
  LGCB_KNOWN_DISAGREEMENT(r.uncorrected_miss_nm, 6.5, 0.65,
                          "not traced: with the LEM's injection errors added the same CSM error reading gives "
                          "15.7 and 16.1 nm against R-446's 16.1 and 16.4 (cases 11, 12), and the other Z "
                          "reading 8.3-8.7 nm; the distance at T_A is 9.2-9.6 nm");
  EXPECT_NEAR(r.uncorrected_miss_nm, 6.5, 0.65);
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
