#pragma once
// The descent engine's thrust behind its throttle (DescentEngineConfig, sim_config.hpp): a
// first-order lag, dF/dt = (F_c - F) / tau, so over a segment that starts at s = 0 with the
// thrust F_c + X (X the excess over the setting F_c)
//
//     F(s)          = F_c + X e^(-s/tau)
//     integral F ds = F_c s + X tau (1 - e^(-s/tau))     (the impulse; the propellant is it / v_e)
//
// The mass flow follows the actual thrust (F / v_e, Isp constant over the range). The exponential
// is memoryless, so a segment restarted mid-transient (an attitude command) carries on with the
// excess decayed to that time. After kSettleTaus time constants the excess is below 1e-12 of any
// change of setting and the truth snaps it to 0 (an internal event): the neglected impulse is
// under 1e-12 F tau, and the segment after is constant-force again (its closed forms hold).
#include <algorithm>
#include <cmath>
#include <limits>

namespace sim {

struct ThrottleLag {
  static constexpr double kSettleTaus = 28.0;  // e^-28 = 6.9e-13
  double tau_s = 0.0;
  double excess_n = 0.0;  // F - F_c at the segment's start

  bool active() const { return excess_n != 0.0; }
  double excess_at(double s) const { return active() ? excess_n * std::exp(-s / tau_s) : 0.0; }
  // Integral over [0, s] of the excess (N s).
  double excess_impulse(double s) const {
    return active() ? excess_n * tau_s * -std::expm1(-s / tau_s) : 0.0;
  }
  double settle_s() const { return kSettleTaus * tau_s; }
};

// The throttle's stops: a commanded fraction of full thrust, clamped to [f_min/f_max, 1]; a
// non-finite command keeps the last setting (the caller's). Returns the fraction.
inline double clamp_throttle(double fraction, double min_fraction) {
  return std::clamp(fraction, min_fraction, 1.0);
}

// Time s >= 0 at which a flow of rate_c + excess_rate e^(-s/tau) has drawn `kg` (the flow is
// positive throughout: it lies between two positive settings). Newton on a monotone convex or
// concave function, from the constant-rate guess; exact to rounding.
inline double lagged_depletion_s(double kg, double rate_c, double excess_rate, double tau_s) {
  if (!(rate_c > 0.0)) return std::numeric_limits<double>::infinity();
  if (excess_rate == 0.0 || tau_s <= 0.0) return kg / rate_c;
  double s = std::max(0.0, (kg - excess_rate * tau_s) / rate_c);
  for (int i = 0; i < 60; ++i) {
    const double drawn = rate_c * s + excess_rate * tau_s * -std::expm1(-s / tau_s);
    const double rate = rate_c + excess_rate * std::exp(-s / tau_s);
    const double step = (drawn - kg) / rate;
    s = std::max(0.0, s - step);
    if (std::abs(step) <= 1e-15 * std::max(1.0, s)) break;
  }
  return s;
}

}  // namespace sim
