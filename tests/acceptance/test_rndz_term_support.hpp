#pragma once
// Closed-loop harness for the terminal rendezvous phase (R-446 7.2.4.2, 7.6; Figs. 7.43-7.46).
//
// Truth: sim::TruthSim (two-body LEM and CSM, the LEM's 16 RCS jets and ascent engine, rate-limited
// attitude, mass flow). LGC side: lgc::rendezvous::terminal::TerminalProgram every 2 s guidance
// cycle, fed either the truth state ("perfect navigation") or the estimate of
// lgc::rendezvous::Navigator from simulated radar marks (R-446 Fig. 7.27's radar and initial
// covariances), the IMU's sensed velocity change and the attitude.
//
// Start state (R-446 gives none; our construction). The ascent of the figure (Fig. 7.34/7.35 for
// Figs. 7.43/7.44/7.46-style runs: phi_FF 153.5 deg, theta_0 8.5 deg, injection at 60,000 ft, 10 deg
// of powered range; Fig. 7.28/7.29 for Figs. 7.45/7.46: phi_FF 132.5 deg, theta_0 8.5 deg, 50,600 ft)
// is built by ground::make_ascent_case (CSM in an 80 nm circular orbit, aim point and
// time of arrival) and its coast flown exactly to the aim point: the injection velocity is the
// two-body Lambert velocity (this harness's own, from test_ascent_support.hpp), so the LEM arrives
// on a collision course, as after a perfect last midcourse correction. The out-of-plane launch
// condition is the one parameter whose reading is open (docs/lgc-ascent.md: with I0 read as the
// wedge angle the Fig. 6.8 closing velocity is 124 fps against R-446's 140), so the wedge is solved
// for here so that the range rate at 5 nm is R-446's (-143 fps for Fig. 7.43, -319 fps for
// Fig. 7.45). The injection velocity and flight-path angle come out as R-446's (5576 fps/0.26 deg,
// 5594 fps/0.25 deg), which checks the in-plane construction.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "tools/ground/ascent_case.hpp"
#include "lgc/rendezvous/navigator.hpp"
#include "lgc/rendezvous/terminal_nav.hpp"
#include "lgc/rendezvous/terminal_reference.hpp"
#include "sim/core/random.hpp"
#include "sim/truth/rcs.hpp"
#include "sim/truth/truth_sim.hpp"
#include "test_ascent_support.hpp"  // lambert_v1 (the test's own Lambert)
#include "sim/core/units.hpp"

namespace term_test {

namespace rv = lgc::rendezvous;
namespace term = lgc::rendezvous::terminal;
using R = lgc::fixed::RefArith;
using Eigen::Matrix3d;
using Eigen::Vector3d;

using sim::units::kFtToM;
using sim::units::kNmToM;
using sim::units::kLbToKg;
inline constexpr double kDeg = 3.141592653589793 / 180.0;
inline constexpr double kMr = 1e-3;
inline constexpr double kRevPerRad = 1.0 / (2.0 * 3.141592653589793);
inline constexpr double kMu = 4.904e12;  // profile r446

inline term::V3 v3(const Vector3d& v) { return {{v.x(), v.y(), v.z()}}; }
inline Vector3d ev(const term::V3& v) { return {v[0], v[1], v[2]}; }

// ---- test-side two-body motion (RK4), independent of lgc/orbit and lgc/rendezvous ------------
struct S6 {
  Vector3d r, v;
};
inline S6 rk4(S6 s, double dt, double mu, double max_step = 5.0) {
  const int n = std::max(1, static_cast<int>(std::ceil(std::abs(dt) / max_step)));
  const double h = dt / n;
  auto acc = [mu](const Vector3d& r) { return Vector3d(-mu * r / std::pow(r.norm(), 3)); };
  for (int i = 0; i < n; ++i) {
    const Vector3d k1r = s.v, k1v = acc(s.r);
    const Vector3d k2r = s.v + 0.5 * h * k1v, k2v = acc(s.r + 0.5 * h * k1r);
    const Vector3d k3r = s.v + 0.5 * h * k2v, k3v = acc(s.r + 0.5 * h * k2r);
    const Vector3d k4r = s.v + h * k3v, k4v = acc(s.r + h * k3r);
    s.r += h / 6 * (k1r + 2 * k2r + 2 * k3r + k4r);
    s.v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return s;
}
inline double range_rate(const S6& lem, const S6& csm) {
  const Vector3d d = csm.r - lem.r;
  return d.dot(csm.v - lem.v) / d.norm();
}

// ---- the start of a case --------------------------------------------------------------------
struct CaseSpec {
  const char* name;
  double phi_ff_deg, theta0_deg, burnout_alt_ft;
  double rdot_5nm_fps;  // R-446's range rate at 5 nm
};
inline constexpr CaseSpec kFig743{"Fig. 7.34 ascent (Figs. 7.43, 7.44)", 153.5, 8.5, 60000.0, -143.0};
inline constexpr CaseSpec kFig745{"Fig. 7.28 ascent (Figs. 7.45, 7.46)", 132.5, 8.5, 50600.0, -319.0};

struct Start {
  double wedge_deg = 0;
  S6 lem0, csm0;            // at injection, t = 0
  double t_arrival_s = 0;   // T_A of the midcourse aim point
  Vector3d r_aim;           // R_CM(T_A)
  double t_5nm_s = 0, rdot_5nm_fps = 0;
  double v_inj_fps = 0, gamma_inj_deg = 0;
  Matrix3d frame;           // measurement axes i, j, k (rows)
};

inline Start coast_for_i0(const CaseSpec& c, double i0_deg) {
  ground::AscentCaseSpec sp;
  sp.phi_ff_deg = c.phi_ff_deg;
  sp.theta0_deg = c.theta0_deg;
  sp.i0_deg = i0_deg;
  sp.burnout_altitude_ft = c.burnout_alt_ft;
  const auto k = ground::make_ascent_case(sp);
  Start s;
  s.wedge_deg = k.wedge_deg;  // the angle between the planes that this I0 gives
  // The injection point R'_LEM, I0 off the CSM plane (tools/ground/ascent_case.hpp); the coast is
  // in the target plane of R'_LEM and the aim point. The harness works in the LEM's frame: the
  // case turned rigidly so that the target plane is x-y and R'_LEM at the powered range on it
  // (two-body motion is the same in any inertial frame; this keeps the frame the terminal
  // phase's flight-word checks were sized in).
  const Vector3d n_case(k.n_plane[0], k.n_plane[1], k.n_plane[2]);
  const Vector3d e1 = Vector3d(k.r_injection_mci_m[0], k.r_injection_mci_m[1], k.r_injection_mci_m[2]).normalized();
  Matrix3d from, to;
  from << e1, n_case.cross(e1), n_case;
  const double a = sp.powered_range_deg * kDeg;
  const Vector3d f1(std::cos(a), std::sin(a), 0.0), f3(0.0, 0.0, 1.0);
  to << f1, f3.cross(f1), f3;
  const Matrix3d turn = to * from.transpose();
  auto turned = [&](const std::array<double, 3>& x) { return Vector3d(turn * Vector3d(x[0], x[1], x[2])); };
  s.lem0.r = turned(k.r_injection_mci_m);
  s.r_aim = turned(k.r_aim_mci_m);
  s.lem0.v = ascent_test::lambert_v1(s.lem0.r, s.r_aim, k.t_ff_s, f3, kMu);
  s.t_arrival_s = k.t_ff_s;
  const S6 csm_aim{s.r_aim, turned(k.v_csm_aim_mci_mps)};
  s.csm0 = rk4(csm_aim, -k.t_ff_s, kMu, 2.0);
  s.v_inj_fps = s.lem0.v.norm() / kFtToM;
  s.gamma_inj_deg = std::asin(s.lem0.v.dot(s.lem0.r.normalized()) / s.lem0.v.norm()) / kDeg;
  // The 5 nm point: 10 s steps to the first one inside 5 nm, then bisection inside that step.
  double lo = 0;
  S6 l0 = s.lem0, c0 = s.csm0;
  while (lo < k.t_ff_s) {
    const S6 l1 = rk4(l0, 10.0, kMu, 2.0), c1 = rk4(c0, 10.0, kMu, 2.0);
    if ((c1.r - l1.r).norm() <= 5 * kNmToM) break;
    l0 = l1, c0 = c1, lo += 10.0;
  }
  double a_s = 0, b_s = 10.0;
  for (int i = 0; i < 50; ++i) {
    const double m = 0.5 * (a_s + b_s);
    ((rk4(c0, m, kMu, 2.0).r - rk4(l0, m, kMu, 2.0).r).norm() > 5 * kNmToM ? a_s : b_s) = m;
  }
  lo += a_s;
  s.t_5nm_s = lo;
  const S6 l = rk4(s.lem0, lo, kMu, 2.0), cm = rk4(s.csm0, lo, kMu, 2.0);
  s.rdot_5nm_fps = range_rate(l, cm) / kFtToM;
  // Measurement axes: i along the line of sight at 5 nm, j along the CSM's orbit normal, so the
  // azimuth stays on R-446's asin branch (x > 0) over the tracking arc (docs/lgc-rendezvous.md).
  const Vector3d i = (cm.r - l.r).normalized();
  Vector3d j = cm.r.cross(cm.v).normalized();
  j = (j - j.dot(i) * i).normalized();
  s.frame.row(0) = i;
  s.frame.row(1) = j;
  s.frame.row(2) = i.cross(j);
  return s;
}

// The I0 that gives R-446's range rate at 5 nm (|Rdot| grows with I0 and the planes' angle).
// Solved once per case and kept.
inline Start make_start(const CaseSpec& c) {
  static std::vector<std::pair<std::string, Start>> cache;
  for (const auto& e : cache)
    if (e.first == c.name) return e.second;
  double lo = 0.0, hi = 6.0;
  for (int i = 0; i < 30; ++i) {
    const double m = 0.5 * (lo + hi);
    (coast_for_i0(c, m).rdot_5nm_fps > c.rdot_5nm_fps ? lo : hi) = m;
  }
  cache.emplace_back(c.name, coast_for_i0(c, 0.5 * (lo + hi)));
  return cache.back().second;
}

// ---- R-446 Fig. 7.27 -----------------------------------------------------------------------
// (E_LEM)_0 in SI: ft^2, ft fps, fps^2, made symmetric (the printed y-ydot term appears once),
// on the inertial axes; (E_BIAS)_0 = diag(0, 100, 100) mr^2 (the "(mr)" read as mr^2).
inline rv::M6<R> fig727_e_lem0() {
  rv::M6<R> e;
  const double pp[3] = {6.66e6, 3.28e6, 7.43e6}, pv[3] = {2010, 5938, 6451}, vv[3] = {12.25, 42.25, 43.56};
  for (int a = 0; a < 3; ++a) {
    e(a, a) = pp[a] * kFtToM * kFtToM;
    e(3 + a, 3 + a) = vv[a] * kFtToM * kFtToM;
    e(a, 3 + a) = e(3 + a, a) = pv[a] * kFtToM * kFtToM;
  }
  return e;
}
inline rv::M3<R> fig727_e_bias0() {
  rv::M3<R> e;
  e(1, 1) = e(2, 2) = 100 * (kMr * kRevPerRad) * (kMr * kRevPerRad);
  return e;
}

// ---- one run --------------------------------------------------------------------------------
struct RunSetup {
  CaseSpec kase = kFig743;
  double weight_lb = 4480.0;          // at 5 nm (7.6.2: 4480 lb; Fig. 7.46: 5680 lb)
  double ascent_propellant_lb = 200.0;
  double rcs_propellant_lb = 300.0;
  term::TerminalConfig cfg{};
  bool perfect_nav = true;
  std::uint64_t seed = 1;
  double nav_start_before_5nm_s = 1200.0;  // tracking starts 20 marks before 5 nm
  double mark_interval_s = 60.0;           // Fig. 7.27
  // Fig. 7.27 radar, "actual" (docs/sensors-radar.md preset r446_fig7_27; range 0.33% is that
  // preset's choice, Fig. 7.27 gives none).
  double angle_noise_mr = 1.0, angle_bias_mr = 5.0;
  double rdot_noise_frac = 0.0033, rdot_noise_floor_fps = 1.0, range_noise_frac = 0.0033;
  // Fig. 7.27: "velocity correction angle uncertainty (IMU+SCS): 10 mr". Our reading: the velocity
  // the IMU reports during a thrust period is turned by a rotation drawn per thrust period
  // (rms angle this), unknown to the LGC.
  double exec_error_mr = 0.0;
  double cutoff_sigma_fps = 0.0;  // sim thrust-termination dispersion of the ascent engine
  // Fly TerminalProgramOn<FlightArith> beside the reference, open loop on the same inputs rounded
  // to the LGC's words (RN B24 m, VN B7 m/cs, the CM at B27 m, TIME at B28 cs), and compare.
  bool flight_twin = false;
};

// The flight instance against the reference (RunSetup::flight_twin). A cutoff's allowance is the
// flight aim point's Delta-V-hat error (0.015 m/s, tests/lgc/test_rndz_term_guidance.cpp) over the
// thruster's a_T, plus 1 cs (the B28 cs time word: the cutoff and TIME rounded).
struct FlightTwin {
  int cycles = 0;
  int mismatches = 0;            // cycles whose mode, engine-on or cutoff decision differed
  int periods = -1;              // the flight instance's thrust periods
  double worst_cut_s = 0;        // |t_cutoff flight - reference|, worst
  double worst_cut_ratio = 0;    // ... over its allowance
  double worst_dv_fps = 0;       // |sensed Delta-V of a period|, flight - reference
  std::string first_mismatch;    // what differed, the first time
  // A decision at a threshold can fall a cycle apart when the reference stands within the words'
  // allowance of it: a schedule range within 0.5 m (the CM's B27 m word rounds 0.43 m at most, the
  // LEM's B24 0.05 m), the ignition attitude within 0.02 deg of its limit, T_go within 0.05 s of
  // the cutoff window. Counted here, not as mismatches; after a thrust point or an ignition a
  // cycle apart the two programs fly different thrust periods, so the comparison stops there.
  int straddles = 0;
  std::string first_straddle;
  bool stopped = false;
};

struct Sample {
  double t_s, range_ft, rdot_fps;
  bool thrusting;              // commanded to thrust over the cycle that starts here
  Eigen::Quaterniond q_body;   // attitude, body -> MCI
};

struct RunResult {
  Start start;
  bool ended = false;
  double t_5nm_s = -1, t_500ft_s = -1;   // truth crossings
  double rdot_500ft_fps = 0;             // truth range rate at 500 ft
  double rdot_end_fps = 0, range_end_ft = 0;  // truth when the program ended the phase
  double t_end_s = 0;
  int corrections = 0;                   // thrust periods (a switched correction counts once)
  std::vector<term::ThrustPeriod> periods;
  std::vector<term::AimRecord> aims;
  double aim_shift_deg = 0;       // R_CM(T_A) to the last R_CM(T'_A)
  double csm_travel_deg = 0;      // R_CM(T_A) to R_CM(t_500ft): the CSM's motion beyond T_A
  double miss_ft = 0, t_closest_s = 0;   // closest approach coasting after the last thrust period
  double dv_total_fps = 0;               // sensed, all thrust periods
  double nav_pos_err_end_ft = 0, nav_vel_err_end_fps = 0;
  FlightTwin twin;
  double duration_s() const { return t_500ft_s - t_5nm_s; }
  std::vector<Sample> profile;
};

inline Eigen::Quaterniond quat(const double q[4]) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }

inline int jets_for(term::ThrusterKind k) {
  if (k != term::ThrusterKind::rcs_2z && k != term::ThrusterKind::rcs_4x) return 0;
  const Vector3d axis = k == term::ThrusterKind::rcs_2z ? Vector3d(0, 0, -1) : Vector3d(1, 0, 0);
  int mask = 0;
  const auto& d = sim::rcs_jet_directions();
  for (int j = 0; j < sim::kRcsJets; ++j)
    if (Vector3d(d[j][0], d[j][1], d[j][2]).dot(axis) > 0.99) mask |= 1 << j;
  return mask;
}

inline RunResult run(const RunSetup& su) {
  RunResult res;
  res.start = make_start(su.kase);
  const Start& st = res.start;

  sim::SimConfig sc;
  sc.profile = sim::LunarProfile::r446;
  sc.lem.initial = sim::LemInitial::state;
  sc.lem.staged = true;
  sc.lem.state.r_mci_m = {st.lem0.r.x(), st.lem0.r.y(), st.lem0.r.z()};
  sc.lem.state.v_mci_mps = {st.lem0.v.x(), st.lem0.v.y(), st.lem0.v.z()};
  sc.lem.mass.ascent_propellant_lb = su.ascent_propellant_lb;
  sc.lem.mass.rcs_propellant_lb = su.rcs_propellant_lb;
  sc.lem.mass.ascent_dry_lb = su.weight_lb - su.ascent_propellant_lb - su.rcs_propellant_lb;
  sc.lem.thrust_termination_sigma_fps = su.cutoff_sigma_fps;
  sc.csm.initial = sim::CsmInitial::state;
  sc.csm.state.r_mci_m = {st.csm0.r.x(), st.csm0.r.y(), st.csm0.r.z()};
  sc.csm.state.v_mci_mps = {st.csm0.v.x(), st.csm0.v.y(), st.csm0.v.z()};
  sim::TruthSim truth(sc, su.seed);
  const double mu = truth.moon().mu_m3ps2;

  term::TerminalConfig cfg = su.cfg;
  cfg.mu_m3ps2 = mu;
  cfg.engines.ascent_propellant_lb = su.ascent_propellant_lb;
  term::TerminalProgram prog(cfg, su.weight_lb * kLbToKg);
  term::TerminalNav tnav(cfg.nav);
  using F = lgc::fixed::FlightArith;
  namespace fdim = lgc::fixed::dim;
  term::TerminalProgramOn<F> fprog(cfg, F::q<16, fdim::Kg>(su.weight_lb * kLbToKg));

  auto to_ns = [](double s) { return static_cast<sim::time_ns>(std::llround(s * 1e9)); };
  auto lem_state = [&](lgcb::truth_state_t& ts) {
    truth.fill_truth(sim::Vehicle::lem, ts);
    return S6{Vector3d(ts.r_mci_m[0], ts.r_mci_m[1], ts.r_mci_m[2]),
              Vector3d(ts.v_mci_mps[0], ts.v_mci_mps[1], ts.v_mci_mps[2])};
  };
  auto csm_state = [&]() {
    lgcb::truth_state_t ts{};
    truth.fill_truth(sim::Vehicle::csm, ts);
    return S6{Vector3d(ts.r_mci_m[0], ts.r_mci_m[1], ts.r_mci_m[2]),
              Vector3d(ts.v_mci_mps[0], ts.v_mci_mps[1], ts.v_mci_mps[2])};
  };

  const double dt = cfg.burn.cycle_s;
  double t0 = st.t_5nm_s - (su.perfect_nav ? 20.0 : su.nav_start_before_5nm_s);
  // The flight twin's TIME is a B28 cs word: its cycles fall on whole centiseconds, as PIPTIME's do,
  // so that the state it is given is the state at its TIME (1650 m/s x 5 ms is 8 m).
  if (su.flight_twin) t0 = std::round(t0 * 100.0) / 100.0;
  truth.advance_to(to_ns(t0));
  lgcb::truth_state_t ts{};
  S6 lem = lem_state(ts);
  S6 csm = csm_state();
  Vector3d dv_prev(ts.dv_sensed_mci_mps[0], ts.dv_sensed_mci_mps[1], ts.dv_sensed_mci_mps[2]);

  // Navigation (7.2.2): the estimate starts off the truth by a draw from (E_LEM)_0.
  sim::Rng rng(su.seed, "rndz_term.nav");
  sim::Rng rr(su.seed, "rndz_term.rr");
  sim::Rng exec(su.seed, "rndz_term.exec");
  rv::MeasFrame<R> frame;
  frame.i = v3(st.frame.row(0));
  frame.j = v3(st.frame.row(1));
  frame.k = v3(st.frame.row(2));
  const rv::M6<R> e0 = fig727_e_lem0();
  rv::NavState<R> s0;
  {
    Eigen::Matrix<double, 6, 6> e;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) e(a, b) = e0(a, b);
    const Eigen::Matrix<double, 6, 6> l = e.llt().matrixL();
    Eigen::Matrix<double, 6, 1> n;
    for (int a = 0; a < 6; ++a) n(a) = rng.normal();
    const Eigen::Matrix<double, 6, 1> d = su.perfect_nav ? Eigen::Matrix<double, 6, 1>::Zero() : Eigen::Matrix<double, 6, 1>(l * n);
    s0.r_lem_m = v3(lem.r + d.head<3>());
    s0.v_lem_mps = v3(lem.v + d.tail<3>());
  }
  rv::Navigator<R> nav({mu, rv::CovForm::W}, s0, e0, fig727_e_bias0());
  const rv::M3<R> zero_cstar{};
  double next_mark = t0;
  Matrix3d exec_rot = Matrix3d::Identity();
  int periods_seen = 0;

  Eigen::Quaterniond q_att = quat(ts.q_body_to_mci);
  Eigen::Quaterniond q_last_cmd = q_att;
  double t = t0;
  double thrust_from = -1, thrust_to = -1;  // thrust interval inside the last cycle
  bool engine_on = false;
  double range_prev = (csm.r - lem.r).norm(), t_prev = t;
  double rdot_prev = range_rate(lem, csm);
  bool final_cutoff_seen = false;
  const double t_max = st.t_5nm_s + 1800.0;
  for (; t < t_max; t += dt) {
    if (t > t0) {
      truth.advance_to(to_ns(t));
      lem = lem_state(ts);
      csm = csm_state();
    }
    const Vector3d dvs(ts.dv_sensed_mci_mps[0], ts.dv_sensed_mci_mps[1], ts.dv_sensed_mci_mps[2]);
    const Vector3d dv_true = dvs - dv_prev;
    dv_prev = dvs;
    const Vector3d dv_meas = exec_rot * dv_true;
    q_att = quat(ts.q_body_to_mci);

    // ---- navigation to t ----
    if (t > t0) {
      if (thrust_from >= 0) {
        const double t_mid = 0.5 * (thrust_from + thrust_to);
        nav.extrapolate(t_mid - (t - dt));
        nav.apply_velocity_correction(v3(dv_meas), zero_cstar);
        nav.extrapolate(t - t_mid);
      } else {
        nav.extrapolate(dt);
      }
    }
    rv::CsmState<R> cm{v3(csm.r), v3(csm.v)};
    const double range_true = (csm.r - lem.r).norm();
    if (!su.perfect_nav) {
      const double range_est = lgc::fixed::abval(cm.r_cm_m - nav.state().r_lem_m);
      tnav.update(nav, range_est);
      if (t >= next_mark - 1e-9 && prog.mode() == term::Mode::coast && thrust_from < 0) {
        next_mark += su.mark_interval_s;
        // Truth radar (the test's own geometry: atan2 angles, R-446 Fig. 7.9 on its branch).
        const Vector3d d = st.frame * (csm.r - lem.r), w = st.frame * (csm.v - lem.v);
        const double rg = d.norm(), rd = d.dot(w) / rg;
        const double beta = std::atan2(d.y(), std::hypot(d.x(), d.z()));
        const double theta = std::atan2(-d.z(), d.x());
        const double a_sd = su.angle_noise_mr * kMr;
        for (const rv::Meas m : tnav.marks()) {
          double q = 0, sd = 0;
          switch (m) {
            case rv::Meas::Range:
              sd = su.range_noise_frac * rg;
              q = rg + sd * rr.normal();
              break;
            case rv::Meas::RangeRate:
              sd = std::hypot(su.rdot_noise_frac * rd, su.rdot_noise_floor_fps * kFtToM);
              q = rd + sd * rr.normal();
              break;
            case rv::Meas::Beta:
              sd = a_sd * kRevPerRad;
              q = (beta + su.angle_bias_mr * kMr + a_sd * rr.normal()) * kRevPerRad;
              break;
            case rv::Meas::Theta:
              sd = a_sd * kRevPerRad;
              q = (theta + su.angle_bias_mr * kMr + a_sd * rr.normal()) * kRevPerRad;
              break;
            default:
              break;
          }
          nav.mark(m, q, sd * sd, cm, frame, term::TerminalNav::bias_slot(m));
        }
      }
    }

    // ---- the LGC's terminal program ----
    term::ProgramInput in;
    in.t_s = t;
    if (su.perfect_nav) {
      in.r_lem_m = v3(lem.r);
      in.v_lem_mps = v3(lem.v);
    } else {
      in.r_lem_m = nav.state().r_lem_m;
      in.v_lem_mps = nav.state().v_lem_mps;
    }
    in.r_cm_m = v3(csm.r);
    in.v_cm_mps = v3(csm.v);
    in.dv_sensed_mps = v3(dv_meas);
    const Matrix3d c = q_att.toRotationMatrix();
    in.body_x = v3(c.col(0));
    in.body_y = v3(c.col(1));
    in.body_z = v3(c.col(2));
    const bool was_ended = prog.ended();
    const double mass_before_kg = prog.mass_kg();
    const term::ProgramOutput out = prog.cycle(in);
    if (su.flight_twin && !res.twin.stopped) {
      term::ProgramInputOn<F> fi;
      fi.t = F::q<28, fdim::Cs>(std::round(t * 100.0));
      fi.r_lem = F::v<24, fdim::M>(in.r_lem_m[0], in.r_lem_m[1], in.r_lem_m[2]);
      fi.v_lem = F::v<7, fdim::MPerCs>(in.v_lem_mps[0] * 0.01, in.v_lem_mps[1] * 0.01, in.v_lem_mps[2] * 0.01);
      fi.r_cm = F::v<27, fdim::M>(in.r_cm_m[0], in.r_cm_m[1], in.r_cm_m[2]);
      fi.v_cm = F::v<7, fdim::MPerCs>(in.v_cm_mps[0] * 0.01, in.v_cm_mps[1] * 0.01, in.v_cm_mps[2] * 0.01);
      fi.dv_sensed = F::v<7, fdim::MPerCs>(in.dv_sensed_mps[0] * 0.01, in.dv_sensed_mps[1] * 0.01, in.dv_sensed_mps[2] * 0.01);
      const auto fo = fprog.cycle(fi, [&](term::ThrusterKind k) {
        const term::V3 b = term::body_axis_of(k);
        const term::V3 a = in.body_x * b[0] + in.body_y * b[1] + in.body_z * b[2];
        return F::v<1>(a[0], a[1], a[2]);
      });
      // The reference's own margins to its thresholds at this cycle.
      // The criterion's range: the present one, or the one predicted for the next cycle when the
      // thrust points are found a cycle ahead (BurnConfig::thrust_point_ahead).
      const term::V3 los_m = in.r_cm_m - in.r_lem_m;
      const double rdot_ref_mps = lgc::fixed::dot(los_m, in.v_cm_mps - in.v_lem_mps) / lgc::fixed::abval(los_m);
      const double range_ref_m = lgc::fixed::abval(los_m) + (cfg.burn.thrust_point_ahead ? rdot_ref_mps * dt : 0.0);
      double range_margin_m = 1e9;
      for (double r_nm : cfg.criteria.schedule_range_nm) range_margin_m = std::min(range_margin_m, std::fabs(range_ref_m - r_nm * kNmToM));
      // The docking range is tested on the present range (TerminalProgramOn: at_docking_range before
      // the thrust point's look ahead), so its margin is too.
      range_margin_m = std::min(range_margin_m, std::fabs(lgc::fixed::abval(los_m) - cfg.criteria.dock_range_ft * kFtToM));
      double ignition_margin_deg = 1e9;
      if (out.attitude_valid && out.thruster != term::ThrusterKind::none) {
        const term::V3 b = term::body_axis_of(out.thruster);
        const term::V3 a = in.body_x * b[0] + in.body_y * b[1] + in.body_z * b[2];
        const double ang = std::acos(std::clamp(lgc::fixed::dot(a, out.thrust_dir), -1.0, 1.0)) / kDeg;
        ignition_margin_deg = std::fabs(ang - cfg.burn.ignition_attitude_deg);
      }
      const auto window_margin_s = [&](bool cut, double t_cut_s) {
        return cut ? std::fabs(t_cut_s - t - cfg.burn.cutoff_window_s) : 1e9;
      };
      const bool cut_only = fo.mode == out.mode && fo.engine_on == out.engine_on && fo.cutoff != out.cutoff;
      const bool benign_cut = cut_only && std::min(window_margin_s(out.cutoff, out.t_cutoff_s),
                                                   window_margin_s(fo.cutoff, fo.t_cutoff.to_double() * 0.01)) < 0.05;
      ++res.twin.cycles;
      const bool differ = fo.mode != out.mode || fo.engine_on != out.engine_on || fo.cutoff != out.cutoff;
      const bool straddle = differ && (benign_cut || range_margin_m < 0.5 || ignition_margin_deg < 0.02);
      if (straddle) {
        if (res.twin.straddles++ == 0) {
          char b[200];
          std::snprintf(b, sizeof b, "t %.1f s: mode %d/%d engine %d/%d cutoff %d/%d; range margin %.2f m, ignition margin %.3f deg",
                        t, static_cast<int>(fo.mode), static_cast<int>(out.mode), fo.engine_on, out.engine_on, fo.cutoff,
                        out.cutoff, range_margin_m, ignition_margin_deg);
          res.twin.first_straddle = b;
        }
        if (!benign_cut) res.twin.stopped = true;
      } else if (differ) {
        if (res.twin.mismatches++ == 0) {
          char b[200];
          std::snprintf(b, sizeof b, "t %.1f s: mode %d/%d engine %d/%d cutoff %d/%d at %.3f/%.3f s", t, static_cast<int>(fo.mode),
                        static_cast<int>(out.mode), fo.engine_on, out.engine_on, fo.cutoff, out.cutoff,
                        fo.t_cutoff.to_double() * 0.01, out.t_cutoff_s);
          res.twin.first_mismatch = b;
        }
      }
      if (fo.cutoff && out.cutoff) {
        const term::ThrusterSpec th = term::thruster_spec(out.thruster, cfg.engines);
        const double allow_s = 0.015 / (th.thrust_n / mass_before_kg) + 0.01;
        const double d = std::fabs(fo.t_cutoff.to_double() * 0.01 - out.t_cutoff_s);
        res.twin.worst_cut_s = std::max(res.twin.worst_cut_s, d);
        res.twin.worst_cut_ratio = std::max(res.twin.worst_cut_ratio, d / allow_s);
      }
    }
    if (prog.thrust_periods() > periods_seen) {  // a new thrust period: its IMU execution error
      periods_seen = prog.thrust_periods();
      // Isotropic: each component N(0, sigma / sqrt 2), so the angle between the true and the
      // sensed direction of a thrust period has an rms of sigma.
      const Vector3d rot(exec.normal(), exec.normal(), exec.normal());
      const Vector3d rv3 = rot * (su.exec_error_mr * kMr / std::sqrt(2.0));
      exec_rot = rv3.norm() > 0 ? Matrix3d(Eigen::AngleAxisd(rv3.norm(), rv3.normalized())) : Matrix3d::Identity();
    }

    // ---- effectors ----
    lgcb::effector_cmd_t cmd{};
    cmd.t_ns = to_ns(t);
    if (out.attitude_valid) {
      const Vector3d axis = c * ev(out.thruster_body_axis);
      Eigen::Quaterniond qd = Eigen::Quaterniond::FromTwoVectors(axis, ev(out.thrust_dir)) * q_att;
      // Resend the last command for a change below 1 urad: sim::Slew turns any angle above 1e-15
      // rad, and a slew of 1e-12 rad while thrusting puts a stop time within rounding of now,
      // which CVODE refuses (flag -27). (Reported in docs/lgc-rendezvous.md, open issues.)
      if (qd.angularDistance(q_last_cmd) < 1e-6) qd = q_last_cmd;
      q_last_cmd = qd;
      cmd.attitude_cmd_valid = true;
      cmd.q_cmd_body_to_mci[0] = qd.w();
      cmd.q_cmd_body_to_mci[1] = qd.x();
      cmd.q_cmd_body_to_mci[2] = qd.y();
      cmd.q_cmd_body_to_mci[3] = qd.z();
    }
    thrust_from = thrust_to = -1;
    // The truth integrator needs a cutoff at least a little way from the cycle boundaries (CVODE
    // refuses a stop time within rounding of its start): 1 ms, far below a 2 s cycle.
    // A cutoff set ahead of this cycle (BurnConfig::cutoff_window_s) falls in a later one: fire on.
    const bool cut_now = out.cutoff && out.t_cutoff_s < t + dt - 1e-3;
    double t_cut = cut_now ? std::clamp(out.t_cutoff_s, t + 1e-3, t + dt - 1e-3) : 0.0;
    const bool fire = out.engine_on && !(cut_now && out.t_cutoff_s < t + 1e-3);
    if (fire) {
      cmd.ascent_engine_on = out.thruster == term::ThrusterKind::ascent;
      cmd.rcs_jets = jets_for(out.thruster);
      thrust_from = t;
      thrust_to = cut_now ? t_cut : t + dt;
    }
    engine_on = fire;
    truth.command(sim::Vehicle::lem, cmd);
    if (cut_now && fire) {
      lgcb::effector_cmd_t off = cmd;
      off.t_ns = to_ns(t_cut);
      off.ascent_engine_on = false;
      off.rcs_jets = 0;
      truth.command(sim::Vehicle::lem, off);
      const int n = prog.thrust_periods();
      if (n > 0 && prog.thrust_period(n - 1).final) final_cutoff_seen = true;
    } else if (cut_now) {
      const int n = prog.thrust_periods();
      if (n > 0 && prog.thrust_period(n - 1).final) final_cutoff_seen = true;
    }

    // ---- truth record ----
    const double rdot_true = range_rate(lem, csm);
    res.profile.push_back({t, range_true / kFtToM, rdot_true / kFtToM, engine_on, q_att});
    if (res.t_5nm_s < 0 && range_true <= 5 * kNmToM && t > t0)
      res.t_5nm_s = t_prev + (t - t_prev) * (range_prev - 5 * kNmToM) / (range_prev - range_true);
    if (res.t_500ft_s < 0 && range_true <= 500 * kFtToM && t > t0) {
      const double f = (range_prev - 500 * kFtToM) / (range_prev - range_true);
      res.t_500ft_s = t_prev + (t - t_prev) * f;
      res.rdot_500ft_fps = (rdot_prev + f * (rdot_true - rdot_prev)) / kFtToM;
    }
    if (prog.ended() && !was_ended) {
      res.ended = true;
      res.t_end_s = t;
      res.range_end_ft = range_true / kFtToM;
      res.rdot_end_fps = rdot_true / kFtToM;
      if (!su.perfect_nav) {
        res.nav_pos_err_end_ft = (ev(nav.state().r_lem_m) - lem.r).norm() / kFtToM;
        res.nav_vel_err_end_fps = (ev(nav.state().v_lem_mps) - lem.v).norm() / kFtToM;
      }
    }
    range_prev = range_true;
    rdot_prev = rdot_true;
    t_prev = t;
    if (prog.ended() && res.t_500ft_s >= 0) break;
    if (final_cutoff_seen && !engine_on && rdot_true > 0) break;  // passed the closest approach
  }

  for (int i = 0; i < prog.thrust_periods(); ++i) {
    res.periods.push_back(prog.thrust_period(i));
    if (!prog.thrust_period(i).continuation) ++res.corrections;
    res.dv_total_fps += prog.thrust_period(i).dv_sensed_mps / kFtToM;
  }
  for (int i = 0; i < prog.aim_points(); ++i) res.aims.push_back(prog.aim_record(i));
  if (su.flight_twin && !res.twin.stopped) {
    res.twin.periods = fprog.thrust_periods();
    for (int i = 0; i < std::min(fprog.thrust_periods(), prog.thrust_periods()); ++i)
      res.twin.worst_dv_fps = std::max(res.twin.worst_dv_fps, std::fabs(fprog.thrust_period(i).dv_sensed.to_double() * 100.0 -
                                                                          prog.thrust_period(i).dv_sensed_mps) / kFtToM);
  }
  if (!res.aims.empty()) {
    const Vector3d last = ev(res.aims.back().r_aim_m);
    res.aim_shift_deg = std::acos(std::clamp(last.normalized().dot(st.r_aim.normalized()), -1.0, 1.0)) / kDeg;
  }
  if (res.t_500ft_s > 0) {
    const S6 c5 = rk4(csm, res.t_500ft_s - t, mu);
    res.csm_travel_deg = std::acos(std::clamp(c5.r.normalized().dot(st.r_aim.normalized()), -1.0, 1.0)) / kDeg;
  }
  // Closest approach coasting on from the last truth state (no thrust after the final period).
  {
    S6 l = lem, cm = csm;
    double tt = t, best = (cm.r - l.r).norm(), tbest = t;
    for (int i = 0; i < 4000; ++i) {
      l = rk4(l, 0.5, mu, 0.5);
      cm = rk4(cm, 0.5, mu, 0.5);
      tt += 0.5;
      const double d = (cm.r - l.r).norm();
      if (d < best) {
        best = d;
        tbest = tt;
      } else if (range_rate(l, cm) > 0) {
        break;
      }
    }
    res.miss_ft = best / kFtToM;
    res.t_closest_s = tbest;
  }
  return res;
}

// The first truth sample at or after t.
inline const Sample& sample_at(const RunResult& r, double t_s) {
  for (const Sample& s : r.profile)
    if (s.t_s >= t_s - 1e-9) return s;
  return r.profile.back();
}
// The thrust periods that are corrections of the criterion (a switched correction counts once).
inline std::vector<term::ThrustPeriod> corrections(const RunResult& r) {
  std::vector<term::ThrustPeriod> out;
  for (const auto& p : r.periods)
    if (!p.continuation) out.push_back(p);
  return out;
}
// R-446 7.6.2's "coast" after a correction: from the cutoff of its last engine to the next ignition.
inline double coast_after(const RunResult& r, int correction) {
  double t_end = -1;
  int k = -1;
  for (std::size_t i = 0; i < r.periods.size(); ++i) {
    if (!r.periods[i].continuation) ++k;
    if (k == correction) t_end = r.periods[i].t_cutoff_s;
    if (k == correction + 1) return r.periods[i].t_ignition_s - t_end;
  }
  return -1;
}

inline void print(const RunResult& r, const char* title) {
  std::printf("---- %s ----\n", title);
  std::printf("start: wedge %.3f deg, injection %.1f fps at %.3f deg, 5 nm at T_A - %.1f s, Rdot %.1f fps\n",
              r.start.wedge_deg, r.start.v_inj_fps, r.start.gamma_inj_deg, r.start.t_arrival_s - r.start.t_5nm_s,
              r.start.rdot_5nm_fps);
  for (const auto& p : r.periods)
    std::printf("  %s point %d%s: call %.1f s R %.0f ft Rdot %.1f -> %.1f fps, ign +%.1f s, burn %.1f s, dv %.1f (imp %.1f) fps%s\n",
                term::to_string(p.thruster), p.point, p.final ? " final" : "", p.t_call_s - r.t_5nm_s,
                p.range_m / kFtToM, p.rdot_mps / kFtToM, p.rdot_d_mps / kFtToM, p.t_ignition_s - r.t_5nm_s,
                p.t_cutoff_s - p.t_ignition_s, p.dv_sensed_mps / kFtToM, p.dv_impulsive_mps / kFtToM,
                p.continuation ? " (continuation)" : "");
  std::printf("corrections %d, 5 nm -> 500 ft %.1f s (%.2f min), Rdot at 500 ft %.2f fps, total dv %.1f fps\n",
              r.corrections, r.duration_s(), r.duration_s() / 60, r.rdot_500ft_fps, r.dv_total_fps);
  std::printf("aim point shift %.2f deg (last T'_A - T_A %.1f s), CSM travel T_A -> 500 ft %.2f deg (%.1f s)\n",
              r.aim_shift_deg, r.aims.empty() ? 0.0 : r.aims.back().t_arrive_s - r.start.t_arrival_s,
              r.csm_travel_deg, r.t_500ft_s - r.start.t_arrival_s);
  std::printf("closest approach %.1f ft at +%.1f s after 500 ft; nav error at end %.1f ft %.3f fps\n", r.miss_ft,
              r.t_closest_s - r.t_500ft_s, r.nav_pos_err_end_ft, r.nav_vel_err_end_fps);
}

}  // namespace term_test
