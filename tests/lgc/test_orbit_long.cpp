// Kepler over long times of flight (lgc/orbit/kepler.hpp): an ellipse whose period fits the
// normalised scale (P < 16 T, a < 1.82 L: every lunar orbit of the envelope) has whole periods
// removed at the interface, t/T - k P^ in TP, so any time is one call; longer periods (and
// hyperbolas) are chained in steps of 2^20 - 1 cs. Checked against analytic truths: period
// closure (after N whole periods the state returns) and the circular orbit; and flight against
// reference on the same rounded inputs, with the budgets of test_orbit_envelope.hpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "test_orbit_envelope.hpp"

namespace {

using namespace orbit_envelope;
using orbit_cases::dist;
using orbit_util::metres;
using orbit_util::mps;

// The state after t = N P + delta (t in whole centiseconds, |delta| <= 5 ms): the initial state
// advanced by delta to second order (the neglected jerk term is below 1e-7 m).
struct Expected {
  V3 r, v;
};
Expected closure_truth(const Inputs& in, double delta) {
  const V3 r0 = metres<R>(in.rr), v0 = mps<R>(in.vr);
  const double mu = mu_r() * 1e4;
  const double rad = std::sqrt(r0[0] * r0[0] + r0[1] * r0[1] + r0[2] * r0[2]);
  Expected e;
  for (int i = 0; i < 3; ++i) {
    const double acc = -mu * r0[i] / (rad * rad * rad);
    e.r[i] = r0[i] + v0[i] * delta + 0.5 * acc * delta * delta;
    e.v[i] = v0[i] + acc * delta;
  }
  return e;
}

// Period closure, N = 1 .. 100 periods (up to 15 days) and backwards, on envelope orbits.
// Reference: 1 mm, 1e-6 m/s. Flight: one call's 2 m / 5 mm/s plus the error of the period it
// removes, kEpsPeriod, times the N periods, at the orbit's largest speed (gravity).
TEST(OrbitLong, PeriodClosure) {
  double worst_r[2] = {0, 0}, worst_v[2] = {0, 0}, worst_ratio = 0;
  for (const Orbit& o : {Orbit{30000 * kFtToM, 0.0, 0.0, 0.3, 0.2}, Orbit{60 * kNmToM, 0.1, 1.0, 0.7, 2.0},
                         Orbit{50000 * kFtToM, 0.2, 4.0, 1.2, 0.5}, Orbit{100 * kNmToM, 0.3, 2.5, 0.0, 0.0}}) {
    const Inputs in = inputs(o.r(), o.v());
    const double period = period_of(in.rr, in.vr);
    for (int n : {1, 2, 3, 5, 8, 16, 100, -4}) {
      const double t = std::round(n * period * 100.0) / 100.0;
      const Expected x = closure_truth(in, t - n * period);
      const auto b = lo::kepler<R>(in.rr, in.vr, lo::time_s<R>(t), mu_r());
      const auto a = lo::kepler<F>(in.rf, in.vf, lo::time_s<F>(t), mu_f());
      ASSERT_EQ(b.status, lo::Status::ok) << n;
      ASSERT_EQ(a.status, lo::Status::ok) << n;
      const double drr = dist(metres<R>(b.r), x.r), dvr = dist(mps<R>(b.v), x.v);
      const double drf = dist(metres<F>(a.r), x.r), dvf = dist(mps<F>(a.v), x.v);
      EXPECT_LT(drr, 1e-3) << n;
      EXPECT_LT(dvr, 1e-6) << n;
      const double br = 2.0 + kEpsPeriod * o.v_perilune() * std::abs(n) * period;
      const double bv = 0.005 + kEpsPeriod * o.g_perilune() * std::abs(n) * period;
      EXPECT_LT(drf, br) << "e " << o.e << " N " << n;
      EXPECT_LT(dvf, bv) << "e " << o.e << " N " << n;
      std::printf("e %.1f h_p %6.0f m, N %4d (%8.0f s): flight %8.3f m %.5f m/s (budget %6.1f m), "
                  "reference %.1e m\n",
                  o.e, o.hp_m, n, t, drf, dvf, br, drr);
      const int k = std::abs(n) <= 16 ? 0 : 1;
      worst_r[k] = std::max(worst_r[k], drf);
      worst_v[k] = std::max(worst_v[k], dvf);
      worst_ratio = std::max(worst_ratio, drf / br);
    }
  }
  std::printf("period closure, flight: worst %.2f m %.4f m/s up to 16 periods, %.2f m %.4f m/s at 100 "
              "(%.2f of budget)\n",
              worst_r[0], worst_v[0], worst_r[1], worst_v[1], worst_ratio);
}

// Flight against reference on the same rounded inputs at 3-30 h (about 1.5-16 periods), with the
// budget of one call plus the removed periods' error (test_orbit_envelope.hpp).
TEST(OrbitLong, FlightAgainstReferenceHours) {
  double worst_r = 0, worst_v = 0, ratio_r = 0, ratio_v = 0;
  int calls = 0;
  for (double hp : {30000 * kFtToM, 60 * kNmToM, 100 * kNmToM}) {
    for (double e : {0.0, 0.1, 0.3}) {
      for (double nu_deg : {0.0, 120.0, 240.0}) {
        const Orbit o{hp, e, nu_deg * kPi / 180, 0.4, 1.1};
        const Inputs in = inputs(o.r(), o.v());
        const double period = period_of(in.rr, in.vr);
        for (double hours : {3.0, 4.5, 6.0, 8.0, 12.0, 20.0, 30.0, -10.0}) {
          const double t = hours * 3600.0 + 17.37;
          const auto a = lo::kepler<F>(in.rf, in.vf, lo::time_s<F>(t), mu_f());
          const auto b = lo::kepler<R>(in.rr, in.vr, lo::time_s<R>(t), mu_r());
          ASSERT_EQ(b.status, lo::Status::ok);
          ASSERT_EQ(a.status, lo::Status::ok) << hours << " h";
          const double dr = dist(metres<F>(a.r), metres<R>(b.r)), dv = dist(mps<F>(a.v), mps<R>(b.v));
          const double br = kepler_dr_budget(t, period, o.v_perilune());
          const double bv = kepler_dv_budget(t, period, o.g_perilune());
          EXPECT_LT(dr, br) << hours << " h, e " << e;
          EXPECT_LT(dv, bv) << hours << " h, e " << e;
          worst_r = std::max(worst_r, dr);
          worst_v = std::max(worst_v, dv);
          ratio_r = std::max(ratio_r, dr / br);
          ratio_v = std::max(ratio_v, dv / bv);
          ++calls;
        }
      }
    }
  }
  std::printf("flight - reference, 3-30 h: %d calls, worst %.2f m %.4f m/s (of budget %.2f, %.2f)\n", calls,
              worst_r, worst_v, ratio_r, ratio_v);
}

// The analytic circle, r(t) = R (cos nt, sin nt, 0), at 8 h and -30 h (in the former chained
// form: 48 m and 335 m). Reference 1e-4 m; flight as period closure.
TEST(OrbitLong, CircularOrbitAnalytic) {
  const double rad = 1.85e6, n = std::sqrt(kMu / (rad * rad * rad)), vc = std::sqrt(kMu / rad);
  const double period = 2.0 * kPi / n;
  for (double t : {28800.0, -108000.0}) {
    const double th = n * t;
    const V3 rt{rad * std::cos(th), rad * std::sin(th), 0};
    const auto b = lo::kepler<R>(lo::pos_m<R>(rad, 0, 0), lo::vel_mps<R>(0, vc, 0), lo::time_s<R>(t),
                                 lo::mu_m3ps2<R>(kMu));
    const auto a = lo::kepler<F>(lo::pos_m<F>(rad, 0, 0), lo::vel_mps<F>(0, vc, 0), lo::time_s<F>(t),
                                 lo::mu_m3ps2<F>(kMu));
    ASSERT_EQ(a.status, lo::Status::ok);
    ASSERT_EQ(b.status, lo::Status::ok);
    const double drf = dist(metres<F>(a.r), rt), drr = dist(metres<R>(b.r), rt);
    const double budget = kepler_dr_budget(t, period, vc);
    std::printf("circle %.0f s: flight %.3f m (budget %.1f m), reference %.1e m\n", t, drf, budget, drr);
    EXPECT_LT(drr, 1e-4);
    EXPECT_LT(drf, budget);
  }
}

// An orbit whose period does not fit the normalised scale (P >= 16 T = 21,900 s: perilune
// 1850 km, apolune 6500 km, P = 24,200 s) is still flown by the chain of 2^20 - 1 cs steps.
// Reference: period closure to 1 mm. Flight: each step's 2 m, plus the drift of each step's
// velocity error (one call's 5 mm/s) over the time that remains after it, 3 dv (t - t_i).
TEST(OrbitLong, ChainedBeyondTheScaleClosure) {
  const double rp = 1.85e6, ra = 6.5e6, a = 0.5 * (rp + ra);
  const V3 r0{rp, 0, 0}, v0{0, std::sqrt(kMu * (2 / rp - 1 / a)) * std::cos(0.3), std::sqrt(kMu * (2 / rp - 1 / a)) * std::sin(0.3)};
  const Inputs in = inputs(r0, v0);
  const double period = period_of(in.rr, in.vr);
  const double t_unit = lo::kL_m / std::sqrt(mu_r() * 1e4 / lo::kL_m);
  ASSERT_GT(period, 16.0 * t_unit);  // not reducible: the chained path
  const double max_step = (1048576.0 - 1.0) / 100.0;
  for (int n : {1, 2}) {
    const double t = std::round(n * period * 100.0) / 100.0;
    const Expected x = closure_truth(in, t - n * period);
    const auto b = lo::kepler<R>(in.rr, in.vr, lo::time_s<R>(t), mu_r());
    const auto f = lo::kepler<F>(in.rf, in.vf, lo::time_s<F>(t), mu_f());
    ASSERT_EQ(b.status, lo::Status::ok);
    ASSERT_EQ(f.status, lo::Status::ok);
    double budget = 0.0;
    for (double done = 0.0; done < t; done += max_step) {
      const double step = std::min(max_step, t - done);
      budget += 2.0 + 3.0 * 0.005 * (t - done - step);
    }
    const double drf = dist(metres<F>(f.r), x.r), drr = dist(metres<R>(b.r), x.r);
    std::printf("chained (P = %.0f s = %.1f T), N %d: flight %.3f m %.5f m/s (budget %.0f m), reference %.1e m\n",
                period, period / t_unit, n, drf, dist(mps<F>(f.v), x.v), budget, drr);
    EXPECT_LT(drr, 1e-3);
    EXPECT_LT(drf, budget);
  }
}

}  // namespace
