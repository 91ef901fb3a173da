#pragma once
// Independent truth for the rendezvous tests: a two-body RK4 propagator on plain arrays, the
// radar measurements written from their definitions (atan2, no b-vectors), and Box-Muller
// normals. Nothing here calls lgc/rendezvous.
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include "sim/core/units.hpp"

namespace rndz_truth {

using S6 = std::array<double, 6>;  // r (m), v (m/s)

inline S6 two_body_rate(const S6& s, double mu) {
  const double r = std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  const double k = -mu / (r * r * r);
  return {s[3], s[4], s[5], k * s[0], k * s[1], k * s[2]};
}

// Classical RK4 with n equal steps over dt.
inline S6 propagate(S6 s, double dt, double mu, int n) {
  const double h = dt / n;
  for (int i = 0; i < n; ++i) {
    auto add = [](const S6& a, const S6& b, double f) {
      S6 r;
      for (int c = 0; c < 6; ++c) r[c] = a[c] + f * b[c];
      return r;
    };
    const S6 k1 = two_body_rate(s, mu);
    const S6 k2 = two_body_rate(add(s, k1, h / 2), mu);
    const S6 k3 = two_body_rate(add(s, k2, h / 2), mu);
    const S6 k4 = two_body_rate(add(s, k3, h), mu);
    for (int c = 0; c < 6; ++c) s[c] += h / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
  }
  return s;
}

// Radar quantities of the CSM seen from the LEM, angles against the axes i, j, k (rows of
// `axes`, identity by default): elevation beta out of the i-k plane, azimuth
// theta = atan2(-z, x) (R-446 Fig. 7.9's asin forms on their branch x > 0). Angles in radians,
// rates by the quotient rule on the components x, y, z.
struct Radar {
  double range_m, range_rate_mps, beta_rad, theta_rad, beta_rate_radps, theta_rate_radps;
};
using Axes = std::array<std::array<double, 3>, 3>;
inline constexpr Axes kIdentityAxes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
inline Radar radar(const S6& lem, const S6& csm, const Axes& axes = kIdentityAxes) {
  double p[3], w[3];
  for (int a = 0; a < 3; ++a) {
    p[a] = w[a] = 0;
    for (int c = 0; c < 3; ++c) {
      p[a] += axes[a][c] * (csm[c] - lem[c]);
      w[a] += axes[a][c] * (csm[3 + c] - lem[3 + c]);
    }
  }
  const double x = p[0], y = p[1], z = p[2], vx = w[0], vy = w[1], vz = w[2];
  Radar m;
  m.range_m = std::sqrt(x * x + y * y + z * z);
  m.range_rate_mps = (x * vx + y * vy + z * vz) / m.range_m;
  const double h = std::hypot(x, z);
  m.beta_rad = std::atan2(y, h);
  m.theta_rad = std::atan2(-z, x);
  const double hdot = (x * vx + z * vz) / h;
  m.beta_rate_radps = (vy * h - y * hdot) / (h * h + y * y);
  m.theta_rate_radps = (-vz * x + z * vx) / (x * x + z * z);
  return m;
}

inline constexpr double kRadPerRev = 2 * std::numbers::pi;

// One radar quantity in the navigation's units (m, m/s, angles and rates in revolutions). Kind is
// the navigation's measurement enum (lgc::rendezvous::Meas), a template parameter so that this
// header stays free of lgc/rendezvous.
template <class Kind>
double value_of(const Radar& m, Kind t) {
  switch (t) {
    case Kind::Range: return m.range_m;
    case Kind::RangeRate: return m.range_rate_mps;
    case Kind::Beta: return m.beta_rad / kRadPerRev;
    case Kind::Theta: return m.theta_rad / kRadPerRev;
    case Kind::BetaRate: return m.beta_rate_radps / kRadPerRev;
    case Kind::ThetaRate: return m.theta_rate_radps / kRadPerRev;
  }
  return 0;
}

// Box-Muller standard normal (CONVENTIONS.md: no std::normal_distribution).
class Normal {
 public:
  explicit Normal(std::uint64_t seed) : rng_(seed) {}
  double operator()() {
    if (have_) {
      have_ = false;
      return spare_;
    }
    double u1;
    do u1 = std::ldexp(static_cast<double>(rng_() >> 11), -53);
    while (u1 <= 0.0);
    const double u2 = std::ldexp(static_cast<double>(rng_() >> 11), -53);
    const double rad = std::sqrt(-2.0 * std::log(u1));
    spare_ = rad * std::sin(2 * std::numbers::pi * u2);
    have_ = true;
    return rad * std::cos(2 * std::numbers::pi * u2);
  }

 private:
  std::mt19937_64 rng_;
  bool have_ = false;
  double spare_ = 0.0;
};

// R-446 scale: lunar mu of the r446 profile (DESIGN.md) and radius.
inline constexpr double kMu = 4.904e12;
inline constexpr double kRMoon = 1741.6e3;
using sim::units::kFtToM;

}  // namespace rndz_truth
