#pragma once
// The landing guidance's law (docs/descent-guidance.md section 6.3, equations D1-D6): Luminary
// 099's quadratic guidance (LUNAR_LANDING_GUIDANCE_EQUATIONS: CGCALC, RGVGCALC, TTF/8CL,
// QUADGUID, AFCCALC) as Klumpp derived it: the acceleration is a quadratic in time toward
// a target position, velocity and acceleration, and the time to go T is the one at which the
// profile's downrange jerk at the target is the stored JD_z. R-446's own Sec. 4.2 is not in our
// copy; this is its flown descendant. Written once over the arithmetic policy A
// (lgc/fixed/arith.hpp), as EGuidance is.
//
// T is positive here (Luminary counts TTF = -T up to 0). Units are the LGC's: metres and
// centiseconds. Scales (B) are Luminary's where the doc's section 10 gives them: positions B24 m,
// VG and the target velocities B10 m/cs, accelerations B-4 m/cs^2, T B17 cs (TTF/8 at B14);
// the target jerk B-20 m/cs^3 (ours: Luminary keeps 8 JD inside its root-finder table), unit
// vectors and the frame B1. The phase logic, the throttle and the attitude are not here.
#include <type_traits>

#include "lgc/guidance/scaled_ops.hpp"

namespace lgc::guidance {

namespace ldim {
using MPerCs3 = fx::Dim<1, -3>;  // m/cs^3
}  // namespace ldim

template <class A>
struct LandingGuidance {
  template <int B, class D = fx::dim::None>
  using Q = typename A::template Q<B, D>;
  template <int B, class D = fx::dim::None>
  using V = typename A::template V<B, D>;

  using Pos = V<24, fx::dim::M>;
  using Vel = V<10, fx::dim::MPerCs>;
  using Acc = V<-4, fx::dim::MPerCs2>;
  using Time = Q<17, fx::dim::Cs>;
  using Jerk = Q<-20, ldim::MPerCs3>;
  using Frame = typename A::template M<1>;  // rows x_G (up at the site), y_G, z_G (downrange)

  // One phase's targets in the guidance frame (Luminary RBRFG, VBRFG, ABRFG, JBRFG*; RAPFG ...).
  struct Targets {
    Pos r{};     // RD, relative to the site
    Vel v{};     // VD
    Acc a{};     // AD, the total acceleration (gravity included)
    Jerk j_z{};  // JD_z: fixes T (only the downrange jerk is used)
  };

  struct TgoResult {
    Time t{};
    bool ok = false;  // false: no positive root within the iterations (Luminary: alarm 1406)
    int iterations = 0;
  };

  // D1 (CGCALC): x_G = unit(LAND); y_G = unit(unit(LAND - R + lead V_rel) x LAND); z_G = x_G x y_G.
  // lead = GAIN * TTF (cs): how far along the track the frame's plane is taken; no effect in
  // planar flight. The bench's target sets use GAIN = 0.
  static Frame frame(const Pos& land, const Pos& r, const Vel& v_rel, Time lead = Time{}) {
    const V<1> x = fx::unit(land);
    const Pos w = land - r + fx::rescale<24>(v_rel * lead);
    const V<1> y = fx::unit(fx::cross(fx::unit(w), land));
    const V<1> z = fx::rescale<1>(fx::cross(x, y));
    Frame cg;
    for (int j = 0; j < 3; ++j) {
      cg(0, j) = x[j];
      cg(1, j) = y[j];
      cg(2, j) = z[j];
    }
    return cg;
  }

  // D2 (RGVGCALC): RG = CG (R - LAND), VG = CG V_rel (V_rel = V - WM x R, the velocity relative
  // to the surface). RG_x is the height above the site's radius, RG_z minus the range to go.
  static Pos rg(const Frame& cg, const Pos& r, const Pos& land) {
    return fx::rescale<24>(fx::mxv(cg, r - land));
  }
  static Vel vg(const Frame& cg, const Vel& v_rel) { return fx::rescale<10>(fx::mxv(cg, v_rel)); }

  // D3 (TTF/8CL, ROOTPSRS): the positive root T of the jerk cubic in the downrange axis
  //     f(T) = JD_z T^3 - 6 AD_z T^2 + (6 VG_z + 18 VD_z) T + 24 (RG_z - RD_z) = 0
  // by Newton's method from last pass's T, at most 8 iterations, stopping when a step is below
  // `precision` of max(the guess, 1 s). Luminary's ROOTPSRS stops at 1/128 of its guess (BIT8);
  // the prototype (tools/proto/descent_proto.py, tgo_solve) at 1e-3, which the tests use.
  // f is in metres (B27: 24 |RG_z - RD_z| reaches 1e7 m at 400 km to go), f' in m/cs (B10).
  static TgoResult time_to_go(Q<24, fx::dim::M> rg_z, Q<10, fx::dim::MPerCs> vg_z, const Targets& tg,
                              Time guess, Q<0> precision = A::template q<0>(1.0 / 128.0)) {
    const Q<24, fx::dim::M> rd_z = tg.r[2];
    const Q<10, fx::dim::MPerCs> vd_z = tg.v[2];
    const Q<-4, fx::dim::MPerCs2> ad_z = tg.a[2];
    // The constant parts: 6 VG_z + 18 VD_z (m/cs) and 24 (RG_z - RD_z) (m).
    const auto lin = mul<10>(A::template q<3>(6.0), vg_z) + mul<10>(A::template q<5>(18.0), vd_z);
    const auto c0 = mul<27>(A::template q<5>(24.0), rg_z - rd_z);
    const Time one_s = A::template q<17, fx::dim::Cs>(100.0);
    const Time floor = guess > one_s ? guess : one_s;
    const Time tol = mul<17>(precision, floor);
    TgoResult out;
    Time t = guess;
    for (int i = 0; i < 8; ++i) {
      out.iterations = i + 1;
      const auto jt = mul<-3>(tg.j_z, t);                                    // JD T, m/cs^2
      const auto inner = jt - mul<-3>(A::template q<3>(6.0), ad_z);          // JD T - 6 AD
      const auto f = mul<27>(mul<10>(inner, t) + lin, t) + c0;               // m
      const auto dinner = mul<-3>(A::template q<2>(3.0), jt) - mul<-3>(A::template q<4>(12.0), ad_z);
      const auto fp = mul<10>(dinner, t) + lin;                              // f'(T), m/cs
      using Fp = std::remove_cv_t<decltype(fp)>;
      if (!(fp < Fp{}) && !(fp > Fp{})) return out;  // a flat cubic: no Newton step
      const Time step = div<17>(f, fp);
      t = t - step;
      const Time mag = step < Time{} ? -step : step;
      if (mag < tol) {
        out.t = t;
        out.ok = t > Time{};
        return out;
      }
    }
    out.t = t;
    return out;
  }

  // D4 (QUADGUID): the commanded total acceleration, r''(-T) of the quartic position profile
  //     ACG = AD - 6 (VD + VG)/T + 12 (RD - RG)/T^2,
  // evaluated as Luminary nests it, with T/8 (TTF/8's B14) as the divisor:
  //     ACG = AD + (3/4) [ (1/4)(RD - RG)/(T/8) - (VD + VG) ] / (T/8),
  // so every intermediate is a velocity (B10) and only the last quotient an acceleration (B-4).
  // Dividing by T/8 rather than T keeps the dividend (1/4)(RD - RG) at B24 (an LSB of 1/16 m)
  // where (RD - RG)/T at B10 would need it at B27 (1/2 m): 8 times the precision, free in flight
  // (T/8 and (1/4) x are the same fractions at scales 3 and 2 lower).
  //
  // LEADTIME (negative, Luminary's pad load) evaluates the same profile |LEADTIME| later, at
  // u = -(T + LEADTIME), to cover the delay from the navigation's epoch to the thrust's response
  // (docs/descent-guidance.md D4). With q = (T + LEADTIME)/T the second derivative there is
  //     ACG = c_a AD + (3/4) [ c_r (1/4)(RD - RG)/(T/8) - (c_v VD + c_g VG) ] / (T/8),
  //     c_a = 6q^2 - 6q + 1,  c_r = 3q^2 - 2q,  c_v = 4q^2 - 3q,  c_g = 2q^2 - q,
  // which is the form above at q = 1. Luminary's QUADGUID keeps T + LEADTIME >= 0 (q >= 0).
  static Acc acceleration(const Pos& rg_, const Vel& vg_, const Targets& tg, Time t, Time lead = Time{}) {
    if (lead < Time{} || lead > Time{}) return acceleration_lead(rg_, vg_, tg, t, lead);
    const Q<14, fx::dim::Cs> t8 = eighth(t);
    const auto three_quarters = A::template q<0>(0.75);
    Acc out;
    for (int i = 0; i < 3; ++i) {
      const Q<22, fx::dim::M> dr4 = quarter(tg.r[i] - rg_[i]);  // (1/4)(RD - RG)
      const auto inner = div<10>(dr4, t8) - (tg.v[i] + vg_[i]);           // m/cs
      out[i] = tg.a[i] + div<-4>(mul<10>(three_quarters, inner), t8);     // m/cs^2
    }
    return out;
  }

 private:
  // T/8 and (1/4) x: the same words read at scales 3 and 2 lower (free in flight).
  static Q<14, fx::dim::Cs> eighth(Time t) {
    if constexpr (A::kFlight) {
      return fx::reinterpret<14, fx::dim::Cs>(t);
    } else {
      return t / 8.0;
    }
  }
  static Q<22, fx::dim::M> quarter(Q<24, fx::dim::M> x) {
    if constexpr (A::kFlight) {
      return fx::reinterpret<22, fx::dim::M>(x);
    } else {
      return x / 4.0;
    }
  }

  static Acc acceleration_lead(const Pos& rg_, const Vel& vg_, const Targets& tg, Time t, Time lead) {
    const Q<14, fx::dim::Cs> t8 = eighth(t);
    Time tl = t + lead;
    if (tl < Time{}) tl = Time{};
    const Q<1> q = div<1>(tl, t);  // in [0, 1]
    // The coefficients in nested form, so that no intermediate leaves B2 for q in [0, 1]:
    // c_a = 6 q (q - 1) + 1, c_r = q (3q - 2), c_v = q (4q - 3), c_g = q (2q - 1).
    const Q<2> q_2 = fx::rescale<2>(q);
    const Q<2> one = A::template q<2>(1.0);
    const Q<2> c_a = mul<2>(A::template q<3>(6.0), mul<1>(q, q_2 - one)) + one;
    const Q<2> c_r = mul<2>(q, mul<2>(A::template q<2>(3.0), q) - A::template q<2>(2.0));
    const Q<2> c_v = mul<2>(q, mul<2>(A::template q<3>(4.0), q) - A::template q<2>(3.0));
    const Q<2> c_g = mul<2>(q, mul<2>(A::template q<2>(2.0), q) - one);
    const auto three_quarters = A::template q<0>(0.75);
    Acc out;
    for (int i = 0; i < 3; ++i) {
      const Q<22, fx::dim::M> dr4 = quarter(tg.r[i] - rg_[i]);  // (1/4)(RD - RG)
      const auto pos = mul<10>(c_r, div<10>(dr4, t8));
      const auto vel = mul<10>(c_v, tg.v[i]) + mul<10>(c_g, vg_[i]);
      out[i] = mul<-4>(c_a, tg.a[i]) + div<-4>(mul<10>(three_quarters, pos - vel), t8);
    }
    return out;
  }

 public:
  // D5 (AFCCALC): the thrust acceleration AFC = ACG - g_G, g_G = CG g(R), in the guidance frame.
  static Acc thrust_acceleration(const Acc& acg, const Frame& cg, const Acc& g_sm) {
    return acg - fx::rescale<-4>(fx::mxv(cg, g_sm));
  }

  // D6 (AFCCALC, AMAXHORIZ): keep the vertical (x) and out-of-plane (y) demand and cut the
  // braking (-z) component so that |AFC| <= a_max = F_max / m: at full thrust the LEM holds its
  // altitude profile and brakes with what is left, and T grows until the demand fits.
  static Acc limit(const Acc& afc, Q<-4, fx::dim::MPerCs2> a_max) {
    const auto room = mul<-8>(a_max, a_max) - mul<-8>(afc[0], afc[0]) - mul<-8>(afc[1], afc[1]);
    using Room = std::remove_cv_t<decltype(room)>;
    const Q<-4, fx::dim::MPerCs2> h =
        room > Room{} ? fx::rescale<-4>(fx::sqrt(room)) : Q<-4, fx::dim::MPerCs2>{};
    Acc out = afc;
    if (out[2] < -h) out[2] = -h;
    return out;
  }
};

}  // namespace lgc::guidance
