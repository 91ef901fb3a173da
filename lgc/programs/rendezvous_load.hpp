#pragma once
// The rendezvous navigation's pad load (R-446 Fig. 7.27): W_0 and the mark noise as the words a
// WordNavigator starts from (word_navigator.hpp), from the configured sigmas. Shared by P20
// (rendezvous_navigation.hpp) and the CMC's monitoring navigation (cmc_monitor_program.cpp),
// whose configurations name the same fields.
#include <algorithm>
#include <cmath>

#include "lgc/rendezvous/word_navigator.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {

// W_0: per local axis the Cholesky factor of Fig. 7.27's 2x2 block (position, cross, velocity),
// scaled to the navigator's initial groups, and the bias sigmas.
template <class B, class Cfg>
rendezvous::word::InitialW<B> initial_w_load(const Cfg& cfg) {
  using sim::units::kFtToM;
  constexpr double kTwoPi = 6.28318530717958647692;
  const rendezvous::word::Scales sc;
  rendezvous::word::InitialW<B> w;
  const double ft2 = kFtToM * kFtToM;
  for (int k = 0; k < 3; ++k) {
    const auto i = static_cast<std::size_t>(k);
    const double pp = cfg.e_lem0_position_ft2[i] * ft2;          // m^2
    const double pv = cfg.e_lem0_cross_ft_fps[i] * ft2 / 100.0;  // m^2/cs
    const double vv = cfg.e_lem0_velocity_fps2[i] * ft2 / 1e4;   // m^2/cs^2
    const double a = std::sqrt(pp), b = pv / a, c = std::sqrt(std::max(0.0, vv - b * b));
    w.a[k] = B::template q<0>(a / std::ldexp(1.0, sc.pos));
    w.b[k] = B::template q<0>(b / std::ldexp(1.0, sc.vel));
    w.c[k] = B::template q<0>(c / std::ldexp(1.0, sc.vel));
  }
  w.bias[0] = B::template q<0>(cfg.range_rate_bias_sd_fps * kFtToM / 100.0 / std::ldexp(1.0, sc.bias[0]));
  for (int i = 1; i < 3; ++i) w.bias[i] = B::template q<0>(cfg.angle_bias_sd_mr * 1e-3 / kTwoPi / std::ldexp(1.0, sc.bias[i]));
  return w;
}

// The mark noise (Fig. 7.27's alpha^2): range rate, angles, and the terminal phase's range.
template <class B, class Cfg>
rendezvous::word::Noise<B> noise_load(const Cfg& cfg) {
  using sim::units::kFtToM;
  constexpr double kTwoPi = 6.28318530717958647692;
  rendezvous::word::Noise<B> n;
  n.range_rate_frac = B::template q<0>(cfg.range_rate_pct / 100.0);
  n.range_rate_floor = B::template q<0, lgc::fixed::dim::MPerCs>(cfg.range_rate_floor_fps * kFtToM / 100.0);
  n.angle_sd = B::template q<0, lgc::fixed::dim::Rev>(cfg.angle_noise_mr * 1e-3 / kTwoPi);
  n.range_frac = B::template q<0>(cfg.terminal.range_pct / 100.0);
  n.range_floor = B::template q<14, lgc::fixed::dim::M>(cfg.terminal.range_floor_ft * kFtToM);
  return n;
}

}  // namespace lgc::programs
