#include "sim/truth/vehicle_truth.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sim/truth/initial_state.hpp"
#include "sim/truth/rcs.hpp"
#include "sim/truth/vehicle_detail.hpp"

// VehicleTruth's construction, state, dynamics, segments, time and output; its effector commands
// are vehicle_commands.cpp, its small attitude steps while thrusting vehicle_attitude_steps.cpp.
namespace sim {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using namespace vehicle_detail;

VehicleTruth::VehicleTruth(Vehicle which, const SimConfig& config, const MoonProfile& moon,
                           std::uint64_t scenario_seed)
    : which_(which),
      moon_(moon),
      impact_radius_m_(moon.radius_m),
      rate_limit_radps_(0.0),
      cutoff_sigma_mps_(0.0),
      rng_(scenario_seed,
           which == Vehicle::lem ? "sim.lem.thrust_termination" : "sim.csm.thrust_termination"),
      rcs_misalign_rng_(scenario_seed, which == Vehicle::lem ? "sim.lem.rcs.thrust_misalignment"
                                                             : "sim.csm.rcs.thrust_misalignment"),
      integrator_(config.integrator, *this),
      burn_integrator_(config.integrator, *this),
      burn_method_(config.integrator.burn_method),
      defer_small_steps_(config.integrator.defer_small_steps) {
  StateVector y{};
  auto engine = [](const EngineConfig& e, int tank) {
    EngineModel m;
    m.present = true;
    m.thrust_n = units::lbf_to_n(e.thrust_lbf);
    m.mdot_kgps = m.thrust_n / exhaust_velocity_mps(e.isp_s);
    m.min_throttle = e.min_throttle;
    m.tank = tank;
    return m;
  };
  Quaterniond q0 = Quaterniond::Identity();
  bool in_orbit = false;  // the circular orbit (else the given state)
  const StateInit* state_init = nullptr;
  const OrbitInit* orbit_init = nullptr;
  const InjectionInit* injection_init = nullptr;  // the LEM's injection form (else the given state)

  if (which == Vehicle::lem) {
    const LemConfig& c = config.lem;
    engines_[static_cast<int>(Engine::ascent)] = engine(c.ascent, kAscentTank);
    {
      EngineModel& d = engines_[static_cast<int>(Engine::descent)];
      d.present = true;
      d.thrust_n = units::lbf_to_n(c.descent.thrust_max_lbf);
      d.mdot_kgps = d.thrust_n / exhaust_velocity_mps(c.descent.isp_s);
      d.min_throttle = c.descent.thrust_min_lbf / c.descent.thrust_max_lbf;
      d.tank = kDescentTank;
      lag_.tau_s = c.descent.throttle_lag_s;
    }
    has_rcs_ = true;
    rcs_jet_thrust_n_ = units::lbf_to_n(c.rcs.jet_thrust_lbf);
    rcs_jet_mdot_kgps_ = rcs_jet_thrust_n_ / exhaust_velocity_mps(c.rcs.isp_s);
    rcs_misalign_sigma_rad_ = c.rcs.thrust_misalignment_mr * 1e-3;
    rcs_misalign_end_s_ = c.rcs.thrust_misalignment_end_s;
    staged_ = c.staged;
    descent_dry_kg_ = units::lb_to_kg(c.mass.descent_dry_lb);
    tank_kg_[kAscentTank] = units::lb_to_kg(c.mass.ascent_propellant_lb);
    tank_kg_[kRcsTank] = units::lb_to_kg(c.mass.rcs_propellant_lb);
    tank_kg_[kDescentTank] = staged_ ? 0.0 : units::lb_to_kg(c.mass.descent_propellant_lb);
    y[6] = units::lb_to_kg(c.mass.ascent_dry_lb) + tank_kg_[kAscentTank] + tank_kg_[kRcsTank] +
           (staged_ ? 0.0 : descent_dry_kg_ + tank_kg_[kDescentTank]);
    impact_radius_m_ = moon.radius_m + units::ft_to_m(c.site.altitude_ft);
    rate_limit_radps_ = units::deg_to_rad(c.attitude.rate_limit_dps);
    cutoff_sigma_mps_ = units::ft_to_m(c.thrust_termination_sigma_fps);
    max_sink_mps_ = units::ft_to_m(c.touchdown.max_vertical_fps);
    max_horizontal_mps_ = units::ft_to_m(c.touchdown.max_horizontal_fps);
    engine_stop_delay_s_ = c.touchdown.engine_stop_delay_s;
    q0 = from_wxyz(c.attitude.q_body_to_mci.data());
    in_orbit = c.initial == LemInitial::orbit;
    state_init = &c.state;
    orbit_init = &c.orbit;
    if (c.initial == LemInitial::injection) injection_init = &c.injection;
    if (c.initial == LemInitial::on_surface) {
      phase_ = Phase::surface;
      r_fixed_m_ = site_position_fixed_m(c.site, moon);
      q_fixed_ = site_attitude_fixed(c.site);
    }
  } else {
    const CsmConfig& c = config.csm;
    engines_[static_cast<int>(Engine::sps)] = engine(c.sps, kSpsTank);
    tank_kg_[kSpsTank] = units::lb_to_kg(c.mass.sps_propellant_lb);
    y[6] = units::lb_to_kg(c.mass.dry_lb) + tank_kg_[kSpsTank];
    rate_limit_radps_ = units::deg_to_rad(c.attitude.rate_limit_dps);
    cutoff_sigma_mps_ = units::ft_to_m(c.thrust_termination_sigma_fps);
    q0 = from_wxyz(c.attitude.q_body_to_mci.data());
    in_orbit = c.initial == CsmInitial::orbit;
    state_init = &c.state;
    orbit_init = &c.orbit;
  }

  if (phase_ == Phase::surface) {
    mass_seg_kg_ = y[6];
    slew_ = Slew::hold(q_fixed_, 0.0);
    y = surface_state(0.0);
  } else {
    if (in_orbit) {
      const CartesianState s = circular_orbit(*orbit_init, moon);
      set_vec(y, 0, s.r_mci_m);
      set_vec(y, 3, s.v_mci_mps);
    } else if (injection_init != nullptr) {
      const CartesianState s = injection_state(*injection_init, moon);
      set_vec(y, 0, s.r_mci_m);
      set_vec(y, 3, s.v_mci_mps);
    } else {
      CartesianState s{Vector3d(state_init->r_mci_m[0], state_init->r_mci_m[1], state_init->r_mci_m[2]),
                       Vector3d(state_init->v_mci_mps[0], state_init->v_mci_mps[1], state_init->v_mci_mps[2])};
      // The initial-state dispersion on a stream of its own, so it shifts no other model's draws.
      Rng dispersion_rng(scenario_seed, which == Vehicle::lem ? "sim.lem.state.dispersion" : "sim.csm.state.dispersion");
      s = disperse(s, state_init->dispersion, dispersion_rng);
      set_vec(y, 0, s.r_mci_m);
      set_vec(y, 3, s.v_mci_mps);
    }
    slew_ = Slew::hold(q0, 0.0);
  }
  begin_segment(y);
}

Event VehicleTruth::event(EventKind kind, Engine engine, double value) const {
  Event e;
  e.t_ns = now_ns_;
  e.vehicle = which_;
  e.kind = kind;
  e.engine = engine;
  e.value = value;
  return e;
}

// ---- state -------------------------------------------------------------------------------

StateVector VehicleTruth::surface_state(double t_s, Quaterniond* q_mci) const {
  // Resting on the surface: fixed in the rotating Moon. The accelerometer senses the support
  // force, a - g: the kinematic (centripetal) acceleration minus gravity, about one lunar g
  // upward. Its integral is closed-form: dv_sensed = [v(t) - v(0)] + mu/r^3 * integral of r.
  // One sincos of the half angle gives the rotation, its integral and the attitude.
  const double w = moon_.rotation_rate_radps;
  const double half = 0.5 * w * t_s;
  const double sh = std::sin(half), ch = std::cos(half);
  const double s = 2.0 * sh * ch, one_minus_c = 2.0 * sh * sh, c = 1.0 - one_minus_c;
  const Vector3d& p = r_fixed_m_;
  const Vector3d r(c * p.x() - s * p.y(), s * p.x() + c * p.y(), p.z());
  const Vector3d v(-w * r.y(), w * r.x(), 0.0);
  const Vector3d v0(-w * p.y(), w * p.x(), 0.0);
  // Integral over [0, t] of Rz(w tau) p.
  const Vector3d ir = (w > 0.0)
                          ? Vector3d((p.x() * s - p.y() * one_minus_c) / w,
                                     (p.x() * one_minus_c + p.y() * s) / w, p.z() * t_s)
                          : Vector3d(p * t_s);
  const double rn = p.norm();
  const Vector3d dvs = dv_sensed0_ + (v - v0) + (moon_.mu_m3ps2 / (rn * rn * rn)) * ir;
  StateVector y;
  set_vec(y, 0, r);
  set_vec(y, 3, v);
  y[6] = mass_seg_kg_ - mdot_kgps_ * (t_s - t_seg_s_) - lag_drawn_kg(t_s - t_seg_s_);
  set_vec(y, 7, dvs);
  if (q_mci) *q_mci = Quaterniond(ch, 0.0, 0.0, sh) * q_fixed_;
  return y;
}

StateVector VehicleTruth::state_now() const {
  switch (phase_) {
    case Phase::surface: return surface_state(now_s_);
    case Phase::flight: return with_deferred(integrator_state());
    case Phase::impacted: break;
  }
  return frozen_;
}

Quaterniond VehicleTruth::attitude(double t_s) const {
  if (phase_ == Phase::surface)
    return Quaterniond(Eigen::AngleAxisd(moon_.rotation_rate_radps * t_s, Vector3d::UnitZ())) *
           q_fixed_;
  return q_deferred_ * slew_.at(t_s);
}

// ---- dynamics ----------------------------------------------------------------------------

void VehicleTruth::rhs(double t_s, const double* y, double* ydot) const {
  const Vector3d r(y[0], y[1], y[2]);
  const double rn = r.norm();
  const Vector3d g = (-moon_.mu_m3ps2 / (rn * rn * rn)) * r;  // point-mass lunar gravity
  Vector3d a_ng = Vector3d::Zero();
  // The descent engine's lag excess (throttle_lag.hpp) adds along +X, and its flow with it.
  const double excess_n = lag_.excess_at(t_s - t_seg_s_);
  if (thrusting_) a_ng = (slew_.at(t_s) * (force_body_n_ + Vector3d(excess_n, 0.0, 0.0))) / y[6];
  ydot[0] = y[3];
  ydot[1] = y[4];
  ydot[2] = y[5];
  ydot[3] = g.x() + a_ng.x();
  ydot[4] = g.y() + a_ng.y();
  ydot[5] = g.z() + a_ng.z();
  const EngineModel& d = engines_[static_cast<int>(Engine::descent)];
  ydot[6] = -(mdot_kgps_ + (excess_n != 0.0 ? excess_n * d.mdot_kgps / d.thrust_n : 0.0));
  ydot[7] = a_ng.x();
  ydot[8] = a_ng.y();
  ydot[9] = a_ng.z();
}

void VehicleTruth::root_functions(double, const double* y, double* g) const {
  const double rn = std::sqrt(y[0] * y[0] + y[1] * y[1] + y[2] * y[2]);
  if (impact_armed_) {
    g[0] = 1.0;                     // nothing to arm
    g[1] = rn - impact_radius_m_;   // exact impact at the site radius
  } else {
    // Just lifted off with thrust barely above weight, the radius sits on the surface radius
    // to within integrator noise, which a root finder would take for an impact. So the exact
    // impact test is armed once the LEM is kArmHeight_m clear; until then an impact is a sink
    // of kHopSink_m below the site (a failed hop).
    g[0] = rn - (impact_radius_m_ + kArmHeight_m);
    g[1] = rn - (impact_radius_m_ - kHopSink_m);
  }
}

// ---- segments ----------------------------------------------------------------------------

double VehicleTruth::lag_drawn_kg(double dt) const {
  if (!lag_.active()) return 0.0;
  const EngineModel& d = engines_[static_cast<int>(Engine::descent)];
  return lag_.excess_impulse(dt) * d.mdot_kgps / d.thrust_n;
}

void VehicleTruth::settle_tanks(double t_s) {
  const double dt = t_s - t_seg_s_;
  const double lagged_kg = lag_drawn_kg(dt);
  for (int k = 0; k < kTanks; ++k) {
    if (tank_rate_[k] <= 0.0) continue;
    const double drawn = tank_rate_[k] * dt + (k == kDescentTank ? lagged_kg : 0.0);
    tank_kg_[k] = (t_s >= tank_empty_s_[k] - kTimeSlack_s) ? 0.0 : std::max(0.0, tank_kg_[k] - drawn);
  }
  mass_seg_kg_ -= mdot_kgps_ * dt + lagged_kg;
  lag_.excess_n = lag_.excess_at(dt);
  t_seg_s_ = t_s;
}

double VehicleTruth::liftoff_time_s() const {
  if (phase_ != Phase::surface || !thrusting_) return kInf;
  // Just landed, the engine still burning until the crew's stop: the LEM stays down (a thrust
  // near the weight, as at the end of a descent, would otherwise lift it off again at once).
  if (std::isfinite(engine_stop_s_)) return kInf;
  // Lift-off when the thrust along the local vertical exceeds the weight less the centripetal
  // relief: F_up / m > mu / r^2 - w^2 (x^2 + y^2) / r. Mass falls linearly in the segment.
  const double rn = r_fixed_m_.norm();
  const Vector3d up_body = q_fixed_.conjugate() * (r_fixed_m_ / rn);
  const double f_up = force_body_n_.dot(up_body);
  if (f_up <= 0.0 && !lag_.active()) return kInf;
  const double w = moon_.rotation_rate_radps;
  const double rho2 = r_fixed_m_.x() * r_fixed_m_.x() + r_fixed_m_.y() * r_fixed_m_.y();
  const double g_eff = moon_.mu_m3ps2 / (rn * rn) - w * w * rho2 / rn;
  if (lag_.active()) return lagged_liftoff_time_s(f_up, lag_.excess_n * up_body.x(), g_eff);
  const double m_crit = f_up / g_eff;
  if (mass_seg_kg_ < m_crit) return t_seg_s_;
  if (mdot_kgps_ <= 0.0) return kInf;
  return t_seg_s_ + (mass_seg_kg_ - m_crit) / mdot_kgps_;
}

// Lift-off during a throttle transient: the first root of h(s) = F_up(s) - m(s) g_eff within the
// transient (F_up and m as throttle_lag.hpp gives them), by a scan and bisection to 1e-12 s. None
// in the window: the settle event ends the transient and the closed form takes over.
double VehicleTruth::lagged_liftoff_time_s(double f_up_c, double f_up_excess, double g_eff) const {
  const double tau = lag_.tau_s;
  const auto h = [&](double s) {
    const double m = mass_seg_kg_ - mdot_kgps_ * s - lag_drawn_kg(s);
    return f_up_c + f_up_excess * std::exp(-s / tau) - m * g_eff;
  };
  if (h(0.0) >= 0.0) return t_seg_s_;
  const int n = 256;
  const double window = lag_.settle_s();
  double a = 0.0;
  for (int i = 1; i <= n; ++i) {
    double b = window * i / n;
    if (h(b) >= 0.0) {
      for (int k = 0; k < 80 && b - a > 1e-12; ++k) {
        const double mid = 0.5 * (a + b);
        (h(mid) >= 0.0 ? b : a) = mid;
      }
      return t_seg_s_ + b;
    }
    a = b;
  }
  return kInf;
}

double VehicleTruth::perilune_radius_m(const StateVector& y) const {
  const Vector3d r = vec(y, 0), v = vec(y, 3);
  const double mu = moon_.mu_m3ps2;
  const Vector3d e = (v.cross(r.cross(v))) / mu - r / r.norm();
  const double p = r.cross(v).squaredNorm() / mu;
  return p / (1.0 + e.norm());
}

void VehicleTruth::begin_segment(const StateVector& y) {
  // y is state_now(), deferred small steps included: the new segment starts from the true
  // attitude (a hold, as steps are only deferred while holding, unless apply() began a slew).
  if (defer_active_) {
    if (q_deferred_.coeffs() != Quaterniond::Identity().coeffs())
      slew_ = Slew::hold(attitude(now_s_), now_s_);
    defer_active_ = false;
  }
  q_deferred_ = Quaterniond::Identity();
  // The descent thrust now, from the last segment (settle_tanks brought its excess to now): the
  // lag starts from it. An engine lighting up starts at its setting (ignition is an event).
  const int kD = static_cast<int>(Engine::descent);
  const EngineModel& dps = engines_[kD];
  const double descent_was_n =
      engine_on_[kD] ? dps.thrust_n * throttle_ + lag_.excess_at(now_s_ - t_seg_s_) : 0.0;
  lag_.excess_n = 0.0;
  t_seg_s_ = now_s_;
  force_body_n_.setZero();
  tank_rate_.fill(0.0);
  main_thrust_n_ = 0.0;
  for (int e = 0; e < kMainEngines; ++e) {
    const EngineModel& m = engines_[static_cast<std::size_t>(e)];
    const bool on = engine_cmd_[static_cast<std::size_t>(e)] && m.present &&
                    tank_kg_[m.tank] > 0.0 &&
                    !(e == static_cast<int>(Engine::descent) && (staged_ || descent_stopped_));
    engine_on_[static_cast<std::size_t>(e)] = on;
    if (!on) continue;
    const double throttle =
        (e == static_cast<int>(Engine::descent)) ? std::clamp(throttle_cmd_, m.min_throttle, 1.0)
                                                 : 1.0;
    if (e == kD) {
      throttle_ = throttle;
      const double excess = descent_was_n > 0.0 && lag_.tau_s > 0.0 ? descent_was_n - m.thrust_n * throttle : 0.0;
      lag_.excess_n = std::abs(excess) > 1e-12 * m.thrust_n ? excess : 0.0;  // settled: snap
    }
    // Engine thrust acts along body +X, the LEM (and CSM SPS) thrust axis.
    force_body_n_.x() += m.thrust_n * throttle;
    main_thrust_n_ += m.thrust_n * throttle;
    tank_rate_[m.tank] += m.mdot_kgps * throttle;
  }
  rcs_on_ = (has_rcs_ && tank_kg_[kRcsTank] > 0.0) ? (rcs_cmd_ & 0xFFFFu) : 0u;
  if (rcs_on_) {
    const auto& dirs = rcs_jet_directions();
    // With a misalignment the jets' net thrust is turned as one (misaligned_rcs); without, each
    // jet adds to the force as it always did (the same sums, bit for bit).
    const bool misaligned = rcs_misalign_sigma_rad_ > 0.0;
    Vector3d f_rcs = Vector3d::Zero();
    for (int j = 0; j < kRcsJets; ++j) {
      if (!(rcs_on_ & (1u << j))) continue;
      const auto& d = dirs[static_cast<std::size_t>(j)];
      (misaligned ? f_rcs : force_body_n_) += rcs_jet_thrust_n_ * Vector3d(d[0], d[1], d[2]);
      tank_rate_[kRcsTank] += rcs_jet_mdot_kgps_;
    }
    if (misaligned) force_body_n_ += misaligned_rcs(f_rcs);
  }
  mdot_kgps_ = 0.0;
  next_event_s_ = kInf;
  for (int k = 0; k < kTanks; ++k) {
    mdot_kgps_ += tank_rate_[k];
    tank_empty_s_[k] = tank_rate_[k] > 0.0 ? now_s_ + tank_kg_[k] / tank_rate_[k] : kInf;
    if (k == kDescentTank && lag_.active())
      tank_empty_s_[k] = now_s_ + lagged_depletion_s(tank_kg_[k], tank_rate_[k],
                                                     lag_.excess_n * dps.mdot_kgps / dps.thrust_n, lag_.tau_s);
    next_event_s_ = std::min(next_event_s_, tank_empty_s_[k]);
  }
  // The throttle transient's end: the excess is snapped to 0 there (throttle_lag.hpp).
  if (lag_.active()) next_event_s_ = std::min(next_event_s_, now_s_ + lag_.settle_s());
  thrusting_ = mdot_kgps_ > 0.0;
  mass_seg_kg_ = y[6];
  if (phase_ == Phase::surface) {
    next_event_s_ = std::min({next_event_s_, liftoff_time_s(), engine_stop_s_});
  } else if (phase_ == Phase::flight) {
    // The end of a slew is a kink in the thrust direction: stop on it. One ending within the
    // slack is over (a stop time a few ulps ahead cannot be stepped to).
    if (slew_.turning(now_s_) && slew_.end_s() <= now_s_ + kTimeSlack_s)
      slew_ = Slew::hold(slew_.target(), now_s_);
    if (thrusting_ && slew_.turning(now_s_)) next_event_s_ = std::min(next_event_s_, slew_.end_s());
    // Gravity is an exact point mass, so a coast follows a conic: if its perilune clears the
    // surface (with the arming margin), no impact can occur in this segment.
    const bool roots =
        thrusting_ || !impact_armed_ || perilune_radius_m(y) <= impact_radius_m_ + kArmHeight_m;
    const double stop_s = std::isfinite(next_event_s_) ? next_event_s_ : now_s_ + kFarStop_s;
    // Every attitude command and slew end starts a segment. Adams climbs back from order 1 at
    // each restart (tens of us), then interpolates frames for next to nothing; the one-step
    // Verner restarts for free but pays ~2 us a frame for its Hermite output and root check.
    // So a segment expected shorter than kShortSegment_s (its stop is near, or the targets
    // come that fast) goes to Verner, the rest to Adams (docs/sim.md, "Cost of a burn").
    const bool short_segment = stop_s - now_s_ < kShortSegment_s ||
                               target_interval_s_ < kShortSegment_s;
    on_erk_ = thrusting_ && (burn_method_ == BurnMethod::erk ||
                             (burn_method_ == BurnMethod::automatic && short_segment));
    if (on_erk_)
      burn_integrator_.reset(now_s_, y, stop_s);
    else
      integrator_.reset(now_s_, y, stop_s, roots);
  }
}

void VehicleTruth::lift_off(AdvanceResult& events) {
  const StateVector y = surface_state(now_s_);
  const Quaterniond q = attitude(now_s_);
  phase_ = Phase::flight;
  impact_armed_ = false;
  slew_ = attitude_cmd_valid_ ? Slew::toward(q, q_cmd_, rate_limit_radps_, now_s_)
                              : Slew::hold(q, now_s_);
  events.add(event(EventKind::liftoff, Engine::ascent, 0.0));
  begin_segment(y);
}

void VehicleTruth::handle_internal_events(AdvanceResult& events) {
  settle_tanks(now_s_);
  for (int e = 0; e < kMainEngines; ++e) {
    const EngineModel& m = engines_[static_cast<std::size_t>(e)];
    if (engine_on_[static_cast<std::size_t>(e)] && tank_kg_[m.tank] <= 0.0)
      events.add(event(EventKind::propellant_depleted, static_cast<Engine>(e)));
  }
  if (rcs_on_ && tank_kg_[kRcsTank] <= 0.0)
    events.add(event(EventKind::propellant_depleted, Engine::rcs));
  if (engine_stop_s_ <= now_s_ + kTimeSlack_s) crew_engine_stop(events);
  begin_segment(state_now());
  if (phase_ == Phase::surface && liftoff_time_s() <= now_s_ + kTimeSlack_s) lift_off(events);
}

// The jets' net thrust f (body axes) as the episode's misalignment turns it: d = f / |f| goes to
// (d + a1 e1 + a2 e2) / |...| at the same magnitude, e1 = d x (-Y) / |d x Y|, e2 = d x e1. For the
// +X translation jets that is e1 = -Z, e2 = +Y: the axes about which the LGC's attitude
// convention (body +Y along minus the orbit normal) put Fig. 7.27's two angles when P20 drew them
// on the commanded attitude. (Along +/-Y, e1 is taken from d x Z instead.)
Vector3d VehicleTruth::misaligned_rcs(const Vector3d& f) const {
  const double n = f.norm();
  if (rcs_misalign_sigma_rad_ <= 0.0 || n <= 0.0) return f;
  const Vector3d d = f / n;
  Vector3d e1 = d.cross(-Vector3d::UnitY());
  if (e1.norm() < 1e-6) e1 = d.cross(Vector3d::UnitZ());
  e1.normalize();
  const Vector3d e2 = d.cross(e1);
  return n * (d + rcs_misalign_rad_[0] * e1 + rcs_misalign_rad_[1] * e2).normalized();
}

// ---- time ----------------------------------------------------------------------------------

void VehicleTruth::advance_to(time_ns t_end, AdvanceResult& events) {
  while (n_pending_ > 0 && pending_[0].t_ns <= t_end) {
    const Pending p = pending_[0];
    for (int k = 1; k < n_pending_; ++k)
      pending_[static_cast<std::size_t>(k - 1)] = pending_[static_cast<std::size_t>(k)];
    --n_pending_;
    advance_segmented(p.t_ns, events);
    apply(p.cmd, events);
  }
  advance_segmented(t_end, events);
}

void VehicleTruth::advance_segmented(time_ns t_end, AdvanceResult& events) {
  if (t_end <= now_ns_) return;
  const double t_end_s = to_seconds(t_end);
  // Small steps carried in closed form are folded in after kDeferMax_s even if no command
  // comes (the neglected gravity gradient grows as T^3).
  if (defer_active_ && phase_ == Phase::flight && now_s_ - t_defer0_s_ >= kDeferMax_s) {
    settle_tanks(now_s_);
    begin_segment(state_now());
  }
  for (;;) {
    if (phase_ == Phase::impacted) break;
    if (phase_ == Phase::surface) {
      if (next_event_s_ > t_end_s) break;
      now_s_ = std::max(now_s_, next_event_s_);
      now_ns_ = std::clamp(from_seconds(now_s_), now_ns_, t_end);
      handle_internal_events(events);
      continue;
    }
    double t_reached = 0.0;
    const CvodeIntegrator::Status status = on_erk_ ? burn_integrator_.advance(t_end_s, t_reached)
                                                   : integrator_.advance(t_end_s, t_reached);
    if (status == CvodeIntegrator::Status::reached) break;
    now_s_ = t_reached;
    now_ns_ = std::clamp(from_seconds(t_reached), now_ns_, t_end);
    const int root = status == CvodeIntegrator::Status::root
                         ? (on_erk_ ? burn_integrator_.root_index() : integrator_.root_index())
                         : -1;
    if (root == 0) {
      // Clear of the surface after lift-off: restart with the exact impact test armed.
      impact_armed_ = true;
      settle_tanks(now_s_);
      begin_segment(state_now());
      if (now_s_ >= t_end_s) break;
      continue;
    }
    if (status == CvodeIntegrator::Status::root) {
      // Reached the surface in flight, at the exact crossing: a landing goes on at rest there
      // (vehicle_touchdown.cpp), anything else is the impact that ends the run.
      const StateVector y = state_now();
      if (!lands(y)) {
        impact(events);
        break;
      }
      touch_down(y, events);
      continue;
    }
    handle_internal_events(events);
    // A stop time that rounding put within a few ulps before the frame end is the frame end:
    // CVODE cannot integrate that far (flag -27, tout too close to t0).
    if (now_s_ >= t_end_s - kRoundSlack * std::max(1.0, std::abs(t_end_s))) break;
  }
  now_ns_ = t_end;
  now_s_ = t_end_s;
}

// ---- output --------------------------------------------------------------------------------

void VehicleTruth::fill(lgcb::truth_state_t& out) const {
  Quaterniond q;
  const StateVector y = phase_ == Phase::surface ? surface_state(now_s_, &q) : state_now();
  if (phase_ != Phase::surface) q = attitude(now_s_);
  out.t_ns = now_ns_;
  for (int i = 0; i < 3; ++i) {
    out.r_mci_m[i] = y[static_cast<std::size_t>(i)];
    out.v_mci_mps[i] = y[static_cast<std::size_t>(3 + i)];
    out.dv_sensed_mci_mps[i] = y[static_cast<std::size_t>(7 + i)];
  }
  out.mass_kg = y[6];
  out.q_body_to_mci[0] = q.w();
  out.q_body_to_mci[1] = q.x();
  out.q_body_to_mci[2] = q.y();
  out.q_body_to_mci[3] = q.z();
  Vector3d w = Vector3d::Zero();
  if (phase_ == Phase::surface)
    w = q.conjugate() * Vector3d(0.0, 0.0, moon_.rotation_rate_radps);  // turns with the Moon
  else if (phase_ == Phase::flight)
    w = slew_.omega_body_radps(now_s_);
  for (int i = 0; i < 3; ++i) out.omega_body_radps[i] = w[i];
  out.thrust_n = main_thrust_n_ + lag_.excess_at(now_s_ - t_seg_s_);
  out.rcs_jets_on = static_cast<std::int32_t>(rcs_on_);
  out.phase = static_cast<std::int8_t>(phase_);
  out.ascent_engine_on = engine_on_[static_cast<int>(Engine::ascent)];
  out.descent_engine_on = engine_on_[static_cast<int>(Engine::descent)];
  out.sps_on = engine_on_[static_cast<int>(Engine::sps)];
  out.staged = staged_;
}

}  // namespace sim
