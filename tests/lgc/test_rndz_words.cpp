// P20's navigation on the LGC's words (lgc/rendezvous/word_*.hpp): each piece against a second
// method (the double forms of measurement.hpp and transition.hpp, Eigen's gimbal matrix, a
// two-body truth), and the flight instance against its own double twin within what the words'
// LSBs allow.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <random>

#include "lgc/fixed/ovfind.hpp"
#include "lgc/rendezvous/filter.hpp"
#include "lgc/rendezvous/measurement.hpp"
#include "lgc/rendezvous/transition.hpp"
#include "lgc/rendezvous/navigator.hpp"
#include "lgc/rendezvous/word_navigator.hpp"
#include "lgc/rendezvous/word_readout.hpp"
#include "test_rndz_case.hpp"
#include "test_word_states.hpp"

namespace fx = lgc::fixed;
namespace dim = fx::dim;
namespace wd = lgc::rendezvous::word;
using namespace rndz_case;
using F = fx::FlightArith;

namespace {

constexpr double kU1 = 1.0 / (1 << 27);  // B1 DP LSB

using word_states::pos;
using word_states::rounded;
using word_states::vel;

// A LEM/CSM pair at a given range along the Fig. 7.26-like geometry (the CSM ahead and above).
void pair_at(double range_m, S6& lem, S6& csm) {
  const Geometry g = make_geometry();
  lem = g.lem0;
  const double rl = std::hypot(lem[0], lem[1]);
  // The CSM on the LEM's local horizontal/up mix, 0.2 of the range out of plane, moving 30 m/s
  // relative.
  const double d[3] = {0.3 * range_m, 0.93 * range_m, 0.2 * range_m};
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  csm = lem;
  for (int c = 0; c < 3; ++c) csm[c] += d[c] * range_m / n;
  csm[3] += -20.0;
  csm[4] += 12.0 * rl / rl;
  csm[5] += 3.0;
}

template <class A>
struct BVec {
  double pos[3], vel[3];
};
// The b-vector of the word geometry in SI per unit of the state (m, m/s), from its blocks.
template <class A>
BVec<A> b_si(const wd::Geometry<A>& g, bool rdot) {
  BVec<A> b{};
  for (int c = 0; c < 3; ++c) {
    b.pos[c] = A::value(g.pos.m[c]) * std::ldexp(1.0, g.pos.exp) * (rdot ? 100.0 : 1.0);
    b.vel[c] = g.has_vel ? A::value(g.vel.m[c]) * std::ldexp(1.0, g.vel.exp) : 0.0;
  }
  return b;
}

rv::MeasFrame<R> frame_of(const wd::Frame<R>& f) { return {f.i, f.j, f.k}; }

}  // namespace

// The word geometry's double instance against measurement.hpp's Fig. 7.8 forms (written
// independently, from R_CL and V_CL in SI), from 150 m to 700 km.
TEST(RndzWords, GeometryMatchesFig78) {
  for (double range : {152.4, 1.0e3, 4.2e4, 3.0e5, 7.0e5}) {
    S6 lem, csm;
    pair_at(range, lem, csm);
    const auto f = wd::mark_frame<R>(pos<R>(csm) - pos<R>(lem), pos<R>(csm), vel<R>(csm));
    const rv::NavState<R> s{{{lem[0], lem[1], lem[2]}}, {{lem[3], lem[4], lem[5]}}, {0, 0, 0}};
    const rv::CsmState<R> cm{{{csm[0], csm[1], csm[2]}}, {{csm[3], csm[4], csm[5]}}};
    for (auto t : {rv::Meas::Range, rv::Meas::RangeRate, rv::Meas::Beta, rv::Meas::Theta}) {
      const auto g = wd::geometry<R>(t, pos<R>(lem), vel<R>(lem), pos<R>(csm), vel<R>(csm), f);
      const auto ref = rv::geometry<R>(t, s, cm, frame_of(f), -1);
      const auto b = b_si<R>(g, t == rv::Meas::RangeRate);
      double scale = 0;
      for (int c = 0; c < 6; ++c) scale = std::max(scale, std::fabs(ref.b(c, 0)));
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(b.pos[c], ref.b(c, 0), 1e-12 * scale) << range << " m, type " << static_cast<int>(t);
        EXPECT_NEAR(b.vel[c], ref.b(3 + c, 0), 1e-12 * scale) << range << " m, type " << static_cast<int>(t);
      }
      switch (t) {
        case rv::Meas::Range: EXPECT_NEAR(g.range, ref.q_hat, 1e-9 * range); break;
        case rv::Meas::RangeRate: EXPECT_NEAR(g.rdot_hat * 100, ref.q_hat, 1e-9); break;
        case rv::Meas::Beta: EXPECT_NEAR(g.beta_hat, ref.q_hat, 1e-12); break;
        case rv::Meas::Theta: EXPECT_NEAR(g.theta_hat, ref.q_hat, 1e-12); break;
        default: break;
      }
    }
  }
}

// The flight instance against its twin on the same words: the b blocks within 32 LSB of their
// B1 mantissas (UNIT, SQRT, a DDV and a few DMPR each round once) plus, for the range rate, what
// V_perp's word carries; q-hat within 4 LSB of its word.
TEST(RndzWords, FlightGeometryWithinItsWords) {
  for (double range : {152.4, 1.0e3, 4.2e4, 3.0e5, 7.0e5}) {
    S6 lem, csm;
    pair_at(range, lem, csm);
    lem = rounded(lem);
    csm = rounded(csm);
    const auto ff = wd::mark_frame<F>(pos<F>(csm) - pos<F>(lem), pos<F>(csm), vel<F>(csm));
    const auto fr = wd::mark_frame<R>(pos<R>(csm) - pos<R>(lem), pos<R>(csm), vel<R>(csm));
    for (auto t : {rv::Meas::Range, rv::Meas::RangeRate, rv::Meas::Beta, rv::Meas::Theta}) {
      const auto gf = wd::geometry<F>(t, pos<F>(lem), vel<F>(lem), pos<F>(csm), vel<F>(csm), ff);
      const auto gr = wd::geometry<R>(t, pos<R>(lem), vel<R>(lem), pos<R>(csm), vel<R>(csm), fr);
      ASSERT_EQ(gf.pos.exp, gr.pos.exp) << range;
      double worst = 0;
      for (int c = 0; c < 3; ++c) {
        worst = std::max(worst, std::fabs(gf.pos.m[c].to_double() - gr.pos.m[c]));
        if (gr.has_vel) worst = std::max(worst, std::fabs(gf.vel.m[c].to_double() - gr.vel.m[c]));
      }
      // The range rate's position part is V_perp / R with V_perp = V_CL - u (u . V_CL) formed on
      // VN's B7 word: its rounding (a few 2^-21 m/cs) is a relative error of the block.
      double allow = 32 * kU1;
      if (t == rv::Meas::RangeRate) {
        double vp = 0;
        const double rdot = gr.rdot_hat;
        for (int c = 0; c < 3; ++c) vp += std::pow((csm[3 + c] - lem[3 + c]) / 100 - ff.i[c].to_double() * rdot, 2);
        allow += 4 * std::ldexp(1.0, -21) / std::sqrt(vp);
      }
      std::printf("range %9.1f m type %d: b mantissa |flight - twin| = %.1f LSB (allowance %.1f)\n", range, static_cast<int>(t),
                  worst / kU1, allow / kU1);
      EXPECT_LT(worst, allow) << range << " m, type " << static_cast<int>(t);
      EXPECT_NEAR(gf.range.to_double(), gr.range, 4 * wd::Range<F>::lsb());
      EXPECT_NEAR(gf.rdot_hat.to_double(), gr.rdot_hat, 4 * wd::RangeRate<F>::lsb());
      EXPECT_NEAR(gf.beta_hat.to_double(), gr.beta_hat, 4 * wd::Ang<F>::lsb() + 2e-9);
      EXPECT_NEAR(gf.theta_hat.to_double(), gr.theta_hat, 4 * wd::Ang<F>::lsb() + 2e-9);
    }
  }
}

// The line of sight from the counters against Eigen's gimbal matrix (p20_common.hpp's
// body_to_sm, the formula P20 used in double), REFSMMAT an arbitrary rotation.
TEST(RndzWords, MeasuredLineOfSightMatchesGimbalMatrix) {
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> counts(-16000, 16000);
  const Eigen::Matrix3d refsmmat =
      (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(-1.1, Eigen::Vector3d::UnitX())).toRotationMatrix();
  F::M<1> rf;
  R::M<1> rr;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      rf.a[i][j] = F::q<1>(refsmmat(i, j));
      rr.a[i][j] = rf.a[i][j].to_double();
    }
  double worst_f = 0, worst_r = 0;
  for (int trial = 0; trial < 200; ++trial) {
    std::int32_t cdu[5];
    for (auto& c : cdu) c = counts(rng);
    const auto rad = [](std::int32_t c) { return c * 2 * std::numbers::pi / 32768.0; };
    const double sh = rad(cdu[0]), tr = rad(cdu[1]);
    const Eigen::Vector3d l_nb(std::sin(sh) * std::cos(tr), -std::sin(tr), std::cos(sh) * std::cos(tr));
    const Eigen::Matrix3d c_bs = (Eigen::AngleAxisd(rad(cdu[3]), Eigen::Vector3d::UnitY()) *
                                  Eigen::AngleAxisd(rad(cdu[4]), Eigen::Vector3d::UnitZ()) *
                                  Eigen::AngleAxisd(rad(cdu[2]), Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
    Eigen::Matrix3d rm;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rm(i, j) = rr.a[i][j];
    const Eigen::Vector3d want = rm.transpose() * (c_bs * l_nb);
    const auto lf = wd::measured_los<F>(cdu, rf);
    const auto lr = wd::measured_los<R>(cdu, rr);
    for (int c = 0; c < 3; ++c) {
      worst_r = std::max(worst_r, std::fabs(lr[c] - want[c]));
      worst_f = std::max(worst_f, std::fabs(lf[c].to_double() - want[c]));
    }
  }
  std::printf("line of sight: twin %.2e, flight %.1f LSB (B1) from the gimbal matrix\n", worst_r, worst_f / kU1);
  EXPECT_LT(worst_r, 1e-12);
  // REFSMMAT rounded to B1 is what both see; the flight chain: 2 SIN/COS pairs' products, three
  // rotations (2 DMPR + DAD per component each) and a VXM: 64 LSB.
  EXPECT_LT(worst_f, 64 * kU1);
}

namespace {
// A W_s from Fig. 7.27's (E_LEM)_0 on the navigator's initial scales.
template <class A>
lgc::rendezvous::WsMat<A> w0_scaled(const wd::Scales& sc) {
  rv::M9<R> e;
  const auto a = fig727_e_lem0();
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) e(i, j) = a(i, j) * (i >= 3 ? 1e-2 : 1.0) * (j >= 3 ? 1e-2 : 1.0);  // m, m/cs
  for (int i = 6; i < 9; ++i) e(i, i) = std::pow(std::ldexp(1.0, sc.bias[i - 6]) * 0.1, 2);
  const rv::M9<R> l = rv::cholesky<R, 9>(e);
  lgc::rendezvous::WsMat<A> w;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) w(i, j) = A::template q<0>(l(i, j) / std::ldexp(1.0, sc.state(i)));
  return w;
}
}  // namespace

// W's columns integrated as deviation vectors (word_extrapolation.hpp) against P W with the RK4
// transition matrix of transition.hpp (a different integrator, double), over a 60 s mark
// interval; the state against a two-body RK4 truth. Then the flight instance against its twin.
TEST(RndzWords, ExtrapolationMatchesRk4TransitionMatrix) {
  const Geometry g = make_geometry();
  const S6 lem = rounded(g.lem0);
  const wd::Scales sc;
  const auto mu_r = R::q<30, lgc::orbit::MuDim>(rndz_truth::kMu * 1e-4);
  const auto mu_f = F::q<30, lgc::orbit::MuDim>(rndz_truth::kMu * 1e-4);
  for (std::int32_t dt_cs : {6000, 16200}) {
    auto rr = pos<R>(lem);
    auto vr = vel<R>(lem);
    auto wr = w0_scaled<R>(sc);
    const auto w0 = wr;
    wd::extrapolate<R>(rr, vr, wr, dt_cs, mu_r, sc.pos, sc.vel);
    // RK4 Phi (SI), P_s = D^-1 P D with the state scales in m and m/cs.
    const auto p = rv::propagate<R>({{lem[0], lem[1], lem[2]}}, {{lem[3], lem[4], lem[5]}}, dt_cs / 100.0, rndz_truth::kMu, 1.0);
    double worst_w = 0;
    for (int a = 0; a < 6; ++a)
      for (int c = 0; c < 9; ++c) {
        double sum = 0;
        for (int k = 0; k < 6; ++k) {
          const double unit = (a >= 3 ? 100.0 : 1.0) / (k >= 3 ? 100.0 : 1.0);  // Phi in m, m/s -> m, m/cs
          sum += p.phi(a, k) / unit * std::ldexp(1.0, sc.state(k) - sc.state(a)) * w0(k, c);
        }
        worst_w = std::max(worst_w, std::fabs(sum - wr(a, c)));
      }
    const S6 truth = rndz_truth::propagate(lem, dt_cs / 100.0, rndz_truth::kMu, 1000);
    double dr = 0, dv = 0;
    for (int c = 0; c < 3; ++c) {
      dr = std::max(dr, std::fabs(rr[c] - truth[c]));
      dv = std::max(dv, std::fabs(vr[c] * 100 - truth[3 + c]));
    }
    // The flight instance on the same words.
    auto rf = pos<F>(lem);
    auto vf = vel<F>(lem);
    auto wf = w0_scaled<F>(sc);
    wd::extrapolate<F>(rf, vf, wf, dt_cs, mu_f, sc.pos, sc.vel);
    double dwf = 0, drf = 0;
    for (int a = 0; a < 9; ++a)
      for (int c = 0; c < 9; ++c) dwf = std::max(dwf, std::fabs(wf(a, c).to_double() - wr(a, c)));
    for (int c = 0; c < 3; ++c) drf = std::max(drf, std::fabs(rf[c].to_double() - rr[c]));
    std::printf("dt %d cs: W twin - RK4 P W %.2e (%.1f LSB), state %.2e m %.2e m/s from truth; flight - twin: W %.1f LSB, r %.3f m\n",
                dt_cs, worst_w, worst_w * (1 << 28), dr, dv, dwf * (1 << 28), drf);
    // RK4 in (at most) 30 s steps against RK4 in 1 s steps: RK4's truncation, within 4 LSB of
    // W_s per 60 s.
    EXPECT_LT(worst_w, 4.0 / (1 << 28) * (dt_cs / 6000.0));
    // The state only places G (word_extrapolation.hpp): 10 m moves G by 2e-5 of itself, and W
    // (whose velocity rows change by k h^2 ~ 3e-3 of themselves a minute) by about 1 LSB.
    EXPECT_LT(dr, 10.0);
    EXPECT_LT(dwf, 64.0 / (1 << 28));
    EXPECT_LT(drf, 8 * wd::Range<F>::lsb());
  }
}

namespace {
// W_0 loaded as P20 loads it: Fig. 7.27's (E_LEM)_0 per local axis (its 2x2 blocks' Cholesky
// factors) and the bias sigmas.
template <class A>
wd::InitialW<A> initial_w(const wd::Scales& sc, double angle_bias_mr) {
  const double pp[3] = {6.66e6, 3.28e6, 7.43e6}, pv[3] = {2010.0, 5938.0, 6451.0}, vv[3] = {12.25, 42.25, 43.56};
  const double ft2 = kFtToM * kFtToM;
  wd::InitialW<A> w;
  for (int k = 0; k < 3; ++k) {
    const double a = std::sqrt(pp[k] * ft2), b = pv[k] * ft2 / 100 / a, c = std::sqrt(vv[k] * ft2 / 1e4 - b * b);
    w.a[k] = A::template q<0>(a / std::ldexp(1.0, sc.pos));
    w.b[k] = A::template q<0>(b / std::ldexp(1.0, sc.vel));
    w.c[k] = A::template q<0>(c / std::ldexp(1.0, sc.vel));
  }
  for (int i = 1; i < 3; ++i) w.bias[i] = A::template q<0>(angle_bias_mr * kRevPerMr / std::ldexp(1.0, sc.bias[i]));
  return w;
}
template <class A>
wd::Noise<A> noise() {
  wd::Noise<A> n;
  n.range_rate_frac = A::template q<0>(0.0033);
  n.range_rate_floor = A::template q<0, dim::MPerCs>(kFtToM / 100);
  n.angle_sd = A::template q<0, dim::Rev>(kRevPerMr);
  return n;
}
}  // namespace

// The whole navigator over 40 marks (300 km to about 55 km, Fig. 7.27's radar with 5 mr angle
// biases): the flight instance against its twin fed the same words, and the twin against the
// double Navigator (filter.hpp, measurement.hpp, transition.hpp: E form, RK4 Phi, written apart)
// on the same marks; the estimate against the truth.
TEST(RndzWords, NavigatorFlightAgainstTwinAndTheDoubleNavigator) {
  const Geometry geo = make_geometry();
  rndz_truth::Normal noise_draw(11);
  const wd::Scales sc;
  S6 lem = geo.lem0, csm = geo.csm0;
  // The LEM's truth off the loaded state by Fig. 7.27's sigmas (one draw).
  const rv::M6<R> e0 = fig727_e_lem0();
  for (int a = 0; a < 3; ++a) {
    const double sp = std::sqrt(e0(a, a)), sv = std::sqrt(e0(3 + a, 3 + a)), rho = e0(a, 3 + a) / (sp * sv);
    const double z1 = noise_draw(), z2 = noise_draw();
    lem[a] += sp * z1;
    lem[3 + a] += sv * (rho * z1 + std::sqrt(1 - rho * rho) * z2);
  }
  const S6 est0 = rounded(geo.lem0);
  const auto mu_f = F::q<30, lgc::orbit::MuDim>(rndz_truth::kMu * 1e-4);
  wd::WordNavigator<F> flight(mu_f, pos<F>(est0), vel<F>(est0), initial_w<F>(sc, 5.0));
  wd::WordNavigator<R> twin(mu_f.to_double(), pos<R>(est0), vel<R>(est0), initial_w<R>(sc, 5.0));
  // The double navigator from the same W_0 (E = W W^T in SI).
  rv::M9<R> e9 = wd::covariance_si(twin);
  rv::M6<R> e6;
  rv::M3<R> eb;
  for (int a = 0; a < 6; ++a)
    for (int b = 0; b < 6; ++b) e6(a, b) = e9(a, b);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) eb(a, b) = e9(6 + a, 6 + b);
  rv::Navigator<R> dnav({rndz_truth::kMu, rv::CovForm::E, 10.0}, wd::state_si(twin), e6, eb);
  const double bias = 5.0 * kRevPerMr;
  double worst_dr = 0, worst_sig = 0, worst_twin_double_m = 0;
  lgc::CycleMeter meter_extrapolate, meter_marks, meter_frame;
  for (int k = 0; k < 40; ++k) {
    lem = rndz_truth::propagate(lem, kMark, rndz_truth::kMu, 60);
    csm = rndz_truth::propagate(csm, kMark, rndz_truth::kMu, 60);
    {
      lgc::mct::Scope scope(meter_extrapolate);
      flight.extrapolate(6000);
    }
    twin.extrapolate(6000);
    dnav.extrapolate(60.0);
    // The twin and the double navigator take the flight's estimate and bias estimates before the
    // marks (as P20's twin takes SERVICER's words), so each cycle compares one cycle's arithmetic.
    S6 est;
    for (int c = 0; c < 3; ++c) {
      est[c] = flight.r()[c].to_double();
      est[3 + c] = flight.v()[c].to_double() * 100;
    }
    twin.set_state(pos<R>(est), vel<R>(est));
    twin.set_biases(flight.bias_rdot().to_double(), flight.bias_angle(0).to_double(), flight.bias_angle(1).to_double());
    rv::NavState<R> ds = wd::state_si(flight);
    dnav.set_state(ds);
    const S6 c_w = rounded(csm);
    const auto ff = [&] {
      lgc::mct::Scope scope(meter_frame);
      return wd::mark_frame<F>(pos<F>(c_w) - flight.r(), pos<F>(c_w), vel<F>(c_w));
    }();
    const wd::Frame<R> fr{{{ff.i[0].to_double(), ff.i[1].to_double(), ff.i[2].to_double()}},
                          {{ff.j[0].to_double(), ff.j[1].to_double(), ff.j[2].to_double()}},
                          {{ff.k[0].to_double(), ff.k[1].to_double(), ff.k[2].to_double()}}};
    const rndz_truth::Axes axes{{{fr.i[0], fr.i[1], fr.i[2]}, {fr.j[0], fr.j[1], fr.j[2]}, {fr.k[0], fr.k[1], fr.k[2]}}};
    const auto m = rndz_truth::radar(lem, csm, axes);
    const double sd_rdot = std::hypot(0.0033 * m.range_rate_mps, 1.0 * kFtToM);
    const double q[3] = {m.range_rate_mps + sd_rdot * noise_draw(),
                         m.beta_rad / rndz_truth::kRadPerRev + bias + kRevPerMr * noise_draw(),
                         m.theta_rad / rndz_truth::kRadPerRev + bias + kRevPerMr * noise_draw()};
    const rv::Meas types[3] = {rv::Meas::RangeRate, rv::Meas::Beta, rv::Meas::Theta};
    for (int i = 0; i < 3; ++i) {
      wd::Measured<F> mf;
      mf.type = types[i];
      if (i == 0)
        mf.rdot = F::q<7, dim::MPerCs>(q[0] / 100);
      else
        mf.angle = F::q<0, dim::Rev>(q[i]);
      wd::Measured<R> mr;
      mr.type = types[i];
      mr.rdot = mf.rdot.to_double();
      mr.angle = mf.angle.to_double();
      {
        lgc::mct::Scope scope(meter_marks);
        flight.mark(mf, noise<F>(), pos<F>(c_w), vel<F>(c_w), ff);
      }
      twin.mark(mr, noise<R>(), pos<R>(c_w), vel<R>(c_w), fr);
      const double alpha2 = i == 0 ? std::pow(std::hypot(0.0033 * mr.rdot * 100, kFtToM), 2) : kRevPerMr * kRevPerMr;
      dnav.mark(types[i], i == 0 ? mr.rdot * 100 : mr.angle, alpha2, rv::CsmState<R>{{{c_w[0], c_w[1], c_w[2]}}, {{c_w[3], c_w[4], c_w[5]}}},
                rv::MeasFrame<R>{fr.i, fr.j, fr.k}, i);
    }
    const auto st = wd::state_si(twin), sf = wd::state_si(flight), sd = dnav.state();
    const auto et = wd::covariance_si(twin), ed = dnav.covariance();
    double dr = 0, ddr = 0;
    for (int c = 0; c < 3; ++c) {
      dr += std::pow(st.r_lem_m[c] - sf.r_lem_m[c], 2);
      ddr += std::pow(st.r_lem_m[c] - sd.r_lem_m[c], 2);
    }
    const double sig_t = std::sqrt(et(0, 0) + et(1, 1) + et(2, 2)), sig_d = std::sqrt(ed(0, 0) + ed(1, 1) + ed(2, 2));
    worst_dr = std::max(worst_dr, std::sqrt(dr) / sig_t);
    worst_sig = std::max(worst_sig, std::fabs(sig_t / sig_d - 1));
    worst_twin_double_m = std::max(worst_twin_double_m, std::sqrt(ddr));
    if (k % 8 == 7 || k == 39)
      std::printf("mark %2d: range %6.1f km, sigma %7.1f m (double navigator %7.1f), |flight - twin| %.4f m, |twin - double| %.3f m\n",
                  k + 1, m.range_m / 1e3, sig_t, sig_d, std::sqrt(dr), std::sqrt(ddr));
  }
  const auto sf = wd::state_si(flight);
  const auto ef = wd::covariance_si(flight);
  double err2 = 0;
  for (int c = 0; c < 3; ++c) err2 += std::pow(sf.r_lem_m[c] - lem[c], 2);
  const double sig = std::sqrt(ef(0, 0) + ef(1, 1) + ef(2, 2));
  std::printf("last mark: error %.1f m, sigma %.1f m; worst |flight - twin| %.2e sigma; worst sigma twin / double - 1: %.2e; "
              "worst |twin - double| %.2e m\n",
              std::sqrt(err2), sig, worst_dr, worst_sig, worst_twin_double_m);
  // The cycles the operations charged (docs/lgc-rendezvous.md's duty figures), per mark cycle.
  std::printf("MCT per mark cycle: W and state over 60 s %lld, the axes %lld, three marks %lld\n",
              static_cast<long long>(meter_extrapolate.used() / 40), static_cast<long long>(meter_frame.used() / 40),
              static_cast<long long>(meter_marks.used() / 40));
  EXPECT_GT(meter_extrapolate.used(), 0);
  EXPECT_GT(meter_marks.used(), 0);
  // The fixed point's share of the estimate, against the filter's own uncertainty: under 1 % of
  // sigma (measured 1.2e-3). The twin's W is never reset here, so W's few-LSB-a-minute
  // difference accumulates over the 40 marks; the per-cycle allowance of the word scales is held
  // on the bench (tests/acceptance/test_lgc_chain_twin.cpp, rendezvous_instruments.hpp).
  EXPECT_LT(worst_dr, 1e-2);
  // The same filter written apart (E form, RK4 Phi, double): sigma within 1e-5 (measured 6e-7:
  // W's RK4 in 30 s steps against Phi's in 10 s).
  EXPECT_LT(worst_sig, 1e-5);
  EXPECT_LT(worst_twin_double_m, 0.01);
  EXPECT_LT(std::sqrt(err2), 3 * sig);
}
