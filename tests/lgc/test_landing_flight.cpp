// The landing guidance's law on the LGC's fixed point (LandingGuidance<FlightArith>) against the
// double prototype's passes (landing_proto_table.hpp), within the error its scales allow: each
// input rounded to half an LSB of its word, each product and quotient rounded to half an LSB of
// the scale the law gives it (lgc/guidance/landing_guidance.hpp), propagated to first order.
// Units inside: metres and centiseconds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "landing_proto_table.hpp"
#include "lgc/fixed/arith.hpp"
#include "lgc/guidance/landing_guidance.hpp"

namespace {

namespace fx = lgc::fixed;
using F = fx::FlightArith;
using LG = lgc::guidance::LandingGuidance<F>;
using landing_table::kPasses;
using landing_table::Pass;

constexpr double kVel = 0.01, kAcc = 1e-4, kJerk = 1e-6, kTime = 100.0;  // SI to m, cs

// One LSB of a word at scale B: 2^(B - 28).
constexpr double lsb(int b) { return fx::pow2(b - 28); }
const double kLr = lsb(24), kLv = lsb(10), kLa = lsb(-4), kLj = lsb(-20), kLt = lsb(17),
             kLf = lsb(27), kLinner = lsb(-3);

LG::Targets targets(const Pass& p) {
  return {F::v<24, fx::dim::M>(p.rd[0], p.rd[1], p.rd[2]),
          F::v<10, fx::dim::MPerCs>(p.vd[0] * kVel, p.vd[1] * kVel, p.vd[2] * kVel),
          F::v<-4, fx::dim::MPerCs2>(p.ad[0] * kAcc, p.ad[1] * kAcc, p.ad[2] * kAcc),
          F::q<-20, lgc::guidance::ldim::MPerCs3>(p.jd_z * kJerk)};
}

}  // namespace

TEST(LandingGuidanceFlight, TimeToGoAgreesWithinItsScales) {
  double worst = 0.0, worst_ratio = 0.0;
  for (const Pass& p : kPasses) {
    const LG::Targets tg = targets(p);
    fx::ovfind = false;
    const LG::TgoResult t = LG::time_to_go(F::q<24, fx::dim::M>(p.rg[2]), F::q<10, fx::dim::MPerCs>(p.vg[2] * kVel),
                                           tg, F::q<17, fx::dim::Cs>(p.guess_s * kTime), F::q<0>(1e-3));
    ASSERT_TRUE(t.ok) << p.name;
    EXPECT_FALSE(fx::bov()) << p.name;
    // The root moves by dT = df / f'(T) for an error df in the cubic (m):
    const double T = p.tgo_s * kTime, jd = p.jd_z * kJerk, ad = p.ad[2] * kAcc;
    const double fp = 3 * jd * T * T - 12 * ad * T + 6 * p.vg[2] * kVel + 18 * p.vd[2] * kVel;
    const double df_inputs = 24 * kLr + 24 * T * kLv / 2 + 6 * T * T * kLa / 2 + T * T * T * kLj / 2;
    const double df_arith = kLf + 1.5 * T * kLv + T * T * kLinner;  // c0, the two mul<27>, lin, inner
    const double bound = (df_inputs + df_arith) / std::abs(fp) + 2 * kLt;  // + the step's and T's rounding
    const double err = std::abs(F::value(t.t) - T);
    worst = std::max(worst, err / kTime);
    worst_ratio = std::max(worst_ratio, err / bound);
    EXPECT_LE(err, bound) << p.name << ": " << err << " cs against a bound of " << bound << " cs";
  }
  std::printf("D3 flight vs prototype: worst %.3e s, at most %.2f of the scales' bound\n", worst, worst_ratio);
}

TEST(LandingGuidanceFlight, CommandedAccelerationAgreesWithinItsScales) {
  double worst = 0.0, worst_ratio = 0.0;
  for (const Pass& p : kPasses) {
    const LG::Targets tg = targets(p);
    fx::ovfind = false;
    const double T = p.tgo_s * kTime;
    const auto acg = LG::acceleration(F::v<24, fx::dim::M>(p.rg[0], p.rg[1], p.rg[2]),
                                      F::v<10, fx::dim::MPerCs>(p.vg[0] * kVel, p.vg[1] * kVel, p.vg[2] * kVel),
                                      tg, F::q<17, fx::dim::Cs>(T));
    EXPECT_FALSE(fx::bov()) << p.name;
    for (int i = 0; i < 3; ++i) {
      // ACG = AD + (3/4) [(1/4)(RD - RG)/(T/8) - (VD + VG)]/(T/8): the inputs (half an LSB each,
      // T included); (1/4)(RD - RG) shifted from B22 to B24 for the DDV (half an LSB of B24); the
      // DDVs truncate (one LSB of B10, of B-4); 3/4 x at B10 (half an LSB).
      const double t8 = T / 8.0;
      const double dr = p.rd[i] - p.rg[i], dv = (p.vd[i] + p.vg[i]) * kVel;
      const double dacg_dt = 6 * dv / (T * T) - 24 * dr / (T * T * T);
      const double d_inner = (kLr / 4 + kLr / 2) / t8 + kLv + kLv;  // dividend, DDV, VD + VG
      const double bound = kLa / 2 + (0.75 * d_inner + kLv / 2) / t8 + kLa + std::abs(dacg_dt) * kLt / 2;
      const double err = std::abs(F::value(acg[i]) - p.acg[i] * kAcc);
      worst = std::max(worst, err / kAcc);
      worst_ratio = std::max(worst_ratio, err / bound);
      EXPECT_LE(err, bound) << p.name << " axis " << i;
    }
  }
  std::printf("D4 flight vs prototype: worst %.3e m/s^2, at most %.2f of the scales' bound\n", worst,
              worst_ratio);
}

// The lead form on the flight words against its double instance (the same source): the
// difference stays within a few LSBs of the B-4 result per term (the coefficients at B2 carry
// 26 bits; the dividend path is the plain D4's).
TEST(LandingGuidanceFlight, LeadTimeAgreesWithTheDoubleInstance) {
  using R = fx::RefArith;
  using LR = lgc::guidance::LandingGuidance<R>;
  double worst = 0.0;
  for (const Pass& p : kPasses) {
    const LG::Targets tg = targets(p);
    const LR::Targets tr{{{p.rd[0], p.rd[1], p.rd[2]}},
                         {{p.vd[0] * kVel, p.vd[1] * kVel, p.vd[2] * kVel}},
                         {{p.ad[0] * kAcc, p.ad[1] * kAcc, p.ad[2] * kAcc}},
                         p.jd_z * kJerk};
    const double T = p.tgo_s * kTime, L = -1.0 * kTime;
    fx::ovfind = false;
    const auto acg = LG::acceleration(F::v<24, fx::dim::M>(p.rg[0], p.rg[1], p.rg[2]),
                                      F::v<10, fx::dim::MPerCs>(p.vg[0] * kVel, p.vg[1] * kVel, p.vg[2] * kVel),
                                      tg, F::q<17, fx::dim::Cs>(T), F::q<17, fx::dim::Cs>(L));
    EXPECT_FALSE(fx::bov()) << p.name;
    const auto ref = LR::acceleration({{p.rg[0], p.rg[1], p.rg[2]}}, {{p.vg[0] * kVel, p.vg[1] * kVel, p.vg[2] * kVel}},
                                      tr, T, L);
    for (int i = 0; i < 3; ++i) {
      // The plain D4's bound (the test above) scaled by the coefficients (|c| <= 1), plus the
      // coefficients' own rounding (1 LSB of B2 each, times the terms they multiply).
      const double t8 = T / 8.0;
      const double dr = std::abs(p.rd[i] - p.rg[i]) / 4.0, dv = (std::abs(p.vd[i]) + std::abs(p.vg[i])) * kVel;
      const double d_inner = (kLr / 4 + kLr / 2) / t8 + 3 * kLv;
      const double d_coef = 4 * lsb(2) * (dr / t8 + dv);
      const double bound = 2 * kLa + (0.75 * (d_inner + d_coef) + kLv / 2) / t8 + lsb(2) * std::abs(p.ad[i] * kAcc);
      const double err = std::abs(F::value(acg[i]) - ref[i]);
      worst = std::max(worst, err / bound);
      EXPECT_LE(err, bound) << p.name << " axis " << i;
    }
  }
  std::printf("D4 with LEADTIME, flight vs double: at most %.2f of the scales' bound\n", worst);
}
