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
//  - The double twin (lem.lgc.rendezvous.twin: true): a ScaledNavigator<RefArith> started from
//    the same state and (E_LEM)_0 as the flight navigator, extrapolated over the same intervals
//    and given, at every mark cycle, the same pre-mark state (SERVICER's RN, VN at the mark) and
//    the same three marks (values, alpha^2, frame, CSM). Its W differs from the flight W only by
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
//    scales (2^13 m, 2^5 m/s). A mark's difference so far reaches the next mark's residual as
//    b_s . dx_s and its update as |w_s,a| |b_s| . |dx_s|: added. Not counted (second order,
//    docs/lgc-rendezvous.md): the accumulated W difference's own effect on the gain (TWDW, beside).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <array>
#include <optional>
#include <type_traits>

#include "lgc/erasable/registry.hpp"
#include "lgc/rendezvous/scaled_navigator.hpp"

namespace lgc::programs {

class RendezvousInstruments {
  using Ref = lgc::fixed::RefArith;
  using Nav = lgc::rendezvous::ScaledNavigator<Ref>;
  using M9 = lgc::rendezvous::M9<Ref>;
  using NavState = lgc::rendezvous::NavState<Ref>;
  using Meas = lgc::rendezvous::Meas;

 public:
  static constexpr double kU = 1.0 / (1 << 28);  // the B0 DP LSB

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

  // P20's start: the twin on the flight navigator's initial state and covariance.
  void begin(bool twin, double mu, const NavState& s0, const M9& e0, double t_cs) {
    if (twin) twin_.emplace(mu, s0, e0);
    t_cs_ = t_cs;
  }
  bool twin_on() const { return twin_.has_value(); }

  // The mark cycle, before the flight navigator's marks: the twin extrapolated to t_cs as the
  // flight navigator was, given the same pre-mark state; dW measured on the extrapolated W.
  template <class FlightNav>
  void cycle_begin(double t_cs, const NavState& s_before, const FlightNav& flight) {
    if (!twin_) return;
    if (t_cs > t_cs_) twin_->extrapolate((t_cs - t_cs_) / 100.0);
    t_cs_ = t_cs;
    twin_->set_state(s_before);
    dw_ = std::max(0.0, w_difference(flight));
    bound_.fill(0.0);
    fed_ = true;
  }

  // One mark, the same as the flight navigator's, on the twin; the cycle's prediction grows by it.
  void mark(Meas type, double q, double alpha2, const lgc::rendezvous::CsmState<Ref>& cm,
            const lgc::rendezvous::MeasFrame<Ref>& frame, int slot) {
    if (!twin_) return;
    const lgc::rendezvous::ScaledNavScales sc;
    const double sq = sc.meas(type);
    // The next term needs b: the mark's difference so far reaches this residual as b_s . dx_s.
    const auto g = lgc::rendezvous::geometry<Ref>(type, twin_->state(), cm, frame, slot);
    double seen = 0;
    for (int a = 0; a < 9; ++a) seen += std::fabs(g.b(a, 0) * sc.state(a) / sq) * bound_[static_cast<std::size_t>(a)];
    const auto m = twin_->mark(type, q, alpha2, cm, frame, slot);
    const double s = m.s / (sq * sq), res = std::fabs(m.residual / sq);
    for (int a = 0; a < 9; ++a)
      bound_[static_cast<std::size_t>(a)] +=
          (8 * kU / s + 16 * kU) * res + 16 * kU + std::fabs(m.w(a, 0) * sq / sc.state(a)) * seen;
  }

  // After the mark cycle: the flight navigator's covariance and estimate beside the twin's.
  template <class FlightNav>
  void record(Erasable& e, const FlightNav& flight) {
    const M9 cov = flight.covariance();
    write_dp(e, *eigmin_, log2_min_correlation_eigenvalue(cov));
    if (!twin_) return;
    if (!fed_) {  // not fed this cycle (the terminal phase): no comparison
      write_dp(e, *twsigr_, 0.0);
      return;
    }
    fed_ = false;
    const M9 ct = twin_->covariance();
    write_dp(e, *eigmint_, log2_min_correlation_eigenvalue(ct));
    double dr2 = 0, dv2 = 0, br2 = 0, bv2 = 0;
    const lgc::rendezvous::ScaledNavScales sc;
    for (int i = 0; i < 3; ++i) {
      dr2 += std::pow(twin_->state().r_lem_m[i] - flight.state().r_lem_m[i], 2);
      dv2 += std::pow(twin_->state().v_lem_mps[i] - flight.state().v_lem_mps[i], 2);
      br2 += std::pow(bound_[i] * sc.pos_m, 2);
      bv2 += std::pow(bound_[3 + i] * sc.vel_mps, 2);
    }
    write_dp(e, *twdr_, std::sqrt(dr2));
    write_dp(e, *twdv_, std::sqrt(dv2));
    write_dp(e, *twsigr_, std::sqrt(ct(0, 0) + ct(1, 1) + ct(2, 2)));
    write_dp(e, *twdw_, std::max(dw_, w_difference(flight)) / kU);
    write_dp(e, *twbndr_, std::sqrt(br2));
    write_dp(e, *twbndv_, std::sqrt(bv2));
  }

 private:
  template <class FlightNav>
  double w_difference(const FlightNav& flight) const {
    double d = 0;
    const auto& wf = flight.root_scaled();
    const auto& wt = twin_->root_scaled();
    for (int a = 0; a < 9; ++a)
      for (int c = 0; c < 9; ++c) d = std::max(d, std::fabs(value(wf(a, c)) - wt(a, c)));
    return d;
  }
  template <class T>
  static double value(const T& x) {
    if constexpr (std::is_arithmetic_v<T>) {
      return x;
    } else {
      return lgc::fixed::FlightArith::value(x);
    }
  }

  const ErasableVar *eigmin_, *eigmint_, *twdr_, *twdv_, *twsigr_, *twdw_, *twbndr_, *twbndv_;
  std::optional<Nav> twin_;
  double t_cs_ = 0;    // time of the twin's W
  double dw_ = 0;      // max |dW_s| at the cycle's start
  bool fed_ = false;   // the twin took this cycle's marks
  std::array<double, 9> bound_{};  // this cycle's bound per component, scaled
};

}  // namespace lgc::programs
