// The SVC decision on the LGC's words (lgc/rendezvous/word_cstar.hpp, word_xmatrix.hpp,
// word_svc.hpp): each piece against svc.hpp's double functions (c_star, extrapolate_x,
// update_x_after_correction, svc_decide, with transition.hpp's RK4 Phi in 10 s steps), the
// RefArith instance against them, and the flight instance against its twin on the same words
// within what the words' LSBs allow.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "lgc/fixed/ovfind.hpp"
#include "lgc/rendezvous/svc.hpp"
#include "lgc/rendezvous/transition.hpp"
#include "lgc/rendezvous/word_cstar.hpp"
#include "lgc/rendezvous/word_navigator.hpp"
#include "lgc/rendezvous/word_readout.hpp"
#include "lgc/rendezvous/word_svc.hpp"
#include "lgc/rendezvous/word_xmatrix.hpp"
#include "test_rndz_case.hpp"
#include "test_word_states.hpp"

namespace fx = lgc::fixed;
namespace dim = fx::dim;
namespace wd = lgc::rendezvous::word;
using namespace rndz_case;
using F = fx::FlightArith;

namespace {

constexpr double kLsb0 = 1.0 / (1 << 28);  // B0 DP LSB
constexpr double kNmToM = 1852.0;
const double kMuWord = F::q<30, lgc::orbit::MuDim>(rndz_truth::kMu * 1e-4).to_double() * 1e4;  // the LGC's mu, SI

using word_states::pos;
using word_states::vel;
template <class A>
wd::Mu<A> mu_word() {
  return A::template q<30, lgc::orbit::MuDim>(kMuWord * 1e-4);
}
using word_states::rounded;
rv::Vec<R> r_of(const S6& s) { return {{s[0], s[1], s[2]}}; }
rv::Vec<R> v_of(const S6& s) { return {{s[3], s[4], s[5]}}; }

// The chain's geometry: the CSM in an 80 nm circular orbit; the LEM's original reference
// trajectory from injection at 60,000 ft (perilune) to the CSM's altitude (apolune), or a
// circular orbit 60,000 ft below the CSM's.
const double kRc = rndz_truth::kRMoon + 80 * kNmToM;
const double kRl = kRc - 60000 * kFtToM;
S6 lem_transfer0() {
  const double rp = rndz_truth::kRMoon + 60000 * kFtToM, a = (rp + kRc) / 2;
  return {rp, 0, 0, 0, std::sqrt(rndz_truth::kMu * (2 / rp - 1 / a)), 0.002 * std::sqrt(rndz_truth::kMu / rp)};
}
S6 lem_circular0() { return {kRl, 0, 0, 0, std::sqrt(rndz_truth::kMu / kRl), 0}; }

// SI readouts of the words.
template <class A>
double c_si(const wd::CStar<A>& c, int a, int b) {  // 1/s
  return A::value(c.m(a, b)) * std::ldexp(1.0, c.exp) * 100.0;
}
template <class A>
rv::M3<R> c_si(const wd::CStar<A>& c) {
  rv::M3<R> m;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) m(a, b) = c_si(c, a, b);
  return m;
}
template <class A>
rv::M6<R> x_si(const wd::XMat<A>& x) {
  rv::M6<R> m;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      m(a, b) = A::value(x.x(a, b)) * std::ldexp(1.0, x.e(a) + x.e(b)) * (a >= 3 ? 100.0 : 1.0) * (b >= 3 ? 100.0 : 1.0);
  return m;
}
// A 6x6 SI matrix loaded as X words (the twin's input from the flight's words, or a test X).
template <class A>
wd::XMat<A> x_words(const rv::M6<R>& m, int pos, int vel) {
  wd::XMat<A> x;
  x.pos = pos;
  x.vel = vel;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b)
      x.x(a, b) = A::template q<0>(m(a, b) / std::ldexp(1.0, x.e(a) + x.e(b)) / (a >= 3 ? 100.0 : 1.0) / (b >= 3 ? 100.0 : 1.0));
  return x;
}
template <class A>
wd::XMat<A> twin_of(const wd::XMat<F>& f) {
  wd::XMat<A> x;
  x.pos = f.pos;
  x.vel = f.vel;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) x.x(a, b) = f.x(a, b).to_double();
  return x;
}
template <class T, int N, int M>
double max_abs(const fx::Mat<T, N, M>& m) {
  double s = 0;
  for (int a = 0; a < N; ++a)
    for (int b = 0; b < M; ++b) s = std::max(s, std::fabs(m(a, b)));
  return s;
}
template <int N, int M>
double max_diff(const fx::Mat<double, N, M>& x, const fx::Mat<double, N, M>& y) {
  double s = 0;
  for (int a = 0; a < N; ++a)
    for (int b = 0; b < M; ++b) s = std::max(s, std::fabs(x(a, b) - y(a, b)));
  return s;
}
// Relative difference per 3x3 block of a 6x6 (position, cross, velocity blocks differ by orders).
double block_rel(const rv::M6<R>& x, const rv::M6<R>& y) {
  double worst = 0;
  for (int gi = 0; gi < 2; ++gi)
    for (int gj = 0; gj < 2; ++gj) {
      double d = 0, n = 0;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          d = std::max(d, std::fabs(x(3 * gi + a, 3 * gj + b) - y(3 * gi + a, 3 * gj + b)));
          n = std::max(n, std::sqrt(std::fabs(y(3 * gi + a, 3 * gi + a) * y(3 * gj + b, 3 * gj + b))));
        }
      worst = std::max(worst, d / n);
    }
  return worst;
}

// W_0 from Fig. 7.27's (E_LEM)_0 (docs/lgc-rendezvous.md "P20's navigation on the words"), the
// state sigmas times k (k < 1: E_LEM after marks).
template <class A>
wd::InitialW<A> initial_w(const wd::Scales& sc, double k) {
  const double pp[3] = {6.66e6, 3.28e6, 7.43e6}, pv[3] = {2010.0, 5938.0, 6451.0}, vv[3] = {12.25, 42.25, 43.56};
  const double ft2 = kFtToM * kFtToM;
  wd::InitialW<A> w;
  for (int i = 0; i < 3; ++i) {
    const double a = std::sqrt(pp[i] * ft2), b = pv[i] * ft2 / 100 / a, c = std::sqrt(vv[i] * ft2 / 1e4 - b * b);
    w.a[i] = A::template q<0>(k * a / std::ldexp(1.0, sc.pos));
    w.b[i] = A::template q<0>(k * b / std::ldexp(1.0, sc.vel));
    w.c[i] = A::template q<0>(k * c / std::ldexp(1.0, sc.vel));
  }
  for (int i = 1; i < 3; ++i) w.bias[i] = A::template q<0>(5.0 * kRevPerMr / std::ldexp(1.0, sc.bias[i]));
  return w;
}

// The flight's C* columns differ from the twin's by the roundings of the RK4 steps: each step
// rounds a column element in its DMPRs and its final sum (k's weighted 1/6..2/6, the 1/6
// multiply, the add: at most 2 LSB), and an error made early grows with Phi itself (by at most
// the columns' largest growth g, measured on the double columns). Allowance per element:
// n_steps x 2 LSB x g.
double columns_allowance_lsb(std::int32_t t_go_cs, double growth) {
  const double n = std::ceil(t_go_cs / static_cast<double>(wd::kMaxStepCs));
  return n * 2.0 * growth;
}

}  // namespace

// ---- C* --------------------------------------------------------------------------------------

// The inverse and product alone (the algebra of Fig. 7.13's C* = V* R*^-1 = -Phi_rv^-1 Phi_rr):
// the RefArith instance on the words' columns against svc.hpp's c_star_from_phi on the Phi those
// columns are.
TEST(RndzSvcWords, CStarAlgebraAgainstDouble) {
  double worst = 0;
  for (const S6& s0 : {lem_transfer0(), lem_circular0()})
    for (std::int32_t tgo_s : {3000, 2000, 1000, 300, 100}) {
      const S6 s = rounded(s0);
      const auto pc = wd::phi_columns<R>(pos<R>(s), vel<R>(s), tgo_s * 100, mu_word<R>());
      rv::M6<R> phi;
      const double c0 = std::ldexp(1.0, wd::kPhiColumnOrder);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          phi(a, b) = pc.rr(a, b) / c0;
          phi(a, 3 + b) = pc.rv(a, b) * std::ldexp(1.0, pc.d) / c0 / 100.0;  // s
        }
      const rv::M3<R> want = rv::c_star_from_phi<R>(phi);
      const auto got = wd::c_star_from_columns<R>(pc);
      ASSERT_TRUE(got.ok);
      worst = std::max(worst, max_diff(c_si(got), want) / max_abs(want));
    }
  std::printf("C* from the same columns, twin against c_star_from_phi: %.1e relative\n", worst);
  EXPECT_LT(worst, 1e-12);
}

// The whole C*: the RefArith instance (Average-G reference, RK4 columns in 30 s steps) against
// svc.hpp's c_star (RK4 on state and Phi in 10 s steps); the flight against the twin on the same
// words.
TEST(RndzSvcWords, CStarAgainstDoubleAndFlightAgainstTwin) {
  double worst_ref = 0, worst_ratio = 0;
  for (const S6& s0 : {lem_transfer0(), lem_circular0()})
    for (std::int32_t tgo_s : {3000, 2000, 1000, 300, 100}) {
      const S6 s = rounded(s0);
      const rv::M3<R> want = rv::c_star<R>(r_of(s), v_of(s), tgo_s, kMuWord);
      const auto twin = wd::c_star<R>(pos<R>(s), vel<R>(s), tgo_s * 100, mu_word<R>());
      (void)fx::bov();
      const auto flight = wd::c_star<F>(pos<F>(s), vel<F>(s), tgo_s * 100, mu_word<F>());
      EXPECT_FALSE(fx::bov()) << tgo_s;
      ASSERT_TRUE(twin.ok && flight.ok);
      // The method: the Average-G reference drifts from the conic (h^2 error of its 15 s half
      // steps), which places the gravity gradient; measured against the two-body truth here.
      const rv::Vec<R> rtruth = r_of(rndz_truth::propagate(s, tgo_s, kMuWord, tgo_s));
      wd::Pos<R> rr = pos<R>(s);
      wd::Vel<R> vv = vel<R>(s);
      rv::WsMat<R> dummy{};
      wd::extrapolate<R>(rr, vv, dummy, tgo_s * 100, mu_word<R>(), 13, -2);
      const double drift = fx::abval(rr - rtruth);
      const double rel_ref = max_diff(c_si(twin), want) / max_abs(want);
      // Allowance of the method: the gravity gradient's relative error along the arc is
      // 3 drift / R (G ~ mu / R^3, its axes turning by drift / R); C* integrates it over the arc
      // with a gain below 1 (C* is dominated by its 1/T part): 3 drift / R, plus the RK4
      // columns' own truncation (1e-7 of Phi over 3000 s in 30 s steps: (omega h)^4 / 120 a step).
      const double allow_ref = 3 * drift / kRl + 1e-7;
      // Flight against twin (one cycle's words): the columns' allowance in relative terms of
      // their block, through the inverse's condition number, plus the DDVs' 2^-24 (|m| >= 1/8).
      const auto pt = wd::phi_columns<R>(pos<R>(s), vel<R>(s), tgo_s * 100, mu_word<R>());
      const double growth = std::max(max_abs(pt.rr), max_abs(pt.rv)) / std::ldexp(1.0, wd::kPhiColumnOrder);
      rv::M3<R> q;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) q(a, b) = pt.rv(a, b);
      const rv::M3<R> qi = rv::inverse3<R>(q);
      const double kappa = 3 * max_abs(q) * max_abs(qi);  // infinity-norm bound
      const double col_rel = columns_allowance_lsb(tgo_s * 100, growth) * kLsb0 / std::min(max_abs(pt.rr), max_abs(pt.rv));
      const double allow_fl = 2 * kappa * col_rel + std::ldexp(1.0, -24);
      const double rel_fl = max_diff(c_si(flight), c_si(twin)) / max_abs(c_si(twin));
      std::printf("T_A - t %4d s %s: |C*| %.3e 1/s; twin - double %.2e (allowed %.2e: reference drift %.0f m); "
                  "flight - twin %.2e (allowed %.2e, kappa %.1f)\n",
                  tgo_s, s0[0] == kRl ? "circular" : "transfer", max_abs(want), rel_ref, allow_ref, drift, rel_fl, allow_fl,
                  kappa);
      EXPECT_LT(rel_ref, allow_ref);
      EXPECT_LT(rel_fl, allow_fl);
      worst_ref = std::max(worst_ref, rel_ref / allow_ref);
      worst_ratio = std::max(worst_ratio, rel_fl / allow_fl);
    }
  std::printf("C*: worst twin - double %.2f of its allowance, flight - twin %.2f of its allowance\n", worst_ref,
              worst_ratio);
}

namespace {
// Infinity norms and the symplectic inverse for the carried rows' error budget.
template <int N, int M>
double inf_norm(const fx::Mat<double, N, M>& m) {
  double worst = 0;
  for (int a = 0; a < N; ++a) {
    double s = 0;
    for (int b = 0; b < M; ++b) s += std::fabs(m(a, b));
    worst = std::max(worst, s);
  }
  return worst;
}
rv::M6<R> symplectic_inverse(const rv::M6<R>& p) {  // [Pvv^T -Prv^T; -Pvr^T Prr^T]
  rv::M6<R> q;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      q(a, b) = p(3 + b, 3 + a);
      q(a, 3 + b) = -p(b, 3 + a);
      q(3 + a, b) = -p(3 + b, a);
      q(3 + a, 3 + b) = p(b, a);
    }
  return q;
}
// W^-1 M W with W = diag(I, I / t0_s): velocity columns of Psi weighted by 1 / T0.
rv::M6<R> weighted(const rv::M6<R>& m, double t0_s) {
  rv::M6<R> r = m;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) r(a, b) *= (a >= 3 ? t0_s : 1.0) / (b >= 3 ? t0_s : 1.0);
  return r;
}
// Psi's rows in SI from the words' columns (any factor per row removed by taking C* only: the
// budget uses the double's Psi).
struct RowsSi {
  rv::M3<R> rr, rv;  // Phi_rr, Phi_rv (s) of Phi(T_A, t)
};
// |delta C*| for |delta Psi W| <= e: C* = -Psi_v^-1 Psi_r, delta C* = -Psi_v^-1 (delta Psi_r +
// delta Psi_v C*), |delta Psi_r| <= e, |delta Psi_v| <= e T0.
double c_star_bound(const RowsSi& psi, double e, double t0_s) {
  const rv::M3<R> vi = rv::inverse3<R>(psi.rv);
  const rv::M3<R> c = rv::c_star_from_phi<R>([&] {
    rv::M6<R> ph;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        ph(a, b) = psi.rr(a, b);
        ph(a, 3 + b) = psi.rv(a, b);
      }
    return ph;
  }());
  return inf_norm(vi) * (e + e * t0_s * inf_norm(c)) / inf_norm(c);  // relative to |C*|
}
}  // namespace

// C* carried from mark time to mark time by the adjoint (CStarRows): from T_A - t = 3000 s down
// to 60 s in 60 s intervals, each interval from the original reference state at its start (the
// two-body truth, rounded to the words, as the caller would supply it).
// - The adjoint's mechanics against an independent double: the twin's carried C* against the
//   C* of Psi_twin(t0) Phi(t0, t), with Phi(t0, t) from transition.hpp's RK4 Phi (symplectic
//   inverse). The difference is only what each interval adds (the Average-G state placing G:
//   3 drift / R of G over (omega dt)^2 / 2 of Psi a 60 s interval; the RK4 columns' truncation
//   1e-11), transported to t by Phi(t_k, t).
// - The flight against the twin: both carried from their own start; the start's difference
//   (the direct C*'s columns, checked above) transported, plus each interval's rounding (two RK4
//   steps, 2 LSB each, a column growth below 2, the NORM's shift: 8 LSB of a column whose largest
//   element is >= 1/8: 64 x 2^-28 of |Psi_k W_k|, W_k = diag(I, 2^-d_k)), transported.
// A start error is carried in absolute terms while Phi_rv(T_A, t) shrinks as T_A - t: the
// relative error of C* grows toward T_A (docs/lgc-rendezvous.md says what that means for P20).
TEST(RndzSvcWords, CStarRowsCarriedAgainstDirect) {
  const std::int32_t t0 = 3000;
  const double kT0 = t0;
  for (const S6& s0 : {lem_transfer0(), lem_circular0()}) {
    S6 st = rounded(s0);
    const auto pcf = wd::phi_columns<F>(pos<F>(st), vel<F>(st), t0 * 100, mu_word<F>());
    const auto pct = wd::phi_columns<R>(pos<R>(st), vel<R>(st), t0 * 100, mu_word<R>());
    auto rf = wd::c_star_rows<F>(pcf, t0 * 100);
    auto rt = wd::c_star_rows<R>(pct, t0 * 100);
    // The twin's start rows in SI (its columns: Phi_rr c0, Phi_rv 2^-d c0 in cs).
    auto rows_si = [](const wd::PhiColumns<R>& pc) {
      rv::M6<R> psi;  // top 3 rows used
      const double c0 = std::ldexp(1.0, wd::kPhiColumnOrder);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          psi(a, b) = pc.rr(a, b) / c0;
          psi(a, 3 + b) = pc.rv(a, b) * std::ldexp(1.0, pc.d) / c0 / 100.0;
        }
      return psi;
    };
    const rv::M6<R> psi0_twin = rows_si(pct);
    wd::PhiColumns<R> pcf_si;
    pcf_si.d = pcf.d;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        pcf_si.rr(a, b) = pcf.rr(a, b).to_double();
        pcf_si.rv(a, b) = pcf.rv(a, b).to_double();
      }
    const rv::M6<R> psi0_fl = rows_si(pcf_si);
    double e_start_fl = 0;  // |(Psi_fl - Psi_tw)(t0) W|
    for (int a = 0; a < 3; ++a) {
      double sum = 0;
      for (int b = 0; b < 6; ++b) sum += std::fabs(psi0_fl(a, b) - psi0_twin(a, b)) / (b >= 3 ? kT0 : 1.0);
      e_start_fl = std::max(e_start_fl, sum);
    }
    // The Average-G drift over one interval (the method's injection), measured against the truth.
    double drift60 = 0;
    {
      wd::Pos<R> r = pos<R>(st);
      wd::Vel<R> v = vel<R>(st);
      rv::WsMat<R> none{};
      wd::extrapolate<R>(r, v, none, 6000, mu_word<R>(), 13, -2);
      drift60 = fx::abval(r - r_of(rndz_truth::propagate(st, 60.0, kMuWord, 60)));
    }
    const double omega_dt2 = std::pow(60.0 * std::sqrt(kMuWord / std::pow(kRl, 3)), 2);
    std::vector<rv::M6<R>> transport;  // Phi(t_k, t) for the intervals' starts t_k, and t0 first
    std::vector<double> psi_norm_w, psi_norm_wk;  // |Psi_k W|, |Psi_k W_k|
    double worst_ref = 0, worst_fl = 0, worst_ref_ratio = 0, worst_fl_ratio = 0;
    lgc::CycleMeter meter_advance, meter_inverse;
    int n = 0;
    const S6 s_start = st;
    for (std::int32_t t = 60; t <= t0 - 60; t += 60) {
      // The double's Psi at this interval's start, and its norms.
      const auto pk = rv::propagate<R>(r_of(st), v_of(st), t0 - (t - 60), kMuWord, 10.0);
      rv::M6<R> psik = pk.phi;
      double nw = 0, nwk = 0;
      const double two_d = std::ldexp(1.0, rt.d) / 100.0;  // 2^d cs in s
      for (int a = 0; a < 3; ++a) {
        double s1 = 0, s2 = 0;
        for (int b = 0; b < 6; ++b) {
          s1 += std::fabs(psik(a, b)) / (b >= 3 ? kT0 : 1.0);
          s2 += std::fabs(psik(a, b)) / (b >= 3 ? two_d : 1.0);
        }
        nw = std::max(nw, s1);
        nwk = std::max(nwk, s2);
      }
      psi_norm_w.push_back(nw);
      psi_norm_wk.push_back(nwk);
      transport.push_back(fx::identity_scaled<double, 6, 6>(1.0));
      const S6 sw = st;
      {
        lgc::mct::Scope scope(meter_advance);
        wd::advance<F>(rf, pos<F>(sw), vel<F>(sw), 6000, mu_word<F>());
      }
      wd::advance<R>(rt, pos<R>(sw), vel<R>(sw), 6000, mu_word<R>());
      // Phi(t_k, t) <- Phi(t_k, t - 60) Phi(t - 60, t), the last the inverse of the interval's.
      const rv::M6<R> back = symplectic_inverse(rv::propagate<R>(r_of(sw), v_of(sw), 60.0, kMuWord, 10.0).phi);
      for (auto& m : transport) m = fx::mxm(m, back);
      st = rounded(rndz_truth::propagate(st, 60.0, kMuWord, 60));
      wd::CStar<F> cf;
      {
        lgc::mct::Scope scope(meter_inverse);
        cf = wd::c_star_from_columns<F>(wd::columns<F>(rf));
      }
      const auto ct = wd::c_star_from_columns<R>(wd::columns<R>(rt));
      ASSERT_TRUE(cf.ok && ct.ok);
      // The prediction: Psi_twin(t0) Phi(t0, t).
      const rv::M6<R> pred = fx::mxm(psi0_twin, transport.front());
      RowsSi pr;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          pr.rr(a, b) = pred(a, b);
          pr.rv(a, b) = pred(a, 3 + b);
        }
      rv::M6<R> prm;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          prm(a, b) = pr.rr(a, b);
          prm(a, 3 + b) = pr.rv(a, b);
        }
      const rv::M3<R> want = rv::c_star_from_phi<R>(prm);
      // The budgets, transported.
      double e_ref = 0, e_fl = e_start_fl * inf_norm(weighted(transport.front(), kT0));
      const double inj_ref = 3 * drift60 / kRl * omega_dt2 / 2 + 1e-11;
      for (std::size_t k = 0; k < transport.size(); ++k) {
        const double g = inf_norm(weighted(transport[k], kT0));
        e_ref += inj_ref * psi_norm_w[k] * g;
        e_fl += 64 * kLsb0 * psi_norm_wk[k] * g;
      }
      const double allow_ref = c_star_bound(pr, e_ref, kT0);
      const double allow_fl = c_star_bound(pr, e_fl, kT0);
      const double rel_ref = max_diff(c_si(ct), want) / max_abs(want);
      const double rel_fl = max_diff(c_si(cf), c_si(ct)) / max_abs(c_si(ct));
      EXPECT_LT(rel_ref, allow_ref) << t;
      EXPECT_LT(rel_fl, allow_fl) << t;
      worst_ref = std::max(worst_ref, rel_ref);
      worst_fl = std::max(worst_fl, rel_fl);
      worst_ref_ratio = std::max(worst_ref_ratio, rel_ref / allow_ref);
      worst_fl_ratio = std::max(worst_fl_ratio, rel_fl / allow_fl);
      // Against svc.hpp's direct c_star at t (the start's method error carried, for the record).
      const double rel_direct = max_diff(c_si(ct), rv::c_star<R>(r_of(st), v_of(st), t0 - t, kMuWord)) /
                                max_abs(rv::c_star<R>(r_of(st), v_of(st), t0 - t, kMuWord));
      ++n;
      if ((t0 - t) % 600 == 0 || t0 - t == 60)
        std::printf("  T_A - t %4d s: twin - Psi0 Phi %.2e (allowed %.2e), flight - twin %.2e (allowed %.2e); twin - "
                    "c_star %.2e\n",
                    t0 - t, rel_ref, allow_ref, rel_fl, allow_fl, rel_direct);
    }
    (void)s_start;
    std::printf("C* carried %s: worst twin - Psi0 Phi %.2e (%.2f of allowed), flight - twin %.2e (%.2f of allowed); "
                "MCT an interval: rows %lld, inverse %lld\n",
                s0[0] == kRl ? "circular" : "transfer", worst_ref, worst_ref_ratio, worst_fl, worst_fl_ratio,
                static_cast<long long>(meter_advance.used() / n), static_cast<long long>(meter_inverse.used() / n));
  }
}

// The rows seeded again from the direct integration at 600 s to go: the carried C* at 60 s against
// svc.hpp's c_star there. Allowance: the direct C*'s own method error at the reseed (measured here
// against the double, as in CStarAgainstDouble...) carried to 60 s with the growth T_r / T = 10 it
// has at most (Phi_rv(T_A, t) shrinks as T; Phi_rr -> I), plus the direct's method allowance at
// 60 s (3 drift / R over the last 540 s).
TEST(RndzSvcWords, CStarRowsReseededNearArrival) {
  const std::int32_t t0 = 3000, tr = 600;
  for (const S6& s0 : {lem_transfer0(), lem_circular0()}) {
    S6 st = rounded(s0);
    auto rows = wd::c_star_rows<R>(wd::phi_columns<R>(pos<R>(st), vel<R>(st), t0 * 100, mu_word<R>()), t0 * 100);
    auto plain = rows;
    bool done = false;
    double at_reseed = 0;
    S6 s_reseed = st;
    for (std::int32_t t = 60; t <= t0 - 60; t += 60) {
      wd::advance<R>(rows, pos<R>(st), vel<R>(st), 6000, mu_word<R>());
      wd::advance<R>(plain, pos<R>(st), vel<R>(st), 6000, mu_word<R>());
      st = rounded(rndz_truth::propagate(st, 60.0, kMuWord, 60));
      if (wd::reseed<R>(rows, done, tr * 100, pos<R>(st), vel<R>(st), mu_word<R>())) {
        const rv::M3<R> want = rv::c_star<R>(r_of(st), v_of(st), t0 - t, kMuWord);
        at_reseed = max_diff(c_si(wd::c_star_from_columns<R>(wd::columns<R>(rows))), want) / max_abs(want);
        s_reseed = st;
      }
    }
    ASSERT_TRUE(done);
    const rv::M3<R> want = rv::c_star<R>(r_of(st), v_of(st), 60, kMuWord);
    const double rel = max_diff(c_si(wd::c_star_from_columns<R>(wd::columns<R>(rows))), want) / max_abs(want);
    const double rel_plain = max_diff(c_si(wd::c_star_from_columns<R>(wd::columns<R>(plain))), want) / max_abs(want);
    // The direct's method allowance over the last 540 s (drift measured as in the direct test).
    wd::Pos<R> r = pos<R>(s_reseed);
    wd::Vel<R> v = vel<R>(s_reseed);
    rv::WsMat<R> none{};
    wd::extrapolate<R>(r, v, none, (tr - 60) * 100, mu_word<R>(), 13, -2);
    const double drift = fx::abval(r - r_of(rndz_truth::propagate(s_reseed, tr - 60, kMuWord, tr - 60)));
    const double allow = at_reseed * tr / 60.0 + 3 * drift / kRl + 1e-7;
    std::printf("C* at 60 s to go %s: reseeded at %d s (error there %.1e) %.2e (allowed %.2e); carried from %d s %.2e\n",
                s0[0] == kRl ? "circular" : "transfer", tr, at_reseed, rel, allow, t0, rel_plain);
    EXPECT_LT(rel, allow);
    EXPECT_LT(rel, rel_plain);
  }
}

// ---- X ---------------------------------------------------------------------------------------


// X' = Phi X Phi^T over a 60 s mark interval, and again over 50 intervals, against svc.hpp's
// extrapolate_x with transition.hpp's Phi; the flight one interval against the twin.
TEST(RndzSvcWords, XExtrapolationAgainstDoubleAndFlightAgainstTwin) {
  const wd::Scales sc;
  for (const S6& s0 : {lem_transfer0(), lem_circular0()}) {
    const S6 s = rounded(s0);
    wd::WordNavigator<F> nf(mu_word<F>(), pos<F>(s), vel<F>(s), initial_w<F>(sc, 1.0));
    wd::XMat<F> xf = wd::x_from_w<F>(nf.root_scaled(), nf.scales());
    wd::XMat<R> xr = twin_of<R>(xf);
    rv::M6<R> xd = x_si(xr);
    S6 st = s;
    double worst_ref = 0, worst_fl = 0, worst_fl_allow = 0;
    for (int k = 0; k < 50; ++k) {
      // The state the navigator carries: SERVICER's, here the truth rounded to the words.
      const S6 sw = rounded(st);
      const wd::XMat<R> x_in = twin_of<R>(xf);  // the twin takes the flight's words each cycle
      (void)fx::bov();
      wd::extrapolate_x<F>(xf, pos<F>(sw), vel<F>(sw), 6000, mu_word<F>());
      EXPECT_FALSE(fx::bov()) << k;
      wd::XMat<R> xt = x_in;
      wd::extrapolate_x<R>(xt, pos<R>(sw), vel<R>(sw), 6000, mu_word<R>());
      wd::extrapolate_x<R>(xr, pos<R>(sw), vel<R>(sw), 6000, mu_word<R>());
      const auto p = rv::propagate<R>(r_of(sw), v_of(sw), 60.0, kMuWord, 10.0);
      xd = rv::extrapolate_x<R>(xd, p.phi);
      // Flight against twin: two passes of two RK4 steps, each element at most 2 LSB a step
      // (above) times the columns' growth over 60 s (< 2.5 a pass), the symmetric average's
      // half LSB, then the NORM's shift (at most 2^2 the other way: the output's LSB is the
      // unit): (2 x 2 x 2.5 x 2.5 + 0.5) LSB of the output's scale, relative to its group's
      // diagonal, >= 1/64.
      const double allow_fl = (2 * 2 * 2.5 * 2.5 + 0.5) * kLsb0 * 64;
      worst_fl = std::max(worst_fl, block_rel(x_si(xf), x_si(xt)));
      worst_fl_allow = allow_fl;
      worst_ref = std::max(worst_ref, block_rel(x_si(xr), xd));
      st = rndz_truth::propagate(st, 60.0, kMuWord, 6);
    }
    // The twin over 50 minutes against the double (Average-G state and 30 s RK4 steps against
    // 10 s RK4 on the same equations): the method's 3 drift / R of the state over the minute
    // (3.5 m, docs) is 6e-6 of G, times (omega dt)^2 / 2 = 1.4e-3 on Phi: 1e-8 a minute,
    // accumulating over 50 minutes with Phi's growth (<= 13): 1e-5.
    std::printf("X' %s: twin - double after 50 min %.2e (allowed 1e-5) of each block's scale; flight - twin, one "
                "minute, worst %.2e (allowed %.2e)\n",
                s0[0] == kRl ? "circular" : "transfer", worst_ref, worst_fl, worst_fl_allow);
    EXPECT_LT(worst_ref, 1e-5);
    EXPECT_LT(worst_fl, worst_fl_allow);
  }
}

// X's edges: a position sigma small beside 60 s of the velocity sigma (30 m, 1 m/s: sigma_p /
// sigma_v = 30 s, below the integration's 2^12 cs) and a velocity sigma tiny beside the position
// (5 km, 0.2 mm/s: 2.5e7 s, above 2^21 cs): the rows of the smaller group are shifted into the
// integration's units. The twin against svc.hpp's extrapolate_x, the flight against the twin.
TEST(RndzSvcWords, XExtrapolationAtTheScaleEdges) {
  const S6 s = rounded(lem_transfer0());
  const auto p = rv::propagate<R>(r_of(s), v_of(s), 60.0, kMuWord, 10.0);
  double drift60 = 0;  // the Average-G state against the two-body truth over the minute
  {
    wd::Pos<R> r = pos<R>(s);
    wd::Vel<R> v = vel<R>(s);
    rv::WsMat<R> none{};
    wd::extrapolate<R>(r, v, none, 6000, mu_word<R>(), 13, -2);
    drift60 = fx::abval(r - r_of(rndz_truth::propagate(s, 60.0, kMuWord, 60)));
  }
  for (const auto& [sp, sv] : {std::pair{30.0, 1.0}, std::pair{5000.0, 2e-4}}) {
    rv::M6<R> x0;  // a correlated X: rho 0.5 between each position and velocity axis
    for (int a = 0; a < 3; ++a) {
      x0(a, a) = sp * sp * (1 + 0.2 * a);
      x0(3 + a, 3 + a) = sv * sv * (1 + 0.1 * a);
      x0(a, 3 + a) = x0(3 + a, a) = 0.5 * std::sqrt(x0(a, a) * x0(3 + a, 3 + a));
    }
    wd::XMat<F> xf = x_words<F>(x0, static_cast<int>(std::ceil(std::log2(sp))) + 1,
                                static_cast<int>(std::ceil(std::log2(sv / 100))) + 1);
    wd::normalize<F>(xf);
    wd::XMat<R> xt = twin_of<R>(xf);
    const rv::M6<R> want = rv::extrapolate_x<R>(x_si(xt), p.phi);
    (void)fx::bov();
    wd::extrapolate_x<F>(xf, pos<F>(s), vel<F>(s), 6000, mu_word<F>());
    EXPECT_FALSE(fx::bov());
    wd::extrapolate_x<R>(xt, pos<R>(s), vel<R>(s), 6000, mu_word<R>());
    const double rel_ref = block_rel(x_si(xt), want), rel_fl = block_rel(x_si(xf), x_si(xt));
    // The twin: the method (the Average-G state's drift over the minute places G 3 drift / R off;
    // a block made of G's coupling alone, as X'_vv is here at 0.2 mm/s beside 5 km x G x 60 s =
    // 0.2 m/s, carries it twice: 6 drift / R). The flight: as above,
    // and the shifted group loses up to its shift in bits: at 30 m / 1 m/s the position rows go
    // right by log2(2^12 cs / 3000 cs) + 1 = 2 bits, at 5 km / 0.2 mm/s the velocity rows by
    // log2(2.5e9 cs / 2^21 cs) + 1 = 11 bits, whose LSB is then that much coarser than the
    // group's own: 2^2 and 2^11 on the allowance of the blocks they reach.
    const int shift_bits = sp < 100 ? 2 : 11;
    const double allow_fl = (2 * 2 * 2.5 * 2.5 + 0.5) * kLsb0 * 64 * std::ldexp(1.0, shift_bits);
    const double allow_ref = 6 * drift60 / fx::abval(r_of(s));
    std::printf("X' at sigma %.0f m, %.1e m/s: twin - double %.2e (allowed %.2e), flight - twin %.2e (allowed %.2e)\n", sp,
                sv, rel_ref, allow_ref, rel_fl, allow_fl);
    EXPECT_LT(rel_ref, allow_ref);
    EXPECT_LT(rel_fl, allow_fl);
  }
}

// The algebra of one interval alone: X' of the twin against Phi X Phi^T formed from the twin's
// own integrated columns (the exact equivalent the header claims: Phi (Phi X)^T = Phi X Phi^T).
TEST(RndzSvcWords, XTwoPassesAreTheSandwich) {
  const wd::Scales sc;
  const S6 s = rounded(lem_transfer0());
  wd::WordNavigator<R> n(mu_word<R>(), pos<R>(s), vel<R>(s), initial_w<R>(sc, 1.0));
  wd::XMat<R> x = wd::x_from_w<R>(n.root_scaled(), n.scales());
  const rv::M6<R> x0 = x_si(x);
  // Phi from the same integrator: the six unit columns in SI units (ep = 0, ev = 0 is outside the
  // integration's range; take X's exponents, as extrapolate_x does).
  rv::WsMat<R> w{};
  for (int c = 0; c < 6; ++c) w(c, c) = 1.0 / 64;
  wd::Pos<R> r = pos<R>(s);
  wd::Vel<R> v = vel<R>(s);
  wd::extrapolate<R>(r, v, w, 6000, mu_word<R>(), x.pos, x.vel);
  rv::M6<R> phi;  // SI: position m, velocity m/s
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      const double row = std::ldexp(1.0, a < 3 ? x.pos : x.vel) * (a >= 3 ? 100.0 : 1.0);
      const double col = std::ldexp(1.0, b < 3 ? x.pos : x.vel) * (b >= 3 ? 100.0 : 1.0);
      phi(a, b) = w(a, b) * 64 * row / col;
    }
  const rv::M6<R> want = rv::extrapolate_x<R>(x0, phi);
  wd::extrapolate_x<R>(x, pos<R>(s), vel<R>(s), 6000, mu_word<R>());
  const double rel = block_rel(x_si(x), want);
  std::printf("X' two passes against Phi X Phi^T of the same integrator: %.1e\n", rel);
  EXPECT_LT(rel, 1e-12);
}

// ---- X after a correction, and the decision ----------------------------------------------------

namespace {
// A midcourse moment: X_0 = (E_LEM)_0 extrapolated over `minutes` along the transfer, E_LEM the
// navigator's W with its sigmas times k (the marks' work), C* to T_A.
struct Moment {
  S6 s;
  wd::XMat<F> x;
  wd::WordNavigator<F> nav;
  wd::CStar<F> cs;
};
Moment moment(int minutes, double k, std::int32_t t_go_s) {
  const wd::Scales sc;
  S6 st = rounded(lem_transfer0());
  wd::WordNavigator<F> n0(mu_word<F>(), pos<F>(st), vel<F>(st), initial_w<F>(sc, 1.0));
  wd::XMat<F> x = wd::x_from_w<F>(n0.root_scaled(), n0.scales());
  for (int m = 0; m < minutes; ++m) {
    wd::extrapolate_x<F>(x, pos<F>(st), vel<F>(st), 6000, mu_word<F>());
    st = rounded(rndz_truth::propagate(st, 60.0, kMuWord, 6));
  }
  wd::WordNavigator<F> n(mu_word<F>(), pos<F>(st), vel<F>(st), initial_w<F>(sc, k));
  const auto cs = wd::c_star<F>(pos<F>(st), vel<F>(st), t_go_s * 100, mu_word<F>());
  return {st, x, n, cs};
}
template <class A>
wd::CStar<A> cs_twin(const wd::CStar<F>& f) {
  wd::CStar<A> c;
  c.exp = f.exp;
  c.ok = f.ok;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) c.m(a, b) = f.m(a, b).to_double();
  return c;
}
}  // namespace

namespace {
// The twin takes the flight's W words (its own W_0 would round differently).
rv::WsMat<R> w_twin(const rv::WsMat<F>& w) {
  rv::WsMat<R> r;
  for (int a = 0; a < 9; ++a)
    for (int c = 0; c < 9; ++c) r(a, c) = w(a, c).to_double();
  return r;
}
// E_LEM (6x6, SI) = W W^T of the scaled W's state rows.
rv::M6<R> e6_si(const rv::WsMat<R>& w, const wd::Scales& sc) {
  rv::M6<R> e;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) {
      double s = 0;
      for (int c = 0; c < 9; ++c) s += w(a, c) * w(b, c);
      e(a, b) = s * std::ldexp(1.0, sc.state(a) + sc.state(b)) * wd::si_factor(a) * wd::si_factor(b);
    }
  return e;
}
}  // namespace

// Fig. 7.11's X after a correction: the twin against svc.hpp's update_x_after_correction on the
// same X', E_LEM and C* (exact algebra: 1e-9); the flight against the twin on the same words.
TEST(RndzSvcWords, XAfterCorrectionAgainstDouble) {
  double worst_ref = 0, worst_fl = 0;
  for (int minutes : {10, 25, 40})
    for (double k : {0.6, 0.3, 0.1}) {
      const std::int32_t tgo = 3000 - 60 * minutes;
      Moment m = moment(minutes, k, tgo);
      const rv::WsMat<R> wt = w_twin(m.nav.root_scaled());
      const wd::Scales sc = m.nav.scales();
      wd::XMat<R> xt = twin_of<R>(m.x);
      const auto ct = cs_twin<R>(m.cs);
      const rv::M6<R> x_before = x_si(xt);
      const rv::M6<R> want = rv::update_x_after_correction<R>(x_before, e6_si(wt, sc), c_si(ct));
      wd::update_x_after_correction<R>(xt, wt, sc, ct);
      (void)fx::bov();
      wd::update_x_after_correction<F>(m.x, m.nav.root_scaled(), sc, m.cs);
      EXPECT_FALSE(fx::bov());
      const double rel_ref = block_rel(x_si(xt), want);
      const double rel_fl = block_rel(x_si(m.x), x_si(xt));
      // Flight: Y = X' - E carries E's rounding (nine products at B2, 4.5 LSB of B2, at most 18
      // LSB of X's B0 words after the shift down, E <= X) and the shift's half LSB; C* Y and
      // C* Y C*^T add three DMPRs each (1.5 LSB), the shifts into the new exponent 0.5 LSB each,
      // and the NORM moves the LSB by up to 2^2: (18.5 + 1.5 + 1.5 + 1) x 4 LSB, relative to the
      // group's diagonal (>= 1/64 of the unit). Y's error reaches the new velocity block through
      // C* ... C*^T at the size of C* X'_rr C*^T, not of C* Y C*^T + E_vv: that ratio (amp)
      // multiplies the allowance.
      rv::M3<R> xrr, cxc;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) xrr(a, b) = x_before(a, b);
      cxc = fx::mxm(fx::mxm(c_si(ct), xrr), fx::transpose(c_si(ct)));
      double vv = 0;
      for (int a = 3; a < 6; ++a) vv = std::max(vv, want(a, a));
      const double amp = std::max(1.0, max_abs(cxc) / vv);
      const double allow_fl = (18.5 + 1.5 + 1.5 + 1) * 4 * kLsb0 * 64 * amp;
      std::printf("%2d min, k %.1f: twin - double %.1e, flight - twin %.2e (allowed %.2e, amp %.1f)\n", minutes, k, rel_ref,
                  rel_fl, allow_fl, amp);
      EXPECT_LT(rel_fl, allow_fl);
      worst_ref = std::max(worst_ref, rel_ref);
      worst_fl = std::max(worst_fl, rel_fl / allow_fl);
    }
  std::printf("X after a correction: twin - double %.1e (allowed 1e-9), flight - twin at most %.2f of its allowance\n",
              worst_ref, worst_fl);
  EXPECT_LT(worst_ref, 1e-9);
}

namespace {
// One decision on the three instances from the same words, and the flight's error budget.
struct DecisionCase {
  rv::SvcDecision<R> want;   // svc.hpp on the twin's words in SI
  wd::SvcWords<R> twin;
  wd::SvcWords<F> fl;
  double delu_t, delv_t, delu_f, delv_f;  // (m/s)^2
  double allow_u, allow_v;                // the flight's allowances, (m/s)^2
  double margin() const { return std::fabs(want.ratio * want.ratio / 0.09 - 1); }
  double band() const { return allow_u / delu_t + allow_v / delv_t; }  // ratio^2's relative allowance
};
DecisionCase decide_all(const Moment& m) {
  DecisionCase d;
  const rv::WsMat<R> wt = w_twin(m.nav.root_scaled());
  const wd::Scales sc = m.nav.scales();
  const wd::XMat<R> xt = twin_of<R>(m.x);
  const auto ct = cs_twin<R>(m.cs);
  d.want = rv::svc_decide<R>(c_si(ct), e6_si(wt, sc), x_si(xt), 0.3);
  d.twin = wd::svc_decide<R>(ct, wt, sc, xt, 0.09);
  (void)fx::bov();
  d.fl = wd::svc_decide<F>(m.cs, m.nav.root_scaled(), sc, m.x, F::q<0>(0.09));
  EXPECT_FALSE(fx::bov());
  d.delu_t = d.twin.delu * std::ldexp(1.0, 2 * d.twin.exp_u) * 1e4;
  d.delv_t = d.twin.delv * std::ldexp(1.0, 2 * d.twin.exp_v - 3) * 1e4;
  d.delu_f = d.fl.delu.to_double() * std::ldexp(1.0, 2 * d.fl.exp_u) * 1e4;
  d.delv_f = d.fl.delv.to_double() * std::ldexp(1.0, 2 * d.fl.exp_v - 3) * 1e4;
  // The flight's error budget (word_svc.hpp's scales): DELU from B W's elements (C*'s
  // mantissa >= 1/8, W's NORMed rows >= 1/4, four DMPRs and a shift each: 2^-24 relative, twice
  // in a square) and its B3 sum's 27 roundings (27 x 2^-26 of the unit 2^(2 exp_u)). The trace's
  // second pass on B1 (LSB 2^-27, half an LSB a rounding): four DMPRs in each G_a x8 element and
  // one in its product with G_a (the element below 1/2, G below 1: at most 2.5 LSB of B1 each,
  // 16 of them) and the 12 entries of G rounded by their shift (2^-29 each, through |G x8| <=
  // 1/2 twice): 2 x 40 + 8 half-LSBs, of the unit 2^(2 exp_v - 3); DELU's shift into it half an
  // LSB more.
  const double u_unit = std::ldexp(1.0, 2 * d.twin.exp_u) * 1e4, v_unit = std::ldexp(1.0, 2 * d.twin.exp_v - 3) * 1e4;
  d.allow_u = 2 * std::ldexp(1.0, -24) * d.delu_t + 27 * std::ldexp(1.0, -26) * u_unit;
  d.allow_v = (80 + 8 + 1) * std::ldexp(1.0, -28) * v_unit + d.allow_u;
  return d;
}
}  // namespace

// DELU, DELV and the decision: the twin against svc.hpp's svc_decide (exact algebra), the flight
// against the twin, and the flight's decision the same as the double one away from the threshold;
// the MCTs of one decision counted.
TEST(RndzSvcWords, DecisionAgainstDoubleAndItsCost) {
  const auto ratio2_f = F::q<0>(0.09);
  double worst_ref = 0, worst_fl = 0, worst_ratio_ref = 0, worst_ratio_fl = 0;
  int cases = 0, decided_same = 0, near = 0, applied = 0;
  for (int minutes : {5, 15, 25, 35, 45})
    for (double k : {1.0, 0.7, 0.5, 0.35, 0.25, 0.18, 0.12, 0.08, 0.05}) {
      const std::int32_t tgo = 3000 - 60 * minutes;
      const DecisionCase d = decide_all(moment(minutes, k, tgo));
      const auto& want = d.want;
      const auto& twin = d.twin;
      const auto& fl = d.fl;
      worst_ref = std::max({worst_ref, std::fabs(d.delu_t / want.delu - 1), std::fabs(d.delv_t / want.delv - 1)});
      if (want.ratio < 100) worst_ratio_ref = std::max(worst_ratio_ref, std::fabs(twin.ratio / want.ratio - 1));
      EXPECT_EQ(twin.apply, want.apply);
      EXPECT_LT(std::fabs(d.delu_f - d.delu_t), d.allow_u) << minutes << " min, k " << k;
      EXPECT_LT(std::fabs(d.delv_f - d.delv_t), d.allow_v) << minutes << " min, k " << k;
      worst_fl = std::max({worst_fl, std::fabs(d.delu_f - d.delu_t) / d.allow_u, std::fabs(d.delv_f - d.delv_t) / d.allow_v});
      // The downlink's ratio: the two words' allowances, halved by the square root, and its B7 LSB.
      const double allow_ratio = 0.5 * d.band() * want.ratio + std::ldexp(1.0, -21);
      if (want.ratio < 100) {
        EXPECT_LT(std::fabs(fl.ratio.to_double() - twin.ratio), allow_ratio);
        worst_ratio_fl = std::max(worst_ratio_fl, std::fabs(fl.ratio.to_double() - twin.ratio) / allow_ratio);
      }
      ++cases;
      // Away from the threshold: DELU / DELV within those allowances of the double's cannot cross
      // 0.09 when the double's is further than that from it.
      if (d.margin() > d.band()) {
        EXPECT_EQ(fl.apply, want.apply) << minutes << " min, k " << k;
        decided_same += fl.apply == want.apply;
      } else {
        ++near;
      }
      applied += want.apply;
      if (k == 1.0 || k == 0.12)
        std::printf("%2d min, k %.2f: DELU %.4e DELV %.4e (m/s)^2, ratio double %.6f twin %.6f flight %.6f, apply %d/%d\n",
                    minutes, k, want.delu, want.delv, want.ratio, twin.ratio, fl.ratio.to_double(), want.apply, fl.apply);
    }
  std::printf("decision: %d cases (%d applied), twin - double DELU/DELV %.1e, ratio %.1e; flight - twin at most %.2f of "
              "its allowance (ratio %.2f); flight's decision the same in %d of %d away from the threshold (%d near)\n",
              cases, applied, worst_ref, worst_ratio_ref, worst_fl, worst_ratio_fl, decided_same, cases - near, near);
  EXPECT_LT(worst_ref, 1e-9);
  EXPECT_LT(worst_ratio_ref, 1e-9);
  EXPECT_GT(applied, 0);
  EXPECT_LT(applied, cases);

  // The cost of one decision on FlightArith, at T_A - t = 3000, 1000 and 100 s: C*, X' over the
  // minute, DELU/DELV and the test, and X's update when it applies.
  for (std::int32_t tgo : {3000, 1000, 100}) {
    Moment m = moment(5, 0.3, tgo);
    lgc::CycleMeter c_meter, x_meter, d_meter, u_meter;
    wd::CStar<F> cs;
    {
      lgc::mct::Scope scope(c_meter);
      cs = wd::c_star<F>(pos<F>(m.s), vel<F>(m.s), tgo * 100, mu_word<F>());
    }
    {
      lgc::mct::Scope scope(x_meter);
      wd::extrapolate_x<F>(m.x, pos<F>(m.s), vel<F>(m.s), 6000, mu_word<F>());
    }
    {
      lgc::mct::Scope scope(d_meter);
      (void)wd::svc_decide<F>(cs, m.nav.root_scaled(), m.nav.scales(), m.x, ratio2_f);
    }
    {
      lgc::mct::Scope scope(u_meter);
      wd::update_x_after_correction<F>(m.x, m.nav.root_scaled(), m.nav.scales(), cs);
    }
    // C* carried instead (CStarRows over the minute, then the inverse): what P20 would run.
    lgc::CycleMeter r_meter;
    {
      auto rows = wd::c_star_rows<F>(wd::phi_columns<F>(pos<F>(m.s), vel<F>(m.s), (tgo + 60) * 100, mu_word<F>()),
                                     (tgo + 60) * 100);
      lgc::mct::Scope scope(r_meter);
      wd::advance<F>(rows, pos<F>(m.s), vel<F>(m.s), 6000, mu_word<F>());
      (void)wd::c_star_from_columns<F>(wd::columns<F>(rows));
    }
    const long long carried = r_meter.used() + x_meter.used() + d_meter.used();
    std::printf("MCT of one SVC decision with C* carried, T_A - t %4d s: C* %lld; total %lld (%.2f s of LGC time, "
                "%.1f %% of the minute)\n",
                tgo, static_cast<long long>(r_meter.used()), carried, carried * lgc::kMctSeconds,
                100 * carried * lgc::kMctSeconds / 60);
    const long long total = c_meter.used() + x_meter.used() + d_meter.used();
    std::printf("MCT of one SVC decision, T_A - t %4d s: C* %lld, X' over 60 s %lld, DELU/DELV and the test %lld; "
                "total %lld (%.2f s of LGC time); X's update after a correction %lld\n",
                tgo, static_cast<long long>(c_meter.used()), static_cast<long long>(x_meter.used()),
                static_cast<long long>(d_meter.used()), total, total * lgc::kMctSeconds,
                static_cast<long long>(u_meter.used()));
    EXPECT_GT(c_meter.used(), 0);
    EXPECT_GT(d_meter.used(), 0);
  }
}

// At the threshold: E_LEM's size k (the marks' work) set by bisection so that the double's
// (DELU / DELV) / 0.09 - 1 is +-1e-3 .. +-1e-7 (30 minutes after injection, T_A - t = 1200 s).
// The flight must decide as the double does wherever that margin exceeds the flight's own
// allowance on DELU / DELV (the band); inside the band either answer is the words' own.
TEST(RndzSvcWords, DecisionAtTheThreshold) {
  const int minutes = 30;
  const std::int32_t tgo = 3000 - 60 * minutes;
  auto signed_margin = [&](double k) {
    const DecisionCase d = decide_all(moment(minutes, k, tgo));
    return d.want.ratio * d.want.ratio / 0.09 - 1;
  };
  int checked = 0, inside = 0;
  double band = 0;
  for (double target : {1e-3, -1e-3, 1e-4, -1e-4, 1e-5, -1e-5, 1e-6, -1e-6, 1e-7, -1e-7}) {
    double lo = 0.2, hi = 2.0;  // margin(lo) < target < margin(hi): the ratio grows with k
    ASSERT_LT(signed_margin(lo), target);
    ASSERT_GT(signed_margin(hi), target);
    for (int i = 0; i < 60 && hi - lo > 1e-12; ++i) {
      const double mid = 0.5 * (lo + hi);
      (signed_margin(mid) < target ? lo : hi) = mid;
    }
    const DecisionCase d = decide_all(moment(minutes, hi, tgo));
    band = d.band();
    const double got = (d.delu_f / d.delv_f) / 0.09 - 1;
    std::printf("k %.9f: double margin %+.2e, flight %+.2e (band %.1e), apply double %d flight %d\n", hi, d.margin() *
                (d.want.apply ? -1 : 1), got, band, d.want.apply, d.fl.apply);
    if (d.margin() > d.band()) {
      EXPECT_EQ(d.fl.apply, d.want.apply) << target;
      ++checked;
    } else {
      ++inside;
    }
  }
  std::printf("at the threshold: %d decisions outside the band (%.1e of DELU / DELV) the same as the double's, %d inside\n",
              checked, band, inside);
  EXPECT_GE(checked, 6);
}
