#pragma once
// Thrust guidance of one terminal thrust period: "a simplified form of the explicit equations
// described for the powered ascent phase in Section 6.2 ... in the form used during the final 30
// seconds of the powered ascent maneuver" (R-446 7.6.1), with its two simplifications:
//   1. burnout velocity is controlled, the radial position is not (the free-altitude form of
//      6.2.4, Eqs. 6.59-6.69, with p1 = 1, Eqs. 6.62-6.63);
//   2. Lambert is interrogated only in the first few cycles, from the predicted burnout point
//      (6.2.5-6.2.6: T_ff = T'_A - (t + T_go), Eqs. 6.70-6.71), which fixes the burnout velocity
//      V_D; after that the equations steer to V_D alone.
//
// A thrust period lasts a few seconds to a minute over a fraction of a degree of arc, so the
// equations are written in the inertial frame, one channel per axis rather than the radial /
// horizontal / out-of-plane split of 6.2 (which they reduce to here):
//   required kinematic acceleration  c1 = (V_D - V) / T_go              (Eq. 6.63, p1 = 1, per axis)
//   thrust direction                 u  = unit(c1 - g)                  (Eq. 6.68: thrust supplies c1 less gravity)
//   time to go                       T_go = tau (1 - exp(-|V_g| / v_e)),  V_g = V_D - V - g (t_BO - t)
//                                    (Eq. 6.40 / 6.46 with the speed to be gained in place of
//                                     h_D - h_0 over r_D; tau = v_e / a_T, Eq. 6.39 / B.9)
//   burnout position                 r_BO = r + V T_go + g T_go^2 / 2 + u d(T_go)   (Eq. 6.69's form,
//                                    d = a_T T^2 h(T / tau) the double integral of a_T(t) = a_T / (1 - t/tau), Eq. B.10)
// with the gravity of the thrusting path (at a third of it for r_BO, at the middle for V_g). c1 and
// T_go are not recomputed in the last seconds (6.2.2); T_go counts down and the cutoff is scheduled
// at t + T_go when it falls inside the coming cycle. The delta_v mode (7.2.4.2's last paragraph)
// steers V_g = Delta-V-hat - (sensed so far) with the same T_go and cutoff.
//
// a_T comes from the engine's known thrust and exhaust velocity and the mass estimate, which the
// sensed velocity change decrements by the rocket equation ("provided thrust characteristics of
// the engine to be used is known", 7.6.1).
//
// TerminalBurnOn<A> runs on the terminal words (terminal_scales.hpp): the state at SERVICER's
// scales (B24 m, B7 m/cs), times at B28 cs, T_go at B17 cs, the products of a thrust period's
// time (B15 cs, < 327 s) with a_T (B-9 m/cs^2) and gravity (B-9) at B21-B22 m, rounded into B24.
// TerminalBurn (terminal_reference.hpp) is its reference instance in SI for the tests.
#include <algorithm>

#include "lgc/orbit/detail.hpp"
#include "lgc/rendezvous/terminal_aimpoint.hpp"
#include "lgc/rendezvous/terminal_config.hpp"
#include "lgc/rendezvous/terminal_engine.hpp"
#include "lgc/rendezvous/terminal_series.hpp"

namespace lgc::rendezvous::terminal {

namespace fx = lgc::fixed;

// Lunar gravity -mu r / |r|^3 at r (B24 m), B-9 m/cs^2.
template <class A>
typename A::template V<-9, fdim::MPerCs2> gravity_on(const typename Words<A>::Pos& r, typename Words<A>::Mu mu) {
  const auto rm = fx::abval(r);                                    // B24 m
  const auto gm = lgc::orbit::detail::div<-9>(mu, rm * rm);        // B30 / B48 -> B-9 m/cs^2
  return -fx::rescale<-9>(fx::unit(r) * gm);                       // B1 x B-9 = B-8 -> B-9
}

// R_CM(T'_A) and T'_A: where and when the thrust period's trajectory must meet the CM.
template <class A>
struct BurnTargetOn {
  typename Words<A>::OrbitPos r_aim{};
  typename Words<A>::Time t_arrive{};
};

template <class A>
struct BurnStepOn {
  typename Words<A>::Unit u_thrust{};  // commanded thrust direction, reference axes
  typename Words<A>::Dt t_go{};        // time to go to cutoff
  bool frozen = false;                 // steering held (last seconds)
  bool cutoff = false;                 // cutoff falls inside the coming cycle, at t_cutoff
  typename Words<A>::Time t_cutoff{};
  typename Words<A>::Vel v_d{};        // the burnout velocity being steered to
  typename Words<A>::Mass mass{};      // the mass estimate now
  lo::Status lambert = lo::Status::ok;  // last Lambert's status (the previous V_D is kept on failure)
};

template <class A>
class TerminalBurnOn {
 public:
  using W = Words<A>;

  TerminalBurnOn(const BurnConfig& cfg, typename W::Mu mu)
      : mu_(mu), delta_v_(cfg.steering == Steering::delta_v), countdown_from_sensed_(cfg.countdown_from_sensed),
        lambert_cycles_(cfg.lambert_cycles),
        cut_window_(A::template q<17, fdim::Cs>(cfg.cutoff_window_s * 100.0)),
        freeze_(A::template q<17, fdim::Cs>(cfg.freeze_s * 100.0)) {}

  // Ignition. dv_impulsive: the correction of Fig. 7.15 (Delta-V-hat), which gives the first
  // steering direction and T_go; v_c: V_C, the first burnout-velocity guess.
  void start(const BurnTargetOn<A>& target, const ThrusterOn<A>& thruster, typename W::Mass mass,
             typename W::Time t, const typename W::Vel& dv_impulsive, const typename W::Vel& v_c) {
    target_ = target;
    th_ = thruster;
    mass_ = mass;
    cycles_ = 0;
    frozen_ = false;
    cutoff_scheduled_ = false;
    t_last_ = t;
    u_ = fx::unit(dv_impulsive);
    t_go_ = t_go_for(fx::abval(dv_impulsive), tau());
    v_d_ = v_c;
    t_bo_ = t;  // V_C is the impulsive velocity, due now
    dv_cmd_ = dv_impulsive;
    dv_sum_ = typename W::Vel{};
  }

  // One guidance cycle at t with the state estimate (r, v) and the velocity sensed over the
  // last cycle (zero at ignition).
  BurnStepOn<A> step(typename W::Time t, const typename W::Pos& r, const typename W::Vel& v,
                     const typename W::Vel& dv_sensed) {
    BurnStepOn<A> out;
    mass_ = mass_ - propellant_for<A>(mass_, fx::abval(dv_sensed), th_.v_e);  // rocket equation
    const typename W::Accel a_t = thrust_accel();
    const typename W::Tau tau_now = tau();
    const typename W::Dt elapsed = fx::rescale<17>(t - t_last_);
    t_last_ = t;
    dv_sum_ = dv_sum_ + dv_sensed;
    if (frozen_) {
      t_go_ = t_go_ - elapsed;  // 6.2.2: hold the steering, count down
    } else if (delta_v_) {
      // 7.2.4.2: the commanded correction less what the IMU has measured.
      const typename W::Vel v_g = dv_cmd_ - dv_sum_;
      t_go_ = t_go_for(fx::abval(v_g), tau_now);
      u_ = fx::unit(v_g);
      if (t_go_ < freeze_ && (!countdown_from_sensed_ || cycles_ > 0)) frozen_ = true;
    } else {
      const auto acc0 = fx::rescale<-8>(gravity_on<A>(r, mu_)) + u_ * a_t;  // g + a_T u, B-8
      if (cycles_ < lambert_cycles_) {
        // 6.2.5-6.2.6: Lambert from the predicted burnout point to the aim point in
        // T_ff = T'_A - t_BO gives the burnout velocity V_D at t_BO = t + T_go, T_go the last
        // cycle's less the time since (a stale T_go would put r_BO where the thrust has not taken
        // the LEM: a_T dt^2 / 2, 15 m for the ascent engine over a 2 s cycle).
        const typename W::Dt zero{};
        // T_go to the whole centisecond, so that r_BO is predicted for the t_BO the time word
        // holds (B28 cs: a T_ff 0.3 cs short of r_BO's time is 1.7 cm/s in V_D at 16 m/cs).
        const typename W::Dt t17 = fx::rescale<17>(fx::rescale<28>(std::max(t_go_ - elapsed, zero)));
        const typename W::BurnDt tb = fx::rescale<15>(t17);
        const auto tb2 = tb * tb;  // B30 cs^2
        // Eq. 6.69's form with the thrust's double integral for a rising a_T (Eq. B.10),
        // a_T T^2 h(T / tau), and gravity at a third of the way (exact for a linearly turning g):
        // over a 30-60 s RCS burn g turns by 1-2 deg, which is 10-20 m here.
        const typename W::Ratio x = lgc::orbit::detail::div<0>(t17, tau_now);
        const auto d_thrust = fx::rescale<24>((a_t * tb2) * thrust_path_factor<A>(x));  // B21 -> B24 m
        const typename W::Pos r_third = r + fx::rescale<24>(v * (tb * A::template q<0>(1.0 / 3.0))) +
                                        fx::rescale<24>(acc0 * (tb2 * A::template q<0>(1.0 / 18.0)));
        const typename W::Pos r_bo = r + fx::rescale<24>(v * tb) +
                                     fx::rescale<24>(gravity_on<A>(r_third, mu_) * (tb2 * A::template q<0>(0.5))) +
                                     fx::rescale<24>(u_ * d_thrust);
        const typename W::Time t_bo = t + fx::rescale<28>(t17);
        const auto l = intercept_velocity<A>(fx::rescale<27>(r_bo), target_.r_aim, target_.t_arrive - t_bo, mu_);
        out.lambert = l.status;
        if (l.status == lo::Status::ok) {
          v_d_ = l.v1;
          t_bo_ = t_bo;
        }
      }
      // Velocity to be gained: V_D less the velocity the LEM would have at t_BO coasting from
      // here. t_BO stays the one V_D was solved for: V_D moves along the transfer conic with the
      // same gravity as the coasting LEM, so a later cutoff changes both alike and only their
      // difference matters. (Letting t_BO follow T_go with V_D held makes |V_g| depend on T_go
      // through g T_go; with the RCS's a_T (0.4 m/s^2) below lunar g (1.4 m/s^2) that loop has a
      // gain above one and the steering oscillates.)
      // Gravity at the middle of the rest of the burn, on the thrusting path: the thrust moves the
      // LEM a_T T^2 / 2 off the coasting one (0.8 km in a 60 s RCS burn), and the gravity gradient
      // over that distance, integrated over the burn and the coast after it, would miss the aim
      // point by tens of metres.
      const typename W::BurnDt t_left = fx::rescale<15>(t_bo_ - t);
      const auto tl2 = t_left * t_left;  // B30 cs^2
      const typename W::Pos r_mid = r + fx::rescale<24>(v * (t_left * A::template q<0>(0.5))) +
                                    fx::rescale<24>(acc0 * (tl2 * A::template q<0>(0.125)));
      const typename W::Vel v_g = v_d_ - v - fx::rescale<7>(gravity_on<A>(r_mid, mu_) * t_left);  // B6 -> B7
      t_go_ = t_go_for(fx::abval(v_g), tau_now);  // Eq. 6.40's form
      u_ = fx::unit(v_g);                         // c1 - g = V_g / T_go (Eqs. 6.63, 6.68)
      if (t_go_ < freeze_ && (!countdown_from_sensed_ || cycles_ > 0)) frozen_ = true;
    }
    ++cycles_;
    out.u_thrust = u_;
    out.t_go = t_go_;
    out.frozen = frozen_;
    out.v_d = v_d_;
    out.mass = mass_;
    // (With countdown_from_sensed the ignition's own step, which has sensed nothing yet, neither
    // holds the steering nor sets the cutoff: the engine may light after it, at its completion.)
    if (!cutoff_scheduled_ && t_go_ <= cut_window_ && (!countdown_from_sensed_ || cycles_ > 1)) {
      const typename W::Dt zero{};
      cutoff_scheduled_ = true;
      out.cutoff = true;
      out.t_cutoff = t + fx::rescale<28>(std::max(t_go_, zero));
    }
    return out;
  }

  typename W::Mass mass() const { return mass_; }
  const ThrusterOn<A>& thruster() const { return th_; }
  const BurnTargetOn<A>& target() const { return target_; }
  // a_T = F / m (B-9 m/cs^2).
  typename W::Accel thrust_accel() const {
    typename W::Accel a = lgc::orbit::detail::div<-9>(th_.thrust, mass_);
    for (int i = 0; i < th_.shift; ++i) a = a + a;  // the thrust word's F / 2^shift (terminal_engine.hpp)
    return a;
  }

 private:
  // tau = m v_e / F (Eq. B.9), B22 cs.
  typename W::Tau tau() const {
    typename W::Tau t = lgc::orbit::detail::div<22>(mass_ * th_.v_e, th_.thrust);
    for (int i = 0; i < th_.shift; ++i) t = fx::rescale<22>(t * A::template q<0>(0.5));  // F / 2^shift
    return t;
  }
  // T_go = tau (1 - e^(-|V_g| / v_e)) (Eq. 6.40's form), B17 cs.
  typename W::Dt t_go_for(typename W::Speed v_g, typename W::Tau tau_now) const {
    return fx::rescale<17>(tau_now * one_minus_exp_neg<A>(lgc::orbit::detail::div<0>(v_g, th_.v_e)));
  }

  typename W::Mu mu_;
  bool delta_v_, countdown_from_sensed_;
  int lambert_cycles_;
  typename W::Dt cut_window_, freeze_;  // BurnConfig::cutoff_window_s, freeze_s
  BurnTargetOn<A> target_{};
  ThrusterOn<A> th_{};
  typename W::Mass mass_{};
  int cycles_ = 0;
  bool frozen_ = false, cutoff_scheduled_ = false;
  typename W::Time t_last_{}, t_bo_{};
  typename W::Dt t_go_{};
  typename W::Unit u_{};
  typename W::Vel v_d_{}, dv_cmd_{}, dv_sum_{};
};

}  // namespace lgc::rendezvous::terminal
