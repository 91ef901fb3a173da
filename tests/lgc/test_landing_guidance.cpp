// The landing guidance's law (lgc/guidance/landing_guidance.hpp, docs/descent-guidance.md D1-D6)
// on RefArith, against two independent truths:
//   * the double-precision prototype tools/proto/descent_proto.py (the second method): its own
//     calls of tgo_solve (D3), quad_accel (D4), limit_afc (D6) and guidance_frame (D1), recorded
//     on passes of its Hohmann and equal-period landings;
//   * the quadratic profile itself: the quartic position profile fixed by the state now and the
//     targets (derived here), which the commanded acceleration must follow to the target at
//     T = 0, with the time to go counting down one second per second along it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lgc/fixed/arith.hpp"
#include "lgc/guidance/landing_guidance.hpp"
#include "landing_proto_table.hpp"

namespace {

using lgc::fixed::RefArith;
using LG = lgc::guidance::LandingGuidance<RefArith>;
using V = RefArith::V<0>;
using landing_table::FrameCase;
using landing_table::kFrames;
using landing_table::kPasses;
using landing_table::Pass;

// SI (the prototype's) to the LGC's metres and centiseconds.
constexpr double kVel = 0.01, kAcc = 1e-4, kJerk = 1e-6, kTime = 100.0;

V vec(const double (&a)[3], double k = 1.0) { return {{a[0] * k, a[1] * k, a[2] * k}}; }

// The prototype's Newton stops at steps below 1e-3 of max(guess, 1 s) (descent_proto.tgo_solve).
constexpr double kProtoPrecision = 1e-3;

}  // namespace

TEST(LandingGuidance, TimeToGoMatchesThePrototype) {
  double worst = 0.0;
  for (const Pass& p : kPasses) {
    LG::Targets tg{vec(p.rd), vec(p.vd, kVel), vec(p.ad, kAcc), p.jd_z * kJerk};
    const LG::TgoResult t =
        LG::time_to_go(p.rg[2], p.vg[2] * kVel, tg, p.guess_s * kTime, kProtoPrecision);
    ASSERT_TRUE(t.ok) << p.name;
    worst = std::max(worst, std::abs(t.t / kTime - p.tgo_s));
    EXPECT_NEAR(t.t / kTime, p.tgo_s, 1e-9 * p.tgo_s) << p.name;
  }
  std::printf("D3 T_go against the prototype: worst %.3e s over %zu passes\n", worst,
              sizeof(kPasses) / sizeof(kPasses[0]));
}

TEST(LandingGuidance, CommandedAccelerationMatchesThePrototype) {
  double worst = 0.0;
  for (const Pass& p : kPasses) {
    LG::Targets tg{vec(p.rd), vec(p.vd, kVel), vec(p.ad, kAcc), p.jd_z * kJerk};
    const V acg = LG::acceleration(vec(p.rg), vec(p.vg, kVel), tg, p.tgo_s * kTime);
    for (int i = 0; i < 3; ++i) {
      worst = std::max(worst, std::abs(acg[i] / kAcc - p.acg[i]));
      EXPECT_NEAR(acg[i] / kAcc, p.acg[i], 1e-11) << p.name << " axis " << i;
    }
    const V lim = LG::limit(vec(p.afc, kAcc), p.a_max * kAcc);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(lim[i] / kAcc, p.afc_limited[i], 1e-11) << p.name << " limited, axis " << i;
  }
  std::printf("D4 ACG against the prototype: worst %.3e m/s^2\n", worst);
}

TEST(LandingGuidance, FrameMatchesThePrototype) {
  for (const FrameCase& f : kFrames) {
    const LG::Frame cg = LG::frame(vec(f.land), vec(f.r), vec(f.v_rel, kVel));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(cg(i, j), f.cg[3 * i + j], 1e-14) << i << "," << j;
    // D2: the site is at the frame's origin and straight up its x axis.
    const V rg = LG::rg(cg, vec(f.land), vec(f.land));
    for (int i = 0; i < 3; ++i) EXPECT_EQ(rg[i], 0.0);
  }
}

// The quartic r(u) = RD + VD u + AD u^2/2 + J u^3/6 + S u^4/24, u = t - t_target in [-T, 0], through
// the state (r0, v0) at u = -T: r(-T) = r0 and r'(-T) = v0 give, with P = r0 - RD + VD T - AD T^2/2
// and Q = v0 - VD + AD T, the two linear equations -J T^3/6 + S T^4/24 = P, J T^2/2 - S T^3/6 = Q,
// so J = -6 (Q + 4 P / T) / T^2 and S = 3 J / T - 6 Q / T^3 (per axis; SI units).
struct Quartic {
  double rd, vd, ad, j, s;
  Quartic(double r0, double v0, double rd_, double vd_, double ad_, double t)
      : rd(rd_), vd(vd_), ad(ad_) {
    const double p = r0 - rd + vd * t - ad * t * t / 2.0, q = v0 - vd + ad * t;
    j = -6.0 * (q + 4.0 * p / t) / (t * t);
    s = 3.0 * j / t - 6.0 * q / (t * t * t);
  }
  double r(double u) const { return rd + vd * u + ad * u * u / 2 + j * u * u * u / 6 + s * u * u * u * u / 24; }
  double v(double u) const { return vd + ad * u + j * u * u / 2 + s * u * u * u / 6; }
  double a(double u) const { return ad + j * u + s * u * u / 2; }
};

namespace {

// A braking-like state and the Hohmann braking targets (docs/descent-guidance.md section 7), SI.
constexpr double kR0[3] = {10000.0, 150.0, -60000.0}, kV0[3] = {-60.0, 3.0, 700.0};
constexpr double kRd[3] = {1708.53, 0.0, -151.64}, kVd[3] = {-49.3136, 0.0, 154.6098},
                 kAd[3] = {-0.26602, 0.0, -4.59376};
constexpr double kT0 = 150.0;

struct Flight {
  double worst_r = 0.0, worst_v = 0.0, worst_t = 0.0;  // against the quartic; T_go vs time left
  double r[3], v[3];                                   // at T = 1 s
};

// Flies the law (D4 re-evaluated continuously, T = kT0 - t) with RK4 steps of h from T = kT0 to
// T = 1 s, comparing the state with the quartic at every step and D3's T_go with the time left
// every 10 s.
Flight fly(const Quartic (&prof)[3], const LG::Targets& tg, double h) {
  Flight f;
  double* r = f.r;
  double* v = f.v;
  for (int i = 0; i < 3; ++i) r[i] = kR0[i], v[i] = kV0[i];
  const auto acc = [&](const double* rr, const double* vv, double tgo, double* out) {
    const V a = LG::acceleration(V{{rr[0], rr[1], rr[2]}}, V{{vv[0] * kVel, vv[1] * kVel, vv[2] * kVel}},
                                 tg, tgo * kTime);
    for (int i = 0; i < 3; ++i) out[i] = a[i] / kAcc;
  };
  const int n = static_cast<int>(std::lround((kT0 - 1.0) / h));
  const int every = static_cast<int>(std::lround(10.0 / h));
  for (int k = 0; k < n; ++k) {
    const double T = kT0 - k * h;
    double a1[3], a2[3], a3[3], a4[3], v2[3], v3[3], v4[3], rr[3];
    acc(r, v, T, a1);
    for (int i = 0; i < 3; ++i) rr[i] = r[i] + 0.5 * h * v[i], v2[i] = v[i] + 0.5 * h * a1[i];
    acc(rr, v2, T - 0.5 * h, a2);
    for (int i = 0; i < 3; ++i) rr[i] = r[i] + 0.5 * h * v2[i], v3[i] = v[i] + 0.5 * h * a2[i];
    acc(rr, v3, T - 0.5 * h, a3);
    for (int i = 0; i < 3; ++i) rr[i] = r[i] + h * v3[i], v4[i] = v[i] + h * a3[i];
    acc(rr, v4, T - h, a4);
    for (int i = 0; i < 3; ++i) {
      r[i] += h / 6.0 * (v[i] + 2 * v2[i] + 2 * v3[i] + v4[i]);
      v[i] += h / 6.0 * (a1[i] + 2 * a2[i] + 2 * a3[i] + a4[i]);
    }
    const double u = -(T - h);
    for (int i = 0; i < 3; ++i) {
      f.worst_r = std::max(f.worst_r, std::abs(r[i] - prof[i].r(u)));
      f.worst_v = std::max(f.worst_v, std::abs(v[i] - prof[i].v(u)));
    }
    if ((k + 1) % every == 0) {
      const LG::TgoResult t = LG::time_to_go(r[2], v[2] * kVel, tg, (T - h + 3.0) * kTime, 1e-6);
      f.worst_t = std::max(f.worst_t, t.ok ? std::abs(t.t / kTime - (T - h)) : 1e9);
    }
  }
  return f;
}

}  // namespace

TEST(LandingGuidance, FollowsItsProfileToTheTargetAtTimeToGoZero) {
  const Quartic prof[3] = {{kR0[0], kV0[0], kRd[0], kVd[0], kAd[0], kT0},
                           {kR0[1], kV0[1], kRd[1], kVd[1], kAd[1], kT0},
                           {kR0[2], kV0[2], kRd[2], kVd[2], kAd[2], kT0}};
  // D3 on the start state with the profile's own downrange jerk finds the same T.
  const LG::Targets tg{vec(kRd), vec(kVd, kVel), vec(kAd, kAcc), prof[2].j * kJerk};
  const LG::TgoResult t_start = LG::time_to_go(kR0[2], kV0[2] * kVel, tg, 1.2 * kT0 * kTime, 1e-6);
  ASSERT_TRUE(t_start.ok);
  EXPECT_NEAR(t_start.t / kTime, kT0, 1e-6);
  // Flown, the state stays on the quartic: what differs is the test's RK4 error, which must
  // fall as h^4 (halving h: 16 times smaller; at least 8 asked), and is far below a metre.
  const Flight coarse = fly(prof, tg, 0.02), fine = fly(prof, tg, 0.01);
  std::printf("flown law vs its quartic profile (RK4 h = 0.02 / 0.01 s): %.3e / %.3e m, "
              "%.3e / %.3e m/s; T_go vs time left %.3e s\n",
              coarse.worst_r, fine.worst_r, coarse.worst_v, fine.worst_v, fine.worst_t);
  EXPECT_GT(coarse.worst_r, 8.0 * fine.worst_r);
  EXPECT_GT(coarse.worst_v, 8.0 * fine.worst_v);
  EXPECT_LT(fine.worst_r, 1e-6);
  EXPECT_LT(fine.worst_v, 1e-6);
  // Along the profile the time to go is the time left.
  EXPECT_LT(fine.worst_t, 1e-6);
  // At T = 1 s the law commands the profile's acceleration; the profile ends on RD, VD, AD at
  // u = 0 (by construction): the law meets its target at T = 0.
  const V acg_end = LG::acceleration(V{{fine.r[0], fine.r[1], fine.r[2]}},
                                     V{{fine.v[0] * kVel, fine.v[1] * kVel, fine.v[2] * kVel}}, tg, 1.0 * kTime);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(prof[i].r(0.0), kRd[i], 1e-9);
    EXPECT_NEAR(prof[i].v(0.0), kVd[i], 1e-12);
    EXPECT_NEAR(prof[i].a(0.0), kAd[i], 1e-15);
    EXPECT_NEAR(acg_end[i] / kAcc, prof[i].a(-1.0), 1e-6) << i;
  }
}

TEST(LandingGuidance, LimitKeepsVerticalAndCutsBraking) {
  // D6: |AFC| <= a_max by cutting only the braking (-z) part; a demand inside the limit is kept.
  const V inside = LG::limit(V{{1e-4, 0.0, -2e-4}}, 4e-4);
  EXPECT_EQ(inside[2], -2e-4);
  const V cut = LG::limit(V{{1.6e-4, 0.5e-4, -6e-4}}, 4e-4);
  EXPECT_EQ(cut[0], 1.6e-4);
  EXPECT_EQ(cut[1], 0.5e-4);
  EXPECT_NEAR(std::sqrt(cut[0] * cut[0] + cut[1] * cut[1] + cut[2] * cut[2]), 4e-4, 1e-18);
  const V over = LG::limit(V{{5e-4, 0.0, -1e-4}}, 4e-4);  // no room left: braking cut to 0
  EXPECT_EQ(over[2], 0.0);
  const V push = LG::limit(V{{1e-4, 0.0, 6e-4}}, 4e-4);  // a forward push is not the limit's
  EXPECT_EQ(push[2], 6e-4);
}

namespace {

// The quartic position profile through the pass's boundary conditions, solved here on its own:
// r(u) = RD + VD u + AD u^2/2 + J u^3/6 + S u^4/24 with r(-T) = RG and r'(-T) = VG gives two
// linear equations in J and S; r''(u) = AD + J u + S u^2/2.
double profile_accel(double rg, double vg, double rd, double vd, double ad, double T, double u) {
  // Unknowns J, S:  -T^3/6 J + T^4/24 S = RG - RD + VD T - AD T^2/2
  //                  T^2/2 J - T^3/6  S = VG - VD + AD T
  const double a11 = -T * T * T / 6, a12 = T * T * T * T / 24, b1 = rg - rd + vd * T - ad * T * T / 2;
  const double a21 = T * T / 2, a22 = -T * T * T / 6, b2 = vg - vd + ad * T;
  const double det = a11 * a22 - a12 * a21;
  const double J = (b1 * a22 - a12 * b2) / det, S = (a11 * b2 - b1 * a21) / det;
  return ad + J * u + S * u * u / 2;
}

}  // namespace

// LEADTIME (Luminary QUADGUID's lead): the commanded acceleration is the profile's at
// u = -(T + LEADTIME), |LEADTIME| later than the pass's epoch. Checked against the quartic solved
// independently, for the prototype's passes and leads of -0.5, -1 and -2.2 s; and at LEADTIME = 0
// it is the plain D4.
TEST(LandingGuidance, LeadTimeEvaluatesTheProfileLater) {
  double worst = 0.0;
  for (const Pass& p : kPasses) {
    LG::Targets tg{vec(p.rd), vec(p.vd, kVel), vec(p.ad, kAcc), p.jd_z * kJerk};
    const double T = p.tgo_s * kTime;
    for (double lead_s : {-0.5, -1.0, -2.2}) {
      const double L = lead_s * kTime;
      const V acg = LG::acceleration(vec(p.rg), vec(p.vg, kVel), tg, T, L);
      for (int i = 0; i < 3; ++i) {
        const double want = profile_accel(p.rg[i], p.vg[i] * kVel, p.rd[i], p.vd[i] * kVel, p.ad[i] * kAcc, T, -(T + L));
        worst = std::max(worst, std::abs(acg[i] - want) / kAcc);
        EXPECT_NEAR(acg[i] / kAcc, want / kAcc, 1e-9) << p.name << " lead " << lead_s << " axis " << i;
      }
    }
  }
  std::printf("D4 with LEADTIME against the quartic: worst %.3e m/s^2\n", worst);
}
