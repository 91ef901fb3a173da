#pragma once
// One IMU error source in the configuration: its 1-sigma, and whether a run draws it or uses
// fixed values. Drawn: each component is an independent N(0, sigma^2) deviate from the model's
// own Rng, once per run, so a Monte Carlo over seeds disperses it. Fixed: the components are
// exactly `fixed` (a scenario that wants a known error).
#include <array>
#include <cstddef>

#include "sim/core/random.hpp"

namespace imu {

template <std::size_t N>
struct ErrorTerm {
  double sigma = 0.0;
  bool drawn = true;
  std::array<double, N> fixed{};

  template <class A>
  void visit(A& a) {
    a.field("sigma", sigma, "1-sigma of each component (unit in the key name)");
    a.check(sigma >= 0.0, "must be >= 0");
    a.field("drawn", drawn, "true: draw each component N(0, sigma^2) per run; false: use fixed");
    a.field("fixed", fixed, "component values used when drawn is false");
  }

  std::array<double, N> realise(sim::Rng& rng) const {
    std::array<double, N> v{};
    for (std::size_t i = 0; i < N; ++i) v[i] = drawn ? sigma * rng.normal() : fixed[i];
    return v;
  }
};

}  // namespace imu
