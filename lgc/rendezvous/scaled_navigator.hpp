#pragma once
// The rendezvous navigation with its covariance held as the scaled square root W_s in the policy
// A's arithmetic (scaled_filter.hpp): ScaledNavigator<FlightArith> keeps W in the LGC's fixed
// point, ScaledNavigator<RefArith> the same scaled algebra in double. The state estimate, the
// reference trajectory, Phi and the b-vectors stay in double here (the reference instance's
// measurement.hpp and transition.hpp): this measures the fixed-point error of the covariance and
// gain arithmetic, the part the flown LGC kept as W for precision's sake. A fixed-point state,
// Phi and geometry are not built yet (docs/lgc-rendezvous.md).
#include <algorithm>
#include <cmath>

#include "lgc/rendezvous/filter.hpp"
#include "lgc/rendezvous/scaled_filter.hpp"

namespace lgc::rendezvous {

// Power-of-two scales (docs/lgc-rendezvous.md, "Scaled W"). State: 2^13 m, 2^5 m/s, bias slots
// 2^5 m/s (range rate) and 2^-6 rev (angles, 98 mr). Measurements: 2^6 m/s, 2^-5 rev, 2^14 m.
// What bounds them: |b_s| < 1 needs S_pos |dq/dr| < S_q (range rate: |V_perp| / R * 2^13 < 2^6,
// i.e. V_perp / R < 7.8e-3 /s; angles: 2^13 / (2 pi R) < 2^-5, i.e. R > 42 km) and
// S_bias <= S_q; |W_s| < 1 needs every standard deviation below its state scale. The angle
// scales therefore hold down to about 42 km range; closer (terminal phase) they need a shift.
// The rate measurements' scales are placeholders, not checked against a trajectory.
struct ScaledNavScales {
  double pos_m = 8192.0;
  double vel_mps = 32.0;
  double bias[3] = {32.0, 1.0 / 64, 1.0 / 64};
  double range_m = 16384.0;
  double range_rate_mps = 64.0;
  double angle_rev = 1.0 / 32;
  double angle_rate_revps = 1.0 / 512;
  double meas(Meas t) const {
    switch (t) {
      case Meas::Range: return range_m;
      case Meas::RangeRate: return range_rate_mps;
      case Meas::Beta:
      case Meas::Theta: return angle_rev;
      case Meas::BetaRate:
      case Meas::ThetaRate: return angle_rate_revps;
    }
    return 1.0;
  }
  double state(int i) const { return i < 3 ? pos_m : (i < 6 ? vel_mps : bias[i - 6]); }
};

template <class A>
class ScaledNavigator {
  using Ref = fx::RefArith;

 public:
  ScaledNavigator(double mu, const NavState<Ref>& s0, const M9<Ref>& e0, const ScaledNavScales& sc = {})
      : mu_(mu), sc_(sc), s_(s0) {
    const M9<Ref> l = cholesky<Ref, 9>(e0);
    for (int a = 0; a < 9; ++a)
      for (int c = 0; c < 9; ++c) w_(a, c) = A::template q<0>(l(a, c) / sc_.state(a));
  }

  const NavState<Ref>& state() const { return s_; }
  const WsMat<A>& root_scaled() const { return w_; }
  const ScaledNavScales& scales() const { return sc_; }
  bool biases_frozen() const { return frozen_; }
  // Replaces the estimate (the reference trajectory) and keeps W: for a program whose LEM state
  // is navigated elsewhere between marks (P20 on SERVICER's state vector).
  void set_state(const NavState<Ref>& s) { s_ = s; }

  // E = D W_s W_s^T D, in double.
  M9<Ref> covariance() const {
    M9<Ref> e;
    for (int a = 0; a < 9; ++a)
      for (int c = 0; c < 9; ++c) {
        double sum = 0;
        for (int k = 0; k < 9; ++k) sum += A::value(w_(a, k)) * A::value(w_(c, k));
        e(a, c) = sum * sc_.state(a) * sc_.state(c);
      }
    return e;
  }

  void extrapolate(double dt_s) {
    const auto p = propagate<Ref>(s_.r_lem_m, s_.v_lem_mps, dt_s, mu_);
    s_.r_lem_m = p.r_m;
    s_.v_lem_mps = p.v_mps;
    const M9<Ref> pm = p_matrix<Ref>(p.phi);
    PsMat<A> ps;
    for (int a = 0; a < 9; ++a)
      for (int c = 0; c < 9; ++c) ps(a, c) = A::template q<1>(pm(a, c) * sc_.state(c) / sc_.state(a));
    extrapolate_w_scaled<A>(w_, ps);
  }

  // ---- the terminal phase (R-446 7.2.4.2) ----------------------------------------------------
  // The bias estimates are fixed: the bias rows of W are cleared, which makes E_bb and E_xb zero
  // and leaves E_xx = W_x W_x^T as it was, so later marks move neither the biases nor their part
  // of E (the W-form equivalent of Navigator::freeze_biases, exact in fixed point).
  void freeze_biases() {
    for (int a = kBias; a < 9; ++a)
      for (int c = 0; c < 9; ++c) w_(a, c) = A::template q<0>(0.0);
    frozen_ = true;
  }

  // E_LEM inflated, position x pos_factor^2, velocity x vel_factor^2, cross terms x their product:
  // W's position and velocity rows times the factors. Each factor is split into a power of two
  // (the group's scale, exact) and a fraction in (1/2, 1] multiplied in, so no element overflows.
  void inflate(double pos_factor, double vel_factor) {
    scale_rows(kPos, pos_factor);
    scale_rows(kVel, vel_factor);
    normalize_scales();
  }

  // Block scaling for the terminal phase, where the standard deviations shrink by two orders of
  // magnitude between 5 nm and 500 ft while the angle marks' b-vectors grow as 1/R: each state
  // group's scale is moved by powers of two so that its largest W_s element lies in [1/16, 1/4),
  // and every mark's measurement scale is chosen from its own b-vector (the interpreter's NORM
  // before a division), so that |b_s| lies in [1/4, 1/2). Both are exact shifts of scale.
  // Without it (the midcourse phase) the fixed scales of ScaledNavScales hold, which fail below
  // about 42 km for the angles and let the noise variance of a short-range mark underflow.
  void set_block_scaling(bool on) {
    block_scaling_ = on;
    if (on) normalize_scales();
  }
  bool block_scaling() const { return block_scaling_; }

  MarkResult<Ref> mark(Meas type, double q, double alpha2, const CsmState<Ref>& cm, const MeasFrame<Ref>& frame,
                       int bias_slot) {
    MeasGeometry<Ref> g = geometry<Ref>(type, s_, cm, frame, bias_slot);
    // Frozen biases (7.2.4.2): the residual keeps the fixed bias estimate; b's bias part is
    // dropped from the update.
    const double fixed_bias = detail::bias_part<Ref>(g.b, s_);
    if (frozen_)
      for (int c = 0; c < 3; ++c) g.b(kBias + c, 0) = 0.0;
    double sq = sc_.meas(type);
    if (block_scaling_) {
      double bmax = 0;
      for (int a = 0; a < 9; ++a) bmax = std::max(bmax, std::fabs(g.b(a, 0) * sc_.state(a)));
      int e2 = 0;
      std::frexp(bmax, &e2);  // bmax = f 2^e2, f in [1/2, 1)
      if (bmax > 0) sq = std::ldexp(1.0, e2 + 1);
    }
    WsVec<A> bs;
    for (int a = 0; a < 9; ++a) bs(a, 0) = A::template q<0>(g.b(a, 0) * sc_.state(a) / sq);
    MarkResult<Ref> m;
    m.residual = q - g.q_hat - fixed_bias;
    const auto sm = incorporate_w_scaled<A>(w_, bs, A::template q<0>(alpha2 / (sq * sq)),
                                            A::template q<0>(m.residual / sq));
    m.s = A::value(sm.s) * sq * sq;
    for (int a = 0; a < 9; ++a) m.w(a, 0) = A::value(sm.w(a, 0)) * sc_.state(a) / sq;
    for (int c = 0; c < 3; ++c) {
      s_.r_lem_m[c] += A::value(sm.dx(kPos + c, 0)) * sc_.state(kPos + c);
      s_.v_lem_mps[c] += A::value(sm.dx(kVel + c, 0)) * sc_.state(kVel + c);
      s_.bias[c] += A::value(sm.dx(kBias + c, 0)) * sc_.state(kBias + c);
    }
    if (block_scaling_) normalize_scales();
    return m;
  }

 private:
  static double& group_scale(ScaledNavScales& sc, int first, int i) {
    return first == kPos ? sc.pos_m : first == kVel ? sc.vel_mps : sc.bias[i];
  }

  // Rows [first, first+3) times `factor` >= 1: the scale takes the power of two 2^k >= factor,
  // the rows the fraction factor / 2^k.
  void scale_rows(int first, double factor) {
    int k = 0;
    while (std::ldexp(1.0, k) < factor) ++k;
    const auto frac = A::template q<0>(factor / std::ldexp(1.0, k) * 0.5);  // in (1/4, 1/2]
    for (int a = first; a < first + 3; ++a)
      for (int c = 0; c < 9; ++c) w_(a, c) = detail::shift_left(fx::rescale<0>(w_(a, c) * frac), 1);
    group_scale(sc_, first, 0) *= std::ldexp(1.0, k);
  }

  // The largest element of each group's rows into [1/16, 1/4) by shifting the rows and the
  // group's scale together (position, velocity; each bias slot has its own scale).
  void normalize_scales() {
    const auto half = A::template q<0>(0.5);
    auto group = [&](int first, int n, double& scale) {
      double m = 0;
      for (int a = first; a < first + n; ++a)
        for (int c = 0; c < 9; ++c) m = std::max(m, std::fabs(A::value(w_(a, c))));
      if (!(m > 0)) return;
      while (m >= 0.25) {
        for (int a = first; a < first + n; ++a)
          for (int c = 0; c < 9; ++c) w_(a, c) = fx::rescale<0>(w_(a, c) * half);
        scale *= 2.0;
        m *= 0.5;
      }
      while (m < 1.0 / 16) {
        for (int a = first; a < first + n; ++a)
          for (int c = 0; c < 9; ++c) w_(a, c) = detail::shift_left(w_(a, c), 1);
        scale *= 0.5;
        m *= 2.0;
      }
    };
    group(kPos, 3, sc_.pos_m);
    group(kVel, 3, sc_.vel_mps);
    for (int i = 0; i < 3; ++i) group(kBias + i, 1, sc_.bias[i]);
  }

  double mu_;
  ScaledNavScales sc_;
  NavState<Ref> s_;
  WsMat<A> w_{};
  bool frozen_ = false, block_scaling_ = false;
};

}  // namespace lgc::rendezvous
