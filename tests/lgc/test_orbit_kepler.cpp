// Kepler (lgc/orbit/kepler.hpp) against a published textbook case, an analytic circular orbit,
// and itself run backwards; flight (fixed point) against reference (double).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lgc/mct.hpp"
#include "test_orbit_cases.hpp"
#include "test_orbit_util.hpp"

namespace {

namespace lo = lgc::orbit;
using F = lgc::fixed::FlightArith;
using R = lgc::fixed::RefArith;
using orbit_cases::dist;
using orbit_cases::V3;
using orbit_util::metres;
using orbit_util::mps;

// Vallado Example 2-4 in the reference instance, with the Earth's mu as published: agreement to
// the printed digits (0.1 m, 1 mm/s).
TEST(OrbitKepler, ReferenceMatchesVallado2_4) {
  const auto c = orbit_cases::vallado_2_4();
  const auto k = lo::kepler<R>(orbit_util::pos<R>(c.r0), orbit_util::vel<R>(c.v0),
                               lo::time_s<R>(c.t), lo::mu_m3ps2<R>(c.mu));
  ASSERT_EQ(k.status, lo::Status::ok);
  const V3 r = metres<R>(k.r), v = mps<R>(k.v);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(r[i], c.r[i], c.r_tol) << i;
    EXPECT_NEAR(v[i], c.v[i], c.v_tol) << i;
  }
}

// The same case mapped exactly onto a lunar analogue (test_orbit_cases.hpp) in the flight
// instance. Budget: the interface rounding (r LSB 0.5 m, t LSB 1 cs exact here) and the
// fixed-point error measured against the reference (docs/lgc-orbit.md): 2 m, 5 mm/s.
TEST(OrbitKepler, FlightMatchesVallado2_4LunarAnalogue) {
  const auto c = orbit_cases::vallado_2_4();
  const auto m = orbit_cases::vallado_2_4_to_moon();
  lgc::CycleMeter meter;
  lo::KeplerResult<F> k;
  {
    lgc::mct::Scope scope(meter);
    k = lo::kepler<F>(orbit_util::pos<F>(m.r(c.r0)), orbit_util::vel<F>(m.v(c.v0)),
                      lo::time_s<F>(m.t(c.t)), lo::mu_m3ps2<F>(m.mu(c.mu)));
  }
  ASSERT_EQ(k.status, lo::Status::ok);
  const double dr = dist(metres<F>(k.r), m.r(c.r));
  const double dv = dist(mps<F>(k.v), m.v(c.v));
  std::printf("Vallado 2-4 lunar analogue, flight: |dr| = %.3f m, |dv| = %.5f m/s, %d iterations, "
              "%lld MCT\n", dr, dv, k.iterations, static_cast<long long>(meter.used()));
  EXPECT_LT(dr, 2.0 + c.r_tol * m.k);
  EXPECT_LT(dv, 0.005 + c.v_tol * m.k / m.s);
  EXPECT_GT(meter.used(), 0);
}

// Analytic truth: a circular lunar orbit, r(t) = R (cos nt, sin nt, 0). Several times, including
// more than one period (reduced by whole periods) and negative times.
template <class A>
void circular_case(double r_tol_m, double v_tol_mps) {
  const double mu = 4.904e12, rad = 1.85e6;
  const double n = std::sqrt(mu / (rad * rad * rad)), vc = std::sqrt(mu / rad);
  const double period = 2.0 * M_PI / n;
  for (double t : {60.0, 1000.0, 0.5 * period, 0.9 * period, 1.3 * period, -700.0, -1.4 * period}) {
    const double tq = std::round(t * 100.0) / 100.0;  // the interface holds whole centiseconds
    const auto k = lo::kepler<A>(lo::pos_m<A>(rad, 0, 0), lo::vel_mps<A>(0, vc, 0),
                                 lo::time_s<A>(tq), lo::mu_m3ps2<A>(mu));
    ASSERT_EQ(k.status, lo::Status::ok) << t;
    const double th = n * tq;
    EXPECT_LT(dist(metres<A>(k.r), {rad * std::cos(th), rad * std::sin(th), 0}), r_tol_m) << t;
    EXPECT_LT(dist(mps<A>(k.v), {-vc * std::sin(th), vc * std::cos(th), 0}), v_tol_mps) << t;
  }
}
TEST(OrbitKepler, ReferenceCircularOrbitAnalytic) { circular_case<R>(1e-5, 1e-8); }
TEST(OrbitKepler, FlightCircularOrbitAnalytic) { circular_case<F>(2.0, 0.005); }

// Round trip: forward by t, then back by -t, returns to the start. The reference must close to
// rounding; the flight budget is one call's error at each end (2 m each) plus the velocity error
// the forward call leaves (measured against the reference) carried back over t.
template <class A>
double round_trip_error(double t, double* dv, lo::Vel<A>* v_fwd) {
  const auto c = orbit_cases::vallado_2_4();
  const auto m = orbit_cases::vallado_2_4_to_moon();
  const auto r0 = orbit_util::pos<A>(m.r(c.r0));
  const auto v0 = orbit_util::vel<A>(m.v(c.v0));
  const auto mu = lo::mu_m3ps2<A>(m.mu(c.mu));
  const auto f = lo::kepler<A>(r0, v0, lo::time_s<A>(t), mu);
  const auto b = lo::kepler<A>(f.r, f.v, lo::time_s<A>(-t), mu);
  EXPECT_EQ(f.status, lo::Status::ok);
  EXPECT_EQ(b.status, lo::Status::ok);
  *v_fwd = f.v;
  *dv = dist(mps<A>(b.v), mps<A>(v0));
  return dist(metres<A>(b.r), metres<A>(r0));
}
TEST(OrbitKepler, RoundTrip) {
  for (double t : {300.0, 2700.0, 6000.0}) {
    double dv = 0;
    lo::Vel<R> vr;
    lo::Vel<F> vf;
    EXPECT_LT(round_trip_error<R>(t, &dv, &vr), 1e-5) << t;
    EXPECT_LT(dv, 1e-8) << t;
    const double dr = round_trip_error<F>(t, &dv, &vf);
    const double dv_fwd = dist(mps<F>(vf), mps<R>(vr));
    std::printf("flight round trip %.0f s: %.3f m, %.5f m/s (forward velocity error %.5f m/s)\n",
                t, dr, dv, dv_fwd);
    EXPECT_LT(dr, 4.0 + dv_fwd * t) << t;
    EXPECT_LT(dv, 0.01) << t;
  }
}

// Flight against reference on the same (rounded) inputs over a sweep of times: the fixed-point
// error of the routine itself.
TEST(OrbitKepler, FlightAgainstReferenceSweep) {
  const auto c = orbit_cases::vallado_2_4();
  const auto m = orbit_cases::vallado_2_4_to_moon();
  const auto r0 = orbit_util::pos<F>(m.r(c.r0));
  const auto v0 = orbit_util::vel<F>(m.v(c.v0));
  const auto mu = lo::mu_m3ps2<F>(m.mu(c.mu));
  const lo::Pos<R> r0r{{F::value(r0[0]), F::value(r0[1]), F::value(r0[2])}};
  const lo::Vel<R> v0r{{F::value(v0[0]), F::value(v0[1]), F::value(v0[2])}};
  double worst_r = 0, worst_v = 0;
  for (double t = -10000.0; t <= 10000.0; t += 250.0) {
    const auto a = lo::kepler<F>(r0, v0, lo::time_s<F>(t), mu);
    const auto b = lo::kepler<R>(r0r, v0r, lo::time_s<R>(t), mu.to_double());
    ASSERT_EQ(a.status, lo::Status::ok) << t;
    worst_r = std::max(worst_r, dist(metres<F>(a.r), metres<R>(b.r)));
    worst_v = std::max(worst_v, dist(mps<F>(a.v), mps<R>(b.v)));
  }
  std::printf("flight - reference over +-10000 s: worst %.3f m, %.5f m/s\n", worst_r, worst_v);
  EXPECT_LT(worst_r, 2.0);
  EXPECT_LT(worst_v, 0.005);
}

// Times beyond 2^20 cs (whole periods removed, or chained): test_orbit_long.cpp.

}  // namespace

namespace {

// A hyperbolic lunar state (1.2 x escape speed, climbing): the reference conserves energy and
// angular momentum (the independent truth of a two-body arc); the flight instance agrees with it
// while z stays within its Stumpff range (z >= -4), and refuses beyond.
TEST(OrbitKepler, HyperbolicArc) {
  const double mu = 4.904e12, rad = 1.85e6, v = 1.2 * std::sqrt(2.0 * mu / rad);
  const V3 r0{rad, 0, 0}, v0{0.3 * v, std::sqrt(1 - 0.09) * v, 0};
  auto energy = [&](const V3& r, const V3& w) {
    return 0.5 * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]) - mu / std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2]);
  };
  auto hz = [](const V3& r, const V3& w) { return r[0] * w[1] - r[1] * w[0]; };
  const auto r0f = orbit_util::pos<F>(r0);
  const auto v0f = orbit_util::vel<F>(v0);
  const lo::Pos<R> r0r{{F::value(r0f[0]), F::value(r0f[1]), F::value(r0f[2])}};
  const lo::Vel<R> v0r{{F::value(v0f[0]), F::value(v0f[1]), F::value(v0f[2])}};
  const double e0 = energy(metres<R>(r0r), mps<R>(v0r)), h0 = hz(metres<R>(r0r), mps<R>(v0r));
  for (double t : {100.0, 400.0, 800.0}) {
    const auto b = lo::kepler<R>(r0r, v0r, lo::time_s<R>(t), lo::mu_m3ps2<R>(mu));
    ASSERT_EQ(b.status, lo::Status::ok);
    EXPECT_NEAR(energy(metres<R>(b.r), mps<R>(b.v)) / e0, 1.0, 1e-10) << t;
    EXPECT_NEAR(hz(metres<R>(b.r), mps<R>(b.v)) / h0, 1.0, 1e-10) << t;
    const auto a = lo::kepler<F>(r0f, v0f, lo::time_s<F>(t), lo::mu_m3ps2<F>(mu));
    ASSERT_EQ(a.status, lo::Status::ok) << t;
    const double dr = dist(metres<F>(a.r), metres<R>(b.r)), dv = dist(mps<F>(a.v), mps<R>(b.v));
    std::printf("hyperbolic %.0f s: flight - reference %.3f m, %.5f m/s\n", t, dr, dv);
    EXPECT_LT(dr, 2.0);
    EXPECT_LT(dv, 0.005);
  }
  // Far along the hyperbola z < -4 (and r beyond 8 L): the flight instance says so.
  const auto far = lo::kepler<F>(r0f, v0f, lo::time_s<F>(6000.0), lo::mu_m3ps2<F>(mu));
  EXPECT_EQ(far.status, lo::Status::out_of_range);
}

}  // namespace
