// VehicleTruth's contact with the surface in flight (vehicle_truth.hpp): the landing that leaves
// the LEM at rest where it touched, the crew's engine stop after it, and the impact that ends the
// run. Contact is the root of |r| = the site radius (vehicle_truth.cpp, root_functions): the
// reference sphere at sim.lem.site.altitude_ft, not the landing radar's terrain, and no gear
// dynamics (docs/sim.md, "Touchdown").
#include <cmath>

#include "sim/truth/vehicle_detail.hpp"
#include "sim/truth/vehicle_truth.hpp"

namespace sim {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;
using namespace vehicle_detail;

namespace {

// The velocity relative to the rotating surface, split along the local vertical at r.
struct SurfaceVelocity {
  double vertical_mps;    // up positive
  double horizontal_mps;  // magnitude
};

SurfaceVelocity surface_velocity(const Vector3d& r, const Vector3d& v, double rotation_radps) {
  const Vector3d v_rel = v - Vector3d(0.0, 0.0, rotation_radps).cross(r);
  const Vector3d up = r.normalized();
  const double vertical = v_rel.dot(up);
  return {vertical, (v_rel - vertical * up).norm()};
}

}  // namespace

bool VehicleTruth::lands(const StateVector& y) const {
  // Only the LEM with its descent stage has landing gear: an ascent stage (or the CSM) meeting
  // the surface crashes whatever its speed.
  if (which_ != Vehicle::lem || staged_) return false;
  const SurfaceVelocity s = surface_velocity(vec(y, 0), vec(y, 3), moon_.rotation_rate_radps);
  return -s.vertical_mps <= max_sink_mps_ && s.horizontal_mps <= max_horizontal_mps_;
}

void VehicleTruth::touch_down(const StateVector& y, AdvanceResult& events) {
  settle_tanks(now_s_);
  const Vector3d r = vec(y, 0), v = vec(y, 3);
  const SurfaceVelocity s = surface_velocity(r, v, moon_.rotation_rate_radps);
  touchdown_ = Touchdown{};
  touchdown_.t_ns = now_ns_;
  for (int i = 0; i < 3; ++i) {
    touchdown_.r_mci_m[static_cast<std::size_t>(i)] = r[i];
    touchdown_.v_mci_mps[static_cast<std::size_t>(i)] = v[i];
  }
  touchdown_.vertical_mps = s.vertical_mps;
  touchdown_.horizontal_mps = s.horizontal_mps;
  touchdown_.mass_kg = y[6];
  touchdown_.descent_propellant_kg = tank_kg_[kDescentTank];
  ++touchdown_revision_;

  // At rest where it touched, fixed in the rotating Moon: the contact point and the attitude at
  // contact, turned back into the Moon-fixed frame (no gear dynamics: it does not settle level).
  const Quaterniond q = attitude(now_s_);
  const Quaterniond to_fixed(AngleAxisd(-moon_.rotation_rate_radps * now_s_, Vector3d::UnitZ()));
  r_fixed_m_ = to_fixed * r;
  q_fixed_ = (to_fixed * q).normalized();
  phase_ = Phase::surface;
  slew_ = Slew::hold(q, now_s_);
  q_deferred_ = Quaterniond::Identity();
  defer_active_ = false;
  impact_armed_ = true;
  mass_seg_kg_ = y[6];
  // The gear stops the LEM in no time: the accelerometer senses that impulse (the rest velocity
  // less the contact velocity) as one step, then the support force as on any surface stay.
  dv_sensed0_.setZero();
  const StateVector rest = surface_state(now_s_);
  dv_sensed0_ = vec(y, 7) + (vec(rest, 3) - v) - vec(rest, 7);
  events.add(event(EventKind::touchdown, Engine::descent, -s.vertical_mps));

  engine_stop_s_ = now_s_ + engine_stop_delay_s_;
  if (engine_stop_delay_s_ <= 0.0) crew_engine_stop(events);
  begin_segment(surface_state(now_s_));
}

void VehicleTruth::crew_engine_stop(AdvanceResult& events) {
  // The tanks are settled to now by the caller (touch_down, handle_internal_events).
  const int kD = static_cast<int>(Engine::descent);
  if (engine_on_[kD]) events.add(event(EventKind::engine_off, Engine::descent, 0.0));
  descent_stopped_ = true;
  engine_stop_s_ = kInf;
  touchdown_.engine_stopped = true;
  touchdown_.engine_stop_t_ns = now_ns_;
  touchdown_.mass_kg = mass_seg_kg_;
  touchdown_.descent_propellant_kg = tank_kg_[kDescentTank];
  ++touchdown_revision_;
}

void VehicleTruth::impact(AdvanceResult& events) {
  // The run ends here, cleanly, at the exact crossing.
  frozen_ = state_now();
  slew_ = Slew::hold(attitude(now_s_), now_s_);
  q_deferred_ = Quaterniond::Identity();
  defer_active_ = false;
  phase_ = Phase::impacted;
  engine_on_.fill(false);
  rcs_on_ = 0;
  thrusting_ = false;
  main_thrust_n_ = 0.0;
  lag_.excess_n = 0.0;
  events.add(event(EventKind::impact, Engine::ascent, vec(frozen_, 3).norm()));
}

}  // namespace sim
