// The terminal phase's words (lgc/rendezvous/terminal_scales.hpp) at the edges of what the phase
// must hold: the relative state from 500 ft and a few tenths of a fps to 5 nm plus the start lead
// at 400 fps, and beyond (overflow flagged); the rocket-equation series against libm; the R-Rdot
// criteria in flight against R-446's statements worked by hand. Truth: double arithmetic on the
// same rounded words (the fixed-point error alone) and the closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lgc/rendezvous/terminal_reference.hpp"
#include "sim/core/units.hpp"

namespace {

namespace tm = lgc::rendezvous::terminal;
namespace fx = lgc::fixed;
namespace dim = lgc::fixed::dim;
using F = fx::FlightArith;
using R = fx::RefArith;
using sim::units::kFtToM;
using sim::units::kNmToM;

tm::V3 d3(const fx::Vec3<fx::Q<27, dim::M>>& v) { return {{v[0].to_double(), v[1].to_double(), v[2].to_double()}}; }
tm::V3 d3(const fx::Vec3<fx::Q<24, dim::M>>& v) { return {{v[0].to_double(), v[1].to_double(), v[2].to_double()}}; }
tm::V3 d3(const fx::Vec3<fx::Q<7, dim::MPerCs>>& v) { return {{v[0].to_double(), v[1].to_double(), v[2].to_double()}}; }

struct Rel {
  bool ok;
  double range_m, rdot_mps, range_ref_m, rdot_ref_mps;
};
// The CSM in an 80 nm orbit, the LEM range_m away along a line of sight mostly along track,
// closing at rdot_fps with a crossing speed of a tenth of it.
Rel relative(double range_m, double rdot_fps) {
  const double rc = 1738e3 + 80 * kNmToM, vc = std::sqrt(4.904e12 / rc);
  const double un = std::sqrt(0.2 * 0.2 + 0.978 * 0.978 + 0.06 * 0.06);
  const double u[3] = {0.2 / un, 0.978 / un, 0.06 / un};
  const double w[3] = {0.0, -0.06, 0.978};  // across the line of sight (unnormalised, tiny)
  const double vr = rdot_fps * kFtToM;
  const auto rcm = F::v<27, dim::M>(rc, 1234.5, -77.25);
  const auto vcm = F::v<7, dim::MPerCs>(0.0031, vc * 0.01, 0.0002);
  const tm::V3 rc_d = d3(rcm), vc_d = d3(vcm);
  fx::Vec3<fx::Q<24, dim::M>> rl;
  fx::Vec3<fx::Q<7, dim::MPerCs>> vl;
  for (int c = 0; c < 3; ++c) {
    rl[c] = fx::Q<24, dim::M>::from_double(rc_d[c] - range_m * u[c]);
    vl[c] = fx::Q<7, dim::MPerCs>::from_double(vc_d[c] - (vr * u[c] + 0.1 * std::fabs(vr) * w[c]) * 0.01);
  }
  const tm::RelativeOn<F> f = tm::relative_state<F>(rcm, rl, vcm, vl);
  // The reference on the same rounded words.
  const tm::RelativeOn<R> r = tm::relative_state<R>(rc_d, d3(rl), vc_d, d3(vl));
  return {f.ok, f.range.to_double(), f.rdot.to_double(), r.range, r.rdot};
}

// Allowance: the range is ABVAL of an exact B16 vector, rounded at its LSB (2^-12 m): 2 LSB. The
// range rate is u_los . (V_CM - V_LEM) with UNIT's rounding (a few 2^-28 of the B1 unit vector)
// times the relative speed, rounded at the B1 LSB (2^-27 m/cs): 4 LSB plus 2^-25 |V|.
TEST(RndzTermWords, RelativeStateHoldsTheSmallestAndLargestRanges) {
  const struct {
    double range_m, rdot_fps;
  } cases[] = {{500 * kFtToM, -0.3}, {500 * kFtToM, -5.0}, {0.25 * kNmToM, -1.0}, {1.5 * kNmToM, -20.0},
               {5 * kNmToM, -319.0}, {5 * kNmToM + 30 * 400 * kFtToM, -400.0}, {60e3, -600.0}};
  for (const auto& k : cases) {
    const Rel r = relative(k.range_m, k.rdot_fps);
    ASSERT_TRUE(r.ok) << k.range_m;
    const double speed = std::fabs(k.rdot_fps * kFtToM * 0.01) * 1.01;
    const double dr = std::fabs(r.range_m - r.range_ref_m), dv = std::fabs(r.rdot_mps - r.rdot_ref_mps);
    std::printf("R %9.1f m Rdot %7.1f fps: range %.3e m (%.1f LSB), rate %.3e m/cs (%.1f LSB)\n", k.range_m, k.rdot_fps, dr,
                dr / fx::pow2(-12), dv, dv / fx::pow2(-27));
    EXPECT_LE(dr, 2 * fx::pow2(-12));
    EXPECT_LE(dv, 4 * fx::pow2(-27) + speed * fx::pow2(-25));
    // Against the closed form: the range and rate the construction put there (the B24 LEM words
    // round the LEM to 2^-4 m and 2^-21 m/cs per axis).
    EXPECT_NEAR(r.range_m, k.range_m, 0.1);
    EXPECT_NEAR(r.rdot_mps * 100.0 / kFtToM, k.rdot_fps, 1e-3);
  }
}

TEST(RndzTermWords, RelativeStateFlagsWhatTheScalesCannotHold) {
  EXPECT_FALSE(relative(70e3, -100.0).ok);        // beyond B16 m (65.5 km)
  EXPECT_FALSE(relative(5 * kNmToM, -700.0).ok);  // beyond B1 m/cs (656 fps)
}

// 1 - e^-x and [(1 - x) ln(1 - x) + x] / x^2 by their series, against libm, over the range the
// phase uses (x < 0.03) and to the stated limit 1/16. Flight: a few LSB of B0 (2^-28);
// reference: the truncation alone.
TEST(RndzTermWords, RocketEquationSeriesAgainstLibm) {
  for (double x : {fx::pow2(-14), 0.003, 0.021, 0.0625}) {
    const double e_true = -std::expm1(-x);
    const double h_true = ((1 - x) * std::log1p(-x) + x) / (x * x);
    const double e_f = tm::one_minus_exp_neg<F>(F::q<0>(x)).to_double();
    const double h_f = tm::thrust_path_factor<F>(F::q<0>(x)).to_double();
    const double xr = F::q<0>(x).to_double();  // the flight argument, rounded
    EXPECT_NEAR(e_f, -std::expm1(-xr), 8 * fx::pow2(-28)) << x;
    EXPECT_NEAR(h_f, ((1 - xr) * std::log1p(-xr) + xr) / (xr * xr), 8 * fx::pow2(-28)) << x;
    EXPECT_NEAR(tm::one_minus_exp_neg<R>(x), e_true, 2e-9 * e_true) << x;
    EXPECT_NEAR(tm::thrust_path_factor<R>(x), h_true, 2e-9 * h_true) << x;
  }
}

// R-446 7.2.4.2's schedule in flight: 5 nm -> -100, 1.5 nm -> -20, 0.25 nm -> -5 fps, each point
// consumed, and the phase's end at 500 ft (the edge: 500 ft is docked, 500 ft + 1 LSB is not).
TEST(RndzTermWords, FlightFixedScheduleAsR446) {
  tm::CriteriaOn<F> c(tm::CriteriaConfig{});
  const auto range = [](double m) { return fx::Q<16, dim::M>::from_double(m); };
  const auto rate = [](double fps) { return fx::Q<1, dim::MPerCs>::from_double(fps * kFtToM * 0.01); };
  EXPECT_FALSE(c.check(range(5.01 * kNmToM), rate(-143)).thrust);
  auto call = c.check(range(4.99 * kNmToM), rate(-143));
  ASSERT_TRUE(call.thrust);
  EXPECT_EQ(call.point, 0);
  const double lsb_fps = fx::pow2(-27) * 100 / kFtToM;  // B1 m/cs: 2.4e-6 fps
  EXPECT_NEAR(call.rdot_d.to_double() * 100 / kFtToM, -100.0, lsb_fps);
  EXPECT_FALSE(c.check(range(4.0 * kNmToM), rate(-100)).thrust);
  EXPECT_FALSE(c.check(range(1.49 * kNmToM), rate(-20.5)).thrust);  // within the 1 fps skip margin
  call = c.check(range(0.249 * kNmToM), rate(-19));
  ASSERT_TRUE(call.thrust);
  EXPECT_TRUE(call.final);
  EXPECT_NEAR(call.rdot_d.to_double() * 100 / kFtToM, -5.0, lsb_fps);
  const auto dock = range(500 * kFtToM);
  EXPECT_TRUE(c.at_docking_range(dock));
  EXPECT_FALSE(c.at_docking_range(dock + fx::Q<16, dim::M>::from_lsb(1)));
}

// 7.6.2 in flight: engine on at (Rdot + 5)^2 / 2 (R - 500) = 1/3 fps^2 (10 ft either side of the
// on-range), aimed at the 1/6 parabola Rdot_d = -5 - sqrt(x / 3) fps; the final period when the
// next coast would be under 15 s, at the smallest ranges the criterion sees (300 ft past docking).
TEST(RndzTermWords, FlightParabolicAsR446) {
  tm::CriteriaConfig cfg;
  cfg.kind = tm::CriteriaKind::parabolic;
  const auto range = [](double ft) { return fx::Q<16, dim::M>::from_double(ft * kFtToM); };
  const auto rate = [](double fps) { return fx::Q<1, dim::MPerCs>::from_double(fps * kFtToM * 0.01); };
  for (double v : {143.0, 20.0, 8.0}) {
    tm::CriteriaOn<F> c(cfg);
    const double r_on_ft = 500.0 + 3.0 * (v - 5) * (v - 5) / 2.0;
    EXPECT_FALSE(c.check(range(r_on_ft + 10), rate(-v)).thrust) << v;
    const auto call = c.check(range(r_on_ft - 10), rate(-v));
    ASSERT_TRUE(call.thrust) << v;
    const double x_ft = r_on_ft - 10 - 500.0;
    const double coast_s = (x_ft / 2.0) / (5.0 + std::sqrt(x_ft / 3.0));
    EXPECT_EQ(call.final, coast_s < 15.0) << v;
    const double want = call.final ? -5.0 : -5.0 - std::sqrt(x_ft / 3.0);
    EXPECT_NEAR(call.rdot_d.to_double() * 100 / kFtToM, want, 1e-5) << v;
  }
}

}  // namespace
