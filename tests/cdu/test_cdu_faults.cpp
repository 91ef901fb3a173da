// CDU channel faults: a stuck counter is silent and catches up on release; a noisy counter's
// pulses jitter with the configured angle noise but never drift.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cdu/cdu.hpp"
#include "stats.hpp"

using namespace imu_test;

namespace {
constexpr double kCountsPerRad = 32768.0 / 6.283185307179586;
}

TEST(CduFaults, StuckCounterSilentThenCatchesUp) {
  cdu::CduConfig cfg;
  cfg.faults.stuck = {false, true, false, false, false};
  cdu::Cdu c(cfg);
  cdu::CduInput in;
  long long sum = 0;
  for (long long k = 0; k <= 100; ++k) {
    in.gimbals.inner_rad = 0.001 * static_cast<double>(k);  // 0.1 rad in all: 521 counts
    sum += c.update(in, k * sim::kDefaultFrameNs).net(cdu::kCduy);
  }
  EXPECT_EQ(sum, 0);
  c.set_stuck(cdu::kCduy, false);
  // Released: it re-tracks at the maximum count rate (64 per frame), 521 counts in 9 frames.
  for (long long k = 101; k <= 120; ++k) sum += c.update(in, k * sim::kDefaultFrameNs).net(cdu::kCduy);
  EXPECT_EQ(sum, static_cast<long long>(std::floor(0.1 * kCountsPerRad)));
}

// Angle noise of sigma counts: per-frame net pulses are floor differences of (angle + noise),
// variance 2 sigma^2 + 1/6 for a fixed angle. Neighbouring frames share one noise draw, so only
// every other frame's pulses enter the chi-square check (those are independent). The sum is the
// code of the last noisy angle, so it stays within a few sigma of the true angle however long
// the run.
TEST(CduFaults, NoisyCounterJittersWithoutDrift) {
  cdu::CduConfig cfg;
  cfg.max_count_rate_pps = 0.0;  // the power-up count in frame 0, which is not sampled
  const double sigma_counts = 4.0;
  cfg.faults.noise_arcsec[cdu::kOptx] = sigma_counts * 360.0 * 3600.0 / 32768.0;
  cdu::Cdu c(cfg, 9);
  cdu::CduInput in;
  in.rr_shaft_rad = 0.25;
  std::vector<double> x;
  long long sum = 0, worst = 0;
  const long long base = static_cast<long long>(std::floor(0.25 * kCountsPerRad));
  for (long long k = 0; k <= 20000; ++k) {
    const int d = c.update(in, k * sim::kDefaultFrameNs).net(cdu::kOptx);
    sum += d;
    if (k > 0 && k % 2 == 0) x.push_back(d);
    worst = std::max(worst, std::llabs(sum - base));
  }
  const SigmaCheck s = check_sigma(x, std::sqrt(2.0 * sigma_counts * sigma_counts + 1.0 / 6.0));
  EXPECT_TRUE(s.ok()) << "rms " << s.rms << " interval " << s.rms_lo << " .. " << s.rms_hi;
  EXPECT_LE(worst, static_cast<long long>(6.0 * sigma_counts));  // 6 sigma over 20,000 frames
}

#include "sim/core/config.hpp"

TEST(CduConfig, LoadsFaultsAndNamesBadKeys) {
  cdu::CduConfig c;
  cfg::load(YAML::Load("rr_flood_fault: true\nfaults:\n  stuck: [false, false, true, false, false]\n"), "t.yaml", c);
  EXPECT_TRUE(c.rr_flood_fault);
  EXPECT_TRUE(c.faults.stuck[2]);
  EXPECT_EQ(c.rr_flood_rate_pps, 5547.0);
  try {
    cdu::CduConfig d;
    cfg::load(YAML::Load("faults:\n  noise_arcsec: [0, 0, -1, 0, 0]\n"), "t.yaml", d);
    FAIL();
  } catch (const cfg::Error& e) {
    EXPECT_EQ(e.key_path(), "faults.noise_arcsec");
  }
  EXPECT_THROW(
      {
        cdu::CduConfig d;
        cfg::load(YAML::Load("preset: fig7_27\n"), "t.yaml", d);
      },
      cfg::Error);
}
