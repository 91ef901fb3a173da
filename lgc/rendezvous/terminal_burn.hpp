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
//                                    d the double integral of a_T(t) = a_T / (1 - t/tau), Eq. B.10)
// with the gravity of the thrusting path (at a third of it for r_BO, at the middle for V_g). c1 and T_go are not recomputed in the last
// seconds (6.2.2); T_go counts down and the cutoff is scheduled at t + T_go when it falls inside
// the coming cycle.
//
// a_T comes from the engine's known thrust and exhaust velocity and the mass estimate, which the
// sensed velocity change decrements by the rocket equation ("provided thrust characteristics of
// the engine to be used is known", 7.6.1). Double precision, SI units.
#include <algorithm>
#include <cmath>

#include "lgc/rendezvous/terminal_aimpoint.hpp"
#include "lgc/rendezvous/terminal_config.hpp"
#include "lgc/rendezvous/terminal_engine.hpp"

namespace lgc::rendezvous::terminal {

namespace fx = lgc::fixed;

inline V3 gravity_mps2(const V3& r_m, double mu) {
  const double r = fx::abval(r_m);
  return r_m * (-mu / (r * r * r));
}

// R_CM(T'_A) and T'_A: where and when the thrust period's trajectory must meet the CM.
struct BurnTarget {
  V3 r_aim_m{};
  double t_arrive_s = 0.0;
};

struct BurnStep {
  V3 u_thrust{};            // commanded thrust direction, MCI
  double t_go_s = 0.0;      // time to go to cutoff
  bool frozen = false;      // steering held (last seconds)
  bool cutoff = false;      // cutoff falls inside the coming cycle, at t_cutoff_s
  double t_cutoff_s = 0.0;
  V3 v_d_mps{};             // the burnout velocity being steered to
  double mass_kg = 0.0;     // the mass estimate now
  lo::Status lambert = lo::Status::ok;  // last Lambert's status (the previous V_D is kept on failure)
};

class TerminalBurn {
 public:
  TerminalBurn(const BurnConfig& cfg, double mu_m3ps2)
      : cfg_(cfg), mu_(mu_m3ps2), delta_v_(cfg.steering == Steering::delta_v) {}

  // Ignition. dv_impulsive_mps: the correction of Fig. 7.15 (Delta-V-hat), which gives the first
  // steering direction and T_go; v_d_mps: V_C, the first burnout-velocity guess.
  void start(const BurnTarget& target, const ThrusterSpec& thruster, double mass_kg, double t_s,
             const V3& dv_impulsive_mps, const V3& v_c_mps) {
    target_ = target;
    th_ = thruster;
    mass_kg_ = mass_kg;
    cycles_ = 0;
    frozen_ = false;
    cutoff_scheduled_ = false;
    t_last_ = t_s;
    u_ = fx::unit(dv_impulsive_mps);
    const double tau = mass_kg_ * th_.v_e_mps / th_.thrust_n;
    t_go_ = tau * (1.0 - std::exp(-fx::abval(dv_impulsive_mps) / th_.v_e_mps));
    v_d_ = v_c_mps;
    t_bo_ = t_s;  // V_C is the impulsive velocity, due now
    dv_cmd_ = dv_impulsive_mps;
    dv_sum_ = V3{};
  }

  // One guidance cycle at t with the state estimate (r, v) and the velocity sensed over the
  // last cycle (zero at ignition).
  BurnStep step(double t_s, const V3& r_m, const V3& v_mps, const V3& dv_sensed_mps) {
    BurnStep out;
    mass_kg_ *= std::exp(-fx::abval(dv_sensed_mps) / th_.v_e_mps);  // rocket equation
    const double a_t = th_.thrust_n / mass_kg_;
    const double tau = th_.v_e_mps / a_t;
    const double elapsed = t_s - t_last_;
    t_last_ = t_s;
    dv_sum_ = dv_sum_ + dv_sensed_mps;
    if (frozen_) {
      t_go_ -= elapsed;  // 6.2.2: hold the steering, count down
    } else if (delta_v_) {
      // 7.2.4.2: the commanded correction less what the IMU has measured.
      const V3 v_g = dv_cmd_ - dv_sum_;
      t_go_ = tau * (1.0 - std::exp(-fx::abval(v_g) / th_.v_e_mps));
      u_ = fx::unit(v_g);
      if (t_go_ < cfg_.freeze_s) frozen_ = true;
    } else {
      if (cycles_ < cfg_.lambert_cycles) {
        // 6.2.5-6.2.6: Lambert from the predicted burnout point to the aim point in
        // T_ff = T'_A - t_BO gives the burnout velocity V_D at t_BO = t + T_go, T_go the last
        // cycle's less the time since (a stale T_go would put r_BO where the thrust has not taken
        // the LEM: a_T dt^2 / 2, 15 m for the ascent engine over a 2 s cycle).
        const double t = std::max(t_go_ - elapsed, 0.0);
        // Eq. 6.69's form with the thrust's double integral for a rising a_T (Eq. B.10),
        // v_e [(tau - T) ln(1 - T/tau) + T], and gravity at a third of the way (exact for a
        // linearly turning g): over a 30-60 s RCS burn g turns by 1-2 deg, which is 10-20 m here.
        const double d_thrust = t > 0.0 ? th_.v_e_mps * ((tau - t) * std::log(1.0 - t / tau) + t) : 0.0;
        const V3 r_third = r_m + v_mps * (t / 3.0) + (gravity_mps2(r_m, mu_) + u_ * a_t) * (t * t / 18.0);
        const V3 r_bo = r_m + v_mps * t + gravity_mps2(r_third, mu_) * (0.5 * t * t) + u_ * d_thrust;
        const double t_ff = target_.t_arrive_s - (t_s + t);
        using R = fx::RefArith;
        const auto l = intercept_velocity<R>(r_bo, target_.r_aim_m, lo::time_s<R>(t_ff),
                                             lo::mu_m3ps2<R>(mu_));
        out.lambert = l.status;
        if (l.status == lo::Status::ok) {
          v_d_ = l.v1 * 100.0;  // m/cs -> m/s
          t_bo_ = t_s + t;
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
      const double t_left = t_bo_ - t_s;
      const V3 r_mid = r_m + v_mps * (0.5 * t_left) + (gravity_mps2(r_m, mu_) + u_ * a_t) * (0.125 * t_left * t_left);
      const V3 g = gravity_mps2(r_mid, mu_);
      const V3 v_g = v_d_ - v_mps - g * t_left;
      t_go_ = tau * (1.0 - std::exp(-fx::abval(v_g) / th_.v_e_mps));  // Eq. 6.40's form
      u_ = fx::unit(v_g);  // c1 - g = V_g / T_go (Eqs. 6.63, 6.68)
      if (t_go_ < cfg_.freeze_s) frozen_ = true;
    }
    ++cycles_;
    out.u_thrust = u_;
    out.t_go_s = t_go_;
    out.frozen = frozen_;
    out.v_d_mps = v_d_;
    out.mass_kg = mass_kg_;
    if (!cutoff_scheduled_ && t_go_ <= cfg_.cycle_s) {
      cutoff_scheduled_ = true;
      out.cutoff = true;
      out.t_cutoff_s = t_s + std::max(t_go_, 0.0);
    }
    return out;
  }

  double mass_kg() const { return mass_kg_; }
  const ThrusterSpec& thruster() const { return th_; }
  const BurnTarget& target() const { return target_; }
  double thrust_accel_mps2() const { return th_.thrust_n / mass_kg_; }

 private:
  BurnConfig cfg_;
  double mu_;
  bool delta_v_;
  BurnTarget target_{};
  ThrusterSpec th_{};
  double mass_kg_ = 1.0;
  int cycles_ = 0;
  bool frozen_ = false, cutoff_scheduled_ = false;
  double t_last_ = 0.0, t_go_ = 0.0, t_bo_ = 0.0;
  V3 u_{}, v_d_{}, dv_cmd_{}, dv_sum_{};
};

}  // namespace lgc::rendezvous::terminal
