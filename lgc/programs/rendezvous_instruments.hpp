#pragma once
// Bench instruments of P20's navigation (issue 6: the fixed point against double over a whole
// rendezvous). Not Luminary's: computed in double, charged no cycles, written to erasable words
// only so that the downlink carries them (docs/lgc-rendezvous.md, "Fixed point against double").
//
//  - EIGMIN: the smallest eigenvalue of the correlation matrix of the flight E = D W_s W_s^T D
//    after each mark cycle, over the states with a prior variance (the range-rate bias slot has
//    none in Fig. 7.27, so its row of W is zero and E is singular there by design). E is
//    positive definite exactly when this is > 0; a fixed-point W that lost rank (an element
//    underflowing its DP word, a row rounding into another) would drive it to 0. The correlation
//    form makes it free of the states' units (m, m/s, rev). Held as log2 (DP, B7).
//  - The double twin (lem.lgc.rendezvous.twin: true): the word navigator's RefArith instance
//    (lgc/rendezvous/word_navigator.hpp, the same template as the flight one) started from the
//    same words and W_0 as the flight navigator, extrapolated over the same intervals and given,
//    at every mark cycle, the same pre-mark state (SERVICER's RN, VN at the mark, Kepler'd in
//    flight) and the same three marks (the measured words, the frame and the CSM as the flight
//    computed them). Its W differs from the flight W only by
//    the fixed-point arithmetic accumulated since P20's start, and its post-mark estimate from
//    the flight's by that and this cycle's rounding. The same marks are what a second run with
//    `arithmetic: reference` cannot give: there the jobs' cycle cost moves the mark times (the
//    time of lock, the reading), so the RR noise and then the corrections differ.
//    TWDR, TWDV: |twin - flight| of the post-mark position and velocity; TWSIGR: the twin's
//    sqrt(trace E_rr); EIGMINT: the twin's EIGMIN; TWDW: max |W_s(flight) - W_s(twin)| over the
//    elements (scaled, in units of the B0 DP LSB u = 2^-28).
//  - TWBNDR, TWBNDV: the leading-order fixed-point difference the flight words' scales predict
//    for this cycle (scaled_filter.hpp's chain, per mark and state component, scaled, u = 2^-28
//    the B0 DP LSB): W_s z is rounded to B4 (8u) BEFORE the NORM shift by k and the division by
//    s_n, so the weighting vector carries 8u 2^k / s_n = 8u / s; the DDV quotient is truncated
//    at B4 (16u); dx_s = w_s res_s is formed at B4 (16u). So |d dx_s| <= (8u / s + 16u) |res_s|
//    + 16u per component, summed over the cycle's three marks and taken to m, m/s by the state
//    groups' scales (2^13 m, 2^-2 m/cs in the midcourse phase). A mark's difference so far reaches the next mark's residual as
//    b_s . dx_s and its update as |w_s,a| |b_s| . |dx_s|: added. The geometry on the words
//    (word_geometry.hpp) adds |w_s,a| dq_s (q-hat to 8 LSB of its word) and eps_b |dx_s,a| (b to
//    2^-21 of itself, the range rate's V_perp / R to 4 x 2^-21 m/cs of V_perp more), the
//    figures tests/lgc/test_rndz_words.cpp measures. Not counted (second order,
//    docs/lgc-rendezvous.md): the accumulated W difference's own effect on the gain (TWDW,
//    beside; W's extrapolation on the words differs from the twin's by a few LSB a minute).
//    The twin takes the flight's bias estimates with the pre-mark state at each cycle.
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <type_traits>

#include "lgc/erasable/registry.hpp"
#include "lgc/rendezvous/word_navigator.hpp"
#include "lgc/rendezvous/word_readout.hpp"

namespace lgc::programs {

class RendezvousInstruments {
  using Ref = lgc::fixed::RefArith;
  using Twin = lgc::rendezvous::word::WordNavigator<Ref>;
  using M9 = lgc::rendezvous::M9<Ref>;
  using Meas = lgc::rendezvous::Meas;

 public:
  static constexpr double kU = 1.0 / (1 << 28);   // the B0 DP LSB
  static constexpr double kU1 = 1.0 / (1 << 27);  // the B1 DP LSB

  explicit RendezvousInstruments(ErasableRegistry& reg)
      : eigmin_(&reg.allocate("EIGMIN", 2, 7, "")), eigmint_(&reg.allocate("EIGMINT", 2, 7, "")),
        twdr_(&reg.allocate("TWDR", 2, 10, "m")), twdv_(&reg.allocate("TWDV", 2, 0, "m/s")),
        twsigr_(&reg.allocate("TWSIGR", 2, 24, "m")), twdw_(&reg.allocate("TWDW", 2, 28, "")),
        twbndr_(&reg.allocate("TWBNDR", 2, 10, "m")), twbndv_(&reg.allocate("TWBNDV", 2, 0, "m/s")) {}

  // log2 of the smallest eigenvalue of E's correlation matrix over the slots with a variance.
  static double log2_min_correlation_eigenvalue(const M9& e) {
    int idx[9], n = 0;
    for (int a = 0; a < 9; ++a)
      if (e(a, a) > 0) idx[n++] = a;
    Eigen::MatrixXd c(n, n);
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b) c(a, b) = e(idx[a], idx[b]) / std::sqrt(e(idx[a], idx[a]) * e(idx[b], idx[b]));
    const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(c, Eigen::EigenvaluesOnly).eigenvalues()(0);
    return lmin > 0 ? std::log2(lmin) : -127.0;
  }

  // P20's start: the twin on the flight navigator's initial words.
  template <class FlightNav>
  void begin(bool twin, const FlightNav& flight, double mu_m3pcs2_b30, const lgc::rendezvous::word::InitialW<Ref>& w0,
             std::int32_t t_cs) {
    namespace wd = lgc::rendezvous::word;
    if (twin) {
      const auto s = wd::state_si(flight);
      twin_.emplace(mu_m3pcs2_b30, wd::Pos<Ref>{{s.r_lem_m[0], s.r_lem_m[1], s.r_lem_m[2]}},
                    wd::Vel<Ref>{{s.v_lem_mps[0] / 100, s.v_lem_mps[1] / 100, s.v_lem_mps[2] / 100}}, w0);
    }
    t_cs_ = t_cs;
  }
  bool twin_on() const { return twin_.has_value(); }

  // The flight navigator carried across a skipped mark cycle to t_cs: the twin with it.
  void carry(std::int32_t t_cs) {
    if (!twin_ || t_cs <= t_cs_) return;
    twin_->extrapolate(t_cs - t_cs_);
    t_cs_ = t_cs;
  }

  // The mark cycle, before the flight navigator's marks: the twin extrapolated to t_cs as the
  // flight navigator was, given the same pre-mark state; dW measured on the extrapolated W.
  template <class FlightNav>
  void cycle_begin(std::int32_t t_cs, const lgc::rendezvous::word::Pos<Ref>& r, const lgc::rendezvous::word::Vel<Ref>& v,
                   const FlightNav& flight) {
    if (!twin_) return;
    if (t_cs > t_cs_) twin_->extrapolate(t_cs - t_cs_);
    t_cs_ = t_cs;
    twin_->set_state(r, v);
    twin_->set_biases(value(flight.bias_rdot()), value(flight.bias_angle(0)), value(flight.bias_angle(1)));
    dw_ = std::max(0.0, w_difference(flight));
    bound_.fill(0.0);
    fed_ = true;
  }

  // One mark, the same as the flight navigator's, on the twin; the cycle's prediction grows by it.
  void mark(const lgc::rendezvous::word::Measured<Ref>& q, const lgc::rendezvous::word::Noise<Ref>& n,
            const lgc::rendezvous::word::Pos<Ref>& r_cm, const lgc::rendezvous::word::Vel<Ref>& v_cm,
            const lgc::rendezvous::word::Frame<Ref>& f) {
    if (!twin_) return;
    // The geometry's part (tests/lgc/test_rndz_words.cpp measures it): q-hat within 8 LSB of its
    // word; b within 2^-21 of itself (32 LSB of its B1 mantissas), the range rate's position part
    // within 4 x 2^-21 m/cs of V_perp = |V_CL - u (u . V_CL)| more.
    double eps_b = 32 * kU1;
    double dq = 8 * (q.type == Meas::Range ? 1.0 / 16 : q.type == Meas::RangeRate ? 1.0 / (1 << 21) : kU);
    if (q.type == Meas::RangeRate) {
      const auto vcl = v_cm - twin_->v();
      const double vr = lgc::fixed::dot(f.i, vcl);
      const double vp = lgc::fixed::abval(vcl - f.i * vr);
      if (vp > 0) eps_b += 4.0 / (1 << 21) / vp;
    }
    const auto m = twin_->mark(q, n, r_cm, v_cm, f);
    dq *= std::ldexp(1.0, -m.eq);
    // The mark's difference so far reaches this residual as b_s . dx_s, and its update as
    // |w_s,a| (b_s . dx_s).
    double seen = 0;
    for (int a = 0; a < 9; ++a) seen += std::fabs(m.b(a, 0)) * bound_[static_cast<std::size_t>(a)];
    const double s = m.s, res = std::fabs(m.residual);
    for (int a = 0; a < 9; ++a)
      bound_[static_cast<std::size_t>(a)] += (8 * kU / s + 16 * kU) * res + 16 * kU + std::fabs(m.w(a, 0)) * (seen + dq) +
                                             eps_b * std::fabs(m.w(a, 0) * m.residual);
  }

  // After the mark cycle: the flight navigator's covariance and estimate beside the twin's.
  template <class FlightNav>
  void record(Erasable& e, const FlightNav& flight) {
    namespace wd = lgc::rendezvous::word;
    const M9 cov = wd::covariance_si(flight);
    write_dp(e, *eigmin_, log2_min_correlation_eigenvalue(cov));
    if (!twin_) return;
    if (!fed_) {  // not fed this cycle (the terminal phase): no comparison
      write_dp(e, *twsigr_, 0.0);
      return;
    }
    fed_ = false;
    const M9 ct = wd::covariance_si(*twin_);
    write_dp(e, *eigmint_, log2_min_correlation_eigenvalue(ct));
    const auto st = wd::state_si(*twin_), sf = wd::state_si(flight);
    double dr2 = 0, dv2 = 0, br2 = 0, bv2 = 0;
    const auto& sc = twin_->scales();
    for (int i = 0; i < 3; ++i) {
      dr2 += std::pow(st.r_lem_m[i] - sf.r_lem_m[i], 2);
      dv2 += std::pow(st.v_lem_mps[i] - sf.v_lem_mps[i], 2);
      br2 += std::pow(bound_[i] * std::ldexp(1.0, sc.pos), 2);
      bv2 += std::pow(bound_[3 + i] * std::ldexp(1.0, sc.vel) * 100.0, 2);
    }
    write_dp(e, *twdr_, std::sqrt(dr2));
    write_dp(e, *twdv_, std::sqrt(dv2));
    write_dp(e, *twsigr_, std::sqrt(ct(0, 0) + ct(1, 1) + ct(2, 2)));
    write_dp(e, *twdw_, std::max(dw_, w_difference(flight)) / kU);
    write_dp(e, *twbndr_, std::sqrt(br2));
    write_dp(e, *twbndv_, std::sqrt(bv2));
  }

 private:
  template <class T>
  static double value(const T& x) {
    if constexpr (std::is_arithmetic_v<T>) {
      return x;
    } else {
      return x.to_double();
    }
  }

  // max |W_s(flight) - W_s(twin)| in W's SI units over the scaled LSB of the twin's groups.
  template <class FlightNav>
  double w_difference(const FlightNav& flight) const {
    namespace wd = lgc::rendezvous::word;
    const M9 wf = wd::root_si(flight), wt = wd::root_si(*twin_);
    const auto& sc = twin_->scales();
    double d = 0;
    for (int a = 0; a < 9; ++a)
      for (int c = 0; c < 9; ++c)
        d = std::max(d, std::fabs(wf(a, c) - wt(a, c)) / (std::ldexp(1.0, sc.state(a)) * wd::si_factor(a)));
    return d;
  }

  const ErasableVar *eigmin_, *eigmint_, *twdr_, *twdv_, *twsigr_, *twdw_, *twbndr_, *twbndv_;
  std::optional<Twin> twin_;
  std::int32_t t_cs_ = 0;  // time of the twin's W
  double dw_ = 0;          // max |dW_s| at the cycle's start
  bool fed_ = false;       // the twin took this cycle's marks
  std::array<double, 9> bound_{};  // this cycle's bound per component, scaled
};

}  // namespace lgc::programs
