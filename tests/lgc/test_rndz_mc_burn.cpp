// The midcourse correction's burn on the words (lgc/programs/midcourse_burn.hpp, issue 13): the
// jets' acceleration from a measured Delta-V and time, and the time still to burn as whole
// centiseconds, on FlightArith against the exact quotient, over the range P20 flies (0.05-3 m/s^2:
// the +X jets on the 27,000 lb LEM with its descent stage up to the ascent stage's last pounds;
// 0.01-30 m/s of Delta-V) and at the scales' edges.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lgc/programs/midcourse_burn.hpp"

namespace {

using F = lgc::fixed::FlightArith;
using W = lgc::rendezvous::terminal::Words<F>;
namespace dim = lgc::fixed::dim;
namespace p20 = lgc::programs::p20;

W::Speed speed(double mps) { return F::q<7, dim::MPerCs>(mps * 0.01); }
W::Accel accel(double mps2) { return F::q<-9, dim::MPerCs2>(mps2 * 1e-4); }

// The rest of a burn over the acceleration, to the whole centisecond: within one centisecond of
// the exact quotient (the words' roundings are 1e-7 of it; a quotient on a half centisecond may
// round either way).
TEST(RndzMcBurn, TimeToBurnAgainstTheExactQuotient) {
  double worst_cs = 0;
  for (double a : {0.05, 0.2, 0.69, 3.0})
    for (double dv : {0.01, 0.1, 1.0, 5.0, 30.0}) {
      const double exact_cs = dv / a * 100.0;
      if (exact_cs > 1300 * 100.0) continue;  // beyond the B17 cs time to go (1310 s)
      const std::int64_t cs = p20::burn_cs<F>(speed(dv), accel(a));
      EXPECT_LE(std::fabs(static_cast<double>(cs) - exact_cs), 1.0) << dv << " m/s at " << a << " m/s^2";
      worst_cs = std::max(worst_cs, std::fabs(static_cast<double>(cs) - exact_cs));
    }
  std::printf("time to burn, flight - exact: at most %.3f cs\n", worst_cs);
  // Nothing left (or the measured change already past the commanded): no time to burn.
  EXPECT_EQ(p20::burn_cs<F>(speed(0.0), accel(0.69)), 0);
  EXPECT_EQ(p20::burn_cs<F>(speed(-0.02), accel(0.69)), 0);
  // Near the edge of the B17 cs time to go: 30 m/s at 0.025 m/s^2 is 1200 s.
  EXPECT_NEAR(static_cast<double>(p20::burn_cs<F>(speed(30.0), accel(0.025))), 120000.0, 1.0);
}

// The acceleration a burn measured: Delta-V over the jets-on time. The quotient is formed with
// the dividend at B8 m/cs (lgc/orbit/detail.hpp's div: Bout + By = -9 + 17), whose LSB, 2^-20
// m/cs, bounds the relative error by 2^-20 / dv: 1.9e-3 for the smallest change here (0.05 m/s,
// five PIPA counts, whose own quantization is 20 %), 7e-5 for a SERVICER period of the four +X
// jets on the ascent stage (1.4 m/s). Plus 1e-6 for the quotient's own rounding.
TEST(RndzMcBurn, AccelerationAgainstTheExactQuotient) {
  double worst = 0;
  for (double dv : {0.05, 1.0, 10.0})
    for (std::int64_t burn : {50, 200, 1500, 30000}) {
      const double exact = dv * 0.01 / static_cast<double>(burn);  // m/cs^2
      if (exact * 1e4 < 0.01 || exact * 1e4 > 19.0) continue;      // outside what the jets give
      const W::Accel a = p20::burn_accel<F>(speed(dv), p20::burn_dt<F>(burn));
      const double allow = std::ldexp(1.0, -20) / (dv * 0.01) + 1e-6;
      EXPECT_NEAR(a.to_double(), exact, allow * exact) << dv << " m/s over " << burn << " cs";
      worst = std::max(worst, std::fabs(a.to_double() - exact) / exact / allow);
    }
  std::printf("acceleration, flight - exact: at most %.2f of the allowance\n", worst);
  // A SERVICER period (200 cs) as a B17 time word is exact.
  EXPECT_DOUBLE_EQ(p20::burn_dt<F>(200).to_double(), 200.0);
  EXPECT_DOUBLE_EQ(p20::burn_dt<F>(130000).to_double(), 130000.0);
}

}  // namespace
