#pragma once
// The monitoring tests' own truths (tests/tools/test_cmc_monitor*.cpp; R-446 7.7): a mark-time
// estimate read from a computer's downlink, and a textbook two-body RK4 (a different integrator
// from either computer's Kepler) to carry one estimate to the other's mark time.
#include <gtest/gtest.h>

#include <lgcb/lgc_downlink_t.hpp>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "sim/core/units.hpp"

namespace cmc_monitor_truths {

using V3 = Eigen::Vector3d;

struct Estimate {
  double t_s = -1;
  V3 r_m, v_mps;
  double sigma_pos_m = 0, sigma_vel_mps = 0;
};

inline double value(const lgcb::lgc_downlink_t& m, const std::string& name) {
  for (int i = 0; i < m.n_values; ++i)
    if (m.names[static_cast<std::size_t>(i)] == name) return m.values[static_cast<std::size_t>(i)];
  ADD_FAILURE() << "no " << name << " on the downlink";
  return 0;
}

// A mark-time estimate from the downlink (positions in ft, velocities in fps, times in s); the
// velocity sigma only when its name sv is given.
inline Estimate estimate(const lgcb::lgc_downlink_t& m, const std::string& r, const std::string& v, const std::string& t,
                         const std::string& sp, const std::string& sv = "") {
  using sim::units::kFtToM;
  Estimate e;
  e.t_s = value(m, t);
  for (int i = 0; i < 3; ++i) {
    const std::string c(1, "xyz"[i]);
    e.r_m[i] = value(m, r + "." + c) * kFtToM;
    e.v_mps[i] = value(m, v + "." + c) * kFtToM;
  }
  e.sigma_pos_m = value(m, sp) * kFtToM;
  if (!sv.empty()) e.sigma_vel_mps = value(m, sv) * kFtToM;
  return e;
}

// Two-body RK4, steps of at most 1 s (the scenario's profile r446: the LGC's own mu,
// lgc/lgc_config.hpp).
inline std::pair<V3, V3> rk4(V3 r, V3 v, double dt_s, double mu = 4.904e12) {
  const auto acc = [mu](const V3& x) { return V3(-mu * x / std::pow(x.norm(), 3)); };
  const int n = std::max(1, static_cast<int>(std::ceil(std::fabs(dt_s) / 1.0)));
  const double h = dt_s / n;
  for (int k = 0; k < n; ++k) {
    const V3 k1r = v, k1v = acc(r);
    const V3 k2r = v + 0.5 * h * k1v, k2v = acc(r + 0.5 * h * k1r);
    const V3 k3r = v + 0.5 * h * k2v, k3v = acc(r + 0.5 * h * k2r);
    const V3 k4r = v + h * k3v, k4v = acc(r + h * k3r);
    r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return {r, v};
}

}  // namespace cmc_monitor_truths
