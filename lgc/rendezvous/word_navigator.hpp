#pragma once
// P20's rendezvous navigator on the LGC's words (R-446 7.2.2-7.2.3, Figs. 7.7-7.11), written
// once over the arithmetic policy: the estimate (LEM position B24 m, velocity B7 m/cs, the three
// bias estimates), the covariance square root W (E = D W_s W_s^T D) and the operations of the
// Fig. 7.7 loop. ScaledNavigator (scaled_navigator.hpp) kept only W on the words; here the state,
// its extrapolation and W's (word_extrapolation.hpp), the mark geometry and b-vectors
// (word_geometry.hpp) and the update (scaled_filter.hpp) are all the policy's. FlightArith is
// P20's flight instance; RefArith the double twin the bench compares it with.
//
// Scaling (docs/lgc-rendezvous.md, "P20's navigation on the words"): W_s's rows are held in
// state groups whose scales are powers of two kept as exponents (Scales: position 2^13 m,
// velocity 2^-2 m/cs, range-rate bias 2^-2 m/cs, angle biases 2^-6 rev to start). Each mark's
// measurement scale 2^eq is chosen from its own b-vector (NORM): its largest scaled component
// lies in [1/4, 1/2), whatever the range (the 42 km limit of the fixed angle scale is gone, and
// a 150 m angle mark keeps its bits). Block scaling (the terminal phase) moves the groups'
// exponents too, so that W_s's largest element in a group stays in [1/16, 1/4) as the
// standard deviations shrink.
#include <cstdint>

#include "lgc/rendezvous/scaled_filter.hpp"
#include "lgc/rendezvous/word_extrapolation.hpp"
#include "lgc/rendezvous/word_geometry.hpp"
#include "lgc/rendezvous/word_ops.hpp"

namespace lgc::rendezvous::word {

// The state groups' exponents: a group's W_s rows times 2^exp are W in m, m/cs, rev.
struct Scales {
  int pos = 13, vel = -2;
  int bias[3] = {-2, -6, -6};
  int state(int a) const { return a < 3 ? pos : (a < 6 ? vel : bias[a - 6]); }
};

// The mark noise, loaded words (R-446 Fig. 7.27's alpha^2): range rate and range a fraction of
// the measurement RSS a floor; the angles a constant.
template <class A>
struct Noise {
  typename A::template Q<0> range_rate_frac{};
  typename A::template Q<0, dim::MPerCs> range_rate_floor{};
  typename A::template Q<0, dim::Rev> angle_sd{};
  typename A::template Q<0> range_frac{};
  typename A::template Q<14, dim::M> range_floor{};
};

// W_0 from (E_LEM)_0 given on three orthogonal local axes with a 2x2 position-velocity block per
// axis (R-446 Fig. 7.27): per axis k the block's Cholesky factor [a 0; b c] (a = sqrt(pp),
// b = pv / a, c = sqrt(vv - b^2)), scaled to the groups, loaded; W's columns 2k and 2k+1 are
// (a x_k, b x_k) and (0, c x_k), the bias columns sd / 2^exp. Then W W^T is (E_LEM)_0 exactly
// (no Cholesky on board).
template <class A>
struct InitialW {
  typename A::template Q<0> a[3]{}, b[3]{}, c[3]{}, bias[3]{};
};

// A change of a group's rows by a factor f = 2^k frac' (7.2.4.2's inflation): frac in (1/4, 1/2]
// is multiplied in and the row shifted left once, 2^k goes into the exponent.
template <class A>
struct Factor {
  int k = 0;
  typename A::template Q<0> frac{};
};

// One mark's measurement, in its unit: range B24 m, range rate B7 m/cs, angles B0 rev.
template <class A>
struct Measured {
  Meas type = Meas::RangeRate;
  Range<A> range{};
  typename A::template Q<7, dim::MPerCs> rdot{};
  Ang<A> angle{};
};

template <class A>
struct MarkOut {
  typename A::template Q<0> residual{};  // (Q - q-hat - b6 . BIAS) / 2^eq
  typename A::template Q<0> s{};         // b^T E' b + alpha^2, scaled
  WsVec<A> b{};                          // the scaled b-vector
  GainVec<A> w{};                        // the scaled weighting vector (B4)
  int eq = 0;                            // the measurement scale's exponent
};

template <class A>
class WordNavigator {
 public:
  using Bias = typename A::template Q<7, dim::MPerCs>;

  WordNavigator(Mu<A> mu, const Pos<A>& r, const Vel<A>& v, const InitialW<A>& w0) : mu_(mu), r_(r), v_(v) {
    using fx::rescale;
    // Local axes of the state (docs/lgc-rendezvous.md, "Readings" 3): X downrange, Y up, Z along
    // the angular momentum.
    const Unit<A> y = fx::unit(r);
    const Unit<A> x = fx::unit(rescale<8>(v) - rescale<8>(y * rescale<8>(fx::dot(v, y))));
    const Unit<A> z = rescale<1>(fx::cross(y, x));
    const Unit<A> ax[3] = {x, y, z};
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) {
        w_(kPos + c, 2 * k) = rescale<0>(ax[k][c] * w0.a[k]);
        w_(kVel + c, 2 * k) = rescale<0>(ax[k][c] * w0.b[k]);
        w_(kVel + c, 2 * k + 1) = rescale<0>(ax[k][c] * w0.c[k]);
      }
    for (int i = 0; i < 3; ++i) w_(kBias + i, kBias + i) = w0.bias[i];
  }

  const Pos<A>& r() const { return r_; }
  const Vel<A>& v() const { return v_; }
  Bias bias_rdot() const { return b_rdot_; }
  Ang<A> bias_angle(int i) const { return b_ang_[i]; }
  const WsMat<A>& root_scaled() const { return w_; }
  const Scales& scales() const { return sc_; }
  bool biases_frozen() const { return frozen_; }
  bool block_scaling() const { return block_scaling_; }

  // The estimate replaced (P20: SERVICER's state at the mark), W kept.
  void set_state(const Pos<A>& r, const Vel<A>& v) {
    r_ = r;
    v_ = v;
  }

  // The bias estimates replaced (the bench's twin takes the flight's at each mark cycle).
  void set_biases(Bias rdot, Ang<A> beta, Ang<A> theta) {
    b_rdot_ = rdot;
    b_ang_[0] = beta;
    b_ang_[1] = theta;
  }

  // The estimate and W to dt_cs later (word_extrapolation.hpp).
  void extrapolate(std::int32_t dt_cs) { word::extrapolate<A>(r_, v_, w_, dt_cs, mu_, sc_.pos, sc_.vel); }

  // One mark (R-446 Fig. 7.7), the CSM's state and the axes at the mark given; simultaneous marks
  // called in turn are processed one at a time (7.2.2).
  MarkOut<A> mark(const Measured<A>& q, const Noise<A>& n, const Pos<A>& r_cm, const Vel<A>& v_cm, const Frame<A>& f) {
    using fx::rescale;
    const Geometry<A> g = geometry<A>(q.type, r_, v_, r_cm, v_cm, f);
    const int slot = q.type == Meas::RangeRate ? 0 : q.type == Meas::Beta ? 1 : q.type == Meas::Theta ? 2 : -1;
    const bool bias_in = slot >= 0 && !frozen_;  // frozen (7.2.4.2): b's bias part dropped
    // NORM: the measurement scale from the largest block (each block's mantissa is in [1/2, 1)).
    int top = g.pos.exp + sc_.pos;
    if (g.has_vel && g.vel.exp + sc_.vel > top) top = g.vel.exp + sc_.vel;
    if (bias_in && 1 + sc_.bias[slot] > top) top = 1 + sc_.bias[slot];
    MarkOut<A> m;
    m.eq = top + 1;
    for (int c = 0; c < 3; ++c) {
      m.b(kPos + c, 0) = shifted<0>(g.pos.m[c], g.pos.exp + sc_.pos - m.eq);
      if (g.has_vel) m.b(kVel + c, 0) = shifted<0>(g.vel.m[c], g.vel.exp + sc_.vel - m.eq);
    }
    if (bias_in) m.b(kBias + slot, 0) = shifted<0>(A::template q<1>(0.5), 1 + sc_.bias[slot] - m.eq);
    // The residual Q - q-hat - BIAS-hat (the bias estimate subtracted frozen or not) and alpha^2.
    typename A::template Q<0> a1{}, a2{};
    switch (q.type) {
      case Meas::Range:
        m.residual = shifted<0>(q.range - g.range, -m.eq);
        a1 = shifted<0>(n.range_frac * q.range, -m.eq);
        a2 = shifted<0>(n.range_floor, -m.eq);
        break;
      case Meas::RangeRate:
        m.residual = shifted<0>(q.rdot - g.rdot_hat - b_rdot_, -m.eq);
        a1 = shifted<0>(n.range_rate_frac * q.rdot, -m.eq);
        a2 = shifted<0>(n.range_rate_floor, -m.eq);
        break;
      case Meas::Beta:
        m.residual = shifted<0>(q.angle - g.beta_hat - b_ang_[0], -m.eq);
        a1 = shifted<0>(n.angle_sd, -m.eq);
        break;
      case Meas::Theta:
        m.residual = shifted<0>(q.angle - g.theta_hat - b_ang_[1], -m.eq);
        a1 = shifted<0>(n.angle_sd, -m.eq);
        break;
      default:
        return m;
    }
    const auto alpha2 = a1 * a1 + a2 * a2;
    const ScaledMark<A> sm = incorporate_w_scaled<A>(w_, m.b, alpha2, m.residual);
    m.s = sm.s;
    m.w = sm.w;
    for (int c = 0; c < 3; ++c) {
      r_[c] = r_[c] + shifted<24, dim::M>(sm.dx(kPos + c, 0), sc_.pos);
      v_[c] = v_[c] + shifted<7, dim::MPerCs>(sm.dx(kVel + c, 0), sc_.vel);
    }
    if (!frozen_) {
      b_rdot_ = b_rdot_ + shifted<7, dim::MPerCs>(sm.dx(kBias, 0), sc_.bias[0]);
      for (int i = 0; i < 2; ++i) b_ang_[i] = b_ang_[i] + shifted<0, dim::Rev>(sm.dx(kBias + 1 + i, 0), sc_.bias[1 + i]);
    }
    if (block_scaling_) normalize();
    return m;
  }

  // sqrt(trace E_rr), sqrt(trace E_vv) (SIGPOS, SIGVEL).
  Range<A> sigma_pos() const { return shifted<24, dim::M>(group_norm(kPos), sc_.pos); }
  typename A::template Q<7, dim::MPerCs> sigma_vel() const { return shifted<7, dim::MPerCs>(group_norm(kVel), sc_.vel); }

  // ---- the terminal phase (R-446 7.2.4.2) ----------------------------------------------------
  // The bias estimates fixed: W's bias rows cleared (E_bb and E_xb zero, E_xx unchanged).
  void freeze_biases() {
    for (int a = kBias; a < 9; ++a)
      for (int c = 0; c < 9; ++c) w_(a, c) = A::template q<0>(0.0);
    frozen_ = true;
  }
  // E_LEM inflated: W's position rows times the position factor, velocity rows times the
  // velocity factor (E's cross terms by their product).
  void inflate(const Factor<A>& pos, const Factor<A>& vel) {
    scale_rows(kPos, pos, sc_.pos);
    scale_rows(kVel, vel, sc_.vel);
    normalize();
  }
  void set_block_scaling(bool on) {
    block_scaling_ = on;
    if (on) normalize();
  }

 private:
  typename A::template Q<1> group_norm(int first) const {
    using fx::rescale;
    typename A::template Q<2> s{};
    for (int a = first; a < first + 3; ++a)
      for (int c = 0; c < 9; ++c) s = s + rescale<2>(w_(a, c) * w_(a, c));
    return fx::sqrt(s);
  }

  void scale_rows(int first, const Factor<A>& f, int& exp) {
    using fx::rescale;
    for (int a = first; a < first + 3; ++a)
      for (int c = 0; c < 9; ++c) w_(a, c) = shifted<0>(rescale<0>(w_(a, c) * f.frac), 1);
    exp += f.k;
  }

  // Each group's largest W_s element into [1/16, 1/4) by shifting its rows and its exponent.
  void normalize() {
    auto group = [&](int first, int rows, int& exp) {
      int top = -127;
      for (int a = first; a < first + rows; ++a)
        for (int c = 0; c < 9; ++c) {
          const int l = order(w_(a, c));
          if (l > top) top = l;
        }
      if (top == -127) return;
      int d = 0;  // rows times 2^d
      if (top > -2) d = -2 - top;
      if (top < -3) d = -3 - top;
      if (d == 0) return;
      for (int a = first; a < first + rows; ++a)
        for (int c = 0; c < 9; ++c) w_(a, c) = shifted<0>(w_(a, c), d);
      exp -= d;
    };
    group(kPos, 3, sc_.pos);
    group(kVel, 3, sc_.vel);
    for (int i = 0; i < 3; ++i) group(kBias + i, 1, sc_.bias[i]);
  }

  Mu<A> mu_;
  Pos<A> r_;
  Vel<A> v_;
  Bias b_rdot_{};
  Ang<A> b_ang_[2]{};
  Scales sc_;
  WsMat<A> w_{};
  bool frozen_ = false, block_scaling_ = false;
};

}  // namespace lgc::rendezvous::word
