#pragma once
// The terminal phase's reference instance with an SI interface (metres, m/s, seconds, kg, N): the
// RefArith instance of the templates in terminal_criteria/engine/burn/program.hpp, converted at
// the interface. The acceptance harness (tests/acceptance/test_rndz_term_support.hpp) and the
// tests drive it; P20 flies the templates on FlightArith (lgc/programs/terminal_phase.hpp) and
// never this header (the flight path names no double: tests/lgc/compile/p20_terminal_flight_path.cpp).
#include <cmath>

#include "lgc/fixed/vector.hpp"
#include "lgc/rendezvous/terminal_program.hpp"

namespace lgc::rendezvous::terminal {

using V3 = lgc::fixed::Vec3<double>;

// ---- the reference instance in SI (the harness's and the tests' interface) ---------------------
struct ThrustCall {
  bool thrust = false;
  bool final = false;
  double rdot_d_mps = 0;
  int point = -1;
};

class Criteria {
 public:
  explicit Criteria(const CriteriaConfig& c) : c_(c), on_(c) {}

  ThrustCall check(double range_m, double rdot_mps) {
    const ThrustCallOn<fx::RefArith> k = on_.check(range_m, rdot_mps * 0.01);
    return {k.thrust, k.final, k.rdot_d * 100.0, k.point};
  }
  double engine_off_rdot(double x_m) const { return on_.engine_off_rdot(x_m) * 100.0; }
  // The braking level (Rdot - Rdot_dock)^2 / 2 (R - R_dock) [m/s^2], for reports.
  double braking_level(double range_m, double rdot_mps) const {
    const double d = rdot_mps - c_.dock_rdot_fps * kFtToM;
    return d * d / (2.0 * (range_m - c_.dock_range_ft * kFtToM));
  }
  bool at_docking_range(double range_m) const { return on_.at_docking_range(range_m); }
  bool parabolic() const { return on_.parabolic(); }
  const CriteriaConfig& config() const { return c_; }

 private:
  CriteriaConfig c_;
  CriteriaOn<fx::RefArith> on_;
};

// ---- the reference instance in SI ---------------------------------------------------------------
struct ThrusterSpec {
  ThrusterKind kind = ThrusterKind::none;
  double thrust_n = 0.0;
  double v_e_mps = 0.0;    // effective exhaust velocity, Isp g0
  V3 body_axis{{1, 0, 0}};  // direction of its thrust in body axes
};

inline ThrusterSpec thruster_spec(ThrusterKind k, const EngineChoiceConfig& c) {
  const ThrusterOn<fx::RefArith> t = thruster_on<fx::RefArith>(k, c);
  ThrusterSpec s;
  s.kind = k;
  s.thrust_n = t.thrust * 1e4;
  s.v_e_mps = t.v_e * 100.0;
  s.body_axis = V3{{0, 0, 0}};
  s.body_axis[body_axis_index(k)] = body_axis_sign(k);
  return s;
}

struct EnginePlan {
  ThrusterKind first = ThrusterKind::rcs_2z;
  bool switch_engines = false;
  ThrusterKind second = ThrusterKind::none;
  double switch_rdot_mps = 0.0;
};

inline EnginePlan choose_engines(double rdot_mps, double dv_mps, double mass_kg, double ascent_propellant_kg,
                                 const EngineChoiceConfig& c) {
  using R = fx::RefArith;
  const auto p = choose_engines_on<R>(rdot_mps * 0.01, dv_mps * 0.01, mass_kg, ascent_propellant_kg,
                                      c.rcs_capability_fps * kFtToM * 0.01, c.ascent_isp_s * kG0Mps2 * 0.01, c);
  return {p.first, p.switch_engines, p.second, p.switch_rdot * 100.0};
}

// ---- the reference instance in SI (the tests' interface) ---------------------------------------
struct BurnTarget {
  V3 r_aim_m{};
  double t_arrive_s = 0.0;
};

struct BurnStep {
  V3 u_thrust{};
  double t_go_s = 0.0;
  bool frozen = false;
  bool cutoff = false;
  double t_cutoff_s = 0.0;
  V3 v_d_mps{};
  double mass_kg = 0.0;
  lo::Status lambert = lo::Status::ok;
};

class TerminalBurn {
 public:
  using R = fx::RefArith;
  TerminalBurn(const BurnConfig& cfg, double mu_m3ps2) : on_(cfg, lo::mu_m3ps2<R>(mu_m3ps2)) {}

  void start(const BurnTarget& target, const ThrusterSpec& thruster, double mass_kg, double t_s,
             const V3& dv_impulsive_mps, const V3& v_c_mps) {
    th_ = thruster;
    ThrusterOn<R> t{thruster.kind, thruster.thrust_n * 1e-4, thruster.v_e_mps * 0.01};
    on_.start({target.r_aim_m, target.t_arrive_s * 100.0}, t, mass_kg, t_s * 100.0, dv_impulsive_mps * 0.01,
              v_c_mps * 0.01);
  }
  BurnStep step(double t_s, const V3& r_m, const V3& v_mps, const V3& dv_sensed_mps) {
    const BurnStepOn<R> s = on_.step(t_s * 100.0, r_m, v_mps * 0.01, dv_sensed_mps * 0.01);
    return {s.u_thrust, s.t_go * 0.01, s.frozen, s.cutoff, s.t_cutoff * 0.01, s.v_d * 100.0, s.mass, s.lambert};
  }
  double mass_kg() const { return on_.mass(); }
  const ThrusterSpec& thruster() const { return th_; }
  double thrust_accel_mps2() const { return on_.thrust_accel() * 1e4; }

 private:
  TerminalBurnOn<R> on_;
  ThrusterSpec th_{};
};

// ---- the reference instance with an SI interface (the harness, the twin) ------------------------
struct ProgramInput {
  double t_s = 0.0;
  V3 r_lem_m{}, v_lem_mps{};  // navigation estimate at t_s
  V3 r_cm_m{}, v_cm_mps{};    // CM ephemeris at t_s
  V3 dv_sensed_mps{};         // IMU: velocity change sensed over the last cycle
  V3 body_x{{1, 0, 0}}, body_y{{0, 1, 0}}, body_z{{0, 0, 1}};  // body axes in MCI (from the IMU gimbals)
};

struct ProgramOutput {
  Mode mode = Mode::coast;
  ThrusterKind thruster = ThrusterKind::none;
  V3 thruster_body_axis{{1, 0, 0}};  // the body axis to point along thrust_dir
  bool attitude_valid = false;
  V3 thrust_dir{};
  bool engine_on = false;
  bool cutoff = false;
  double t_cutoff_s = 0.0;
  bool ignite_ahead = false;  // light the thruster at t_ignition_s, the next cycle's time (BurnConfig::thrust_point_ahead)
  double t_ignition_s = 0.0;
};

struct ThrustPeriod {
  int point = -1;
  bool final = false;
  ThrusterKind thruster = ThrusterKind::none;
  double t_call_s = 0.0;
  double t_ignition_s = 0.0, t_cutoff_s = 0.0;
  double range_m = 0.0, rdot_mps = 0.0;
  double rdot_d_mps = 0.0;
  double dv_impulsive_mps = 0.0;
  double dv_sensed_mps = 0.0;
  bool continuation = false;
};
struct AimRecord {
  double t_s = 0.0, t_arrive_s = 0.0;
  V3 r_aim_m{};
};

inline V3 body_axis_of(ThrusterKind k) {
  V3 a{{0, 0, 0}};
  a[body_axis_index(k)] = body_axis_sign(k);
  return a;
}

class TerminalProgram {
 public:
  using R = fx::RefArith;
  static constexpr int kMaxRecords = TerminalProgramOn<R>::kMaxRecords;

  TerminalProgram(const TerminalConfig& cfg, double mass_kg) : on_(cfg, mass_kg) {}

  ProgramOutput cycle(const ProgramInput& in) {
    ProgramInputOn<R> x;
    x.t = in.t_s * 100.0;
    x.r_lem = in.r_lem_m;
    x.v_lem = in.v_lem_mps * 0.01;
    x.r_cm = in.r_cm_m;
    x.v_cm = in.v_cm_mps * 0.01;
    x.dv_sensed = in.dv_sensed_mps * 0.01;
    const auto axis_of = [&](ThrusterKind k) {
      const V3 b = body_axis_of(k);
      return in.body_x * b[0] + in.body_y * b[1] + in.body_z * b[2];
    };
    const ProgramOutputOn<R> o = on_.cycle(x, axis_of);
    return {o.mode,   o.thruster,         body_axis_of(o.axis), o.attitude_valid, o.thrust_dir, o.engine_on,
            o.cutoff, o.t_cutoff * 0.01,  o.ignite_ahead,       o.t_ignition * 0.01};
  }

  Mode mode() const { return on_.mode(); }
  bool ended() const { return on_.ended(); }
  int thrust_periods() const { return on_.thrust_periods(); }
  ThrustPeriod thrust_period(int i) const {
    const ThrustPeriodOn<R>& p = on_.thrust_period(i);
    return {p.point,        p.final,           p.thruster,        p.t_call * 0.01,         p.t_ignition * 0.01,
            p.cut ? p.t_cutoff * 0.01 : 0.0,   p.range,           p.rdot * 100.0,          p.rdot_d * 100.0,
            p.dv_impulsive * 100.0,            p.dv_sensed * 100.0, p.continuation};
  }
  int aim_points() const { return on_.aim_points(); }
  AimRecord aim_record(int i) const {
    const AimRecordOn<R>& a = on_.aim_record(i);
    return {a.t * 0.01, a.t_arrive * 0.01, a.r_aim};
  }
  double mass_kg() const { return on_.mass(); }
  double ascent_propellant_kg() const { return on_.ascent_propellant(); }
  const TerminalProgramOn<R>& on() const { return on_; }

 private:
  TerminalProgramOn<R> on_;
};

}  // namespace lgc::rendezvous::terminal
