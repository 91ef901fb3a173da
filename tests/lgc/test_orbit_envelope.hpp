#pragma once
// The operating envelope of the conic routines (docs/lgc-orbit.md, "Operating envelope"): lunar
// orbits from 30,000 ft perilune to 100 nm, eccentricities 0..0.3, as the guidance programs use
// them (R-446 5.4 CSM orbits and ascent transfers, 6.2.5 ascent targeting, 7.2 rendezvous), with
// the states built analytically from the elements, and the error budgets of the flight instance
// against the reference derived from the flight scales.
#include <array>
#include <cmath>

#include "test_orbit_cases.hpp"
#include "test_orbit_util.hpp"
#include "sim/core/units.hpp"

namespace orbit_envelope {

using V3 = std::array<double, 3>;
namespace lo = lgc::orbit;
using F = lgc::fixed::FlightArith;
using R = lgc::fixed::RefArith;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kMu = 4.904e12;        // profile r446 (sim::moon_profile)
inline constexpr double kMoonR = 1741.6e3;     // profile r446 reference radius
using sim::units::kFtToM;
using sim::units::kNmToM;

// A conic from its elements: perilune altitude, eccentricity, true anomaly of the state, and the
// plane's orientation (inclination about x, then a rotation about z).
struct Orbit {
  double hp_m = 0, e = 0, nu = 0, inc = 0, node = 0;
  double rp() const { return kMoonR + hp_m; }
  double a() const { return rp() / (1.0 - e); }
  double p() const { return a() * (1.0 - e * e); }
  double period_s() const { return 2.0 * kPi * std::sqrt(a() * a() * a() / kMu); }
  double v_perilune() const { return std::sqrt(kMu * (1.0 + e) / rp()); }
  double g_perilune() const { return kMu / (rp() * rp()); }
  V3 rotate(double x, double y) const {
    const double yi = y * std::cos(inc), zi = y * std::sin(inc);
    return {x * std::cos(node) - yi * std::sin(node), x * std::sin(node) + yi * std::cos(node), zi};
  }
  // Position and velocity at true anomaly nu + dnu.
  V3 r(double dnu = 0) const {
    const double f = nu + dnu, rad = p() / (1.0 + e * std::cos(f));
    return rotate(rad * std::cos(f), rad * std::sin(f));
  }
  V3 v(double dnu = 0) const {
    const double f = nu + dnu, k = std::sqrt(kMu / p());
    return rotate(-k * std::sin(f), k * (e + std::cos(f)));
  }
  // Time from the state to true anomaly nu + dnu (0 < dnu < 2 pi), by Kepler's equation.
  double time_to(double dnu) const {
    auto mean = [&](double f) {
      const double ea = 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(f / 2), std::sqrt(1.0 + e) * std::cos(f / 2));
      return ea - e * std::sin(ea);
    };
    double dm = mean(nu + dnu) - mean(nu);
    while (dm < 0) dm += 2.0 * kPi;
    while (dm >= 2.0 * kPi) dm -= 2.0 * kPi;
    return dm / (2.0 * kPi) * period_s();
  }
};

// The flight inputs (rounded to the interface scales) and the same values for the reference.
struct Inputs {
  lo::Pos<F> rf;
  lo::Vel<F> vf;
  lo::Pos<R> rr;
  lo::Vel<R> vr;
};
inline Inputs inputs(const V3& r, const V3& v) {
  Inputs in;
  in.rf = orbit_util::pos<F>(r);
  in.vf = orbit_util::vel<F>(v);
  in.rr = {{F::value(in.rf[0]), F::value(in.rf[1]), F::value(in.rf[2])}};
  in.vr = {{F::value(in.vf[0]), F::value(in.vf[1]), F::value(in.vf[2])}};
  return in;
}
inline lo::Mu<F> mu_f() { return lo::mu_m3ps2<F>(kMu); }
inline double mu_r() { return mu_f().to_double(); }

// The period (s) of the rounded state, in double: the analytic truth for period closure.
inline double period_of(const lo::Pos<R>& r, const lo::Vel<R>& v) {
  const V3 rm = orbit_util::metres<R>(r), vm = orbit_util::mps<R>(v);
  const double mu = mu_r() * 1e4;  // m^3/s^2
  const double rad = std::sqrt(rm[0] * rm[0] + rm[1] * rm[1] + rm[2] * rm[2]);
  const double a = 1.0 / (2.0 / rad - (vm[0] * vm[0] + vm[1] * vm[1] + vm[2] * vm[2]) / mu);
  return 2.0 * kPi * std::sqrt(a * a * a / mu);
}

// ---- Budgets of the flight Kepler against the reference on the same rounded inputs ----
//
// Base, one call: 2 m and 5 mm/s (the fixed-point resolution of the f and g series and the
// Stumpff functions: test_orbit_kepler's budget).
//
// The energy the flight instance propagates: alpha = 2/r^ - v^2 (L/a) differs from the exact value
// of the same inputs by at most
//   r^ = |r|/L rounded at B3 (2^-25), through 2/r^: 2 2^-25 / r^2 <= 8.6e-8 (r^ >= 0.83, 30,000 ft),
//   2/r^ truncated at B2: 2^-26 = 1.5e-8,
//   v^ = v/V truncated at B2 per component: 2 sqrt(3) |v^| 2^-26 <= 6.0e-8 (|v^| <= 1.15),
//   v^2 rounded at B4: 2^-25 = 3.0e-8,
// i.e. 1.9e-7 absolute, at most kEpsAlpha of alpha (alpha >= 0.76 in the envelope, a <= 2750 km).
// Its mean motion is then wrong by 1.5 kEpsAlpha, an along-track drift 1.5 kEpsAlpha v t over the
// time flown (t reduced by whole periods), and a velocity error of g times that time.
inline constexpr double kEpsAlpha = 2.5e-7;
// The period the flight instance removes whole periods with, P^ = 2 pi / (alpha sqrt(alpha)) at
// B4: 1.5 kEpsAlpha, plus n^ = alpha sqrt(alpha) rounded at B3 (2^-26 / n^ <= 2.2e-8 for
// n^ >= 0.67), sqrt(alpha) at B1 (4e-9) and the quotient truncated at B4 (2^-24 / P^ <= 1.3e-8).
inline constexpr double kEpsPeriod = 1.5 * kEpsAlpha + 2.2e-8 + 4e-9 + 1.3e-8;

// t reduced into (-P/2, P/2] and the number of whole periods removed.
inline double reduced(double t, double period, double* k = nullptr) {
  const double n = std::round(t / period);
  if (k != nullptr) *k = n;
  return t - n * period;
}
// Flight - reference position and velocity budgets for a time t on an orbit of period P whose
// speed and gravity are at most v_max and g_max.
inline double kepler_dr_budget(double t, double period, double v_max) {
  double k = 0;
  const double tr = reduced(t, period, &k);
  return 2.0 + 1.5 * kEpsAlpha * v_max * std::fabs(tr) + kEpsPeriod * v_max * std::fabs(k) * period;
}
inline double kepler_dv_budget(double t, double period, double g_max) {
  double k = 0;
  const double tr = reduced(t, period, &k);
  return 0.005 + 1.5 * kEpsAlpha * g_max * std::fabs(tr) + kEpsPeriod * g_max * std::fabs(k) * period;
}

}  // namespace orbit_envelope
