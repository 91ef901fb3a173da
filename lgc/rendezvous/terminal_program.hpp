#pragma once
// The terminal rendezvous phase as the LGC's rendezvous program runs it every guidance cycle
// (R-446 7.2.4.2, 7.6): coast and track, and at each thrust point of the R-Rdot criterion a new
// aim point (Figs. 7.14, 7.15), the engine choice (Fig. 7.45), orientation, the thrust period under
// the explicit guidance (7.6.1) or Delta-V-hat as measured (7.2.4.2), cutoff; the phase ends at the
// docking range (500 ft). Nothing here knows the truth: the inputs are the navigation estimate, the
// CM ephemeris, the IMU's sensed velocity change and the attitude; the outputs are what the LGC
// commands (thruster, thrust direction, engine on, cutoff time). The navigation itself (marks,
// bias freeze, E inflation) is the caller's, with terminal_nav.hpp.
//
// TerminalProgramOn<A> is written once over the arithmetic policy on the terminal words
// (terminal_scales.hpp); P20 flies TerminalProgramOn<FlightArith> (lgc/programs/terminal_phase.cpp),
// whose operations count their own MCTs. TerminalProgram (terminal_reference.hpp) is the reference
// instance with an SI interface: the acceptance harness (tests/acceptance/test_rndz_term_support.hpp).
#include <array>

#include "lgc/rendezvous/terminal_aimpoint.hpp"
#include "lgc/rendezvous/terminal_burn.hpp"
#include "lgc/rendezvous/terminal_criteria.hpp"
#include "lgc/rendezvous/terminal_engine.hpp"
#include "lgc/rendezvous/word_extrapolation.hpp"

namespace lgc::rendezvous::terminal {

enum class Mode { coast, orienting, thrusting, ended };

template <class A>
struct ProgramInputOn {
  typename Words<A>::Time t{};                     // TIME (PIPTIME)
  typename Words<A>::Pos r_lem{};                  // navigation estimate at t (RN)
  typename Words<A>::Vel v_lem{};                  // (VN)
  typename Words<A>::OrbitPos r_cm{};              // CM ephemeris at t (Kepler)
  typename Words<A>::Vel v_cm{};
  typename Words<A>::Vel dv_sensed{};              // IMU: velocity change sensed over the last cycle
};

template <class A>
struct ProgramOutputOn {
  Mode mode = Mode::coast;
  ThrusterKind thruster = ThrusterKind::none;   // selected (fires while engine_on)
  ThrusterKind axis = ThrusterKind::rcs_4x;     // the thruster whose body axis is to be pointed
  bool attitude_valid = false;                  // point that axis along thrust_dir
  typename Words<A>::Unit thrust_dir{};         // reference axes, B1
  bool engine_on = false;                       // fire the thruster from now
  bool ignite_ahead = false;                    // light the thruster at t_ignition, a later PIPTIME (BurnConfig::thrust_point_ahead)
  typename Words<A>::Time t_ignition{};
  bool cutoff = false;                          // ... and stop it at t_cutoff (inside this cycle)
  typename Words<A>::Time t_cutoff{};
};

// What the program did, for the downlink and the tests.
template <class A>
struct ThrustPeriodOn {
  int point = -1;  // the criterion's point (schedule index / parabolic count)
  bool final = false;
  ThrusterKind thruster = ThrusterKind::none;
  typename Words<A>::Time t_call{}, t_ignition{}, t_cutoff{};  // thrust point, ignition, cutoff
  typename Words<A>::Range range{};                            // estimated, at the thrust point
  typename Words<A>::Rate rdot{}, rdot_d{};
  typename Words<A>::Speed dv_impulsive{};  // |Delta-V-hat| (Fig. 7.15)
  typename Words<A>::Speed dv_sensed{};     // sum of |sensed dv| while thrusting
  bool cut = false;                         // t_cutoff set
  bool continuation = false;                // second engine of a switched correction (Fig. 7.45 cases 2, 3)
};
template <class A>
struct AimRecordOn {
  typename Words<A>::Time t{}, t_arrive{};  // TIME and T'_A (Fig. 7.14)
  typename Words<A>::OrbitPos r_aim{};      // R_CM(T'_A)
};

// The relative state at its own scale (terminal_scales.hpp): the line of sight R_CL = R_CM - R_LEM
// formed at B24 m and shifted into B16 m, V_CM - V_LEM at B7 shifted into B1 m/cs, the range
// ABVAL, the range rate Rdot = u_los . (V_CM - V_LEM). ok = false when a shift overflowed: a range
// beyond 65 km or a relative speed beyond 656 fps, which the phase does not fly.
template <class A>
struct RelativeOn {
  bool ok = false;
  typename Words<A>::Unit u_los{};
  typename Words<A>::Range range{};
  typename Words<A>::Rate rdot{};
};
template <class A>
RelativeOn<A> relative_state(const typename Words<A>::OrbitPos& r_cm, const typename Words<A>::Pos& r_lem,
                             const typename Words<A>::Vel& v_cm, const typename Words<A>::Vel& v_lem) {
  RelativeOn<A> rel;
  lo::detail::overflowed<A>();
  const typename Words<A>::Los los = fx::rescale<16>(fx::rescale<24>(r_cm) - r_lem);
  const typename Words<A>::RelVel vrel = fx::rescale<1>(v_cm - v_lem);
  if (lo::detail::overflowed<A>()) return rel;
  rel.ok = true;
  rel.u_los = fx::unit(los);
  rel.range = fx::abval(los);
  rel.rdot = fx::rescale<1>(fx::dot(rel.u_los, vrel));  // B2 -> B1
  return rel;
}

template <class A>
class TerminalProgramOn {
 public:
  using W = Words<A>;
  static constexpr int kMaxRecords = 16;

  // The pad load: the configuration's constants on the terminal words.
  TerminalProgramOn(const TerminalConfig& cfg, typename W::Mass mass)
      : cfg_(cfg), mu_(lo::mu_m3ps2<A>(cfg.mu_m3ps2)), criteria_(cfg.criteria), burn_(cfg.burn, mu_),
        mass_(mass), ascent_prop_(A::template q<16, fdim::Kg>(cfg.engines.ascent_propellant_lb * kLbToKg)),
        cap_(A::template q<1, fdim::MPerCs>(cfg.engines.rcs_capability_fps * kFtToM * 0.01)),
        switch_window_(A::template q<17, fdim::Cs>(cfg.burn.cutoff_window_s * 100.0)),
        cos_ignition_(fx::rescale<2>(fx::cos(A::template q<0, fdim::Rev>(cfg.burn.ignition_attitude_deg / 360.0)))),
        ahead_(A::template q<11, fdim::Cs>(cfg.burn.thrust_point_ahead ? cfg.burn.cycle_s * 100.0 : 0.0)),
        ahead_on_(cfg.burn.thrust_point_ahead),
        ascent_(thruster_on<A>(ThrusterKind::ascent, cfg.engines)) {}

  // One guidance cycle. axis_of(kind) gives the thruster's thrust axis in reference axes (B1 unit
  // vector) at the attitude the IMU reads; it is asked only while orienting.
  template <class AxisOf>
  ProgramOutputOn<A> cycle(const ProgramInputOn<A>& in, AxisOf&& axis_of) {
    ProgramOutputOn<A> out;
    // The relative state at its own scale (terminal_scales.hpp): the line of sight R_CL at B16 m,
    // V_CM - V_LEM at B1 m/cs. An overflow is a range beyond 65 km or a rate beyond 656 fps: the
    // program has nothing to do there.
    const RelativeOn<A> rel = relative_state<A>(in.r_cm, in.r_lem, in.v_cm, in.v_lem);
    if (!rel.ok) {
      out.mode = mode_;
      return out;
    }
    const typename W::Unit u_los = rel.u_los;
    const typename W::Range range = rel.range;
    const typename W::Rate rdot = rel.rdot;
    if (mode_ == Mode::thrusting || cutoff_pending_) {
      // The mass estimate follows the sensed velocity of the engine that fired.
      const typename W::Speed dv = fx::abval(in.dv_sensed);
      const typename W::Mass dm = propellant_for<A>(mass_, dv, burn_.thruster().v_e);
      if (burn_.thruster().kind == ThrusterKind::ascent) ascent_prop_ = ascent_prop_ - dm;
      mass_ = mass_ - dm;
      if (n_thrust_ > 0) thrusts_[n_thrust_ - 1].dv_sensed = thrusts_[n_thrust_ - 1].dv_sensed + dv;
    }
    if (cutoff_pending_ && in.t < t_cutoff_) {
      // The cutoff set at an earlier cycle is still ahead (BurnConfig::cutoff_window_s): the
      // thruster burns on, steering held, to it.
      out.thruster = burn_.thruster().kind;
      out.axis = out.thruster;
      out.attitude_valid = true;
      out.thrust_dir = last_u_;
      out.engine_on = true;
      out.cutoff = true;
      out.t_cutoff = t_cutoff_;
      out.mode = mode_;
      return out;
    }
    if (cutoff_pending_) {
      // The cutoff has passed: the thrust period is over.
      cutoff_pending_ = false;
      thrusts_[n_thrust_ - 1].t_cutoff = t_cutoff_;
      thrusts_[n_thrust_ - 1].cut = true;
      if (switching_) {
        // Fig. 7.45 cases 2 and 3: the second engine completes the correction "to the desired
        // -100 fps level" (B to D, E to F). Its aim point is redefined from the range it starts
        // at, with the same Rdot_d (Fig. 7.14; 7.2.4.2: "T_GO is redefined at subsequent velocity
        // correction points"), so that it ends at -100 fps however long the first engine and the
        // reorientation took. While it turns, the attitude follows the correction to the present
        // aim point; the aim point itself is redefined at its ignition.
        switching_ = false;
        begin_orienting(plan_.second, true);
      } else {
        mode_ = Mode::coast;
      }
    }

    if (mode_ == Mode::coast) {
      if (criteria_.at_docking_range(range)) {
        mode_ = Mode::ended;
      } else {
        // The thrust point a cycle ahead (BurnConfig::thrust_point_ahead): the criterion on the
        // range at the next PIPTIME, the coast's range rate held over the cycle.
        const typename W::Range range_at_point = ahead_on_ ? range + fx::rescale<16>(rdot * ahead_) : range;
        const ThrustCallOn<A> call = criteria_.check(range_at_point, rdot);
        bool called = false;
        if (call.thrust) {
          const ProgramInputOn<A> at = ahead_on_ ? carried_ahead(in) : in;
          const AimPoint<A> ap = aim_point(at, range_at_point, call.rdot_d);
          if (ap.status == lo::Status::ok) {
            call_ = call;
            target_ = {ap.r_aim, at.t + ap.t_go};
            record_aim(at.t);
            dv_call_ = fx::abval(ap.dv);
            plan_ = choose_engines_on<A>(rdot, dv_call_, mass_, ascent_prop_, cap_, ascent_.v_e, cfg_.engines);
            t_call_ = at.t;
            range_call_ = range_at_point;
            rdot_call_ = rdot;
            begin_orienting(plan_.first, false);
            point_ = at;
            point_ahead_ = ahead_on_;
            // This cycle's required velocity is Delta-V-hat itself (the same Lambert: R-hat_LEM
            // to R_CM(T'_A) in T_GO): no second solution (0.7 s of the LGC's time).
            dv_now_ = ap.dv;
            dv_now_t_ = at.t;
            dv_now_valid_ = true;
            called = true;
          }
        }
        if (!called) {
          // Between thrust points: hold the braking attitude of the expected next thruster (the
          // corrections are "essentially entirely along the line of sight", 7.6.1), so that little
          // reorientation is left at the thrust point.
          out.axis = -rdot > cap_ ? ThrusterKind::ascent : ThrusterKind::rcs_2z;
          out.attitude_valid = true;
          out.thrust_dir = -u_los;
        }
      }
    }

    bool lit_ahead = false;
    if (mode_ == Mode::orienting) {
      // Required velocity from here to the aim point, for the direction; at a thrust point found
      // ahead, from the states carried to it, where the ignition then is.
      const ProgramInputOn<A>& at = point_ahead_ ? point_ : in;
      const bool found_ahead = point_ahead_;
      point_ahead_ = false;
      // The thrust point's Delta-V-hat serves the cycle it was solved for: a point found ahead
      // that the attitude does not let light at once ignites, once turned, on the next cycle's
      // step without a second Lambert (0.35 s after PIPTIME instead of 1.3 s).
      const bool reuse = dv_now_valid_ && (found_ahead || !(dv_now_t_ < in.t || in.t < dv_now_t_));
      const typename W::Vel dv = reuse ? dv_now_ : required_dv(in);
      if (reuse) dv_valid_ = true;
      dv_now_valid_ = found_ahead;
      const typename W::Unit dir = dv_valid_ ? fx::unit(dv) : -u_los;  // Lambert failed: keep braking
      out.thruster = orient_kind_;
      out.axis = orient_kind_;
      out.attitude_valid = true;
      out.thrust_dir = dir;
      const typename W::Unit axis = axis_of(orient_kind_);
      if (dv_valid_ && fx::dot(axis, dir) >= cos_ignition_) {
        // Ignition. A continuation's aim point is redefined now, after the reorientation, from the
        // range it starts at (see the engine switch above).
        typename W::Vel dv_ign = dv;
        if (orient_continuation_) {
          const AimPoint<A> ap = aim_point(in, range, call_.rdot_d);
          if (ap.status == lo::Status::ok) {
            target_ = {ap.r_aim, in.t + ap.t_go};
            record_aim(in.t);
            dv_call_ = fx::abval(ap.dv);
            dv_ign = ap.dv;
          }
        }
        burn_.start(target_, thruster_on<A>(orient_kind_, cfg_.engines), mass_, at.t, dv_ign, dv_ign + at.v_lem);
        mode_ = Mode::thrusting;
        burn_started_ = true;
        t_ignition_ = at.t;
        dv_now_valid_ = false;
        if (at.t > in.t) {
          // Lit by a Waitlist task at the thrust point's PIPTIME; the thrust period's first step
          // is the next cycle's, at that time.
          lit_ahead = true;
          out.ignite_ahead = true;
          out.t_ignition = at.t;
        }
        if (n_thrust_ < kMaxRecords) {
          ThrustPeriodOn<A>& p = thrusts_[n_thrust_++];
          p = ThrustPeriodOn<A>{};
          p.point = call_.point;
          p.final = call_.final;
          p.thruster = orient_kind_;
          p.t_call = t_call_;
          p.t_ignition = at.t;
          p.range = range_call_;
          p.rdot = rdot_call_;
          p.rdot_d = call_.rdot_d;
          p.dv_impulsive = dv_call_;
          p.continuation = orient_continuation_;
        }
      }
    }

    if (mode_ == Mode::thrusting && !cutoff_pending_ && !lit_ahead) {
      // The first step after the ignition leaves out the cycle's sensed velocity when the cycle
      // ended at or before the ignition (no thrust in it); after a restart that let the lit
      // thruster run past its first PIPTIME, the step comes later and the cycle holds thrust.
      const bool no_thrust_sensed = burn_started_ && !(t_ignition_ < in.t);
      burn_started_ = false;
      const BurnStepOn<A> s = burn_.step(in.t, in.r_lem, in.v_lem, no_thrust_sensed ? typename W::Vel{} : in.dv_sensed);
      out.thruster = burn_.thruster().kind;
      out.axis = out.thruster;
      out.attitude_valid = true;
      out.thrust_dir = s.u_thrust;
      last_u_ = s.u_thrust;
      out.engine_on = true;
      bool cut = s.cutoff;
      typename W::Time t_cut = s.t_cutoff;
      if (plan_.switch_engines && burn_.thruster().kind == plan_.first) {
        // Fig. 7.45 cases 2, 3: the first engine stops when the closing rate reaches -capability.
        // d(Rdot)/dt = -(a_T u) . los-hat (the thrust changes the LEM velocity only).
        const auto rate = -(burn_.thrust_accel() * fx::dot(s.u_thrust, u_los));  // B-7 m/cs^2
        if (rate > decltype(rate){}) {
          const typename W::Dt zero{};
          const typename W::Dt t_sw = std::max(lo::detail::div<17>(plan_.switch_rdot - rdot, rate), zero);
          const typename W::Time t_at = in.t + fx::rescale<28>(t_sw);
          if (t_sw <= switch_window_ && (!cut || t_at < t_cut)) {
            cut = true;
            t_cut = t_at;
            switching_ = true;
          }
        }
      }
      if (cut) {
        out.cutoff = true;
        out.t_cutoff = t_cut;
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
  const ThrustPeriodOn<A>& thrust_period(int i) const { return thrusts_[i]; }
  int aim_points() const { return n_aim_; }
  const AimRecordOn<A>& aim_record(int i) const { return aims_[i]; }
  typename W::Mass mass() const { return mass_; }
  typename W::Mass ascent_propellant() const { return ascent_prop_; }

 private:
  // Figs. 7.14, 7.15 at the range formed here.
  AimPoint<A> aim_point(const ProgramInputOn<A>& in, typename W::Range range, typename W::Rate rdot_d) const {
    return terminal_aim_point_at<A>(fx::rescale<27>(in.r_lem), in.v_lem, in.r_cm, in.v_cm, range, rdot_d, mu_);
  }
  // Both states carried over the cycle to the next PIPTIME by one Average-G step each (SERVICER's
  // integrator; in coast, centimetres from the conic over 2 s), the CSM through RN's B24 m.
  ProgramInputOn<A> carried_ahead(const ProgramInputOn<A>& in) const {
    ProgramInputOn<A> at = in;
    at.t = in.t + fx::rescale<28>(ahead_);
    word::Gravity<A> g1;
    word::state_step<A>(at.r_lem, at.v_lem, word::gravity<A>(in.r_lem, mu_).g, g1, ahead_, mu_);
    typename W::Pos r_cm = fx::rescale<24>(in.r_cm);
    word::state_step<A>(r_cm, at.v_cm, word::gravity<A>(r_cm, mu_).g, g1, ahead_, mu_);
    at.r_cm = fx::rescale<27>(r_cm);
    at.dv_sensed = typename W::Vel{};
    return at;
  }
  // Lambert from the present estimate to the thrust period's aim point, at its T'_A.
  typename W::Vel required_dv(const ProgramInputOn<A>& in) {
    const auto l = intercept_velocity<A>(fx::rescale<27>(in.r_lem), target_.r_aim, target_.t_arrive - in.t, mu_);
    dv_valid_ = l.status == lo::Status::ok;
    if (!dv_valid_) return typename W::Vel{};
    return l.v1 - in.v_lem;
  }
  void record_aim(typename W::Time t) {
    if (n_aim_ < kMaxRecords) aims_[n_aim_++] = {t, target_.t_arrive, target_.r_aim};
  }
  void begin_orienting(ThrusterKind k, bool continuation) {
    orient_kind_ = k;
    orient_continuation_ = continuation;
    mode_ = Mode::orienting;
  }

  TerminalConfig cfg_;
  typename W::Mu mu_;
  CriteriaOn<A> criteria_;
  TerminalBurnOn<A> burn_;
  typename W::Mass mass_, ascent_prop_;
  typename W::Rate cap_;
  typename W::Dt switch_window_;  // the engine switch is set as a cutoff is (BurnConfig::cutoff_window_s)
  typename W::Cosine cos_ignition_;
  word::HalfStep<A> ahead_;  // the next PIPTIME's lead (B11 cs: a cycle)
  bool ahead_on_;
  ProgramInputOn<A> point_{};  // the thrust point found ahead: both states carried to its PIPTIME
  bool point_ahead_ = false;
  ThrusterOn<A> ascent_;
  Mode mode_ = Mode::coast;
  ThrustCallOn<A> call_{};
  EnginePlanOn<A> plan_{};
  BurnTargetOn<A> target_{};
  ThrusterKind orient_kind_ = ThrusterKind::none;
  bool orient_continuation_ = false, burn_started_ = false, dv_valid_ = false, dv_now_valid_ = false;
  typename W::Vel dv_now_{};
  typename W::Time dv_now_t_{};  // the time dv_now_ is for
  typename W::Unit last_u_{};
  bool cutoff_pending_ = false, switching_ = false;
  typename W::Time t_cutoff_{}, t_call_{}, t_ignition_{};
  typename W::Range range_call_{};
  typename W::Rate rdot_call_{};
  typename W::Speed dv_call_{};
  std::array<ThrustPeriodOn<A>, kMaxRecords> thrusts_{};
  std::array<AimRecordOn<A>, kMaxRecords> aims_{};
  int n_thrust_ = 0, n_aim_ = 0;
};

}  // namespace lgc::rendezvous::terminal
