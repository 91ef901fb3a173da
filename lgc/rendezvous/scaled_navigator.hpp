#pragma once
// The rendezvous navigation with its covariance held as the scaled square root W_s in the policy
// A's arithmetic (scaled_filter.hpp): ScaledNavigator<FlightArith> keeps W in the LGC's fixed
// point, ScaledNavigator<RefArith> the same scaled algebra in double. The state estimate, the
// reference trajectory, Phi and the b-vectors stay in double here (the reference instance's
// measurement.hpp and transition.hpp): this measures the fixed-point error of the covariance and
// gain arithmetic, the part the flown LGC kept as W for precision's sake. A fixed-point state,
// Phi and geometry are not built yet (docs/lgc-rendezvous.md).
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
  double meas(Meas t) const {
    switch (t) {
      case Meas::Range: return 16384.0;
      case Meas::RangeRate: return 64.0;
      case Meas::Beta:
      case Meas::Theta: return 1.0 / 32;
      case Meas::BetaRate:
      case Meas::ThetaRate: return 1.0 / 512;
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

  MarkResult<Ref> mark(Meas type, double q, double alpha2, const CsmState<Ref>& cm, const MeasFrame<Ref>& frame,
                       int bias_slot) {
    const MeasGeometry<Ref> g = geometry<Ref>(type, s_, cm, frame, bias_slot);
    const double sq = sc_.meas(type);
    WsVec<A> bs;
    for (int a = 0; a < 9; ++a) bs(a, 0) = A::template q<0>(g.b(a, 0) * sc_.state(a) / sq);
    MarkResult<Ref> m;
    m.residual = q - g.q_hat - detail::bias_part<Ref>(g.b, s_);
    const auto sm = incorporate_w_scaled<A>(w_, bs, A::template q<0>(alpha2 / (sq * sq)),
                                            A::template q<0>(m.residual / sq));
    m.s = A::value(sm.s) * sq * sq;
    for (int a = 0; a < 9; ++a) m.w(a, 0) = A::value(sm.w(a, 0)) * sc_.state(a) / sq;
    for (int c = 0; c < 3; ++c) {
      s_.r_lem_m[c] += A::value(sm.dx(kPos + c, 0)) * sc_.state(kPos + c);
      s_.v_lem_mps[c] += A::value(sm.dx(kVel + c, 0)) * sc_.state(kVel + c);
      s_.bias[c] += A::value(sm.dx(kBias + c, 0)) * sc_.state(kBias + c);
    }
    return m;
  }

 private:
  double mu_;
  ScaledNavScales sc_;
  NavState<Ref> s_;
  WsMat<A> w_{};
};

}  // namespace lgc::rendezvous
