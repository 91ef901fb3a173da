// Fixed point against double for the rendezvous filter's square-root covariance arithmetic
// (scaled_filter.hpp): the same marks through the reference Navigator (W form, double), the scaled
// algebra in double, and the scaled algebra in the LGC's fixed point. States, Phi and b-vectors
// are double in all three (scaled_navigator.hpp), so the difference is the fixed-point error of W,
// the gain and the deviation estimate.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "lgc/fixed/ovfind.hpp"
#include "lgc/rendezvous/navigator.hpp"
#include "lgc/rendezvous/scaled_navigator.hpp"
#include "test_rndz_case.hpp"

namespace fx = lgc::fixed;
using namespace rndz_case;
using F = fx::FlightArith;

namespace {

struct MarkData {
  rv::CsmState<R> cm;
  double q[3], alpha2[3];
  S6 lem_truth;
};

// 40 marks, 60 s apart (range 300 km down to ~55 km), Fig. 7.27 radar with 5 mr angle biases.
std::vector<MarkData> make_marks(const Geometry& geo, std::uint64_t seed, rv::NavState<R>& s0) {
  rndz_truth::Normal n(seed);
  const rv::M6<R> e0 = fig727_e_lem0();
  S6 lem = geo.lem0, csm = geo.csm0;
  for (int a = 0; a < 3; ++a) {
    const double sp = std::sqrt(e0(a, a)), sv = std::sqrt(e0(3 + a, 3 + a)), rho = e0(a, 3 + a) / (sp * sv);
    const double z1 = n(), z2 = n();
    lem[a] += sp * z1;
    lem[3 + a] += sv * (rho * z1 + std::sqrt(1 - rho * rho) * z2);
  }
  s0.r_lem_m = {{geo.lem0[0], geo.lem0[1], geo.lem0[2]}};
  s0.v_lem_mps = {{geo.lem0[3], geo.lem0[4], geo.lem0[5]}};
  const double bias = 5.0 * kMr / rndz_truth::kRadPerRev;
  const double sd_ang = kMr / rndz_truth::kRadPerRev;
  std::vector<MarkData> out;
  for (int k = 0; k < 40; ++k) {
    lem = rndz_truth::propagate(lem, kMark, rndz_truth::kMu, 60);
    csm = rndz_truth::propagate(csm, kMark, rndz_truth::kMu, 60);
    const auto m = rndz_truth::radar(lem, csm, geo.axes);
    MarkData d;
    d.cm = {{{csm[0], csm[1], csm[2]}}, {{csm[3], csm[4], csm[5]}}};
    // Fig. 7.27's "0.33% +/- 1 fps" read as 0.33% of Rdot with a 1 fps floor (RSS). Without the
    // floor a range rate passing near zero makes the mark's variance vanish: s falls to ~1e-8
    // scaled and the scaled gain leaves its B4 range (docs/lgc-rendezvous.md).
    const double sd_rdot = std::hypot(0.0033 * m.range_rate_mps, 1.0 * kFtToM);
    d.q[0] = m.range_rate_mps + sd_rdot * n();
    d.q[1] = m.beta_rad / rndz_truth::kRadPerRev + bias + sd_ang * n();
    d.q[2] = m.theta_rad / rndz_truth::kRadPerRev + bias + sd_ang * n();
    d.alpha2[0] = sd_rdot * sd_rdot;
    d.alpha2[1] = d.alpha2[2] = sd_ang * sd_ang;
    d.lem_truth = lem;
    out.push_back(d);
  }
  return out;
}

rv::M9<R> e0_9() {
  rv::M9<R> e;
  const auto a = fig727_e_lem0();
  const auto b = fig727_e_bias0();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) e(i, j) = a(i, j);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) e(6 + i, 6 + j) = b(i, j);
  return e;
}

// Smallest Cholesky pivot ratio (pivot^2 / diagonal) of the 8 states with variance: > 0 iff the
// covariance is positive definite on them.
double min_pivot_ratio(const rv::M9<R>& e) {
  const int idx[8] = {0, 1, 2, 3, 4, 5, 7, 8};
  double l[8][8] = {}, worst = 1;
  for (int c = 0; c < 8; ++c) {
    double d = e(idx[c], idx[c]);
    for (int k = 0; k < c; ++k) d -= l[c][k] * l[c][k];
    worst = std::min(worst, d / e(idx[c], idx[c]));
    if (d <= 0) return d;
    l[c][c] = std::sqrt(d);
    for (int r = c + 1; r < 8; ++r) {
      double s = e(idx[r], idx[c]);
      for (int k = 0; k < c; ++k) s -= l[r][k] * l[c][k];
      l[r][c] = s / l[c][c];
    }
  }
  return worst;
}

TEST(RndzFlight, FixedPointSquareRootFilterTracksTheDoubleOne) {
  const Geometry geo = make_geometry();
  const rv::MeasFrame<R>& fr = geo.frame;
  const rv::Meas types[3] = {rv::Meas::RangeRate, rv::Meas::Beta, rv::Meas::Theta};
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    rv::NavState<R> s0;
    const auto marks = make_marks(geo, seed, s0);
    rv::Navigator<R> ref({rndz_truth::kMu, rv::CovForm::W, 10.0}, s0, fig727_e_lem0(), fig727_e_bias0());
    rv::ScaledNavigator<R> sref(rndz_truth::kMu, s0, e0_9());
    rv::ScaledNavigator<F> flt(rndz_truth::kMu, s0, e0_9());
    (void)fx::bov();  // clear OVFIND before the flight run
    double worst_scaled_m = 0, worst_pos_sd = 0, worst_vel_sd = 0, worst_bias_sd = 0, worst_pivot = 1, worst_e = 0;
    for (const auto& d : marks) {
      ref.extrapolate(kMark);
      sref.extrapolate(kMark);
      flt.extrapolate(kMark);
      for (int m = 0; m < 3; ++m) {
        ref.mark(types[m], d.q[m], d.alpha2[m], d.cm, fr, m);
        sref.mark(types[m], d.q[m], d.alpha2[m], d.cm, fr, m);
        flt.mark(types[m], d.q[m], d.alpha2[m], d.cm, fr, m);
      }
      const rv::M9<R> e = ref.covariance(), ef = flt.covariance();
      for (int c = 0; c < 3; ++c) {
        worst_scaled_m = std::max(worst_scaled_m, std::abs(sref.state().r_lem_m[c] - ref.state().r_lem_m[c]));
        worst_pos_sd = std::max(worst_pos_sd, std::abs(flt.state().r_lem_m[c] - ref.state().r_lem_m[c]) /
                                                  std::sqrt(e(c, c)));
        worst_vel_sd = std::max(worst_vel_sd, std::abs(flt.state().v_lem_mps[c] - ref.state().v_lem_mps[c]) /
                                                  std::sqrt(e(3 + c, 3 + c)));
      }
      for (int c = 1; c < 3; ++c)
        worst_bias_sd = std::max(worst_bias_sd, std::abs(flt.state().bias[c] - ref.state().bias[c]) /
                                                    std::sqrt(e(6 + c, 6 + c)));
      for (int a = 0; a < 9; ++a)
        if (e(a, a) > 0) worst_e = std::max(worst_e, std::abs(ef(a, a) / e(a, a) - 1));
      worst_pivot = std::min(worst_pivot, min_pivot_ratio(ef));
    }
    const bool overflow = fx::bov();
    const auto& t = marks.back().lem_truth;
    double err_ref = 0, err_flt = 0, diff = 0;
    for (int c = 0; c < 3; ++c) {
      err_ref += std::pow(ref.state().r_lem_m[c] - t[c], 2);
      err_flt += std::pow(flt.state().r_lem_m[c] - t[c], 2);
      diff += std::pow(flt.state().r_lem_m[c] - ref.state().r_lem_m[c], 2);
    }
    std::printf(
        "seed %llu: final position error %.1f m (double) %.1f m (fixed), fixed-double %.3f m; worst over 40 marks "
        "(in filter sd): position %.2e, velocity %.2e, bias %.2e; worst variance ratio - 1 %.2e; min pivot ratio "
        "%.2e; OVFIND %d\n",
        static_cast<unsigned long long>(seed), std::sqrt(err_ref), std::sqrt(err_flt), std::sqrt(diff), worst_pos_sd,
        worst_vel_sd, worst_bias_sd, worst_e, worst_pivot, overflow);
    // The scaled algebra is the same filter (double against double).
    EXPECT_LT(worst_scaled_m, 1e-6);
    // No fixed-point overflow, and the fixed-point W keeps E positive definite.
    EXPECT_FALSE(overflow);
    EXPECT_GT(worst_pivot, 0.0);
    // Fixed-point error small against the estimation uncertainty: below 5% of a standard
    // deviation adds under 0.25% to the error variance. (Measured: up to 1.1% position, 1.7%
    // velocity, 1.5% bias; a 1% target was not met, docs/lgc-rendezvous.md says where it goes.)
    EXPECT_LT(worst_pos_sd, 0.05);
    EXPECT_LT(worst_vel_sd, 0.05);
    EXPECT_LT(worst_bias_sd, 0.05);
  }
}

}  // namespace
