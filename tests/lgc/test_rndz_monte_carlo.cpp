// Monte Carlo of the rendezvous navigation (R-446 7.2.2-7.2.3) on an ascent-like LEM/CSM coast
// with Fig. 7.27's initial covariance, radar accuracy and angle bias. The truth (two-body RK4,
// radar from the truth geometry, Box-Muller noise) is test_rndz_truth.hpp, independent of the
// code. Checks: normalized estimation error squared within its chi-square band, bias estimates
// converging on the true 5 mr, and the SVC's DELU/DELV (Fig. 7.13) equal to the Monte Carlo mean
// squared correction uncertainty and estimated correction.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "lgc/rendezvous/navigator.hpp"
#include "test_rndz_case.hpp"

namespace rv = lgc::rendezvous;
using R = lgc::fixed::RefArith;
using rndz_truth::kFtToM;
using rndz_truth::S6;

namespace {

using namespace rndz_case;

// Lower Cholesky factor and e^T M^-1 e, written here independently of the code's cholesky.
template <int N>
double nees(const double (&m)[N][N], const double (&e)[N]) {
  double l[N][N] = {};
  for (int c = 0; c < N; ++c) {
    double d = m[c][c];
    for (int k = 0; k < c; ++k) d -= l[c][k] * l[c][k];
    l[c][c] = std::sqrt(d);
    for (int r = c + 1; r < N; ++r) {
      double s = m[r][c];
      for (int k = 0; k < c; ++k) s -= l[r][k] * l[c][k];
      l[r][c] = s / l[c][c];
    }
  }
  double y[N], q = 0;
  for (int r = 0; r < N; ++r) {
    double s = e[r];
    for (int k = 0; k < r; ++k) s -= l[r][k] * y[k];
    y[r] = s / l[r][r];
    q += y[r] * y[r];
  }
  return q;
}

struct RunOut {
  double nees_at[kMarks];       // 8-state NEES after each mark time (range-rate bias slot dropped)
  double bias_err_mr[2];        // final angle-bias estimate errors
  double bias_sd_mr[2];         // their filter standard deviations
  double dv_est[3], dv_err[3];  // B dx-hat and B (dx-hat - dx) at the last mark (SVC check)
  rv::SvcDecision<R> svc;
  double x_pre[6], x_post[6];    // diagonal of X before and after applying the estimated correction
  double dx_pre[6], dx_post[6];  // the true deviation from the original reference, before and after
};

// One seed. bias_truth_mr < 0 draws the angle biases from (E_BIAS)_0 (NEES runs); otherwise both
// angle biases are that value (Fig. 7.27's 5 mr).
RunOut run(const Geometry& geo, std::uint64_t seed, double bias_truth_mr, rv::CovForm form) {
  rndz_truth::Normal n(seed);
  const rv::M6<R> e0 = fig727_e_lem0();
  // Initial error drawn from (E_LEM)_0 (per axis: a 2x2 position/velocity block).
  S6 lem = geo.lem0;
  for (int a = 0; a < 3; ++a) {
    const double sp = std::sqrt(e0(a, a)), rho = e0(a, 3 + a) / (sp * std::sqrt(e0(3 + a, 3 + a)));
    const double z1 = n(), z2 = n();
    lem[a] += sp * z1;
    lem[3 + a] += std::sqrt(e0(3 + a, 3 + a)) * (rho * z1 + std::sqrt(1 - rho * rho) * z2);
  }
  double bias_rev[3] = {0, 0, 0};
  for (int c = 1; c < 3; ++c) bias_rev[c] = (bias_truth_mr < 0 ? 10.0 * n() : bias_truth_mr) * kRevPerMr;

  rv::NavState<R> s0;
  s0.r_lem_m = {{geo.lem0[0], geo.lem0[1], geo.lem0[2]}};
  s0.v_lem_mps = {{geo.lem0[3], geo.lem0[4], geo.lem0[5]}};
  rv::Navigator<R> nav({rndz_truth::kMu, form, 10.0}, s0, e0, fig727_e_bias0());

  S6 csm = geo.csm0, nominal = geo.lem0;
  RunOut out{};
  for (int k = 0; k < kMarks; ++k) {
    lem = rndz_truth::propagate(lem, kMark, rndz_truth::kMu, 60);
    csm = rndz_truth::propagate(csm, kMark, rndz_truth::kMu, 60);
    nominal = rndz_truth::propagate(nominal, kMark, rndz_truth::kMu, 60);
    nav.extrapolate(kMark);
    const auto m = rndz_truth::radar(lem, csm, geo.axes);
    EXPECT_GT(std::cos(m.theta_rad), 0.2) << "geometry left the asin branch";
    const rv::CsmState<R> cm{{{csm[0], csm[1], csm[2]}}, {{csm[3], csm[4], csm[5]}}};
    // Fig. 7.27 radar: 0.33% range rate, 1 mr random + bias angles; the three marks of one time
    // processed one at a time (7.2.2).
    const double sd_rdot = 0.0033 * std::abs(m.range_rate_mps);
    nav.mark(rv::Meas::RangeRate, m.range_rate_mps + sd_rdot * n(), sd_rdot * sd_rdot, cm, geo.frame, 0);
    const double sd_ang = kRevPerMr;
    nav.mark(rv::Meas::Beta, m.beta_rad / rndz_truth::kRadPerRev + bias_rev[1] + sd_ang * n(), sd_ang * sd_ang, cm,
             geo.frame, 1);
    nav.mark(rv::Meas::Theta, m.theta_rad / rndz_truth::kRadPerRev + bias_rev[2] + sd_ang * n(), sd_ang * sd_ang, cm,
             geo.frame, 2);

    const auto& st = nav.state();
    const rv::M9<R> e = nav.covariance();
    double err[9];
    for (int c = 0; c < 3; ++c) {
      err[c] = st.r_lem_m[c] - lem[c];
      err[3 + c] = st.v_lem_mps[c] - lem[3 + c];
      err[6 + c] = st.bias[c] - bias_rev[c];
    }
    // Drop slot 6 (range-rate bias, zero variance in Fig. 7.27).
    const int idx[8] = {0, 1, 2, 3, 4, 5, 7, 8};
    double m8[8][8], e8[8];
    for (int a = 0; a < 8; ++a) {
      e8[a] = err[idx[a]];
      for (int b = 0; b < 8; ++b) m8[a][b] = e(idx[a], idx[b]);
    }
    out.nees_at[k] = nees<8>(m8, e8);
    if (k == kMarks - 1) {
      for (int c = 0; c < 2; ++c) {
        out.bias_err_mr[c] = err[7 + c] / kRevPerMr;
        out.bias_sd_mr[c] = std::sqrt(e(7 + c, 7 + c)) / kRevPerMr;
      }
      // SVC at this time for an arrival 20 min later, C* along the original reference.
      const auto cs = rv::c_star<R>({{nominal[0], nominal[1], nominal[2]}}, {{nominal[3], nominal[4], nominal[5]}},
                                    1200.0, rndz_truth::kMu);
      out.svc = rv::svc_decide<R>(cs, nav.e_lem(), nav.x(), 0.3);
      double dx_hat[6], dx[6];
      for (int c = 0; c < 3; ++c) {
        dx_hat[c] = st.r_lem_m[c] - nominal[c];
        dx_hat[3 + c] = st.v_lem_mps[c] - nominal[3 + c];
        dx[c] = lem[c] - nominal[c];
        dx[3 + c] = lem[3 + c] - nominal[3 + c];
      }
      for (int a = 0; a < 3; ++a) {
        out.dv_est[a] = -dx_hat[3 + a];
        out.dv_err[a] = -(dx_hat[3 + a] - dx[3 + a]);
        for (int c = 0; c < 3; ++c) {
          out.dv_est[a] += cs(a, c) * dx_hat[c];
          out.dv_err[a] += cs(a, c) * (dx_hat[c] - dx[c]);
        }
      }
      // Apply the estimated correction, perfectly executed: the truth and the estimate both get
      // it; X follows Fig. 7.11.
      for (int a = 0; a < 6; ++a) {
        out.x_pre[a] = nav.x()(a, a);
        out.dx_pre[a] = dx[a];
        out.dx_post[a] = dx[a] + (a >= 3 ? out.dv_est[a - 3] : 0.0);
      }
      nav.apply_velocity_correction({{out.dv_est[0], out.dv_est[1], out.dv_est[2]}}, cs);
      for (int a = 0; a < 6; ++a) out.x_post[a] = nav.x()(a, a);
    }
  }
  return out;
}

constexpr int kSeeds = 200;

TEST(RndzMonteCarlo, NormalizedErrorSquaredIsChiSquareAndSvcMatchesTheEnsemble) {
  const Geometry geo = make_geometry();
  std::vector<RunOut> runs;
  for (int s = 0; s < kSeeds; ++s) runs.push_back(run(geo, 1000 + s, -1.0, rv::CovForm::W));
  // Mean NEES over seeds: 8 N NEES-bar ~ chi^2(8 N); 99.9% band for N = 200 is 8 +/- 3.29 * 4 / sqrt(200).
  const double half = 3.29 * std::sqrt(2.0 * 8) / std::sqrt(double(kSeeds));
  for (int k : {0, 4, 9, 19}) {
    double mean = 0;
    for (const auto& r : runs) mean += r.nees_at[k] / kSeeds;
    std::printf("mark %2d (t = %4.0f s): mean NEES %.2f (band %.2f .. %.2f)\n", k + 1, (k + 1) * kMark, mean, 8 - half,
                8 + half);
    EXPECT_GT(mean, 8 - half) << "mark " << k + 1;
    EXPECT_LT(mean, 8 + half) << "mark " << k + 1;
  }
  // SVC (Fig. 7.13): DELV = E|B dx-hat|^2, DELU = E|B (dx-hat - dx)|^2 over the ensemble; both
  // are means of squares of ~3 normals, so 200 seeds measure them to ~10% (1 sigma).
  double mc_delv = 0, mc_delu = 0, delv = 0, delu = 0;
  for (const auto& r : runs) {
    for (int a = 0; a < 3; ++a) {
      mc_delv += r.dv_est[a] * r.dv_est[a] / kSeeds;
      mc_delu += r.dv_err[a] * r.dv_err[a] / kSeeds;
    }
    delv += r.svc.delv / kSeeds;  // the same in every run up to the estimated-trajectory spread
    delu += r.svc.delu / kSeeds;
  }
  std::printf("DELV %.3f vs ensemble %.3f (m/s)^2; DELU %.4f vs ensemble %.4f; sqrt(DELU/DELV) %.3f\n", delv, mc_delv,
              delu, mc_delu, std::sqrt(delu / delv));
  EXPECT_NEAR(mc_delv / delv, 1.0, 0.3);
  EXPECT_NEAR(mc_delu / delu, 1.0, 0.3);

  // X (the covariance of the true deviations, Figs. 7.5, 7.11) against the ensemble, before and
  // after the correction: traces of the position and velocity blocks (sums of 3 variances; 200
  // seeds measure each to ~10%).
  for (int when = 0; when < 2; ++when) {
    double x_tr[2] = {}, mc_tr[2] = {};
    for (const auto& r : runs)
      for (int a = 0; a < 6; ++a) {
        const double d = when ? r.dx_post[a] : r.dx_pre[a];
        x_tr[a / 3] += (when ? r.x_post[a] : r.x_pre[a]) / kSeeds;
        mc_tr[a / 3] += d * d / kSeeds;
      }
    std::printf("X %s correction: position trace %.4g vs ensemble %.4g m^2, velocity trace %.4g vs %.4g (m/s)^2\n",
                when ? "after " : "before", x_tr[0], mc_tr[0], x_tr[1], mc_tr[1]);
    EXPECT_NEAR(mc_tr[0] / x_tr[0], 1.0, 0.3);
    EXPECT_NEAR(mc_tr[1] / x_tr[1], 1.0, 0.3);
  }
}

TEST(RndzMonteCarlo, AngleBiasesConvergeOnTheTrue5Mr) {
  const Geometry geo = make_geometry();
  constexpr int kN = 100;
  double mean_err[2] = {}, ms_err[2] = {}, sd[2] = {};
  for (int s = 0; s < kN; ++s) {
    const RunOut r = run(geo, 5000 + s, 5.0, rv::CovForm::W);
    for (int c = 0; c < 2; ++c) {
      mean_err[c] += r.bias_err_mr[c] / kN;
      ms_err[c] += r.bias_err_mr[c] * r.bias_err_mr[c] / kN;
      sd[c] += r.bias_sd_mr[c] / kN;
    }
  }
  for (int c = 0; c < 2; ++c) {
    const double rms = std::sqrt(ms_err[c]);
    std::printf("%s bias: true 5 mr, prior sd 10 mr; after 20 min mean error %.2f mr, rms %.2f mr, filter sd %.2f mr\n",
                c == 0 ? "beta " : "theta", mean_err[c], rms, sd[c]);
    EXPECT_LT(sd[c], 5.0);                                   // converged well inside the 10 mr prior
    EXPECT_LT(std::abs(mean_err[c]), 4 * sd[c] / std::sqrt(double(kN)));  // unbiased
    EXPECT_GT(rms / sd[c], 0.75);                              // errors as large as the filter says
    EXPECT_LT(rms / sd[c], 1.3);                               // and no larger
  }
}

TEST(RndzMonteCarlo, EFormAndWFormGiveTheSameEstimate) {
  const Geometry geo = make_geometry();
  const RunOut e = run(geo, 77, 5.0, rv::CovForm::E);
  const RunOut w = run(geo, 77, 5.0, rv::CovForm::W);
  for (int k = 0; k < kMarks; ++k) EXPECT_NEAR(e.nees_at[k], w.nees_at[k], 1e-6 * (1 + w.nees_at[k]));
  for (int c = 0; c < 2; ++c) EXPECT_NEAR(e.bias_err_mr[c], w.bias_err_mr[c], 1e-6);
}

}  // namespace
