#pragma once
// The terminal rendezvous phase as the LGC's rendezvous program runs it every guidance cycle
// (R-446 7.2.4.2, 7.6): coast and track, and at each thrust point of the R-Rdot criterion a new
// aim point (Figs. 7.14, 7.15), the engine choice (Fig. 7.45), orientation, the thrust period under
// the explicit guidance (7.6.1), cutoff; the phase ends at the docking range (500 ft). Nothing here
// knows the truth: the inputs are the navigation estimate, the CM ephemeris, the IMU's sensed
// velocity change and the attitude; the outputs are what the LGC commands (thruster, thrust
// direction, engine on, cutoff time). The navigation itself (marks, bias freeze, E inflation) is
// the caller's, with terminal_nav.hpp.
#include <algorithm>
#include <array>
#include <cmath>

#include "lgc/rendezvous/terminal_aimpoint.hpp"
#include "lgc/rendezvous/terminal_burn.hpp"
#include "lgc/rendezvous/terminal_criteria.hpp"
#include "lgc/rendezvous/terminal_engine.hpp"

namespace lgc::rendezvous::terminal {

enum class Mode { coast, orienting, thrusting, ended };

struct ProgramInput {
  double t_s = 0.0;
  V3 r_lem_m{}, v_lem_mps{};  // navigation estimate at t_s
  V3 r_cm_m{}, v_cm_mps{};    // CM ephemeris at t_s
  V3 dv_sensed_mps{};         // IMU: velocity change sensed over the last cycle
  V3 body_x{{1, 0, 0}}, body_y{{0, 1, 0}}, body_z{{0, 0, 1}};  // body axes in MCI (from the IMU gimbals)
};

struct ProgramOutput {
  Mode mode = Mode::coast;
  ThrusterKind thruster = ThrusterKind::none;  // selected (fires while engine_on)
  V3 thruster_body_axis{{1, 0, 0}};           // its thrust direction in body axes
  bool attitude_valid = false;                 // point thruster_body_axis along thrust_dir
  V3 thrust_dir{};                             // MCI
  bool engine_on = false;                      // fire the thruster from now
  bool cutoff = false;                         // ... and stop it at t_cutoff_s (inside this cycle)
  double t_cutoff_s = 0.0;
};

// What the program did, for the downlink and the tests.
struct ThrustPeriod {
  int point = -1;              // the criterion's point (schedule index / parabolic count)
  bool final = false;
  ThrusterKind thruster = ThrusterKind::none;
  double t_call_s = 0.0;       // thrust point reached (aim point computed)
  double t_ignition_s = 0.0, t_cutoff_s = 0.0;
  double range_m = 0.0, rdot_mps = 0.0;  // estimated, at the thrust point
  double rdot_d_mps = 0.0;
  double dv_impulsive_mps = 0.0;  // |Delta-V-hat| (Fig. 7.15)
  double dv_sensed_mps = 0.0;     // sum of |sensed dv| while thrusting
  bool continuation = false;      // second engine of a switched correction (Fig. 7.45 cases 2, 3)
};
struct AimRecord {
  double t_s = 0.0, t_arrive_s = 0.0;  // TIME and T'_A (Fig. 7.14)
  V3 r_aim_m{};                        // R_CM(T'_A)
};

class TerminalProgram {
 public:
  static constexpr int kMaxRecords = 16;

  TerminalProgram(const TerminalConfig& cfg, double mass_kg)
      : cfg_(cfg), criteria_(cfg.criteria), burn_(cfg.burn, cfg.mu_m3ps2), mass_kg_(mass_kg),
        ascent_prop_kg_(cfg.engines.ascent_propellant_lb * kLbToKg) {}

  ProgramOutput cycle(const ProgramInput& in) {
    ProgramOutput out;
    const V3 los = in.r_cm_m - in.r_lem_m;  // R_CL
    const double range = fx::abval(los);
    const double rdot = fx::dot(los, in.v_cm_mps - in.v_lem_mps) / range;
    const ThrusterSpec active = burn_.thruster();
    if (mode_ == Mode::thrusting || cutoff_pending_) {
      // The mass estimate follows the sensed velocity of the engine that fired.
      const double dv = fx::abval(in.dv_sensed_mps);
      if (active.kind == ThrusterKind::ascent) ascent_prop_kg_ -= mass_kg_ * (1.0 - std::exp(-dv / active.v_e_mps));
      mass_kg_ *= std::exp(-dv / active.v_e_mps);
      if (n_thrust_ > 0) thrusts_[n_thrust_ - 1].dv_sensed_mps += dv;
    }
    if (cutoff_pending_) {
      // The cutoff was scheduled inside the last cycle: the thrust period is over.
      cutoff_pending_ = false;
      thrusts_[n_thrust_ - 1].t_cutoff_s = t_cutoff_;
      if (switching_) {
        // Fig. 7.45 cases 2 and 3: the second engine completes the correction "to the desired
        // -100 fps level" (B to D, E to F). Its aim point is redefined from the range it starts
        // at, with the same Rdot_d (Fig. 7.14; 7.2.4.2: "T_GO is redefined at subsequent velocity
        // correction points"), so that it ends at -100 fps however long the first engine and the
        // reorientation took.
        // While it turns, the attitude follows the correction to the present aim point; the aim
        // point itself is redefined at its ignition.
        switching_ = false;
        begin_orienting(plan_.second, in, true);
      } else {
        if (current_final_) final_done_ = true;
        mode_ = Mode::coast;
      }
    }

    switch (mode_) {
      case Mode::ended:
        break;
      case Mode::coast: {
        if (criteria_.at_docking_range(range)) {
          mode_ = Mode::ended;
          break;
        }
        const ThrustCall call = criteria_.check(range, rdot);
        if (call.thrust) {
          call_ = call;
          current_final_ = call.final;
          const auto ap = aim_point(in, call.rdot_d_mps);
          if (ap.status == lo::Status::ok) {
            target_ = {ap.r_aim_m, in.t_s + ap.t_go_s};
            if (n_aim_ < kMaxRecords) aims_[n_aim_++] = {in.t_s, target_.t_arrive_s, target_.r_aim_m};
            plan_ = choose_engines(rdot, fx::abval(ap.dv_mps), mass_kg_, ascent_prop_kg_, cfg_.engines);
            t_call_ = in.t_s;
            range_call_ = range;
            rdot_call_ = rdot;
            dv_call_ = fx::abval(ap.dv_mps);
            begin_orienting(plan_.first, in, false);
            break;
          }
        }
        // Between thrust points: hold the braking attitude of the expected next thruster (the
        // corrections are "essentially entirely along the line of sight", 7.6.1), so that little
        // reorientation is left at the thrust point.
        const ThrusterKind next = -rdot > cfg_.engines.rcs_capability_fps * kFtToM ? ThrusterKind::ascent
                                                                                : ThrusterKind::rcs_2z;
        out.thruster = ThrusterKind::none;
        out.thruster_body_axis = thruster_spec(next, cfg_.engines).body_axis;
        out.attitude_valid = true;
        out.thrust_dir = los * (-1.0 / range);
        break;
      }
      default:
        break;
    }

    if (mode_ == Mode::orienting) {
      // Required velocity from here to the aim point, for the direction.
      const V3 dv = required_dv(in);
      const ThrusterSpec th = thruster_spec(orient_kind_, cfg_.engines);
      const V3 dir = fx::unit(dv);
      const V3 axis = body_to_mci(th.body_axis, in);
      out.thruster = orient_kind_;
      out.thruster_body_axis = th.body_axis;
      out.attitude_valid = true;
      out.thrust_dir = dir;
      const double err_deg = std::acos(std::clamp(fx::dot(axis, dir), -1.0, 1.0)) * 180.0 / 3.141592653589793;
      if (err_deg <= cfg_.burn.ignition_attitude_deg) {
        // Ignition. A continuation's aim point is redefined now, after the reorientation, from the
        // range it starts at (see the engine switch above).
        V3 dv_ign = dv;
        if (orient_continuation_) {
          const auto ap = aim_point(in, call_.rdot_d_mps);
          if (ap.status == lo::Status::ok) {
            target_ = {ap.r_aim_m, in.t_s + ap.t_go_s};
            if (n_aim_ < kMaxRecords) aims_[n_aim_++] = {in.t_s, target_.t_arrive_s, target_.r_aim_m};
            dv_call_ = fx::abval(ap.dv_mps);
            dv_ign = ap.dv_mps;
          }
        }
        burn_.start(target_, th, mass_kg_, in.t_s, dv_ign, dv_ign + in.v_lem_mps);
        mode_ = Mode::thrusting;
        if (n_thrust_ < kMaxRecords) {
          ThrustPeriod& p = thrusts_[n_thrust_++];
          p = ThrustPeriod{};
          p.point = call_.point;
          p.final = call_.final;
          p.thruster = orient_kind_;
          p.t_call_s = t_call_;
          p.t_ignition_s = in.t_s;
          p.range_m = range_call_;
          p.rdot_mps = rdot_call_;
          p.rdot_d_mps = call_.rdot_d_mps;
          p.dv_impulsive_mps = dv_call_;
          p.continuation = orient_continuation_;
        }
      }
    }

    if (mode_ == Mode::thrusting && !cutoff_pending_) {
      const bool first_cycle = burn_just_started();
      const BurnStep s = burn_.step(in.t_s, in.r_lem_m, in.v_lem_mps,
                                    first_cycle ? V3{} : in.dv_sensed_mps);
      last_step_ = s;
      out.thruster = burn_.thruster().kind;
      out.thruster_body_axis = burn_.thruster().body_axis;
      out.attitude_valid = true;
      out.thrust_dir = s.u_thrust;
      out.engine_on = true;
      double t_cut = s.cutoff ? s.t_cutoff_s : -1.0;
      if (plan_.switch_engines && burn_.thruster().kind == plan_.first) {
        // Fig. 7.45 cases 2, 3: the first engine stops when the closing rate reaches -capability.
        // d(Rdot)/dt = -(a_T u) . los-hat (the thrust changes the LEM velocity only).
        const double rate = -burn_.thrust_accel_mps2() * fx::dot(s.u_thrust, los) / range;
        if (rate > 0.0) {
          const double t_sw = (plan_.switch_rdot_mps - rdot) / rate;
          if (t_sw <= cfg_.burn.cycle_s && (t_cut < 0.0 || in.t_s + std::max(t_sw, 0.0) < t_cut)) {
            t_cut = in.t_s + std::max(t_sw, 0.0);
            switching_ = true;
          }
        }
      }
      if (t_cut >= 0.0) {
        out.cutoff = true;
        out.t_cutoff_s = t_cut;
        t_cutoff_ = t_cut;
        cutoff_pending_ = true;
      }
    }
    out.mode = mode_;
    return out;
  }

  Mode mode() const { return mode_; }
  bool ended() const { return mode_ == Mode::ended; }
  int thrust_periods() const { return n_thrust_; }
  const ThrustPeriod& thrust_period(int i) const { return thrusts_[i]; }
  int aim_points() const { return n_aim_; }
  const AimRecord& aim_record(int i) const { return aims_[i]; }
  double mass_kg() const { return mass_kg_; }
  double ascent_propellant_kg() const { return ascent_prop_kg_; }
  const BurnStep& last_step() const { return last_step_; }
  const Criteria& criteria() const { return criteria_; }

 private:
  struct AimSi {
    lo::Status status;
    double t_go_s;
    V3 r_aim_m, dv_mps;
  };
  // Figs. 7.14, 7.15 on the reference arithmetic (SI in, SI out).
  AimSi aim_point(const ProgramInput& in, double rdot_d_mps) const {
    using R = fx::RefArith;
    const auto ap = terminal_aim_point<R>(in.r_lem_m, in.v_lem_mps * 0.01, in.r_cm_m, in.v_cm_mps * 0.01,
                                          rdot_d_mps * 0.01, lo::mu_m3ps2<R>(cfg_.mu_m3ps2));
    return {ap.status, ap.t_go * 0.01, ap.r_aim, ap.dv * 100.0};
  }
  // Lambert from the present estimate to the thrust period's aim point, at its T'_A.
  V3 required_dv(const ProgramInput& in) const {
    using R = fx::RefArith;
    const auto l = intercept_velocity<R>(in.r_lem_m, target_.r_aim_m, lo::time_s<R>(target_.t_arrive_s - in.t_s),
                                         lo::mu_m3ps2<R>(cfg_.mu_m3ps2));
    if (l.status != lo::Status::ok) return fx::unit(in.r_lem_m - in.r_cm_m);  // keep braking attitude
    return l.v1 * 100.0 - in.v_lem_mps;
  }
  static V3 body_to_mci(const V3& b, const ProgramInput& in) {
    return in.body_x * b[0] + in.body_y * b[1] + in.body_z * b[2];
  }
  void begin_orienting(ThrusterKind k, const ProgramInput&, bool continuation) {
    orient_kind_ = k;
    orient_continuation_ = continuation;
    mode_ = Mode::orienting;
    burn_started_ = true;
  }
  bool burn_just_started() {
    const bool b = burn_started_;
    burn_started_ = false;
    return b;
  }

  TerminalConfig cfg_;
  Criteria criteria_;
  TerminalBurn burn_;
  double mass_kg_, ascent_prop_kg_;
  Mode mode_ = Mode::coast;
  ThrustCall call_{};
  EnginePlan plan_{};
  BurnTarget target_{};
  ThrusterKind orient_kind_ = ThrusterKind::none;
  bool orient_continuation_ = false, burn_started_ = false;
  bool current_final_ = false, final_done_ = false;
  bool cutoff_pending_ = false, switching_ = false;
  double t_cutoff_ = 0.0, t_call_ = 0.0, range_call_ = 0.0, rdot_call_ = 0.0, dv_call_ = 0.0;
  BurnStep last_step_{};
  std::array<ThrustPeriod, kMaxRecords> thrusts_{};
  std::array<AimRecord, kMaxRecords> aims_{};
  int n_thrust_ = 0, n_aim_ = 0;
};

}  // namespace lgc::rendezvous::terminal
