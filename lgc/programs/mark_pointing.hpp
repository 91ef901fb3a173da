#pragma once
// P20's pointing for a mark (R-446 7.2.2; mark_cycle.hpp step 0), on the words: the LEM's attitude
// by CALCGA (body +Z along the line of sight projected into the LEM's orbit plane, +Y along minus
// the orbit normal, +X up) as IMU CDU counts, and the RR's designation, shaft S and trunnion T of
// the boresight (sin S cos T, -sin T, cos S cos T) in the nav base (the body on the LM;
// docs/sensors-radar.md), as RR CDU counts: S = atan2(l_x, l_z), T = arcsin(-l_y) for the line of
// sight l in body axes. The body axes are the commanded ones or, in the terminal phase (whose
// guidance owns the attitude), the ones the CDUs read (body_axis_ref). On P20's flight path
// (tests/lgc/compile/p20_terminal_flight_path.cpp).
#include <cmath>
#include <cstdint>

#include "lgc/programs/calcga.hpp"
#include "lgc/programs/cdu_angles.hpp"
#include "lgc/programs/terminal_phase.hpp"
#include "lgc/rendezvous/terminal_scales.hpp"

namespace lgc::programs {

// An angle word (B0 rev) as CDU counts (2^15 a revolution), rounded on the 13 bits below a count.
template <class A>
std::int32_t rev_counts(typename A::template Q<0, fx::dim::Rev> a) {
  if constexpr (A::kFlight) {
    return wrap_counts(static_cast<std::int32_t>((static_cast<std::int64_t>(a.lsbs()) + 4096) >> 13));
  } else {
    return wrap_counts(static_cast<std::int32_t>(std::lround(a * 32768.0)));
  }
}

struct MarkPointing {
  std::int32_t imu_counts[3] = {0, 0, 0};  // CDUX, CDUY, CDUZ (outer, inner, middle)
  std::int32_t rr_counts[2] = {0, 0};      // shaft, trunnion
};

// r_lem, v_lem: SERVICER's RN, VN; r_cm: the CSM ephemeris at the same time (B24 m);
// cdu: the CDUs' angles, used in the terminal phase.
template <class A>
MarkPointing mark_pointing(const typename rendezvous::terminal::Words<A>::Pos& r_lem,
                           const typename rendezvous::terminal::Words<A>::Vel& v_lem,
                           const typename rendezvous::terminal::Words<A>::Pos& r_cm, const typename A::template M<1>& refsmmat,
                           bool terminal, const typename A::template Q<0, fx::dim::Rev> (&cdu)[3]) {
  MarkPointing out;
  const auto los = r_cm - r_lem;  // B24 m
  const typename A::template V<1> n = fx::unit(fx::cross(r_lem, v_lem));
  const typename A::template V<1> xb = fx::unit(fx::cross(los, n));
  const GimbalCommand<A> g = calcga<A>(xb, n, refsmmat);
  out.imu_counts[0] = rev_counts<A>(g.outer);
  out.imu_counts[1] = rev_counts<A>(g.inner);
  out.imu_counts[2] = rev_counts<A>(g.middle);
  typename A::template V<1> axes[3];
  if (terminal) {
    for (int i = 0; i < 3; ++i) axes[i] = body_axis_ref<A>(i, 1, refsmmat, cdu);
  } else {
    axes[0] = xb;
    axes[1] = -n;
    axes[2] = fx::rescale<1>(fx::cross(xb, axes[1]));
  }
  const auto u = fx::unit(los);
  typename A::template V<1> l{};
  for (int i = 0; i < 3; ++i) l[i] = fx::rescale<1>(fx::dot(u, axes[i]));
  l = fx::unit(l);
  out.rr_counts[0] = rev_counts<A>(arctan2<A>(l[0], l[2]));
  out.rr_counts[1] = rev_counts<A>(fx::arcsin(-l[1]));
  return out;
}

}  // namespace lgc::programs
