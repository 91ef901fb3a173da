// The midcourse correction logic (lgc/rendezvous/midcourse.hpp, R-446 7.2.4.1, 7.5) against
// independent truths: the test's own two-body RK4 (test_rndz_truth.hpp) for the Lambert
// correction and the 25 nm crossing, plane geometry for the 180 deg band, R-446 7.5.3's schedule
// written out, and Fig. 7.21's behaviour of the SVC ratio after a correction.
#include <gtest/gtest.h>

#include <cstdio>

#include "lgc/rendezvous/midcourse.hpp"
#include "test_rndz_case.hpp"

namespace rv = lgc::rendezvous;
namespace lo = lgc::orbit;
using F = lgc::fixed::FlightArith;
using R = lgc::fixed::RefArith;
using rndz_truth::S6;

namespace {

constexpr double kMu = rndz_truth::kMu;
constexpr double kTa = 2400.0;  // arrival time of the test target

// The test's LEM coast (test_rndz_case.hpp) and an aim point on it at T_A.
struct TestTarget {
  rndz_case::Geometry geo = rndz_case::make_geometry();
  S6 aim = rndz_truth::propagate(geo.lem0, kTa, kMu, 2400);
  rv::MidcourseTarget<R> target() const {
    return {{{geo.lem0[0], geo.lem0[1], geo.lem0[2]}}, {{geo.lem0[3], geo.lem0[4], geo.lem0[5]}}, kTa,
            {{aim[0], aim[1], aim[2]}}, kMu};
  }
};

template <class A>
rv::LambertCorrection<A> correction(const S6& s, const S6& aim, double t_go, const S6& ref0, bool project) {
  const double h[3] = {ref0[1] * ref0[5] - ref0[2] * ref0[4], ref0[2] * ref0[3] - ref0[0] * ref0[5],
                       ref0[0] * ref0[4] - ref0[1] * ref0[3]};
  const double hn = std::sqrt(h[0] * h[0] + h[1] * h[1] + h[2] * h[2]);
  return rv::lambert_correction<A>(lo::pos_m<A>(s[0], s[1], s[2]), lo::vel_mps<A>(s[3], s[4], s[5]),
                                   lo::pos_m<A>(aim[0], aim[1], aim[2]), lo::time_s<A>(t_go), lo::mu_m3ps2<A>(kMu),
                                   A::template v<1>(h[0] / hn, h[1] / hn, h[2] / hn), project,
                                   A::template q<0, lgc::fixed::dim::Rev>(20.0 / 360.0));
}

// Delta-V-hat = Lambert(R-hat, R_CM(T_A), T_A - t) - V-hat (Fig. 7.12): a state 2 km and 2 m/s
// off the reference at 600 s, corrected, reaches the aim point at T_A on the test's RK4 truth.
TEST(RndzMidcourse, LambertCorrectionReachesTheAimPoint) {
  const TestTarget su;
  S6 s = rndz_truth::propagate(su.geo.lem0, 600.0, kMu, 600);
  s[0] += 1200, s[1] -= 900, s[2] += 1300, s[3] += 1.2, s[4] -= 1.0, s[5] += 1.1;
  for (int flight = 0; flight < 2; ++flight) {
    double dv[3];
    bool ok;
    if (flight) {
      const auto c = correction<F>(s, su.aim, kTa - 600.0, su.geo.lem0, false);
      ok = c.status == lo::Status::ok;
      for (int i = 0; i < 3; ++i) dv[i] = c.dv[i].to_double() * 100.0;
    } else {
      const auto c = correction<R>(s, su.aim, kTa - 600.0, su.geo.lem0, false);
      ok = c.status == lo::Status::ok;
      for (int i = 0; i < 3; ++i) dv[i] = c.dv[i] * 100.0;
    }
    ASSERT_TRUE(ok);
    S6 c = s;
    for (int i = 0; i < 3; ++i) c[3 + i] += dv[i];
    const S6 end = rndz_truth::propagate(c, kTa - 600.0, kMu, 3600);
    const double miss = std::hypot(end[0] - su.aim[0], end[1] - su.aim[1], end[2] - su.aim[2]);
    std::printf("%s: |dV| %.3f m/s, miss at T_A %.3f m\n", flight ? "flight" : "reference",
                std::hypot(dv[0], dv[1], dv[2]), miss);
    EXPECT_LT(miss, flight ? 20.0 : 0.5);
  }
}

// The band test against plane geometry: the aim point at 150, 165, 195, 210 deg from R-hat.
TEST(RndzMidcourse, BandAbout180Degrees) {
  const double r1 = 1.76e6, r2 = 1.89e6;
  for (double ang : {150.0, 159.0, 161.0, 165.0, 180.5, 195.0, 199.0, 201.0, 210.0}) {
    const double a = ang * std::numbers::pi / 180;
    const bool expect = std::abs(ang - 180.0) < 20.0;
    const auto band_r = R::q<0, lgc::fixed::dim::Rev>(20.0 / 360);
    const auto band_f = F::q<0, lgc::fixed::dim::Rev>(20.0 / 360);
    EXPECT_EQ(rv::in_band<R>(lo::pos_m<R>(r1, 0, 0), lo::pos_m<R>(r2 * std::cos(a), r2 * std::sin(a), 1e3), band_r), expect)
        << ang;
    EXPECT_EQ(rv::in_band<F>(lo::pos_m<F>(r1, 0, 0), lo::pos_m<F>(r2 * std::cos(a), r2 * std::sin(a), 1e3), band_f), expect)
        << ang;
  }
}

// R-446 7.5.3: "10 minutes and 25 minutes ... corrections at 40 minutes and every 20 minute
// interval thereafter".
TEST(RndzMidcourse, FixedTimeSchedule) {
  rv::MidcourseConfig c;
  const double expect[] = {600, 1500, 2400, 3600, 4800, 6000};
  for (int n = 0; n < 6; ++n) EXPECT_DOUBLE_EQ(c.scheduled_time_s(n), expect[n]);
  c.repeat_interval_min = 0;
  EXPECT_LT(c.scheduled_time_s(3), 0.0);
  c.schedule = lgc::rendezvous::MidcourseSchedule::fixed_time;
  EXPECT_DOUBLE_EQ(c.threshold_fps(), 1.0);  // 7.5.3 "typically 1 fps"
  EXPECT_TRUE(c.project_in_band());          // 7.5.2
  c.schedule = lgc::rendezvous::MidcourseSchedule::svc;
  EXPECT_DOUBLE_EQ(c.threshold_fps(), 0.0);
  EXPECT_FALSE(c.project_in_band());  // 7.2.4.1: held off instead
}

rv::Navigator<R> navigator(const TestTarget& su, const S6& est0) {
  rv::NavState<R> s0;
  s0.r_lem_m = {{est0[0], est0[1], est0[2]}};
  s0.v_lem_mps = {{est0[3], est0[4], est0[5]}};
  return rv::Navigator<R>({kMu, rv::CovForm::W, 10.0}, s0, rndz_case::fig727_e_lem0(), rndz_case::fig727_e_bias0());
  (void)su;
}

// Fixed time: a correction at the first mark at or after each scheduled time (600 s, 1500 s),
// none between. With no marks the estimate is on an intercept after the first one, so the second
// Delta-V-hat is near zero: applied with no threshold, held by 7.5.3's 1 fps.
TEST(RndzMidcourse, FixedTimeDecisions) {
  const TestTarget su;
  rv::ReferenceTrajectory<R> ref(su.target());
  S6 est = su.geo.lem0;
  est[4] += 2.0;  // the estimate 2 m/s off the reference: a nonzero Delta-V-hat
  for (double threshold : {0.0, 1.0, 1000.0}) {
    rv::MidcourseConfig cfg;
    cfg.schedule = lgc::rendezvous::MidcourseSchedule::fixed_time;
    cfg.min_dv_fps = threshold;
    rv::MidcourseLogic<R> logic(cfg, ref);
    auto nav = navigator(su, est);
    int applied = 0, called = 0;
    for (double t = 60; t <= 1800; t += 60) {
      nav.extrapolate(60.0);
      const auto d = logic.after_marks(t, nav);
      if (d.kind == rv::CorrectionKind::scheduled) {
        ++called;
        EXPECT_TRUE(t == 600 || t == 1500) << t;
        const double dv_fps = lgc::fixed::abval(d.dv_mps) * rv::kFtPerM;
        if (t == 600) {
          EXPECT_GT(dv_fps, 1.0);
        } else if (applied == 1) {
          EXPECT_LT(dv_fps, 0.01);  // on an intercept since 600 s
        }
      }
      if (d.apply) {
        ++applied;
        nav.apply_velocity_correction(d.dv_mps, d.cstar);
      }
    }
    EXPECT_EQ(called, 2);
    EXPECT_EQ(applied, threshold == 0.0 ? 2 : (threshold == 1.0 ? 1 : 0)) << threshold;
  }
}

// Fig. 7.21: "After each correction, the DELU/DELV ratio increases to near infinity since the
// desired velocity correction essentially forces DELV to zero": after ten minutes of noise-free
// marks, apply the SVC correction; at the next mark DELV has collapsed and the ratio is far above
// the 0.3 threshold.
TEST(RndzMidcourse, SvcRatioJumpsAfterACorrection) {
  const TestTarget su;
  rv::ReferenceTrajectory<R> ref(su.target());
  rv::MidcourseConfig cfg;
  cfg.ratio = 10.0;  // call a correction at the first look
  rv::MidcourseLogic<R> logic(cfg, ref);
  auto nav = navigator(su, su.geo.lem0);
  S6 lem = su.geo.lem0, csm = su.geo.csm0;
  const double a2 = std::pow(rndz_case::kRevPerMr, 2), r2 = 0.3048 * 0.3048;
  double t = 0;
  auto marks = [&] {
    lem = rndz_truth::propagate(lem, 60.0, kMu, 60);
    csm = rndz_truth::propagate(csm, 60.0, kMu, 60);
    nav.extrapolate(60.0);
    t += 60;
    const auto m = rndz_truth::radar(lem, csm, su.geo.axes);
    const rv::CsmState<R> cm{{{csm[0], csm[1], csm[2]}}, {{csm[3], csm[4], csm[5]}}};
    nav.mark(rv::Meas::RangeRate, m.range_rate_mps, r2, cm, su.geo.frame, 0);
    nav.mark(rv::Meas::Beta, m.beta_rad / rndz_truth::kRadPerRev, a2, cm, su.geo.frame, 1);
    nav.mark(rv::Meas::Theta, m.theta_rad / rndz_truth::kRadPerRev, a2, cm, su.geo.frame, 2);
  };
  for (int k = 0; k < 10; ++k) marks();
  const auto d = logic.after_marks(t, nav);
  ASSERT_TRUE(d.apply);
  std::printf("before: DELU %.3g DELV %.3g ratio %.3f\n", d.svc.delu, d.svc.delv, d.svc.ratio);
  nav.apply_velocity_correction(d.dv_mps, d.cstar);
  marks();
  const auto after = rv::svc_decide<R>(ref.c_star_at(t), nav.e_lem(), nav.x(), 0.3);
  std::printf("after: DELU %.3g DELV %.3g ratio %.3f\n", after.delu, after.delv, after.ratio);
  EXPECT_LT(after.delv, 0.02 * d.svc.delv);
  EXPECT_GT(after.ratio, 5.0 * 0.3);
}

// The 180 deg band: with the aim point about 180 deg ahead of R-hat (and slightly out of the
// reference plane), SVC is held off (inhibit) and a correction uses the 7.5.2 projection (project).
TEST(RndzMidcourse, BandHoldsSvcAndProjectsFixedTime) {
  const TestTarget su;
  // First time on the coast 182 deg past the state at 60 s (the test's RK4).
  const S6 at60 = rndz_truth::propagate(su.geo.lem0, 60.0, kMu, 60);
  S6 far = at60;
  double t_far = 60;
  for (;;) {
    far = rndz_truth::propagate(far, 10.0, kMu, 10);
    t_far += 10;
    const double c = (far[0] * at60[0] + far[1] * at60[1] + far[2] * at60[2]) /
                     (std::hypot(far[0], far[1], far[2]) * std::hypot(at60[0], at60[1], at60[2]));
    const double cr = at60[0] * far[1] - at60[1] * far[0];  // motion about +z
    if (cr < 0 && c > -std::cos(2.0 * std::numbers::pi / 180)) break;
  }
  rv::MidcourseTarget<R> tg = su.target();
  tg.t_arrival_s = t_far;
  tg.r_aim_m = {{far[0], far[1], far[2] + 3000.0}};
  rv::ReferenceTrajectory<R> ref(tg);
  S6 est = su.geo.lem0;
  est[2] += 2000.0;  // out of plane
  for (const char* policy : {"inhibit", "project"}) {
    rv::MidcourseConfig cfg;
    cfg.schedule = lgc::rendezvous::MidcourseSchedule::fixed_time;
    cfg.fixed_times_min = {1.0};
    cfg.min_dv_fps = 0.0;
    cfg::parse_enum(policy, cfg.band_policy);
    rv::MidcourseLogic<R> logic(cfg, ref);
    auto nav = navigator(su, est);
    nav.extrapolate(60.0);
    const auto d = logic.after_marks(60.0, nav);
    std::printf("%s (T_A %.0f s): in band %d, apply %d, projected %d, |dV| %.1f m/s\n", policy, t_far, d.in_band, d.apply,
                d.projected, lgc::fixed::abval(d.dv_mps));
    EXPECT_TRUE(d.in_band);
    EXPECT_EQ(d.apply, std::string(policy) == "project");
    EXPECT_EQ(d.projected, std::string(policy) == "project");
  }
  // The exact Lambert there asks for a plane change: more than the projected correction.
  rv::MidcourseConfig cfg;
  cfg.schedule = lgc::rendezvous::MidcourseSchedule::fixed_time;
  cfg.fixed_times_min = {1.0};
  cfg.band_deg = 0.0;  // no band: the exact solution
  rv::MidcourseLogic<R> exact(cfg, ref);
  auto nav = navigator(su, est);
  nav.extrapolate(60.0);
  cfg.band_deg = 20.0;
  cfg.band_policy = lgc::rendezvous::BandPolicy::project;
  rv::MidcourseLogic<R> projected(cfg, ref);
  const double dv_exact = lgc::fixed::abval(exact.after_marks(60.0, nav).dv_mps);
  const double dv_proj = lgc::fixed::abval(projected.after_marks(60.0, nav).dv_mps);
  std::printf("exact %.1f m/s, projected %.1f m/s\n", dv_exact, dv_proj);
  EXPECT_GT(dv_exact, 2.0 * dv_proj);
}

// The final-range crossing: the returned time puts the two conics (here on the test's RK4) at the
// final range.
TEST(RndzMidcourse, FinalRangeCrossing) {
  const TestTarget su;
  // The LEM 50 km behind and 10 km below a CSM on a slightly different orbit, closing.
  S6 csm = su.geo.csm0;
  const double r = std::hypot(csm[0], csm[1]), v = std::hypot(csm[3], csm[4]);
  S6 lem{csm[0] * (r - 10e3) / r, csm[1] * (r - 10e3) / r, 0, csm[3] * 1.0, csm[4] * 1.0, 0};
  const double back = 50e3 / r;  // rotate the LEM back along the orbit
  const double c = std::cos(-back), s = std::sin(-back);
  lem = {c * lem[0] - s * lem[1], s * lem[0] + c * lem[1], 0, c * lem[3] - s * lem[4], s * lem[3] + c * lem[4], 0};
  lem[3] *= 1.01, lem[4] *= 1.01;  // faster: closing
  (void)v;
  rv::ReferenceTrajectory<R> ref(su.target());
  rv::MidcourseLogic<R> logic(rv::MidcourseConfig{}, ref);
  rv::NavState<R> st;
  st.r_lem_m = {{lem[0], lem[1], lem[2]}};
  st.v_lem_mps = {{lem[3], lem[4], lem[5]}};
  const rv::CsmState<R> cm{{{csm[0], csm[1], csm[2]}}, {{csm[3], csm[4], csm[5]}}};
  const double r0 = std::hypot(csm[0] - lem[0], csm[1] - lem[1]);
  ASSERT_GT(r0, 25 * 1852.0);
  const double dt = logic.final_range_crossing_s(600.0, st, cm);
  ASSERT_GT(dt, 0.0);
  const S6 l = rndz_truth::propagate(lem, dt, kMu, 600), k = rndz_truth::propagate(csm, dt, kMu, 600);
  const double range = std::hypot(k[0] - l[0], k[1] - l[1], k[2] - l[2]);
  std::printf("crossing after %.2f s: range %.2f m (25 nm = %.2f m; %.0f m at the start)\n", dt, range, 25 * 1852.0, r0);
  EXPECT_NEAR(range, 25 * 1852.0, 2.0);
  EXPECT_LT(logic.final_range_crossing_s(1.0, st, cm), 0.0);  // not within 1 s
}

}  // namespace
