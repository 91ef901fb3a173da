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
//    sqrt(trace E_rr); EIGMINT: the twin's EIGMIN.
#include <Eigen/Dense>
#include <cmath>
#include <optional>

#include "lgc/erasable/registry.hpp"
#include "lgc/rendezvous/scaled_navigator.hpp"

namespace lgc::programs {

class RendezvousInstruments {
  using Ref = lgc::fixed::RefArith;
  using Nav = lgc::rendezvous::ScaledNavigator<Ref>;

 public:
  explicit RendezvousInstruments(ErasableRegistry& reg)
      : eigmin_(&reg.allocate("EIGMIN", 2, 7, "")), eigmint_(&reg.allocate("EIGMINT", 2, 7, "")),
        twdr_(&reg.allocate("TWDR", 2, 10, "m")), twdv_(&reg.allocate("TWDV", 2, 0, "m/s")),
        twsigr_(&reg.allocate("TWSIGR", 2, 24, "m")) {}

  // log2 of the smallest eigenvalue of E's correlation matrix over the slots with a variance.
  static double log2_min_correlation_eigenvalue(const lgc::rendezvous::M9<Ref>& e) {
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
  void begin(bool twin, double mu, const lgc::rendezvous::NavState<Ref>& s0, const lgc::rendezvous::M9<Ref>& e0,
             double t_cs) {
    if (twin) twin_.emplace(mu, s0, e0);
    t_cs_ = t_cs;
  }
  Nav* twin() { return twin_ ? &*twin_ : nullptr; }
  // The twin extrapolated to t_cs (sim centiseconds) as the flight navigator is, or null.
  Nav* twin_at(double t_cs) {
    if (!twin_) return nullptr;
    if (t_cs > t_cs_) twin_->extrapolate((t_cs - t_cs_) / 100.0);
    t_cs_ = t_cs;
    return &*twin_;
  }

  // After the mark cycle: the flight navigator's covariance and estimate, the twin's (already
  // fed the cycle's marks) beside them.
  void record(Erasable& e, const lgc::rendezvous::M9<Ref>& flight_cov, const lgc::rendezvous::NavState<Ref>& flight,
              const Nav* twin) const {
    write_dp(e, *eigmin_, log2_min_correlation_eigenvalue(flight_cov));
    if (twin == nullptr) return;
    const lgc::rendezvous::M9<Ref> ct = twin->covariance();
    write_dp(e, *eigmint_, log2_min_correlation_eigenvalue(ct));
    double dr2 = 0, dv2 = 0;
    for (int i = 0; i < 3; ++i) {
      dr2 += std::pow(twin->state().r_lem_m[i] - flight.r_lem_m[i], 2);
      dv2 += std::pow(twin->state().v_lem_mps[i] - flight.v_lem_mps[i], 2);
    }
    write_dp(e, *twdr_, std::sqrt(dr2));
    write_dp(e, *twdv_, std::sqrt(dv2));
    write_dp(e, *twsigr_, std::sqrt(ct(0, 0) + ct(1, 1) + ct(2, 2)));
  }

 private:
  const ErasableVar *eigmin_, *eigmint_, *twdr_, *twdv_, *twsigr_;
  std::optional<Nav> twin_;
  double t_cs_ = 0;  // time of the twin's W
};

}  // namespace lgc::programs
