#pragma once
// The rendezvous navigation of R-446 7.2.2-7.2.3 as one object: the 9-state estimate, its
// covariance (E form or the flown W form), the X matrix for the SVC logic, and the operations of
// the Fig. 7.7/7.10 loop: extrapolate to the next mark time, process the marks of that time one at
// a time, apply a measured velocity correction, freeze the biases and inflate E for the terminal
// phase (7.2.4.2).
#include "lgc/rendezvous/filter.hpp"
#include "lgc/rendezvous/svc.hpp"

namespace lgc::rendezvous {

enum class CovForm { E, W };

template <class A>
class Navigator {
 public:
  struct Config {
    Scalar<A> mu_m3ps2{};
    CovForm form = CovForm::W;
    double max_step_s = 10.0;  // RK4 step bound for the reference and Phi
  };

  // (E_LEM)_0 (6x6) and (E_BIAS)_0 (3x3) combine with zero cross terms into the 9x9 (E_LEM)_0
  // (7.2.2, footnote to A.2); X_0 = (E_LEM)_0 (7.2.3).
  Navigator(const Config& cfg, const NavState<A>& s0, const M6<A>& e_lem0, const M3<A>& e_bias0)
      : cfg_(cfg), s_(s0), x_(e_lem0) {
    M9<A> e;
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b) e(a, b) = e_lem0(a, b);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) e(6 + a, 6 + b) = e_bias0(a, b);
    set_covariance(e);
  }

  const NavState<A>& state() const { return s_; }
  const M6<A>& x() const { return x_; }
  bool biases_frozen() const { return frozen_; }
  const M9<A>& root() const { return root_; }  // W form only
  M9<A> covariance() const { return cfg_.form == CovForm::E ? e_ : fx::e_from_w(root_); }
  M6<A> e_lem() const { return upper6<A>(covariance()); }
  // Replaces the estimate and keeps E (or W) and X: for P20 in the LGC, whose LEM state is
  // SERVICER's and whose marks a fixed-point navigator incorporates; this instance runs beside it
  // for the midcourse decision's E_LEM and X (docs/lgc-rendezvous.md, "P20 in the LGC").
  void set_state(const NavState<A>& s) { s_ = s; }

  // Reference trajectory, Phi, E' and X' to the next mark time (Figs. 7.7, 7.9, 7.11).
  M6<A> extrapolate(Scalar<A> dt_s) {
    const auto p = propagate<A>(s_.r_lem_m, s_.v_lem_mps, dt_s, cfg_.mu_m3ps2, cfg_.max_step_s);
    s_.r_lem_m = p.r_m;
    s_.v_lem_mps = p.v_mps;
    const M9<A> pm = p_matrix<A>(p.phi);
    if (cfg_.form == CovForm::E)
      e_ = extrapolate_e<A>(e_, pm);
    else
      root_ = extrapolate_w<A>(root_, pm);
    x_ = extrapolate_x<A>(x_, p.phi);
    return p.phi;
  }

  // One mark Q of the given type (alpha2 its random-error variance); the b-vector and q-hat come
  // from the current estimate, so simultaneous marks called in turn are processed sequentially
  // (7.2.2).
  MarkResult<A> mark(Meas type, Scalar<A> q, Scalar<A> alpha2, const CsmState<A>& cm, const MeasFrame<A>& frame,
                     int bias_slot) {
    MeasGeometry<A> g = geometry<A>(type, s_, cm, frame, bias_slot);
    if (frozen_) {
      // Frozen biases (7.2.4.2): the residual keeps the fixed bias estimate, b's bias part is
      // dropped from the gain and the E update.
      const Scalar<A> fixed_bias = detail::bias_part<A>(g.b, s_);
      for (int c = 0; c < 3; ++c) g.b(kBias + c, 0) = 0.0;
      g.q_hat = g.q_hat + fixed_bias;
    }
    return cfg_.form == CovForm::E ? incorporate_e<A>(s_, e_, g, alpha2, q) : incorporate_w<A>(s_, root_, g, alpha2, q);
  }

  // A velocity correction dv as measured by the IMU updates the estimate (7.2.2, "further update
  // the new reference trajectory") and X (Fig. 7.11); E_LEM is not changed (7.2.3).
  void apply_velocity_correction(const Vec<A>& dv_mps, const M3<A>& cstar) {
    s_.v_lem_mps = s_.v_lem_mps + dv_mps;
    x_ = update_x_after_correction<A>(x_, e_lem(), cstar);
  }

  // Start of the terminal phase (7.2.4.2): the bias estimate is fixed; the bias rows and columns
  // of E are decoupled from position and velocity so that later marks leave them alone.
  void freeze_biases() {
    M9<A> e = covariance();
    for (int a = 0; a < 6; ++a)
      for (int b = 6; b < 9; ++b) e(a, b) = e(b, a) = 0.0;
    set_covariance(e);
    frozen_ = true;
  }

  // 7.2.4.2: position components of E_LEM x pos_factor^2 (100), velocity x vel_factor^2 (9),
  // cross terms x pos_factor * vel_factor (30): E -> D E D with D = diag(10 I, 3 I, I), W -> D W.
  void inflate(Scalar<A> pos_factor = 10.0, Scalar<A> vel_factor = 3.0) {
    auto scale_rows = [&](M9<A>& m, bool both_sides) {
      for (int a = 0; a < 9; ++a) {
        const Scalar<A> da = a < 3 ? pos_factor : (a < 6 ? vel_factor : Scalar<A>(1.0));
        for (int b = 0; b < 9; ++b) {
          const Scalar<A> db = b < 3 ? pos_factor : (b < 6 ? vel_factor : Scalar<A>(1.0));
          m(a, b) = m(a, b) * da * (both_sides ? db : Scalar<A>(1.0));
        }
      }
    };
    if (cfg_.form == CovForm::E)
      scale_rows(e_, true);
    else
      scale_rows(root_, false);
  }

 private:
  void set_covariance(const M9<A>& e) {
    if (cfg_.form == CovForm::E)
      e_ = e;
    else
      root_ = cholesky<A, 9>(e);
  }

  Config cfg_;
  NavState<A> s_;
  M9<A> e_{};
  M9<A> root_{};
  M6<A> x_{};
  bool frozen_ = false;
};

}  // namespace lgc::rendezvous
