#pragma once
// Helpers for the RR tests: vehicles placed by hand, and a loop that advances the radar.
#include <cmath>

#include "radar_model/rendezvous_radar.hpp"
#include "sim/core/units.hpp"

namespace rrtest {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kMoonR = 1741.6e3;
using sim::units::kNmToM;
using sim::units::kFtToM;

// A LEM at rest at (R + alt, 0, 0) MCI with body axes = MCI axes (nav base x along MCI x).
inline radar::VehicleState lem_at(double alt_m = 100e3) {
  radar::VehicleState s;
  s.r_mci_m = {kMoonR + alt_m, 0.0, 0.0};
  return s;
}

// A target along the nav-base direction given by shaft/trunnion (boresight formula written out
// here independently of the model: (sin S cos T, -sin T, cos S cos T)).
inline radar::VehicleState target_at(const radar::VehicleState& own, double shaft_rad, double trunnion_rad,
                                     double range_m) {
  const Eigen::Vector3d u(std::sin(shaft_rad) * std::cos(trunnion_rad), -std::sin(trunnion_rad),
                          std::cos(shaft_rad) * std::cos(trunnion_rad));
  radar::VehicleState t = own;
  t.r_mci_m = own.r_mci_m + own.q_body_to_mci * u * range_m;
  return t;
}

inline sim::time_ns secs(double s) { return sim::from_seconds(s); }

// Runs the radar at a fixed frame from t0 for duration; returns the last output.
inline radar::RrOutput run(radar::RendezvousRadar& rr, radar::VehicleState own, radar::VehicleState target,
                           double t0_s, double duration_s, double frame_s = 0.01) {
  radar::RrOutput out;
  const int n = static_cast<int>(std::lround(duration_s / frame_s));
  for (int i = 0; i <= n; ++i) {
    own.t_ns = target.t_ns = secs(t0_s + i * frame_s);
    out = rr.update(own, target);
  }
  return out;
}

}  // namespace rrtest
