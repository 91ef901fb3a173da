#pragma once
// Angle helpers shared by the sensor models (the IMU's gimbals, the rendezvous radar's antenna).
#include <cmath>

#include "sim/core/units.hpp"

namespace sim {

// Wraps an angle into (-pi, pi].
inline double wrap_pi(double a) {
  constexpr double kPi = units::kPi;
  // Already in (-pi, pi]: remainder would return `a` exactly (its quotient rounds to 0, a tie
  // at pi going to the even 0), so the common case skips the libm call.
  if (a > -kPi && a <= kPi) return a;
  a = std::remainder(a, 2.0 * kPi);  // [-pi, pi]
  return a <= -kPi ? a + 2.0 * kPi : a;
}

}  // namespace sim
