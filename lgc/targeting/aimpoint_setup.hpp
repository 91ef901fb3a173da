#pragma once
// The program's start: the prelaunch load scaled into the program's units, the CSM orbit normal,
// the predicted injection point R'_LEM, and the search for the injection time t_1 at which the
// CSM leads R'_LEM by a given theta_0 (R-446 Sec. 5.4, Fig. 5.5).
#include "lgc/targeting/aimpoint_candidate.hpp"
#include "lgc/targeting/aimpoint_config.hpp"
#include "lgc/targeting/aimpoint_inputs.hpp"
#include "sim/core/units.hpp"

namespace lgc::targeting {

inline constexpr double kDegToRev = 1.0 / 360.0;
using sim::units::kFtToM;
inline constexpr double kMpsToMpcs = 0.01;

template <class A>
struct Setup {
  using S = Scaled<A>;
  Constants<A> k;
  typename S::Pos r_csm0{};          // R_CM at t_ref
  typename S::Vel v_csm0{};          // V_CM at t_ref
  typename S::Unit n{};              // CSM orbit normal
  typename S::Pos r_injection{};     // R'_LEM
  typename S::Unit u_injection_plane{};  // R'_LEM projected into the CSM orbit plane
  typename S::Angle site_out_of_plane{};
};

template <class A>
typename Scaled<A>::Pos scale_position(const std::array<double, 3>& r_m) {
  return A::template v<Scaled<A>::kR, dim::M>(r_m[0], r_m[1], r_m[2]);
}
template <class A>
typename Scaled<A>::Vel scale_velocity(const std::array<double, 3>& v_mps) {
  return A::template v<Scaled<A>::kV, dim::MPerCs>(v_mps[0] * kMpsToMpcs, v_mps[1] * kMpsToMpcs,
                                                   v_mps[2] * kMpsToMpcs);
}
template <class A>
typename Scaled<A>::Time scale_time(double t_s) {
  return A::template q<Scaled<A>::kT, dim::Cs>(t_s * 100.0);
}
template <class A>
typename Scaled<A>::Angle scale_angle(double deg) {
  return A::template q<0, dim::Rev>(deg * kDegToRev);
}

template <class A>
Setup<A> make_setup(const AimpointInputs& in, const AimpointConfig& cfg) {
  using S = Scaled<A>;
  Setup<A> s;
  s.k.mu = A::template q<30, fx::Dim<3, -2>>(in.mu_m3ps2 * 1e-4);  // m^3/s^2 -> m^3/cs^2
  s.k.moon_radius = A::template q<22, dim::M>(in.moon_radius_m);
  s.k.dv_limit = A::template q<S::kV, dim::MPerCs>(cfg.dv_limit_fps * kFtToM * kMpsToMpcs);
  s.k.perilune_min = A::template q<22, dim::M>(cfg.perilune_min_ft * kFtToM);
  s.r_csm0 = scale_position<A>(in.r_csm_mci_m);
  s.v_csm0 = scale_velocity<A>(in.v_csm_mci_mps);
  s.n = orbit_normal<A>(s.r_csm0, s.v_csm0);
  const auto r_site = scale_position<A>(in.r_site_mci_m);
  s.site_out_of_plane = out_of_plane<A>(r_site, s.n);
  const auto r_inj = A::template q<S::kR, dim::M>(in.moon_radius_m + cfg.injection_altitude_ft * kFtToM);
  s.r_injection = injection_point<A>(r_site, s.n, scale_angle<A>(cfg.ascent_arc_deg), r_inj);
  s.u_injection_plane = project_into_plane<A>(fx::unit(s.r_injection), s.n);
  return s;
}

// The CSM at injection time t_1 (from t_ref) for a separation angle theta_0.
template <class A>
struct CsmAtInjection {
  typename Scaled<A>::Time t1{};
  typename Scaled<A>::Pos r{};
  typename Scaled<A>::Vel v{};
  typename Scaled<A>::Rate omega{};
  bool ok = false;
};

// Newton on time: theta(t) grows at the CSM's angular rate, so each pass moves t by the angle
// still missing divided by that rate. A circular orbit converges in one pass; four cover an
// eccentric CSM orbit. `guess` picks the CSM pass (the nearest solution to it is found).
// Kepler for the CSM at t, or at t +/- 1 cs if the routine does not converge at t (a conic-routine
// failure at one instant says nothing about the orbit; 1 cs moves the CSM 17 m). `t` is updated
// to the time actually used.
template <class A>
typename OrbitCalls<A>::State csm_kepler(const Setup<A>& s, typename Scaled<A>::Time& t) {
  const auto one_cs = A::template q<Scaled<A>::kT, dim::Cs>(1.0);
  auto st = OrbitCalls<A>::kepler(s.r_csm0, s.v_csm0, t, s.k.mu);
  if (st.ok) return st;
  for (const auto& dt : {one_cs, -one_cs}) {
    st = OrbitCalls<A>::kepler(s.r_csm0, s.v_csm0, t + dt, s.k.mu);
    if (st.ok) {
      t = t + dt;
      return st;
    }
  }
  return st;
}

template <class A>
CsmAtInjection<A> csm_at_separation(const Setup<A>& s, typename Scaled<A>::Angle theta0,
                                    typename Scaled<A>::Time guess) {
  using S = Scaled<A>;
  CsmAtInjection<A> c;
  const auto half = A::template q<0, dim::Rev>(0.5);
  c.t1 = guess;
  for (int pass = 0; pass < 4; ++pass) {
    const auto st = csm_kepler<A>(s, c.t1);
    if (!st.ok) return c;
    c.r = st.r;
    c.v = st.v;
    c.omega = angular_rate<A>(st.r, st.v);
    auto d = theta0 - separation_angle<A>(s.u_injection_plane, st.r, s.n);
    if (d > half) d = (d - half) - half;
    if (d < -half) d = (d + half) + half;
    c.t1 = c.t1 + fx::rescale<S::kT>(fx::rescale<1>(d) / c.omega);  // B1 rev / B-19 = B20 cs
  }
  const auto st = csm_kepler<A>(s, c.t1);
  c.r = st.r;
  c.v = st.v;
  c.omega = angular_rate<A>(st.r, st.v);
  c.ok = st.ok;
  return c;
}

}  // namespace lgc::targeting
