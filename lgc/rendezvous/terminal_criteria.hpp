#pragma once
// The terminal R-Rdot criteria (R-446 7.2.4.2, 7.6.2): when a thrust period starts, and the desired
// range rate Rdot_d that sets its time to go T_GO = R / Rdot_d (Fig. 7.14).
//
// Fixed schedule (7.2.4.2; Fig. 7.43): at 5 nm to -100 fps, at 1.5 nm to -20, at 0.25 nm to -5.
// A point is skipped when the vehicles already close no faster than desired (Fig. 8.18 text).
//
// Parabolic (7.6.2; Fig. 7.44), referenced to the docking conditions R_dock = 500 ft,
// Rdot_dock = -5 fps: with the "braking level" a = (Rdot - Rdot_dock)^2 / 2 (R - R_dock),
//   engine on  when a >= 1/3 fps^2,  engine off when a <= 1/6 fps^2.
// R-446 prints "(R + 5 fps)^2"; the quantity that is squared is the range rate (Rdot + 5 fps), the
// closing speed left above the docking one: a is then the constant deceleration that would
// reach -5 fps at 500 ft, and the pair is a hysteresis about the parabola a = 1/4 fps^2.
// The LGC steers a thrust period by Lambert to an aim point (Fig. 7.15), so the engine-off level is
// turned into a desired range rate at the present range,
//   Rdot_d = Rdot_dock - sqrt(2 a_off (R - R_dock)),
// which is the range rate at which the engine-off criterion holds (the impulsive view of 7.2.4.2).
// The final thrust period goes to Rdot_dock itself: see CriteriaConfig::min_coast_s.
#include <algorithm>
#include <cmath>

#include "lgc/rendezvous/terminal_config.hpp"

namespace lgc::rendezvous::terminal {

struct ThrustCall {
  bool thrust = false;     // a thrust period starts now
  bool final = false;      // it is the last one (its desired range rate is the docking one)
  double rdot_d_mps = 0;   // the desired range rate (< 0)
  int point = -1;          // fixed schedule: index of the schedule point; parabolic: count
};

class Criteria {
 public:
  explicit Criteria(const CriteriaConfig& c) : c_(c), parabolic_(c.kind == CriteriaKind::parabolic) {}

  // Called at each guidance cycle of a coast with the estimated range and range rate. A point
  // that is passed is consumed whether or not it asks for thrust.
  ThrustCall check(double range_m, double rdot_mps) {
    ThrustCall call;
    const double r_dock = c_.dock_range_ft * kFtToM, rdot_dock = c_.dock_rdot_fps * kFtToM;
    if (!parabolic_) {
      const int n = static_cast<int>(c_.schedule_range_nm.size());
      while (next_ < n && range_m <= c_.schedule_range_nm[next_] * kNmToM) {
        const int k = next_++;
        const double rdot_d = c_.schedule_rdot_fps[k] * kFtToM;
        if (rdot_mps < rdot_d - c_.skip_margin_fps * kFtToM) {  // closing faster than desired
          call = {true, k == n - 1, rdot_d, k};
        }
      }
      return call;
    }
    const double x = range_m - r_dock;
    if (x <= 0.0 || rdot_mps >= rdot_dock || done_) return call;
    const double a = (rdot_mps - rdot_dock) * (rdot_mps - rdot_dock) / (2.0 * x);
    const double a_on = c_.a_on_fps2 * kFtToM, a_off = c_.a_off_fps2 * kFtToM;
    if (a < a_on) return call;
    call.thrust = true;
    call.point = count_++;
    call.rdot_d_mps = engine_off_rdot(x);
    // After this thrust period the vehicles would close at Rdot_d until a reaches a_on again,
    // at x_next = x a_off / a_on: the coast from x to x_next at |Rdot_d| (the distance covered
    // while thrusting is ignored). Too short a coast: this is the final thrust period.
    const double coast_s = (x - x * a_off / a_on) / -call.rdot_d_mps;
    if (coast_s < c_.min_coast_s) {
      call.final = true;
      call.rdot_d_mps = rdot_dock;
      done_ = true;
    }
    return call;
  }

  // The range rate on the engine-off parabola at R - R_dock = x (parabolic criterion).
  double engine_off_rdot(double x_m) const {
    return c_.dock_rdot_fps * kFtToM - std::sqrt(2.0 * c_.a_off_fps2 * kFtToM * std::max(x_m, 0.0));
  }
  // The braking level (Rdot - Rdot_dock)^2 / 2 (R - R_dock) [m/s^2].
  double braking_level(double range_m, double rdot_mps) const {
    const double d = rdot_mps - c_.dock_rdot_fps * kFtToM;
    return d * d / (2.0 * (range_m - c_.dock_range_ft * kFtToM));
  }
  // The phase ends at the docking range (7.6.1).
  bool at_docking_range(double range_m) const { return range_m <= c_.dock_range_ft * kFtToM; }
  bool parabolic() const { return parabolic_; }
  const CriteriaConfig& config() const { return c_; }

 private:
  CriteriaConfig c_;
  bool parabolic_;
  int next_ = 0;   // fixed schedule: next point
  int count_ = 0;  // parabolic: thrust periods called
  bool done_ = false;
};

}  // namespace lgc::rendezvous::terminal
