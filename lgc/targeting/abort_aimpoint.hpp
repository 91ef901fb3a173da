#pragma once
// The abort aim point of R-446 Sec. 8.2: during the coast of a Hohmann descent an abort needs a
// rendezvous aim point on the CSM orbit. "This operation is identical to that previously described
// in Chapter 5 with the exception that a single near optimum Delta V point is determined within the
// perilune criteria by the search or iteration technique represented by the vertical lines in Fig.
// 5.7. Horizontal or phase angle iteration in order to determine launch interval is not used in
// this case." So: Fig. 5.6's trial (lgc/targeting/aimpoint_candidate.hpp) from the LEM's injection
// point r1 at t1 (its present or predicted state; the burn is impulsive there), with the LEM's
// velocity V'_LEM before the burn (Delta V1 = |V1 - V'_LEM|, the orbital form of Fig. 5.6), and
// the Ch. 5 sequencer's walk in t_A at that one injection (walk_to_minimum, aimpoint_search.hpp:
// Point 2, then golden section or edge bisection to Point 3). No theta_0 sweep.
//
// The quantity minimised is Delta V_T = |Delta V1| + |Delta V2| (Sec. 5.4's "minimum Delta V_T
// condition"); tests/acceptance/test_abort_fig8_2.cpp tests this reading against minimising Delta
// V1 alone, and Fig. 8.2 follows Delta V_T (docs/lgc-abort-targeting.md).
//
//   namespace lt = lgc::targeting;
//   lt::AbortAimInputs in;   // r_lem_mci_m, v_lem_mci_mps, t1_s, r_csm_mci_m, v_csm_mci_mps, t_csm_s,
//                            // moon_radius_m, mu_m3ps2
//   lt::AbortAimConfig cfg;  // perilune_min_ft (30,000), dv_limit_fps, the phi range and step
//   lgc::mct_t mct = 0;
//   lt::AbortAimResult r = lt::abort_aimpoint(in, cfg, lt::Arithmetic::flight, &mct);
//   // r.status, r.t_arrival_s, r.phi2_deg, r.aim_point_mci_m, r.v1_mci_mps, r.dv1_fps, r.dv2_fps, ...
//
// In the LGC (flight words already at the search's scales) call find_abort_aimpoint<A> on an
// AbortAimProblem<A>; it charges the current MCT meter.
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "lgc/mct.hpp"
#include "lgc/targeting/aimpoint.hpp"
#include "lgc/targeting/aimpoint_search.hpp"
#include "lgc/targeting/aimpoint_setup.hpp"
#include "sim/core/config.hpp"
#include "sim/core/units.hpp"

namespace lgc::targeting {

// The abort aim point's limits and search range (R-446 units; scaled once at the start).
struct AbortAimConfig {
  // "an appropriate aim point based on Delta V and perilune requirements" (Sec. 8.2). Figs. 8.2
  // and 8.3 state no Delta V limit; Sec. 5.4's (arbitrary) 5900 fps is kept, far from binding.
  double dv_limit_fps = 5900.0;
  // Figs. 8.2/8.3 "general restrictions": minimum perilune 30,000 ft.
  double perilune_min_ft = 30000.0;
  // The vertical line of Fig. 5.7 searched: the walk starts at the central angle phi_start (Point
  // 1; the CSM must travel phi - theta_0) and steps t_A toward phi_stop. The default is the
  // above-180 family of Ch. 5 (Fig. 8.2's phi_2 are 265-298 deg), 5 deg clear of 180 deg, as
  // AimpointConfig::phi_exclusion_deg, and clear of the near-360 deg Lambert (docs/lgc-orbit.md).
  double phi_start_deg = 340.0;
  double phi_stop_deg = 185.0;
  double phi_step_deg = 1.0;       // Ch. 5's sequencer step (AimpointConfig::phi_step_deg)
  double t_a_tolerance_s = 0.5;    // golden section / bisection in t_A (AimpointConfig)
  // A rise of Delta V_T from one trial to the next smaller than this does not end the walk
  // (walk_to_minimum): above the flight arithmetic's noise between neighbouring trials (flight
  // minus reference up to 0.05 fps on Fig. 8.2's trials), below what matters (R-446 prints fps).
  // Fig. 8.2's phi_1 = 28.9 deg row falls 0.02 fps per degree of phi_2: without the margin the
  // flight walk stopped at 242 deg on noise while the reference went on to 186 deg.
  double rise_margin_fps = 0.1;

  template <class A>
  void visit(A& a) {
    a.field("dv_limit_fps", dv_limit_fps, "Delta V_T limit [fps]");
    a.check(dv_limit_fps > 0.0 && dv_limit_fps < 10000.0, "must be in (0, 10000)");
    a.field("perilune_min_ft", perilune_min_ft, "perilune altitude limit, Figs. 8.2/8.3 [ft]");
    a.check(perilune_min_ft > -500000.0 && perilune_min_ft < 500000.0, "must be within +/-500,000");
    a.field("phi_start_deg", phi_start_deg, "central angle where the walk in t_A starts (Point 1) [deg]");
    a.check(phi_start_deg > 5.0 && phi_start_deg < 355.0, "must be in (5, 355)");
    a.field("phi_stop_deg", phi_stop_deg, "central angle where the walk stops [deg]");
    a.check(phi_stop_deg > 1.0 && phi_stop_deg < 359.0, "must be in (1, 359)");
    a.check(std::abs(phi_stop_deg - phi_start_deg) > 1.0, "must differ from phi_start_deg by more than 1 deg");
    a.field("phi_step_deg", phi_step_deg, "step of the walk in t_A, as CSM travel [deg]");
    a.check(phi_step_deg > 0.01 && phi_step_deg <= 10.0, "must be in (0.01, 10]");
    a.field("t_a_tolerance_s", t_a_tolerance_s, "refinement of the minimum's t_A [s]");
    a.check(t_a_tolerance_s > 0.0 && t_a_tolerance_s <= 60.0, "must be in (0, 60]");
    a.field("rise_margin_fps", rise_margin_fps, "a smaller rise of Delta V_T does not end the walk [fps]");
    a.check(rise_margin_fps >= 0.0 && rise_margin_fps <= 50.0, "must be in [0, 50]");
  }
};

// The LEM and CSM states (SI, Moon-centred inertial): what navigation holds at the abort.
struct AbortAimInputs {
  std::array<double, 3> r_lem_mci_m{};    // r1: the LEM at the injection (impulsive burn) time t1
  std::array<double, 3> v_lem_mci_mps{};  // V'_LEM at t1 before the burn (Delta V1 = V1 - V'_LEM)
  double t1_s = 0.0;
  std::array<double, 3> r_csm_mci_m{};    // the CSM at its epoch t_csm
  std::array<double, 3> v_csm_mci_mps{};
  double t_csm_s = 0.0;
  double moon_radius_m = 0.0;             // perilune altitudes are above this
  double mu_m3ps2 = 0.0;
};

enum class AbortAimStatus { ok, constrained, no_acceptable_trial, csm_kepler_failed };

inline const char* to_string(AbortAimStatus s) {
  switch (s) {
    case AbortAimStatus::ok: return "ok";
    case AbortAimStatus::constrained: return "constrained";
    case AbortAimStatus::no_acceptable_trial: return "no_acceptable_trial";
    case AbortAimStatus::csm_kepler_failed: return "csm_kepler_failed";
  }
  return "?";
}

// The problem at the search's scales (lgc/orbit's interface: B27 m, B7 m/cs, B28 cs).
template <class A>
struct AbortAimProblem {
  using S = Scaled<A>;
  Constants<A> k;                   // mu, moon radius, Delta V and perilune limits
  typename S::Pos r1{};             // R'_LEM: the injection point at t1
  typename S::Vel v_before{};       // V'_LEM at t1
  typename S::Pos r_csm{};          // the CSM at its epoch
  typename S::Vel v_csm{};
  typename S::Time dt_csm{};        // t1 - t_csm
  typename S::Angle phi_start{}, phi_stop{}, phi_step{};
  typename S::Time tol{};
  typename S::Spd rise_margin{};
};

template <class A>
struct AbortAimOutcome {
  using S = Scaled<A>;
  AbortAimStatus status = AbortAimStatus::no_acceptable_trial;
  int trials = 0;                   // Fig. 5.6 passes (each a Kepler, a Lambert and a Kepler)
  typename S::Unit n{};             // CSM orbit normal at t1: the sense of phi and theta_0
  typename S::Angle theta0{};       // CSM's lead over r1 at t1 (Sec. 5.4's sign: CSM ahead > 0)
  typename S::Rate omega{};         // CSM angular rate at t1
  Candidate<A> aim;                 // Point 3: t_a (from t1), phi, r_aim = R_CM(t_A), v1, dv1, dv2, ...
  typename S::Vel dv1{};            // the impulse Delta V1 = V1 - V'_LEM
};

// R-446 8.2 with Figs. 5.6 and 5.7: the single near-minimum-Delta V_T aim point at one injection.
template <class A>
AbortAimOutcome<A> find_abort_aimpoint(const AbortAimProblem<A>& p) {
  using S = Scaled<A>;
  using Time = typename S::Time;
  using O = OrbitCalls<A>;
  AbortAimOutcome<A> out;
  // The CSM at t1 from its navigated state (Fig. 5.6's Kepler routine), once; each trial then
  // advances it by t_A from there, as the Ch. 5 sequencer advances it from t_1.
  // A CSM state at t1 itself is used as it is (Kepler refuses a step of zero length).
  const bool at_t1 = !(p.dt_csm < Time{}) && !(Time{} < p.dt_csm);
  const auto csm = at_t1 ? typename O::State{p.r_csm, p.v_csm, true} : O::kepler(p.r_csm, p.v_csm, p.dt_csm, p.k.mu);
  if (!csm.ok) {
    out.status = AbortAimStatus::csm_kepler_failed;
    return out;
  }
  out.n = orbit_normal<A>(csm.r, csm.v);
  out.omega = angular_rate<A>(csm.r, csm.v);
  out.theta0 = separation_angle<A>(project_into_plane<A>(fx::unit(p.r1), out.n), csm.r, out.n);
  auto trial = [&](Time t_a) {
    ++out.trials;
    const auto st = O::kepler(csm.r, csm.v, t_a, p.k.mu);
    if (st.ok) return evaluate_candidate<A>(p.k, p.r1, out.n, st.r, st.v, t_a, &p.v_before);
    // Kepler failed: not solved, but the walk keeps its place (phi from the CSM's rate).
    Candidate<A> c;
    c.t_a = t_a;
    // theta_0 + omega t_A at B1 (up to 1.5 rev of travel), reduced into [0, 1) rev.
    const auto one = A::template q<1, dim::Rev>(1.0);
    auto phi = fx::rescale<1>(out.theta0) + out.omega * fx::rescale<20>(t_a);  // B-19 * B20 = B1 rev
    if (!(phi < one)) phi = phi - one;
    if (phi < A::template q<1, dim::Rev>(0.0)) phi = phi + one;
    c.phi = fx::rescale<0>(phi);
    return c;
  };
  const bool down = p.phi_stop < p.phi_start;
  auto in_band = [&](const Candidate<A>& c) { return down ? c.phi > p.phi_stop : c.phi < p.phi_stop; };
  // Point 1: the CSM must travel phi_start - theta_0 in t_A. Formed in time, not as an angle: with
  // the LEM far ahead (theta_0 < phi_start - 1 rev) the travel exceeds a revolution, which an angle
  // in revolutions cannot hold; a travel of zero or less takes one more CSM period.
  const Time t_phi = fx::rescale<S::kT>(fx::rescale<1>(p.phi_start) / out.omega);  // B1 rev / B-19 = B20 cs
  const Time t_lead = fx::rescale<S::kT>(fx::rescale<1>(out.theta0) / out.omega);
  Time t_start = t_phi - t_lead;
  if (t_start <= Time{}) t_start = t_start + fx::rescale<S::kT>(A::template q<1, dim::Rev>(1.0) / out.omega);
  Time step = fx::rescale<S::kT>(fx::rescale<1>(p.phi_step) / out.omega);
  if (down) step = -step;
  const WalkOutcome<A> w = walk_to_minimum<A>(trial, in_band, t_start, step, p.tol, &p.rise_margin);
  if (!w.found) return out;
  // On a limit, at the range's far end, or rising from phi_start (the minimum may lie beyond it).
  out.status = w.constrained || w.at_start ? AbortAimStatus::constrained : AbortAimStatus::ok;
  out.aim = w.aim;
  out.dv1 = w.aim.v1 - p.v_before;
  return out;
}

// The pad's part of the problem (the constants and the search's range, as the ground loads them):
// everything but the two states, which the LGC has in its own words (abort_program.cpp).
template <class A>
AbortAimProblem<A> scale_abort_limits(const AbortAimConfig& cfg, double moon_radius_m, double mu_m3ps2) {
  using S = Scaled<A>;
  AbortAimProblem<A> p;
  p.k.mu = A::template q<30, fx::Dim<3, -2>>(mu_m3ps2 * 1e-4);  // m^3/s^2 -> m^3/cs^2
  p.k.moon_radius = A::template q<22, dim::M>(moon_radius_m);
  p.k.dv_limit = A::template q<S::kV, dim::MPerCs>(cfg.dv_limit_fps * kFtToM * kMpsToMpcs);
  p.k.perilune_min = A::template q<22, dim::M>(cfg.perilune_min_ft * kFtToM);
  p.phi_start = scale_angle<A>(cfg.phi_start_deg);
  p.phi_stop = scale_angle<A>(cfg.phi_stop_deg);
  p.phi_step = scale_angle<A>(cfg.phi_step_deg);
  p.tol = scale_time<A>(cfg.t_a_tolerance_s);
  p.rise_margin = A::template q<S::kV, dim::MPerCs>(cfg.rise_margin_fps * kFtToM * kMpsToMpcs);
  return p;
}

template <class A>
AbortAimProblem<A> scale_abort_problem(const AbortAimInputs& in, const AbortAimConfig& cfg) {
  AbortAimProblem<A> p = scale_abort_limits<A>(cfg, in.moon_radius_m, in.mu_m3ps2);
  p.r1 = scale_position<A>(in.r_lem_mci_m);
  p.v_before = scale_velocity<A>(in.v_lem_mci_mps);
  p.r_csm = scale_position<A>(in.r_csm_mci_m);
  p.v_csm = scale_velocity<A>(in.v_csm_mci_mps);
  p.dt_csm = scale_time<A>(in.t1_s - in.t_csm_s);
  return p;
}

// What the abort aim point reports, in R-446 units (keys with the unit as suffix) and SI vectors.
struct AbortAimResult {
  std::string arithmetic;           // "flight" | "reference"
  std::string status;               // ok | constrained (the minimum is on a limit, at the range's
                                    // far end, or rising from phi_start: it may lie beyond the
                                    // range) | no_acceptable_trial | csm_kepler_failed
  bool found = false;               // an aim point passing both checks (ok or constrained)
  int trials = 0;
  double t1_s = 0.0;                // injection (burn) time
  double theta0_deg = 0.0;          // CSM's lead over the LEM at t1 (Sec. 5.4's sign)
  double t_a_s = 0.0;               // time of flight t_A from t1
  double t_arrival_s = 0.0;         // t1 + t_A: the CSM is at the aim point then
  double phi2_deg = 0.0;            // central angle from r1 to the aim point (Fig. 8.2's phi_2)
  std::array<double, 3> aim_point_mci_m{};   // R_CM(t_A)
  std::array<double, 3> v_csm_aim_mci_mps{};  // V_CM(t_A)
  std::array<double, 3> v1_mci_mps{};        // required velocity V1 at r1
  std::array<double, 3> dv1_mci_mps{};       // Delta V1 = V1 - V'_LEM
  double dv1_fps = 0.0, dv2_fps = 0.0, dvt_fps = 0.0;
  double gamma1_deg = 0.0;          // flight-path angle after the burn
  double perilune_ft = 0.0;         // perilune altitude of the abort coast (from a and e)
  double aim_miss_ft = 0.0;         // |R_LEM(t_A) - R_CM(t_A)| after the Kepler step (a check)

  template <class Sink>
  void report(Sink& s) const {
    s.str("arithmetic", arithmetic);
    s.str("status", status);
    s.flag("found", found);
    s.num("trials", trials);
    s.num("t1_s", t1_s);
    s.num("theta0_deg", theta0_deg);
    s.num("t_a_s", t_a_s);
    s.num("t_arrival_s", t_arrival_s);
    s.num("phi2_deg", phi2_deg);
    s.vec("aim_point_mci_m", aim_point_mci_m);
    s.vec("v_csm_aim_mci_mps", v_csm_aim_mci_mps);
    s.vec("v1_mci_mps", v1_mci_mps);
    s.vec("dv1_mci_mps", dv1_mci_mps);
    s.num("dv1_fps", dv1_fps);
    s.num("dv2_fps", dv2_fps);
    s.num("dvt_fps", dvt_fps);
    s.num("gamma1_deg", gamma1_deg);
    s.num("perilune_ft", perilune_ft);
    s.num("aim_miss_ft", aim_miss_ft);
  }
};

namespace abort_detail {

template <class A, class X>
double val(const X& x) {
  return A::value(x);
}

template <class A, class V>
std::array<double, 3> vec(const V& v, double k) {
  return {val<A>(v[0]) * k, val<A>(v[1]) * k, val<A>(v[2]) * k};
}

template <class A>
AbortAimResult to_result(const AbortAimOutcome<A>& o, const AbortAimInputs& in) {
  using sim::units::kFpsPerMPerCs;
  using sim::units::kFtPerM;
  AbortAimResult r;
  r.arithmetic = A::kFlight ? "flight" : "reference";
  r.status = to_string(o.status);
  r.found = o.status == AbortAimStatus::ok || o.status == AbortAimStatus::constrained;
  r.trials = o.trials;
  r.t1_s = in.t1_s;
  r.theta0_deg = val<A>(o.theta0) * 360.0;
  if (!r.found) return r;
  const Candidate<A>& c = o.aim;
  r.t_a_s = val<A>(c.t_a) / 100.0;
  r.t_arrival_s = in.t1_s + r.t_a_s;
  r.phi2_deg = val<A>(c.phi) * 360.0;
  r.aim_point_mci_m = vec<A>(c.r_aim, 1.0);
  r.v_csm_aim_mci_mps = vec<A>(c.v_csm_aim, 100.0);
  r.v1_mci_mps = vec<A>(c.v1, 100.0);
  r.dv1_mci_mps = vec<A>(o.dv1, 100.0);
  r.dv1_fps = val<A>(c.dv1) * kFpsPerMPerCs;
  r.dv2_fps = val<A>(c.dv2) * kFpsPerMPerCs;
  r.dvt_fps = val<A>(c.dvt) * kFpsPerMPerCs;
  r.gamma1_deg = val<A>(c.gamma1) * 360.0;
  r.perilune_ft = val<A>(c.perilune_alt) * kFtPerM;
  r.aim_miss_ft = val<A>(c.aim_miss) * kFtPerM;
  return r;
}

inline void check_abort_inputs(const AbortAimInputs& in) {
  auto norm = [](const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); };
  if (!(in.mu_m3ps2 > 0.0)) throw std::invalid_argument("abort.mu_m3ps2: must be positive");
  if (!(in.moon_radius_m > 0.0)) throw std::invalid_argument("abort.moon_radius_m: must be positive");
  if (!(norm(in.r_lem_mci_m) > in.moon_radius_m))
    throw std::invalid_argument("abort.r_lem_mci_m: the LEM is not above the lunar surface");
  if (!(norm(in.r_csm_mci_m) > in.moon_radius_m))
    throw std::invalid_argument("abort.r_csm_mci_m: the CSM is not above the lunar surface");
  if (!(norm(in.v_csm_mci_mps) > 0.0)) throw std::invalid_argument("abort.v_csm_mci_mps: CSM velocity is zero");
}

}  // namespace abort_detail

// The entry point: scale, search in the arithmetic asked for (flight charges a meter of its own
// and returns its count in *mct_used), convert. Throws std::invalid_argument for unusable inputs.
inline AbortAimResult abort_aimpoint(const AbortAimInputs& in, const AbortAimConfig& cfg, Arithmetic arith,
                                     lgc::mct_t* mct_used = nullptr) {
  abort_detail::check_abort_inputs(in);
  if (arith == Arithmetic::reference) {
    using R = fx::RefArith;
    return abort_detail::to_result<R>(find_abort_aimpoint<R>(scale_abort_problem<R>(in, cfg)), in);
  }
  using F = fx::FlightArith;
  lgc::CycleMeter meter;
  AbortAimOutcome<F> o;
  {
    lgc::mct::Scope scope(meter);
    o = find_abort_aimpoint<F>(scale_abort_problem<F>(in, cfg));
  }
  if (mct_used != nullptr) *mct_used = meter.used();
  return abort_detail::to_result<F>(o, in);
}

}  // namespace lgc::targeting
