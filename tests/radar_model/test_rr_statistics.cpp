// RR error statistics from N seeded samples against the configured values, each with its
// confidence interval (3 sigma of the estimator, 99.7 %):
//   mean:  |m - mu| < 3 sigma / sqrt(N)
//   std:   |s - sigma| < 3 sigma / sqrt(2 (N - 1))   (large-N normal approximation of chi)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>
#include <algorithm>
#include <string>

#include "rr_test_util.hpp"

using namespace radar;
using namespace rrtest;

namespace {
struct Stats {
  double mean = 0, std = 0;
  std::size_t n = 0;
};
Stats stats(const std::vector<double>& x) {
  Stats s;
  s.n = x.size();
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(s.n);
  for (double v : x) s.std += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(s.std / static_cast<double>(s.n - 1));
  return s;
}
void expect_matches(const Stats& s, double mu, double sigma, const char* what) {
  const double n = static_cast<double>(s.n);
  std::printf("  %-22s N=%zu  mean %.4f (configured %.4f +- %.4f)  std %.4f (configured %.4f +- %.4f)\n", what, s.n,
              s.mean, mu, 3.0 * sigma / std::sqrt(n), s.std, sigma, 3.0 * sigma / std::sqrt(2.0 * (n - 1.0)));
  EXPECT_NEAR(s.mean, mu, 3.0 * sigma / std::sqrt(n)) << what << " mean";
  EXPECT_NEAR(s.std, sigma, 3.0 * sigma / std::sqrt(2.0 * (n - 1.0))) << what << " std";
}

// A locked radar on a fixed geometry: LEM, CSM 100 km away along S = 10, T = -5 deg, the CSM
// receding at 1000 m/s along the line of sight.
struct Bench {
  RrConfig cfg;
  VehicleState own = lem_at();
  VehicleState tgt;
  double range_m = 100e3, rate_mps = 1000.0;
  explicit Bench(const std::string& preset) {
    cfg.errors = RrErrorConfig::from_preset(preset);
    tgt = target_at(own, 10 * kDeg, -5 * kDeg, range_m);
    tgt.v_mci_mps = (tgt.r_mci_m - own.r_mci_m).normalized() * rate_mps;
  }
};
}  // namespace

TEST(RrStatistics, Fig727AnglesBiasAndRandomError) {
  Bench b("r446_fig7_27");
  RendezvousRadar rr(b.cfg, 1234);
  rr.set_pointing(angles_for(b.tgt.r_mci_m - b.own.r_mci_m, 1));
  RrCommand c;
  c.mode = RrMode::kAutoTrack;
  rr.command(c, 0);
  // Samples 10 s apart (10 tau): correlation exp(-10), independent for this test.
  std::vector<double> ds, dt;
  for (int i = 0; i < 4000; ++i) {
    b.own.t_ns = b.tgt.t_ns = secs(10.0 * i);
    const RrOutput o = rr.update(b.own, b.tgt);
    if (i < 2) continue;  // acquisition
    ASSERT_TRUE(o.antenna.locked);
    ds.push_back((o.antenna.angles.shaft_rad - 10 * kDeg) * 1e3);
    dt.push_back((o.antenna.angles.trunnion_rad + 5 * kDeg) * 1e3);
  }
  // Fig. 7.27: 1 mr random (1 sigma), 5 mr fixed bias.
  expect_matches(stats(ds), 5.0, 1.0, "shaft [mr]");
  expect_matches(stats(dt), 5.0, 1.0, "trunnion [mr]");
}

TEST(RrStatistics, Fig727RangeAndRangeRate) {
  Bench b("r446_fig7_27");
  RendezvousRadar rr(b.cfg, 99);
  rr.set_pointing(angles_for(b.tgt.r_mci_m - b.own.r_mci_m, 1));
  RrCommand c;
  c.mode = RrMode::kAutoTrack;
  rr.command(c, 0);
  run(rr, b.own, b.tgt, 0.0, 2.0, 0.5);
  std::vector<double> range_ft, rate_fps;
  double t = 3.0;
  for (int i = 0; i < 6000; ++i, t += 0.2) {
    c.read_quantity = (i % 2 == 0) ? RrQuantity::kRange : RrQuantity::kRangeRate;
    c.read_seq = i + 1;
    rr.command(c, secs(t));
    b.own.t_ns = b.tgt.t_ns = secs(t + 0.1);
    const RrOutput o = rr.update(b.own, b.tgt);
    ASSERT_TRUE(o.reading.has_value());
    ASSERT_TRUE(o.reading->data_good);
    if (o.reading->quantity == RrQuantity::kRange)
      range_ft.push_back((o.reading->range_m - b.range_m) / kFtToM);
    else
      rate_fps.push_back((o.reading->range_rate_mps - b.rate_mps) / kFtToM);
  }
  // Range: 0.33 % of range (Tables 5.1, 5.2). Range rate: 0.33 % with 1 fps, in quadrature.
  const double sr = 0.0033 * b.range_m / kFtToM;
  const double rate_fps_true = b.rate_mps / kFtToM;
  const double sv = std::sqrt(std::pow(0.0033 * rate_fps_true, 2) + 1.0);
  expect_matches(stats(range_ft), 0.0, sr, "range [ft]");
  expect_matches(stats(rate_fps), 0.0, sv, "range rate [fps]");
}

TEST(RrStatistics, PresetsCarryR446Levels) {
  struct Row { const char* name; double noise_mr, bias_mr, rate_frac; };
  const Row rows[] = {{"r446_fig7_30_bias15", 1, 15, 0.0033}, {"r446_fig7_30_bias30", 1, 30, 0.0033},
                      {"r446_fig7_30_3mr", 3, 5, 0.0033},     {"r446_fig7_22_2mr", 2, 5, 0.0033},
                      {"r446_fig7_22_1pct", 1, 5, 0.01},      {"r446_table5_1_2pct", 1, 0, 0.02},
                      {"r446_table5_2_2pct", 1, 0, 0.02},     {"r446_sec9_2_3", 1, 0, 0.01 / 3}};
  for (const Row& r : rows) {
    const RrErrorConfig e = RrErrorConfig::from_preset(r.name);
    EXPECT_EQ(e.angle_noise_mr, r.noise_mr) << r.name;
    EXPECT_EQ(e.shaft_bias_mr, r.bias_mr) << r.name;
    EXPECT_EQ(e.trunnion_bias_mr, r.bias_mr) << r.name;
    EXPECT_NEAR(e.range_rate_noise_frac, r.rate_frac, 1e-15) << r.name;
  }
}

TEST(RrStatistics, Fig730Case8ThreeMilliradianAngles) {
  Bench b("r446_fig7_30_3mr");
  RendezvousRadar rr(b.cfg, 5);
  rr.set_pointing(angles_for(b.tgt.r_mci_m - b.own.r_mci_m, 1));
  RrCommand c;
  c.mode = RrMode::kAutoTrack;
  rr.command(c, 0);
  std::vector<double> ds;
  for (int i = 0; i < 3000; ++i) {
    b.own.t_ns = b.tgt.t_ns = secs(10.0 * i);
    const RrOutput o = rr.update(b.own, b.tgt);
    if (i >= 2) ds.push_back((o.antenna.angles.shaft_rad - 10 * kDeg) * 1e3);
  }
  expect_matches(stats(ds), 5.0, 3.0, "shaft [mr]");
}

TEST(RrStatistics, PerRunRandomBiasAcrossSeeds) {
  RrConfig cfg;
  cfg.errors.bias_sigma_mr = 10.0;  // Fig. 7.27's 10 mr a-priori bias uncertainty
  std::vector<double> bs;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) bs.push_back(RendezvousRadar(cfg, seed).bias().shaft_rad * 1e3);
  expect_matches(stats(bs), 0.0, 10.0, "per-run bias [mr]");
}

TEST(RrStatistics, TrackingErrorIsCorrelatedOverTau) {
  // Gauss-Markov: lag-dt autocorrelation exp(-dt / tau). At dt = tau: 0.368.
  RrConfig cfg;
  cfg.errors.angle_noise_mr = 1.0;
  cfg.errors.angle_noise_tau_s = 1.0;
  VehicleState own = lem_at();
  VehicleState tgt = target_at(own, 0, 0, 50e3);
  RendezvousRadar rr(cfg, 3);
  rr.set_pointing({0, 0});
  RrCommand c;
  c.mode = RrMode::kAutoTrack;
  rr.command(c, 0);
  std::vector<double> x;
  for (int i = 0; i < 20000; ++i) {
    own.t_ns = tgt.t_ns = secs(1.0 * i);
    x.push_back(rr.update(own, tgt).antenna.angles.shaft_rad * 1e3);
  }
  double num = 0, den = 0;
  for (std::size_t i = 10; i + 1 < x.size(); ++i) {
    num += x[i] * x[i + 1];
    den += x[i] * x[i];
  }
  // Standard error of a lag-1 autocorrelation ~ sqrt((1 - rho^2)... ) < 1/sqrt(N) = 0.007.
  EXPECT_NEAR(num / den, std::exp(-1.0), 3.0 / std::sqrt(20000.0));
}

// angle_error_axes: line_of_sight puts the bias on the boresight, so the reported line of sight
// (the boresight formula at the read angles, written out here) is off the true one by the bias
// whatever the trunnion angle; gimbal puts it on the shaft angle, which moves the line of sight by
// bias x cos(trunnion). At T = 60 deg: 10 mr against 5 mr. Noise off, the bias exact.
TEST(RrStatistics, ShaftBiasOnTheLineOfSightOrOnTheGimbal) {
  for (const char* axes : {"gimbal", "line_of_sight"}) {
    RrConfig cfg;
    cfg.errors = RrErrorConfig::from_preset("perfect");
    cfg.errors.shaft_bias_mr = 10.0;
    cfg::parse_enum(axes, cfg.errors.angle_error_axes);
    VehicleState own = lem_at();
    const double s = 10 * kDeg, t = -60 * kDeg;
    VehicleState tgt = target_at(own, s, t, 100e3);
    RendezvousRadar rr(cfg, 1);
    rr.set_pointing(angles_for(tgt.r_mci_m - own.r_mci_m, 1));
    RrCommand c;
    c.mode = RrMode::kAutoTrack;
    rr.command(c, 0);
    RrOutput o;
    for (int i = 0; i < 3; ++i) {
      own.t_ns = tgt.t_ns = secs(i);
      o = rr.update(own, tgt);
    }
    ASSERT_TRUE(o.antenna.locked);
    const double sh = o.antenna.angles.shaft_rad, tr = o.antenna.angles.trunnion_rad;
    const Eigen::Vector3d read(std::sin(sh) * std::cos(tr), -std::sin(tr), std::cos(sh) * std::cos(tr));
    const Eigen::Vector3d truth(std::sin(s) * std::cos(t), -std::sin(t), std::cos(s) * std::cos(t));
    const double off_mr = std::acos(std::clamp(read.dot(truth), -1.0, 1.0)) * 1e3;
    const double want_mr = std::string(axes) == "gimbal" ? 10.0 * std::cos(t) : 10.0;
    std::printf("  %-13s shaft bias 10 mr at T = -60 deg: line of sight off by %.3f mr (expected %.3f)\n", axes, off_mr,
                want_mr);
    EXPECT_NEAR(off_mr, want_mr, 0.01) << axes;
  }
}
