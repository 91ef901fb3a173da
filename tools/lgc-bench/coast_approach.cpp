#include "tools/lgc-bench/coast_approach.hpp"

#include <algorithm>
#include <cmath>

namespace bench {

namespace {

using S6 = std::array<double, 6>;

S6 deriv(const S6& s, double mu) {
  const double r2 = s[0] * s[0] + s[1] * s[1] + s[2] * s[2];
  const double k = -mu / (r2 * std::sqrt(r2));
  return {s[3], s[4], s[5], k * s[0], k * s[1], k * s[2]};
}

S6 axpy(const S6& x, double h, const S6& d) {
  S6 o;
  for (int i = 0; i < 6; ++i) o[i] = x[i] + h * d[i];
  return o;
}

S6 rk4(const S6& s, double h, double mu) {
  const S6 k1 = deriv(s, mu), k2 = deriv(axpy(s, h / 2, k1), mu), k3 = deriv(axpy(s, h / 2, k2), mu),
           k4 = deriv(axpy(s, h, k3), mu);
  S6 o;
  for (int i = 0; i < 6; ++i) o[i] = s[i] + h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  return o;
}

}  // namespace

S6 coast_state(const S6& s0, double mu, double dt_s, double step_s) {
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(dt_s) / step_s)));
  S6 s = s0;
  for (int i = 0; i < n; ++i) s = rk4(s, dt_s / n, mu);
  return s;
}

CoastApproach coast_closest_approach(const S6& a0, const S6& b0, double mu, double span_s, double step_s) {
  S6 a = a0, b = b0;
  double best = 1e300, t_best = 0;
  S6 rel_best{};
  for (double t = 0; t <= span_s + 1e-9; t += step_s) {
    S6 rel;
    for (int i = 0; i < 6; ++i) rel[i] = b[i] - a[i];
    const double d = std::sqrt(rel[0] * rel[0] + rel[1] * rel[1] + rel[2] * rel[2]);
    if (d < best) best = d, t_best = t, rel_best = rel;
    a = rk4(a, step_s, mu);
    b = rk4(b, step_s, mu);
  }
  // Straight-line refinement through the closest sample, within one step either side.
  const double w2 = rel_best[3] * rel_best[3] + rel_best[4] * rel_best[4] + rel_best[5] * rel_best[5];
  double tau = 0;
  if (w2 > 0) tau = -(rel_best[0] * rel_best[3] + rel_best[1] * rel_best[4] + rel_best[2] * rel_best[5]) / w2;
  tau = std::clamp(tau, -step_s, step_s);
  double m2 = 0;
  for (int i = 0; i < 3; ++i) m2 += std::pow(rel_best[i] + tau * rel_best[3 + i], 2);
  return {std::sqrt(m2), t_best + tau};
}

}  // namespace bench
