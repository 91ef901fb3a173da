// PIPA pulses: free fall reads zero; under thrust the accumulated pulses equal the analytic
// integral of specific force within one pulse per axis; no velocity is lost to quantization.
#include <gtest/gtest.h>

#include <cmath>

#include "imu_model/imu.hpp"
#include "imu_model/pipa.hpp"
#include "sim/core/random.hpp"
#include "truth.hpp"

using namespace imu_test;

namespace {
imu::ImuConfig rotated_perfect(const Eigen::Quaterniond& q_sm) {
  imu::ImuConfig c = imu::ImuConfig::perfect();
  c.initial_q_sm_to_mci = {q_sm.w(), q_sm.x(), q_sm.y(), q_sm.z()};
  return c;
}
}  // namespace

TEST(Pipa, FreeFallReadsZeroForAnHour) {
  const Eigen::Quaterniond q_sm(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  imu::Imu unit(rotated_perfect(q_sm), 7);
  const Eigen::Vector3d dv(1234.567, -89.01, 2.5);  // constant: an earlier burn, now coasting
  long long nonzero = 0;
  for (sim::time_ns t = 0; t <= 3600 * sim::kNsPerSecond; t += sim::kDefaultFrameNs) {
    // The vehicle tumbles slowly; a stabilised platform and constant dv_sensed give no pulses.
    const Eigen::Quaterniond q_body(Eigen::AngleAxisd(0.01 * sim::to_seconds(t), Eigen::Vector3d::UnitZ()));
    const auto& o = unit.update(truth(t, q_body, dv), t);
    for (int i = 0; i < 3; ++i) nonzero += o.pipa_pulses[i] != 0;
  }
  EXPECT_EQ(nonzero, 0);
}

// Ascent-engine burn of R-446 Vol. II Sec. 6.4 (3500 lbf, Isp 306 s, 10,500 lb initial mass,
// 421 s): specific force F/(m0 - mdot t) along a fixed direction, so
//   integral a dt = Isp g0 ln(m0 / (m0 - mdot t))   (rocket equation, analytic).
TEST(Pipa, BurnPulsesEqualAnalyticIntegralWithinOnePulse) {
  const double g0 = 9.80665, thrust_n = 3500.0 * 4.4482216152605, m0 = 10500.0 * 0.45359237, isp = 306.0;
  const double mdot = thrust_n / (isp * g0);
  const Eigen::Vector3d u = Eigen::Vector3d(0.3, 0.9, -0.2).normalized();
  const Eigen::Quaterniond q_sm(Eigen::AngleAxisd(-1.1, Eigen::Vector3d(0.2, -1, 0.5).normalized()));
  imu::Imu unit(rotated_perfect(q_sm), 3);
  const Eigen::Vector3d u_sm = q_sm.conjugate() * u;  // thrust direction in SM axes
  long long sum[3] = {0, 0, 0};
  double worst = 0.0;
  const sim::time_ns burn = 421 * sim::kNsPerSecond;
  for (sim::time_ns t = 0; t <= burn; t += sim::kDefaultFrameNs) {
    const double ts = sim::to_seconds(t);
    const double dv_mag = isp * g0 * std::log(m0 / (m0 - mdot * ts));
    const auto& o = unit.update(truth(t, Eigen::Quaterniond::Identity(), u * dv_mag), t);
    for (int i = 0; i < 3; ++i) {
      sum[i] += o.pipa_pulses[i];
      worst = std::fmax(worst, std::fabs(static_cast<double>(sum[i]) - dv_mag * u_sm[i] / 0.01));
    }
  }
  const double total = isp * g0 * std::log(m0 / (m0 - mdot * 421.0));
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::fabs(sum[i] - total * u_sm[i] / 0.01), 1.0) << i;
  EXPECT_LT(worst, 1.0);  // and at every frame of the burn
}

// Arbitrary increments of both signs: the pulses always equal floor(integral / 1 cm/s).
TEST(Pipa, QuantizerCarriesEveryRemainder) {
  imu::PulseQuantizer q(0.01);
  sim::Rng rng(42);
  double integral = 0.0;
  long long sum = 0;
  for (int k = 0; k < 200000; ++k) {
    const double inc = rng.uniform(-0.037, 0.041);
    integral += inc;
    sum += q.add(inc);
    // The remainder left over is in [0, 1) pulse: nothing lost, nothing invented.
    const double rem = integral / 0.01 - static_cast<double>(sum);
    ASSERT_GE(rem, -1e-9) << k;
    ASSERT_LT(rem, 1.0 + 1e-9) << k;
  }
}

// Caged platform on a vehicle turning at R-446's maximum attitude rate (10 deg/s, Sec. 6.4)
// about body Z while thrusting about 3 m/s^2 along body X. In MCI the specific force is
// a (cos wt, sin wt, 0), so the sensed velocity is analytic: (a/w)(sin wt, 1 - cos wt, 0).
// The SM turns with the body, so PIPA X reads a t and PIPA Y nothing, within one pulse.
TEST(Pipa, CagedPlatformOnTurningVehicle) {
  imu::ImuConfig c = imu::ImuConfig::perfect();
  c.initial_mode = imu::Mode::caged;
  imu::Imu u(c, 1);
  // 3.00017 m/s^2: a t = 30,001.7 pulses at 100 s, off a pulse boundary so that "within one
  // pulse" is strict (at exactly 30,000 the mid-frame resolution's (w dt)^2/24 shortfall, 0.004
  // pulse, would floor to 29,999).
  const double a = 3.00017, w = 10.0 * kDeg;
  long long sum[3] = {0, 0, 0};
  for (sim::time_ns t = 0; t <= 100 * sim::kNsPerSecond; t += sim::kDefaultFrameNs) {
    const double ts = sim::to_seconds(t);
    const Eigen::Quaterniond q(Eigen::AngleAxisd(w * ts, Eigen::Vector3d::UnitZ()));
    const Eigen::Vector3d dv(a / w * std::sin(w * ts), a / w * (1.0 - std::cos(w * ts)), 0.0);
    const auto& o = u.update(truth(t, q, dv), t);
    for (int i = 0; i < 3; ++i) sum[i] += o.pipa_pulses[i];
  }
  EXPECT_LT(std::fabs(static_cast<double>(sum[0]) - a * 100.0 / 0.01), 1.0);
  EXPECT_LE(std::llabs(sum[1]), 1);
  EXPECT_LE(std::llabs(sum[2]), 1);
}
