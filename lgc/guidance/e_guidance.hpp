#pragma once
// Powered ascent E guidance (R-446 Vol. II, Sec. 6.2, App. B, App. C), written once over an
// arithmetic policy A (lgc/fixed/arith.hpp): EGuidance<FlightArith> runs on the LGC's scaled
// double precision, EGuidance<RefArith> on double, from this same source.
//
// Units are the LGC's: metres, centiseconds, and angles in radians only inside dimensionless
// products (the trig ops take revolutions). Scales (B) are chosen for the lunar ascent:
//   r B24 m, v B7 m/cs, times B17 cs (TOF and t B19 cs), a_T B-10 m/cs^2, radial accelerations
//   B-9 m/cs^2, c2 B-22 m/cs^3, h B25 m^2/cs, v_e B6 m/cs, 1/a_T B12 cs^2/m, ratios B1.
//
// Choices documented in docs/lgc-ascent.md:
//   p1(t) = 1, p2(t) = T - t (R-446 Eqs. 6.19-6.20) and so the E matrix of Eq. 6.23;
//   the out-of-plane channel (R-446 Fig. 6.3 "i" is controlled, equations not given) uses the
//   same E matrix on the distance y and rate y' from the target plane, to y = y' = 0.
#include <cstdint>

#include "lgc/guidance/scaled_ops.hpp"

namespace lgc::guidance {

namespace dim = lgc::fixed::dim;

// Dimensions used here beyond lgc/fixed/dim.hpp.
namespace gdim {
using MPerCs2 = fx::Dim<1, -2>;   // m/cs^2
using MPerCs3 = fx::Dim<1, -3>;   // m/cs^3
using M2PerCs = fx::Dim<2, -1>;   // m^2/cs (specific angular momentum)
using M2PerCs2 = fx::Dim<2, -2>;  // m^2/cs^2
using M3PerCs2 = fx::Dim<3, -2>;  // m^3/cs^2 (mu)
using PerCs = fx::Dim<0, -1>;     // 1/cs (rad/cs)
using PerCs2 = fx::Dim<0, -2>;    // rad/cs^2
using Cs2PerM = fx::Dim<-1, 2>;   // cs^2/m (1/a_T)
using CsPerM = fx::Dim<-1, 1>;    // cs/m (the 1/a_T slope, -1/v_e)
using Cs2 = fx::Dim<0, 2>;
}  // namespace gdim

enum class AscentMode : std::int8_t {
  radius_control = 0,    // Sec. 6.2.2: r, r', v_theta at burnout
  free_altitude = 1,     // Sec. 6.2.4: r', v_theta; burnout radius predicted (Eq. 6.69)
  burnout_attitude = 2,  // Sec. 6.2.7: r', v_theta and the thrust angle alpha at burnout
};

// Fixed parameters (the LGC's pad loads / rope constants).
struct EGuidanceParams {
  double mu_m3ps2 = 4.904e12;     // lunar gravitational parameter (profile r446)
  double ve_nominal_mps = 3000.8;  // 306 s * 9.80665: prior for the 1/a_T filter slope (App. B)
  double freeze_s = 10.0;         // c1, c2 and T_go no longer recomputed below this T_go (6.2.2)
  double cutoff_s = 4.0;          // T_go below this: schedule the cutoff at t + T_go (field notes)
  int first_passes = 4;           // passes through the T_go loop on the first cycle (Fig. 6.6)
  int slope_min_samples = 10;     // 1/a_T samples before the filter's slope (-1/v_e) is estimated
  // T_go from the speed to be gained, T = tau (1 - e^(-|v_g| / v_e)) (App. B's rocket equation),
  // v_g = (r'_D - r', (h_D - h) / r_D, -y'), instead of Eq. 6.57's angular momentum alone. For a
  // burn that is not mostly horizontal (the equal-period DOI: 372 fps down, 13 fps back) h hardly
  // changes, and Eq. 6.57 read T_go = 3 s at the start of a 31 s burn. Off for the ascent.
  bool t_go_from_speed = false;
};

template <class A>
class EGuidance {
 public:
  template <int B, class D = dim::None>
  using Q = typename A::template Q<B, D>;
  template <int B, class D = dim::None>
  using V = typename A::template V<B, D>;

  using Pos = V<24, dim::M>;
  using Vel = V<7, dim::MPerCs>;
  using Unit = V<1>;
  using Time = Q<17, dim::Cs>;
  using Clock = Q<19, dim::Cs>;
  using Acc = Q<-9, gdim::MPerCs2>;

  // Guidance targets (R-446 Fig. 6.2): burnout radius, radial rate, horizontal velocity, the
  // plane the burnout state must lie in, and (burnout-attitude mode) sin(alpha_D).
  struct Targets {
    AscentMode mode = AscentMode::radius_control;
    Q<24, dim::M> r_d{};
    Q<7, dim::MPerCs> rdot_d{};
    Q<7, dim::MPerCs> vtheta_d{};
    Unit n_plane{};  // unit normal of the target plane, along r x v of the intended motion
    Q<1> sin_alpha_d{};
  };

  // One navigation cycle's input: state at t, and the sensed velocity change over the last dt.
  struct Nav {
    Clock t{};      // time since the nominal ignition
    Pos r{};        // position (inertial)
    Vel v{};        // velocity
    V<1, dim::MPerCs> dv{};  // sensed (non-gravitational) delta-v over the last cycle
    Time dt{};      // length of that cycle
    bool thrusting_whole_cycle = false;  // the engine burned the whole last cycle
  };

  struct Output {
    Unit u_thrust{};          // commanded thrust direction
    Time t_go{};              // time to go to burnout
    Q<1> sin_alpha{};         // thrust angle above the local horizontal (Eq. 6.26)
    Q<1> sin_yaw{};           // thrust component out of the target plane
    bool frozen = false;      // c1, c2 frozen (last seconds)
    bool cutoff_due = false;  // T_go fell under the cutoff threshold this cycle: cut at t_cutoff
    Clock t_cutoff{};
    Pos r_bo{};               // predicted burnout position (Sec. 6.2.6)
    Q<1> theta_go{};          // predicted central angle still to travel [rad]
    Q<24, dim::M> r_bo_mag{};  // predicted burnout radius (= r_D under radius control)
    Q<6, dim::MPerCs> v_e{};  // exhaust velocity estimate (App. B)
    Q<-10, gdim::MPerCs2> a_t{};
    Time tau{};
    Acc c1{};
    Q<-22, gdim::MPerCs3> c2{};
    Q<1> k_hc{};  // exp(-h_c / (r_D v_e)), Eq. 6.56
  };

  explicit EGuidance(const EGuidanceParams& p = {}) : p_(p) {
    mu_ = A::template q<30, gdim::M3PerCs2>(p.mu_m3ps2 * 1e-4);  // m^3/cs^2
    const double ve_mpcs = p.ve_nominal_mps / 100.0;
    beta_ = A::template q<-4, gdim::CsPerM>(-1.0 / ve_mpcs);
    beta_prior_ = beta_;
    freeze_ = A::template q<17, dim::Cs>(p.freeze_s * 100.0);
    cutoff_ = A::template q<17, dim::Cs>(p.cutoff_s * 100.0);
  }

  // One 2 s guidance cycle: filter the thrust acceleration, solve for T_go and the steering,
  // predict burnout. Call it every cycle from ignition on; the caller decides when to steer
  // (after the vertical rise) and carries out the cutoff at out.t_cutoff.
  Output step(const Nav& nav, const Targets& tg) {
    Output o;
    filter_thrust(nav);
    o.v_e = v_e_;
    o.a_t = a_t_;
    o.tau = tau_;
    if (!have_filter_) return o;  // no thrust measured yet

    // ---- in-plane geometry (R-446 Fig. 6.2, 6.4) ----
    const auto r_mag = fx::abval(nav.r);
    const auto r21 = fx::rescale<21>(r_mag);
    const Unit rhat = fx::unit(nav.r);
    const Unit that = fx::unit(fx::rescale<1>(fx::cross(tg.n_plane, rhat)));
    const auto rdot = fx::rescale<7>(fx::dot(nav.v, rhat));
    const auto vth = fx::rescale<7>(fx::dot(nav.v, that));
    const auto y = fx::rescale<17>(fx::dot(nav.r, tg.n_plane));
    const auto ydot = fx::rescale<7>(fx::dot(nav.v, tg.n_plane));
    const auto h = mul<25>(r_mag, vth);
    const auto mu_r = div<9>(mu_, r21);  // mu / r, m^2/cs^2
    const auto g = div<-12>(mu_r, r21);  // mu / r^2
    const auto cf = div<-12>(fx::rescale<9>(vth * vth), r21);  // v_theta^2 / r
    const Acc gc = fx::rescale<-9>(g - cf);  // the part of Eq. 6.26's numerator from gravity
    const auto theta_dot = div<-16>(vth, r21);  // v_theta / r = h / r^2, rad/cs
    const auto rdot_r = div<-21>(rdot, r21);    // r' / r, 1/cs
    const Geo geo{r_mag, rdot, vth, y, ydot, h, g, gc, theta_dot, rdot_r};

    if (!initialised_) {
      t_last_ = nav.t;
      initialised_ = true;
    }
    const Time elapsed = fx::rescale<17>(nav.t - t_last_);
    t_last_ = nav.t;

    if (frozen_) {
      // Sec. 6.2.2: c1 and c2 are not recomputed in the last seconds; T_go counts down.
      t_go_ = t_go_ - elapsed;
    } else {
      // R-446 Eq. 6.69 (free altitude) or the target radius: the r_D of the T_go loop.
      const auto r_d = burnout_radius(geo, tg, t_go_valid_ ? t_go_ - elapsed : Time{});
      r_d_ = r_d;
      const auto h_d = mul<25>(r_d, tg.vtheta_d);
      const auto rd_ve = mul<26>(r_d, v_e_);
      const auto x = div<0>(fx::rescale<26>(h_d - h), rd_ve);
      const auto e0 = exp_neg<A>(limit(x, A::template q<0>(-0.5), A::template q<0>(0.99)));
      const Q<1> one = A::template q<1>(1.0);
      int passes = 1;
      Time t_try;
      if (p_.t_go_from_speed) {
        Vel vg;
        vg[0] = tg.rdot_d - geo.rdot;
        // The horizontal part from the angular momentum to gain, (h_D - h) / r_D: descending, the
        // LEM's v_theta grows by itself (h is kept), 4.8 fps over the equal-period burn.
        vg[1] = div<7>(fx::rescale<25>(h_d - h), r_d);
        vg[2] = -geo.ydot;
        const auto xs = div<0>(fx::abval(vg), v_e_);
        t_try = mul<17>(tau_, one - exp_neg<A>(limit(xs, Q<0>{}, A::template q<0>(0.99))));
        passes = 0;
      } else if (!t_go_valid_) {
        // First cycle: h_c = 0 (Eq. 6.40 with h_c,1 = 0), then several passes (Fig. 6.6).
        k_hc_ = one;
        t_try = mul<17>(tau_, one - mul<1>(e0, k_hc_));
        passes = p_.first_passes;
      } else {
        // Eq. 6.58: the pass-and-a-half, exp(-h_c / r_D v_e) from the decremented T_go.
        t_try = t_go_ - elapsed;
        const auto frac = one - fx::rescale<1>(div<0>(t_try, tau_));
        k_hc_ = limit(div<1>(fx::rescale<2>(frac), e0), A::template q<1>(0.5),
                      A::template q<1>(1.5));
      }
      for (int pass = 0; pass < passes; ++pass) {
        // Steps 3-7 of Sec. 6.2.3: the steering for t_try, H(t_try) from its Taylor series
        // (Eq. 6.51, App. C), the better exp(-h_c / r_D v_e) (Eqs. 6.55-6.56), T_go (Eq. 6.57).
        const Steer s = steering(geo, tg, t_try, r_d);
        const auto hh = h_of(geo, s, t_try);
        k_hc_ = limit(div<1>(mul<2>(e0, k_hc_), hh), A::template q<1>(0.5),
                      A::template q<1>(1.5));
        t_try = mul<17>(tau_, one - mul<1>(e0, k_hc_));
      }
      t_go_ = t_try;
      t_go_valid_ = true;
      const Steer s = steering(geo, tg, t_go_, r_d);  // step 8
      c1_ = s.c1;
      c2_ = s.c2;
      c1y_ = s.c1y;
      c2y_ = s.c2y;
      if (t_go_ < freeze_) frozen_ = true;
    }

    // Eq. 6.26 with the current (or frozen) c1, c2. The attitude command is held for a whole
    // cycle, so the thrust angle is evaluated for the middle of the hold, t + dt/2: p2 = T_go -
    // dt/2, a_T(t + dt/2) = a_T / (1 - dt/(2 tau)) (Eq. B.10), and mu/r^2 - v_theta^2/r carried
    // by its rate. Evaluated at t itself, the zero-order hold lags the program and, with c1 and c2
    // frozen, leaves about 0.035 fps of r' error per second of freeze.
    // The hold ends at the next cycle, or at the cutoff if that comes first.
    const Time hold = limit(t_go_, Time{}, nav.dt);
    const Time half = mul<17>(hold, A::template q<0>(0.5));
    const Time tgo_pos = max_of(t_go_ - half, Time{});
    const auto cos_prev = fx::sqrt(max_of(A::template q<2>(1.0) - sin_a_prev_ * sin_a_prev_, Q<2>{}));
    const Acc gc_mid = gc + fx::rescale<-9>(gc_rate(geo, cos_prev) * half);
    const auto a_t_mid = div<-10>(a_t_, A::template q<1>(1.0) - fx::rescale<1>(div<-1>(half, tau_)));
    const Acc n = gc_mid + c1_ + fx::rescale<-9>(c2_ * tgo_pos);
    o.sin_alpha = limit(div<1>(n, a_t_mid), A::template q<1>(-1.0), A::template q<1>(1.0));
    sin_a_prev_ = o.sin_alpha;
    const Acc ny = c1y_ + fx::rescale<-9>(c2y_ * tgo_pos) +
                   mul<-9>(geo.g, div<-4>(geo.y, r21));  // + mu y / r^3 (out-of-plane gravity)
    o.sin_yaw = limit(div<1>(ny, a_t_mid), A::template q<1>(-0.5), A::template q<1>(0.5));
    const auto cos2 = A::template q<2>(1.0) - o.sin_alpha * o.sin_alpha - o.sin_yaw * o.sin_yaw;
    const auto cos_a = fx::sqrt(max_of(cos2, Q<2>{}));
    // The local frame turns by theta' dt/2 by the middle of the hold: build the inertial thrust
    // direction from the mid-hold r_hat and theta_hat (first order in the angle, ~1e-3 rad).
    const auto turn = mul<1>(geo.theta_dot, half);
    const Unit rhat_mid = rhat + fx::rescale<1>(that * turn);
    const Unit that_mid = that - fx::rescale<1>(rhat * turn);
    o.u_thrust = fx::rescale<1>(rhat_mid * o.sin_alpha) + fx::rescale<1>(that_mid * cos_a) +
                 fx::rescale<1>(tg.n_plane * o.sin_yaw);

    o.t_go = t_go_;
    o.frozen = frozen_;
    if (!cutoff_scheduled_ && t_go_ < cutoff_) {
      cutoff_scheduled_ = true;
      o.cutoff_due = true;
      o.t_cutoff = nav.t + fx::rescale<19>(max_of(t_go_, Time{}));
    }
    predict_burnout(geo, tg, rhat, that, cos_a, o);
    o.c1 = c1_;
    o.c2 = c2_;
    o.k_hc = k_hc_;
    return o;
  }

  bool cutoff_scheduled() const { return cutoff_scheduled_; }

 private:
  struct Geo {
    Q<24, dim::M> r;
    Q<7, dim::MPerCs> rdot, vth;
    Q<17, dim::M> y;
    Q<7, dim::MPerCs> ydot;
    Q<25, gdim::M2PerCs> h;
    Q<-12, gdim::MPerCs2> g;
    Acc gc;
    Q<-16, gdim::PerCs> theta_dot;
    Q<-21, gdim::PerCs> rdot_r;
  };
  struct Steer {
    Acc c1{}, c1y{};
    Q<-22, gdim::MPerCs3> c2{}, c2y{};
    Q<1> sin_a{}, cos_a{};
    Acc n{};  // the radial acceleration program now, Eq. 6.25's right-hand side less a_T sin
  };

  // App. B: 1/a_T = gamma + beta t (Eq. B.12) fitted by growing-memory least squares to the
  // measured reciprocals dt/|dv| (one per cycle, at the cycle's mid-point; equal spacing), so
  // v_e = -1/beta (Eq. B.14) and tau = v_e / a_T (Eq. B.9).
  void filter_thrust(const Nav& nav) {
    if (n_samples_ > 0) y_est_ = y_est_ + mul<12>(beta_, nav.dt);  // carried to this mid-point
    if (nav.thrusting_whole_cycle) {
      const auto dv = fx::abval(nav.dv);
      const auto y_meas = div<12>(nav.dt, dv);  // cs^2/m
      ++n_samples_;
      if (n_samples_ == 1) {
        y_est_ = y_meas;  // beta keeps its prior, -1 / v_e nominal
      } else {
        // Expanding-memory least squares for a line (equal spacing; a skipped sample is only
        // predicted, which keeps exactly linear data exact).
        const double n = n_samples_;
        const auto g1 = A::template q<1>(2.0 * (2.0 * n - 1.0) / (n * (n + 1.0)));
        const auto g2 = A::template q<1>(6.0 / (n * (n + 1.0)));
        const auto e = y_meas - y_est_;
        y_est_ = y_est_ + mul<12>(g1, e);
        beta_ = beta_ + div<-4>(mul<12>(g2, e), nav.dt);
      }
    }
    if (n_samples_ == 0) return;
    // The estimate now (half a cycle after the last mid-point).
    // App. B's slope from a few samples 2 s apart is one PIPA pulse (1 cm/s of ~6.5 m/s) away from
    // +/-70% wrong: with IMU errors a run read v_e = 4300 m/s and T_go = 0.5 s on its second cycle
    // and cut the engine off. Until the line spans slope_min_samples the prior slope is used (the
    // least-squares line is still kept, so it is exact once used).
    const auto beta = n_samples_ < p_.slope_min_samples ? beta_prior_ : beta_;
    const auto y_now = y_est_ + mul<12>(beta, fx::rescale<17>(mul<17>(nav.dt, A::template q<0>(0.5))));
    a_t_ = div<-10>(A::template q<1>(1.0), y_now);
    const auto neg_beta = -beta;
    v_e_ = div<6>(A::template q<1>(1.0), neg_beta);
    tau_ = mul<17>(v_e_, y_now);
    have_filter_ = true;
  }

  // The r_D the T_go loop and the plane prediction use: the target radius, or (free altitude,
  // burnout attitude) the predicted burnout radius, Eq. 6.69 with the present c1, c2.
  Q<24, dim::M> burnout_radius(const Geo& geo, const Targets& tg, Time tgo) const {
    if (tg.mode == AscentMode::radius_control || !t_go_valid_) return tg.r_d;
    const auto t2 = mul<34>(tgo, tgo);
    auto dr = mul<24>(geo.rdot, tgo) + mul<24>(mul<-10>(c1_, A::template q<0>(0.5)), t2);
    if (tg.mode == AscentMode::burnout_attitude) {
      // + c2 T^3 / 3 (double integral of p2 = T - t)
      const auto c2t = mul<-9>(c2_, tgo);
      dr = dr + mul<24>(mul<-10>(c2t, A::template q<0>(1.0 / 3.0)), t2);
    }
    return geo.r + dr;
  }

  // Eq. 6.23 (radius control), 6.63 (free altitude) or 6.94-6.95 (burnout attitude) for c1, c2
  // at time to go t, and the thrust angle of Eq. 6.26 now.
  Steer steering(const Geo& geo, const Targets& tg, Time t, Q<24, dim::M> r_d) const {
    Steer s;
    const Time tmin = A::template q<17, dim::Cs>(100.0);  // keep the E matrix finite
    const Time tt = max_of(t, tmin);
    const auto d_rdot = tg.rdot_d - geo.rdot;
    const auto e1 = div<-9>(d_rdot, tt);  // (r'_D - r'_0) / T_go
    if (tg.mode == AscentMode::radius_control) {
      // E matrix, Eq. 6.23: c1 = 4 e1 - 6 e2, c2 T_go = -6 e1 + 12 e2,
      // e2 = (r_D - r_0 - r'_0 T_go) / T_go^2.
      const auto d_r = fx::rescale<16>(r_d - geo.r - mul<24>(geo.rdot, tt));
      const auto e2 = div<-9>(div<-1>(d_r, tt), tt);
      s.c1 = mul<-9>(A::template q<3>(4.0), e1) - mul<-9>(A::template q<3>(6.0), e2);
      const Acc c2t = mul<-9>(A::template q<3>(-6.0), e1) + mul<-9>(A::template q<4>(12.0), e2);
      s.c2 = div<-22>(c2t, tt);
    } else if (tg.mode == AscentMode::free_altitude) {
      s.c1 = e1;  // Eq. 6.63, p1 = 1
    } else {
      // Eq. 6.86-6.95: c1 = r''_D = -mu/r_BO^2 + v_theta_D^2 / r_BO + a_T(T) sin(alpha_D).
      const auto rbo21 = fx::rescale<21>(r_d);
      const auto g_bo = div<-12>(div<9>(mu_, rbo21), rbo21);
      const auto cf_bo = div<-12>(fx::rescale<9>(tg.vtheta_d * tg.vtheta_d), rbo21);
      const auto left = A::template q<1>(1.0) - fx::rescale<1>(div<0>(tt, tau_));
      const auto a_tf = div<-9>(a_t_, fx::rescale<1>(left));  // a_T(T) = a_T / (1 - T/tau)
      s.c1 = fx::rescale<-9>(cf_bo - g_bo) + mul<-9>(a_tf, tg.sin_alpha_d);
      const Acc c2t = mul<-9>(A::template q<2>(2.0), e1 - s.c1);  // Eq. 6.95 times T_go
      s.c2 = div<-22>(c2t, tt);
    }
    // Out of plane: the Eq. 6.23 E matrix on y, y' toward y = y' = 0 at burnout.
    {
      const auto e1y = div<-9>(-geo.ydot, tt);
      const auto d_y = fx::rescale<16>(-geo.y - fx::rescale<17>(mul<24>(geo.ydot, tt)));
      const auto e2y = div<-9>(div<-1>(d_y, tt), tt);
      s.c1y = mul<-9>(A::template q<3>(4.0), e1y) - mul<-9>(A::template q<3>(6.0), e2y);
      const Acc c2ty = mul<-9>(A::template q<3>(-6.0), e1y) + mul<-9>(A::template q<4>(12.0), e2y);
      s.c2y = div<-22>(c2ty, tt);
    }
    s.n = geo.gc + s.c1 + fx::rescale<-9>(s.c2 * tt);
    s.sin_a = limit(div<1>(s.n, a_t_), A::template q<1>(-1.0), A::template q<1>(1.0));
    // The in-plane horizontal share of the thrust, which feeds h' (Eq. 6.31b), loses the
    // out-of-plane component too.
    const Acc ny = s.c1y + fx::rescale<-9>(s.c2y * tt) + mul<-9>(geo.g, div<-4>(geo.y, fx::rescale<21>(geo.r)));
    const auto sin_y = limit(div<1>(ny, a_t_), A::template q<1>(-0.5), A::template q<1>(0.5));
    s.cos_a = fx::sqrt(max_of(A::template q<2>(1.0) - s.sin_a * s.sin_a - sin_y * sin_y, Q<2>{}));
    return s;
  }

  // d/dt(mu/r^2 - v_theta^2/r) = -(r'/r)(2 g - v_theta^2/r) - 2 (v_theta/r) v_theta', with
  // v_theta' = a_T cos(alpha) - r' v_theta / r (Eq. C.21).
  Q<-22, gdim::MPerCs3> gc_rate(const Geo& geo, Q<1> cos_a) const {
    const auto two_g_minus_cf = fx::rescale<-11>(geo.g) + fx::rescale<-11>(geo.gc);  // 2g - cf
    const auto vth_dot = fx::rescale<-9>(mul<-9>(a_t_, cos_a) - mul<-9>(geo.rdot, geo.theta_dot));
    return -mul<-22>(geo.rdot_r, two_g_minus_cf) -
           mul<-22>(mul<-15>(A::template q<1>(2.0), geo.theta_dot), vth_dot);
  }

  // H(T_go) = exp[-(h_f - h_0) / r_D v_e] from the Taylor series of Eq. 6.51, with the
  // derivatives of App. C (Eqs. C.1-C.5, C.16-C.19). With r = r_D (C.7) the r_D's cancel, so
  // each derivative is written in units of tau: with a = cos(alpha), s = sin(alpha),
  // w = alpha' tau, u = T_go / tau,
  //   h' k tau = a,  h'' k tau^2 = a - s w,  h3 k tau^3 = 2 b - a w^2,  h4 k tau^4 = 3 c + s w^3
  // (k = 1 / r_D v_e; b, c the previous two), and H = sum of H^(n) tau^n u^n / n!.
  Q<1> h_of(const Geo& geo, const Steer& s, Time t) const {
    // alpha': d/dt sin(alpha) = (N' + N beta ... ): with 1/a_T linear (B.12),
    // tau d(sin alpha)/dt = (N' tau - N) / a_T, N' = d/dt(mu/r^2 - v_theta^2/r) - c2.
    // d/dt(mu/r^2 - v_theta^2/r) = -(r'/r)(2 g - v_theta^2/r) - 2 (v_theta/r) v_theta',
    // v_theta' = a_T cos(alpha) - r' v_theta / r (Eq. C.21).
    const auto gc_dot = gc_rate(geo, s.cos_a);
    const Q<-22, gdim::MPerCs3> n_dot = gc_dot - s.c2;
    const auto sdot_tau = div<3>(fx::rescale<-7>(fx::rescale<-9>(n_dot * tau_) - s.n), a_t_);
    const auto cos_floor = max_of(s.cos_a, A::template q<1>(0.1));
    const auto w = limit(div<4>(sdot_tau, cos_floor), A::template q<4>(-4.0), A::template q<4>(4.0));
    const auto a = s.cos_a;
    const auto sa = s.sin_a;
    const auto b = fx::rescale<4>(a) - mul<4>(sa, w);
    const auto w2 = mul<6>(w, w);
    const auto c = mul<6>(A::template q<2>(2.0), b) - mul<6>(a, w2);
    const auto d = mul<8>(A::template q<2>(3.0), c) + mul<8>(sa, mul<8>(w2, w));
    // Taylor coefficients times tau^n (C.1-C.5).
    const auto a2 = mul<2>(a, a);
    const auto k1 = -a;                                    // H' tau
    const auto k2 = fx::rescale<4>(a2) - b;                // H'' tau^2
    const auto k3 = -mul<6>(a2, a) + mul<6>(A::template q<3>(3.0), mul<4>(a, b)) - c;  // H3 tau^3
    const auto k4 = mul<8>(a2, a2) - mul<8>(A::template q<3>(6.0), mul<4>(a2, b)) +
                    mul<8>(A::template q<3>(4.0), mul<6>(a, c)) +
                    mul<8>(A::template q<2>(3.0), mul<8>(b, b)) - d;  // H4 tau^4
    const auto u = div<0>(t, tau_);
    // Horner at B8: H = 1 + u (k1 + u (k2/2 + u (k3/6 + u k4/24)))
    auto acc = mul<8>(k4, A::template q<0>(1.0 / 24.0));
    acc = fx::rescale<8>(mul<6>(k3, A::template q<0>(1.0 / 6.0))) + mul<8>(u, acc);
    acc = fx::rescale<8>(mul<4>(k2, A::template q<0>(0.5))) + mul<8>(u, acc);
    acc = fx::rescale<8>(k1) + mul<8>(u, acc);
    return A::template q<1>(1.0) + mul<1>(u, acc);
  }

  // Sec. 6.2.6, Eqs. 6.72-6.80: theta_go = T (2 theta'_0 + theta'_f) / 3 + theta''_0 T^2 / 6,
  // the quadratic theta'(t) through theta'_0, theta''_0 and theta'_f integrated; then
  // r_BO = r_BO (cos theta_go r_hat + sin theta_go theta_hat).
  void predict_burnout(const Geo& geo, const Targets& tg, const Unit& rhat, const Unit& that,
                       Q<1> cos_a, Output& o) const {
    const Time t = max_of(t_go_, Time{});
    const auto r21 = fx::rescale<21>(geo.r);
    const auto rbo = r_d_;
    const auto theta_dot_f = div<-16>(tg.vtheta_d, fx::rescale<21>(rbo));
    // theta''_0 = h'_0 / r^2 - 2 r' h / r^3 = (a_T cos(alpha) - 2 r' theta'_0) / r   (Eq. 6.77)
    const auto num = mul<-10>(a_t_, cos_a) -
                     fx::rescale<-10>(mul<-9>(A::template q<2>(2.0), mul<-9>(geo.rdot, geo.theta_dot)));
    const auto theta_ddot = div<-30>(num, r21);
    const auto td14 = fx::rescale<-14>(geo.theta_dot);
    const auto rate = mul<-16>(td14 + td14 + fx::rescale<-14>(theta_dot_f), A::template q<0>(1.0 / 3.0)) +
                      mul<-16>(mul<-14>(theta_ddot, t), A::template q<0>(1.0 / 6.0));
    o.theta_go = mul<1>(rate, t);
    const auto ang = to_angle(mul<0>(o.theta_go, A::template q<-2>(1.0 / 6.283185307179586)));
    const auto dir = fx::rescale<1>(rhat * fx::cos(ang)) + fx::rescale<1>(that * fx::sin(ang));
    o.r_bo = fx::rescale<24>(dir * rbo);
    o.r_bo_mag = rbo;
  }

  EGuidanceParams p_;
  Q<30, gdim::M3PerCs2> mu_{};
  Time freeze_{}, cutoff_{};
  // 1/a_T filter (App. B)
  int n_samples_ = 0;
  bool have_filter_ = false;
  Q<12, gdim::Cs2PerM> y_est_{};
  Q<-4, gdim::CsPerM> beta_{};
  Q<-4, gdim::CsPerM> beta_prior_{};  // -1 / v_e nominal (App. B prior)
  Q<-10, gdim::MPerCs2> a_t_{};
  Q<6, dim::MPerCs> v_e_{};
  Time tau_{};
  // T_go loop and steering
  bool initialised_ = false, t_go_valid_ = false, frozen_ = false, cutoff_scheduled_ = false;
  Clock t_last_{};
  Time t_go_{};
  Q<1> k_hc_{};
  Q<1> sin_a_prev_{};
  Q<24, dim::M> r_d_{};
  Acc c1_{}, c1y_{};
  Q<-22, gdim::MPerCs3> c2_{}, c2y_{};
};

}  // namespace lgc::guidance
