// CDU counting: pulses over any motion equal the angle change in counts (2^15 per revolution),
// with wrap-around through 360 deg and reversals; the LGC's counters track the IMU gimbal angles
// within one count; the Apollo 11 flood fault produces its configured pulse rate.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "cdu/cdu.hpp"
#include "imu_model/imu.hpp"
#include "sim/core/random.hpp"
#include "truth.hpp"

using namespace imu_test;

namespace {
constexpr double kCountsPerRad = 32768.0 / (2.0 * kPi);
// The LGC's counter after adding pulses: 15-bit, so compare modulo 2^15 the short way.
long long mod_diff(long long a, long long b) {
  long long d = (a - b) % 32768;
  if (d >= 16384) d -= 32768;
  if (d < -16384) d += 32768;
  return d;
}
double wrap(double a) { return std::remainder(a, 2.0 * kPi); }
}  // namespace

// Random motion on all five channels: several revolutions, reversals, wraps through +/-180 and
// 0/360 deg, rates up to 1.5 rev/s. The test keeps its own unwrapped angle; the CDU sees only the
// wrapped angle. Sum of net pulses == floor(unwrapped end) - floor(unwrapped start) in counts,
// exactly, and so at every frame.
namespace {
// Counting without the maximum-rate limit (tested on its own below).
cdu::CduConfig unlimited() {
  cdu::CduConfig c;
  c.max_count_rate_pps = 0.0;
  return c;
}
}  // namespace

TEST(Cdu, PulsesEqualAngleChangeWithWrapsAndReversals) {
  cdu::Cdu c(unlimited());
  sim::Rng rng(7);
  double theta[5] = {3.1, -3.1, 0.2, 0.0, -1e-9};  // unwrapped [rad]
  double rate[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  long long net[5] = {0, 0, 0, 0, 0};
  long long start[5];
  for (int i = 0; i < 5; ++i) start[i] = static_cast<long long>(std::floor(theta[i] * kCountsPerRad));
  long long mismatches = 0, reversals = 0, wraps = 0;
  for (long long k = 0; k <= 100000; ++k) {
    const sim::time_ns t = k * sim::kDefaultFrameNs;
    if (k > 0) {
      for (int i = 0; i < 5; ++i) {
        if (k % 50 == 0) {
          const double r = rng.uniform(-9.0, 9.0);  // [rad/s]
          reversals += (r * rate[i] < 0);
          rate[i] = r;
        }
        const double before = wrap(theta[i]);
        theta[i] += rate[i] * 0.01 + rng.uniform(-1e-3, 1e-3);
        wraps += std::fabs(wrap(theta[i]) - before) > kPi;
      }
    }
    cdu::CduInput in;
    in.gimbals.outer_rad = wrap(theta[0]);
    in.gimbals.inner_rad = wrap(theta[1]);
    in.gimbals.middle_rad = wrap(theta[2]);  // any angle: the counter does not know the gimbal
    in.rr_shaft_rad = wrap(theta[3]);
    in.rr_trunnion_rad = wrap(theta[4]);
    const auto& o = c.update(in, t);
    for (int i = 0; i < 5; ++i) {
      ASSERT_GE(o.plus[i], 0);
      ASSERT_GE(o.minus[i], 0);
      ASSERT_TRUE(o.plus[i] == 0 || o.minus[i] == 0);  // no flood: one direction per frame
      net[i] += o.net(i);
      if (k == 0) net[i] = 0;  // first frame: the counter comes up from zero to the angle
      const long long expect = static_cast<long long>(std::floor(theta[i] * kCountsPerRad)) - start[i];
      // The wrapped angle loses ~1e-16 rad vs the unwrapped one: allow a boundary straddle.
      mismatches += std::llabs(net[i] - expect) > (std::fabs(std::remainder(theta[i] * kCountsPerRad, 1.0)) < 1e-6 ? 1 : 0);
    }
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(reversals, 1000);  // the motion did reverse and wrap many times
  EXPECT_GT(wraps, 1000);
}

TEST(Cdu, FirstFrameBringsCounterFromZeroToAngle) {
  cdu::Cdu c(unlimited());
  cdu::CduInput in;
  in.gimbals.outer_rad = -0.5;               // floor(-2607.6) = -2608
  in.gimbals.inner_rad = 179.0 * kDeg;       // floor(16292.9) = 16292
  in.rr_shaft_rad = 10.0 * kDeg;             // floor(910.2) = 910
  const auto& o = c.update(in, 0);
  EXPECT_EQ(o.net(cdu::kCdux), -2608);
  EXPECT_EQ(o.net(cdu::kCduy), 16292);
  EXPECT_EQ(o.net(cdu::kCduz), 0);
  EXPECT_EQ(o.net(cdu::kOptx), 910);
}

// IMU + CDU: the vehicle turns through an arbitrary attitude history with a stabilised,
// misaligned platform; the truth gimbal angles are the ones the test composed the attitude from.
// The LGC's counters (sum of pulses) stay within one count of them at every frame.
TEST(Cdu, CountersTrackImuGimbalAnglesWithinOneCount) {
  imu::ImuConfig ic = imu::ImuConfig::perfect();
  const Eigen::Quaterniond q_sm(Eigen::AngleAxisd(2.0, Eigen::Vector3d(-1, 0.5, 2).normalized()));
  ic.initial_q_sm_to_mci = {q_sm.w(), q_sm.x(), q_sm.y(), q_sm.z()};
  imu::Imu unit(ic, 1);
  cdu::Cdu c(unlimited());  // the inner gimbal turns at up to 2.15 rad/s, beyond 6,400 counts/s
  long long counter[3] = {0, 0, 0};
  long long worst = 0;
  for (long long k = 0; k <= 60000; ++k) {
    const double ts = k * 0.01;
    const double o = 3.0 * std::sin(0.05 * ts) + 0.7 * ts;  // many turns of the outer gimbal
    const double i = -2.0 * ts + 0.3 * std::cos(0.5 * ts);   // inner turns the other way
    const double m = 1.3 * std::sin(0.021 * ts);             // middle up to +/-74.5 deg
    const Eigen::Quaterniond q_body(q_sm.toRotationMatrix() * body_to_sm(o, i, m));
    const sim::time_ns t = k * sim::kDefaultFrameNs;
    const auto& io = unit.update(truth(t, q_body, Eigen::Vector3d::Zero()), t);
    cdu::CduInput in;
    in.gimbals = io.gimbals;
    in.q_sm_to_mci = io.q_sm_to_mci;
    const auto& co = c.update(in, t);
    const double truth_angle[3] = {o, i, m};  // CDUX outer, CDUY inner, CDUZ middle
    for (int j = 0; j < 3; ++j) {
      counter[j] += co.net(j);
      const long long want = static_cast<long long>(std::floor(truth_angle[j] * kCountsPerRad));
      worst = std::max(worst, std::llabs(mod_diff(counter[j], want)));
    }
  }
  EXPECT_LE(worst, 1);
}

// Flood fault: both RR counters get the configured rate of alternating +1/-1 pulses.
// Default 5,547 pulses/s per counter: 2 x 5,547 x 11.71875 us = 13.0% of the LGC's cycles.
TEST(Cdu, FloodFaultProducesConfiguredRate) {
  for (double rate : {5547.0, 6400.0, 123.4}) {
    cdu::CduConfig cfg;
    cfg.rr_flood_fault = true;
    cfg.rr_flood_start_s = 2.0;
    cfg.rr_flood_rate_pps = rate;
    cfg.max_count_rate_pps = 0.0;  // the power-up count all in frame 0, which is not summed
    cdu::Cdu c(cfg);
    cdu::CduInput in;
    in.rr_shaft_rad = 0.3;
    in.rr_trunnion_rad = -0.2;
    in.gimbals.outer_rad = 0.1;
    long long plus[5] = {}, minus[5] = {};
    long long worst_dither = 0;
    const double t_end = 102.0;
    for (sim::time_ns t = 0; t <= sim::from_seconds(t_end); t += sim::kDefaultFrameNs) {
      const auto& o = c.update(in, t);
      if (t == 0) continue;  // power-up frame
      for (int i = 0; i < 5; ++i) {
        plus[i] += o.plus[i];
        minus[i] += o.minus[i];
      }
      worst_dither = std::max(worst_dither, std::llabs(plus[cdu::kOptx] - minus[cdu::kOptx]));
      EXPECT_EQ(o.rr_flood_active, t > sim::from_seconds(2.0));
    }
    const long long expect = static_cast<long long>(std::floor(rate * (t_end - 2.0)));
    for (int i : {cdu::kOptx, cdu::kOpty}) {
      EXPECT_NEAR(static_cast<double>(plus[i] + minus[i]), static_cast<double>(expect), 1.0) << rate;
      EXPECT_LE(plus[i] - minus[i], 1);  // no net angle change
      EXPECT_GE(plus[i] - minus[i], 0);
    }
    for (int i : {cdu::kCdux, cdu::kCduy, cdu::kCduz}) EXPECT_EQ(plus[i] + minus[i], 0);  // IMU CDUs untouched
    EXPECT_LE(worst_dither, 1);
    if (rate == 5547.0) {
      const double stolen = 2.0 * rate * 11.71875e-6;  // fraction of MCTs, 1 MCT per pulse
      EXPECT_NEAR(stolen, 0.13, 0.0005);
    }
  }
}

TEST(Cdu, FloodSwitchesOffAndOn) {
  cdu::Cdu c(cdu::CduConfig{});
  cdu::CduInput in;
  long long total = 0;
  for (long long k = 0; k <= 300; ++k) {
    if (k == 100) c.set_rr_flood(true);
    if (k == 200) c.set_rr_flood(false);
    const auto& o = c.update(in, k * sim::kDefaultFrameNs);
    total += o.plus[cdu::kOpty] + o.minus[cdu::kOpty];
  }
  EXPECT_NEAR(static_cast<double>(total), 5547.0, 1.0);  // one second of flood at the default
}

// Maximum count rate (default 6,400 counts/s: 64 per 10 ms frame): a counter whose angle moves
// faster lags, never emits more than the limit in a frame, and catches up exactly.
TEST(Cdu, MaxCountRateLagsAndCatchesUp) {
  cdu::Cdu c(cdu::CduConfig{});
  cdu::CduInput in;
  in.rr_trunnion_rad = 16000.5 * 2.0 * kPi / 32768.0;  // power-up: 16,000 counts to count
  long long sum = 0, frames_to_power_up = -1;
  for (long long k = 0; k <= 400; ++k) {
    const auto& o = c.update(in, k * sim::kDefaultFrameNs);
    ASSERT_LE(o.plus[cdu::kOpty] + o.minus[cdu::kOpty], 64);
    sum += o.net(cdu::kOpty);
    if (sum == 16000 && frames_to_power_up < 0) frames_to_power_up = k;
  }
  EXPECT_EQ(frames_to_power_up, 250);  // 16,000 / 64 per frame: 2.5 s
  // Now 20,000 counts/s for 1 s (200 counts per frame), then stop.
  const double start = 16000.5;
  for (long long k = 1; k <= 400; ++k) {
    in.rr_trunnion_rad = (start + 200.0 * static_cast<double>(std::min<long long>(k, 100))) * 2.0 * kPi / 32768.0;
    const auto& o = c.update(in, (400 + k) * sim::kDefaultFrameNs);
    ASSERT_LE(std::abs(o.net(cdu::kOpty)), 64);
    sum += o.net(cdu::kOpty);
  }
  // 20,000 counts at 64 per frame: caught up after 313 frames (the lag peaked at 13,600 counts,
  // under the half revolution the short-way count can follow); the 15-bit counter wrapped.
  EXPECT_EQ(mod_diff(sum, 36000), 0);
}

// count_code's floor_to_int64 is std::floor as an integer, at and on either side of whole
// counts over more than a revolution each way, at +-0 and at the largest exactly held values.
TEST(Cdu, FloorToInt64IsFloor) {
  auto floor_ref = [](double x) { return static_cast<std::int64_t>(std::floor(x)); };
  std::vector<double> xs{0.0, -0.0, 0x1p52, -0x1p52, 0x1p62, -0x1p62, 5e-324, -5e-324};
  for (int k = -40000; k <= 40000; ++k) {
    const double x = k;
    xs.insert(xs.end(), {x, std::nextafter(x, 1e9), std::nextafter(x, -1e9), x + 0.5});
  }
  for (double x : xs) ASSERT_EQ(cdu::floor_to_int64(x), floor_ref(x)) << x;
}
