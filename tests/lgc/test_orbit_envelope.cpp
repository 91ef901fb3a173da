// Flight (fixed point) Kepler and Lambert against the reference (double) on the same rounded inputs
// over the envelope the guidance programs use (test_orbit_envelope.hpp): every call the reference
// solves, the flight instance solves too, within budgets derived from the flight scales. Times up
// to 2^20 cs here; longer ones (whole periods removed) in test_orbit_long.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "test_orbit_envelope.hpp"

namespace {

using namespace orbit_envelope;
using orbit_cases::dist;
using orbit_util::metres;
using orbit_util::mps;

struct Worst {
  double dr = 0, dv = 0, ratio_r = 0, ratio_v = 0;
  int calls = 0, max_iterations = 0;
  void print(const char* what) const {
    std::printf("%s: %d calls, flight - reference worst %.3f m, %.5f m/s (of budget: %.2f, %.2f), "
                "at most %d Newton steps\n",
                what, calls, dr, dv, ratio_r, ratio_v, max_iterations);
  }
};

// One Kepler call in both instances: status, and the differences against the budgets.
void kepler_case(const Inputs& in, double t, double period, double v_max, double g_max, Worst& w,
                 const char* what) {
  const auto a = lo::kepler<F>(in.rf, in.vf, lo::time_s<F>(t), mu_f());
  const auto b = lo::kepler<R>(in.rr, in.vr, lo::time_s<R>(t), mu_r());
  ++w.calls;
  ASSERT_EQ(b.status, lo::Status::ok) << what << " t " << t;
  ASSERT_EQ(a.status, lo::Status::ok) << what << " t " << t << " (reference solved it)";
  const double dr = dist(metres<F>(a.r), metres<R>(b.r)), dv = dist(mps<F>(a.v), mps<R>(b.v));
  const double br = kepler_dr_budget(t, period, v_max), bv = kepler_dv_budget(t, period, g_max);
  EXPECT_LT(dr, br) << what << " t " << t;
  EXPECT_LT(dv, bv) << what << " t " << t;
  w.dr = std::max(w.dr, dr);
  w.dv = std::max(w.dv, dv);
  w.ratio_r = std::max(w.ratio_r, dr / br);
  w.ratio_v = std::max(w.ratio_v, dv / bv);
  w.max_iterations = std::max(w.max_iterations, a.iterations);
}

// Perilune 30,000 ft .. 100 nm, e 0 .. 0.3, four starting anomalies, an inclined plane; times of
// flight of either sign up to 2^20 cs (10,485 s), about 1.5 periods of the largest orbit.
TEST(OrbitEnvelope, KeplerFlightAgainstReference) {
  Worst w;
  for (double hp : {30000 * kFtToM, 50000 * kFtToM, 60 * kNmToM, 80 * kNmToM, 100 * kNmToM}) {
    for (double e : {0.0, 0.01, 0.1, 0.2, 0.3}) {
      for (double nu_deg : {0.0, 100.0, 200.0, 300.0}) {
        const Orbit o{hp, e, nu_deg * kPi / 180, 0.4, 1.1};
        const Inputs in = inputs(o.r(), o.v());
        const double period = period_of(in.rr, in.vr);
        for (double t = -10480.0; t <= 10480.0; t += 97.3) {
          kepler_case(in, t, period, o.v_perilune(), o.g_perilune(), w, "envelope");
          if (HasFatalFailure()) return;
        }
      }
    }
  }
  w.print("Kepler envelope");
}

// The orbit on which the prelaunch aim-point sweep found flight Kepler failing (docs/lgc-aimpoint.md:
// no_convergence on 24% of times of flight at commit 000017b, where the convergence test asked
// for a Newton step below 2^-22 while tau was held at B7, 2^-21): the Fig. 5.7 CSM, 80 nm circular
// in the MCI x-y plane, at every 1.01 s of time of flight up to 2^20 cs.
TEST(OrbitEnvelope, KeplerFig5_7CsmOrbitEveryTime) {
  const Orbit o{80 * kNmToM, 0.0, -2.0 * kPi / 180, 0.0, 0.0};
  const Inputs in = inputs(o.r(), o.v());
  const double period = period_of(in.rr, in.vr);
  Worst w;
  for (double t = 1.0; t < 10485.0; t += 1.01) {
    kepler_case(in, t, period, o.v_perilune(), o.g_perilune(), w, "Fig. 5.7 CSM");
    if (HasFatalFailure()) return;
  }
  w.print("Kepler, Fig. 5.7 CSM orbit");
}

// The coasts of R-446 Fig. 5.6's trial trajectories: injection at 50,000 and 60,000 ft with
// 1650-1800 m/s (5400-5900 fps) and flight-path angles of -2..+2 deg, for 60-5000 s (t_A of
// Figs. 5.7/5.8 and 6.13 is 2500-4750 s). Some perilunes lie below the surface (the program
// rejects those trials on the perilune check, after Kepler).
TEST(OrbitEnvelope, KeplerAimPointTransfers) {
  Worst w;
  for (double h_ft : {50000.0, 60000.0}) {
    for (double speed : {1650.0, 1700.0, 1750.0, 1800.0}) {
      for (double gamma_deg : {-2.0, -1.0, 0.0, 1.0, 2.0}) {
        const double r = kMoonR + h_ft * kFtToM, g = gamma_deg * kPi / 180;
        const V3 r0{r, 0, 0};
        const V3 v0{speed * std::sin(g), speed * std::cos(g) * std::cos(0.01), speed * std::cos(g) * std::sin(0.01)};
        const Inputs in = inputs(r0, v0);
        const double period = period_of(in.rr, in.vr);
        // Speed and gravity bounds of this conic: perilune speed from energy and momentum.
        const double energy = 0.5 * speed * speed - kMu / r, h = r * speed * std::cos(g);
        const double a = -kMu / (2 * energy), e = std::sqrt(1 - h * h / (kMu * a));
        const double rp = a * (1 - e);
        const double v_max = std::sqrt(kMu * (2 / rp - 1 / a)), g_max = kMu / (rp * rp);
        for (double t = 60.0; t <= 5000.0; t += 61.7) {
          kepler_case(in, t, period, v_max, g_max, w, "aim-point transfer");
          if (HasFatalFailure()) return;
        }
      }
    }
  }
  w.print("Kepler, aim-point transfers");
}

// Lambert over transfer angles 2..358 deg (every 4 deg, avoiding 0 and 180 where the plane is
// undefined) between two points of an envelope orbit, in the time that orbit takes: the reference
// must reach r2 (Kepler from r1 with its v1), the flight instance must solve every case the
// reference solves (before the midpoint fix, z's bisection midpoint zl + zh wrapped at B6 and every
// long-way transfer beyond about 320 deg failed), and up to 330 deg agree within
//   5 mm/s (the routine's budget at moderate arcs)
//   + v1 2^-23 / (2 y): y = r1 + r2 - A c1/sqrt(c2) (= r1 r2 (1 - cos theta) / p) carries the
//     absolute errors of |r1| + |r2| (two B3 roundings, 2^-25), A (B4, 2^-25 times |c1/sqrt c2|
//     <= 1.5) and c1/sqrt(c2) (B2, 2^-27 times |A| <= 2): <= 2^-23 in all, relative 2^-23 / y;
//     short arcs have y ~ 1e-3, and the velocities carry half of it through sqrt(y);
//   + v1 2^-25 / |sin theta|: the plane normal from u1 x u2 (unit vectors at B1) near 0 and 180.
// Beyond 330 deg (only the launch-window map goes there, to 358 deg) c1(w) falls towards zero and
// the flight tau(w) loses its relative precision: printed, and only the status is asserted.
TEST(OrbitEnvelope, LambertFlightAgainstReference) {
  struct Band {
    double worst = 0, ratio = 0;
  };
  std::vector<Band> bands(36);
  int cases = 0, max_iterations = 0;
  for (double hp : {30000 * kFtToM, 100 * kNmToM}) {
    for (double e : {0.0, 0.15, 0.3}) {
      for (double nu_deg : {0.0, 130.0, 250.0}) {
        for (double deg = 2.0; deg < 359.0; deg += 4.0) {
          const Orbit o{hp, e, nu_deg * kPi / 180, 0.4, 1.1};
          const double th = deg * kPi / 180;
          const double t = std::round(o.time_to(th) * 100.0) / 100.0;
          const Inputs i1 = inputs(o.r(), o.v()), i2 = inputs(o.r(th), o.v(th));
          lo::LambertOptions<F> of;
          lo::LambertOptions<R> orr;
          of.transfer = orr.transfer = deg > 180 ? lo::Transfer::long_way : lo::Transfer::short_way;
          const auto a = lo::lambert<F>(i1.rf, i2.rf, lo::time_s<F>(t), mu_f(), of);
          const auto b = lo::lambert<R>(i1.rr, i2.rr, lo::time_s<R>(t), mu_r(), orr);
          ++cases;
          ASSERT_EQ(b.status, lo::Status::ok) << deg << " e " << e;
          ASSERT_EQ(a.status, lo::Status::ok) << deg << " e " << e << " (reference solved it)";
          const auto k = lo::kepler<R>(i1.rr, b.v1, lo::time_s<R>(t), mu_r());
          EXPECT_LT(dist(metres<R>(k.r), metres<R>(i2.rr)), 1e-3) << deg;
          const V3 v1 = mps<R>(b.v1), r1 = metres<R>(i1.rr), r2 = metres<R>(i2.rr);
          const double dv = dist(mps<F>(a.v1), v1);
          const double speed = std::sqrt(v1[0] * v1[0] + v1[1] * v1[1] + v1[2] * v1[2]);
          // y (units of L) from the reference's transfer conic: p = |r1 x v1|^2 / mu.
          const V3 hv{r1[1] * v1[2] - r1[2] * v1[1], r1[2] * v1[0] - r1[0] * v1[2], r1[0] * v1[1] - r1[1] * v1[0]};
          const double p = (hv[0] * hv[0] + hv[1] * hv[1] + hv[2] * hv[2]) / (mu_r() * 1e4);
          const double n1 = std::sqrt(r1[0] * r1[0] + r1[1] * r1[1] + r1[2] * r1[2]);
          const double n2 = std::sqrt(r2[0] * r2[0] + r2[1] * r2[1] + r2[2] * r2[2]);
          const double y = n1 * n2 * (1 - std::cos(th)) / p / lo::kL_m;
          const double budget = 0.005 + speed * lgc::fixed::pow2(-23) / (2 * y) +
                                speed * lgc::fixed::pow2(-25) / std::fabs(std::sin(th));
          if (deg <= 330.0) {
            EXPECT_LT(dv, budget) << deg << " e " << e << " nu " << nu_deg;
          }
          Band& band = bands[static_cast<int>(deg / 10)];
          band.worst = std::max(band.worst, dv);
          band.ratio = std::max(band.ratio, dv / budget);
          max_iterations = std::max(max_iterations, a.iterations);
        }
      }
    }
  }
  std::printf("Lambert envelope: %d cases, all solved in both instances, at most %d iterations\n", cases,
              max_iterations);
  for (int i = 0; i < 36; ++i)
    std::printf("  %3d-%3d deg: flight - reference worst |dv1| %.4f m/s (%.2f of budget)\n", 10 * i, 10 * i + 10,
                bands[i].worst, bands[i].ratio);
}

// The flight limits that stay (docs/lgc-orbit.md, "Limits"): a state with alpha < -4 (a
// hyperbola with |a| < L/4, v_inf > 2 V = 3.06 km/s for the Moon) leaves alpha's B2 scale, and a
// hyperbolic arc with z < -4 leaves the Stumpff range; both are refused, not wrapped. The
// reference solves them.
TEST(OrbitEnvelope, KeplerLimitsRefusedNotWrapped) {
  // The launch-window map's 45 s trials at 3.2 km/s (Delta V far above any limit).
  const Inputs fast = inputs({1730084.0, 305060.0, 15331.0}, {2548.96, 1871.98, -325.36});
  EXPECT_EQ(lo::kepler<F>(fast.rf, fast.vf, lo::time_s<F>(47.09), mu_f()).status, lo::Status::out_of_range);
  EXPECT_EQ(lo::kepler<R>(fast.rr, fast.vr, lo::time_s<R>(47.09), mu_r()).status, lo::Status::ok);
  // 1.05 escape speed, climbing: z < -4 after about 4000 s.
  const double vesc = std::sqrt(2 * kMu / 1.85e6);
  const Inputs hyp = inputs({1.85e6, 0, 0}, {0.2 * vesc, 1.0 * vesc, 0.2 * vesc});
  EXPECT_EQ(lo::kepler<F>(hyp.rf, hyp.vf, lo::time_s<F>(5000.0), mu_f()).status, lo::Status::out_of_range);
  EXPECT_EQ(lo::kepler<R>(hyp.rr, hyp.vr, lo::time_s<R>(5000.0), mu_r()).status, lo::Status::ok);
}

}  // namespace
