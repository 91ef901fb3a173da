#pragma once
// P20's pointing for a mark (R-446 7.2.2; mark_cycle.hpp step 0), on the words: the LEM's attitude
// by CALCGA (body +Z along the line of sight projected into the LEM's orbit plane, +Y along minus
// the orbit normal, +X up) as IMU CDU counts, and the RR's designation, shaft S and trunnion T of
// the boresight (sin S cos T, -sin T, cos S cos T) in the nav base (the body on the LM;
// docs/sensors-radar.md), as RR CDU counts: S = atan2(l_x, l_z), T = arcsin(-l_y) for the line of
// sight l in body axes. The body axes are the commanded ones or, in the terminal phase (whose
// guidance owns the attitude), the ones the CDUs read (body_axis_ref). On P20's flight path
// (tests/lgc/compile/p20_terminal_flight_path.cpp).
#include <cstdint>

#include "lgc/programs/calcga.hpp"
#include "lgc/programs/cdu_steering.hpp"
#include "lgc/programs/terminal_phase.hpp"
#include "lgc/rendezvous/terminal_scales.hpp"

namespace lgc::programs {

struct MarkPointing {
  std::int32_t imu_counts[3] = {0, 0, 0};  // CDUX, CDUY, CDUZ (outer, inner, middle)
  std::int32_t rr_counts[2] = {0, 0};      // shaft, trunnion
};

// r_own, v_own: the pointing vehicle's state (P20: SERVICER's RN, VN; the CMC: its CSM state);
// r_target: the other vehicle at the same time (B24 m); cdu: the CDUs' angles, used when
// `through_cdus` (P20's terminal phase). The attitude is CALCGA's in the own orbit plane.
template <class A>
MarkPointing mark_pointing(const typename rendezvous::terminal::Words<A>::Pos& r_own,
                           const typename rendezvous::terminal::Words<A>::Vel& v_own,
                           const typename rendezvous::terminal::Words<A>::Pos& r_target, const typename A::template M<1>& refsmmat,
                           bool through_cdus, const typename A::template Q<0, fx::dim::Rev> (&cdu)[3]) {
  MarkPointing out;
  const auto los = r_target - r_own;  // B24 m
  const typename A::template V<1> n = fx::unit(fx::cross(r_own, v_own));
  const typename A::template V<1> xb = fx::unit(fx::cross(los, n));
  const GimbalCommand<A> g = calcga<A>(xb, n, refsmmat);
  out.imu_counts[0] = cdu_counts_of<A>(g.outer);
  out.imu_counts[1] = cdu_counts_of<A>(g.inner);
  out.imu_counts[2] = cdu_counts_of<A>(g.middle);
  typename A::template V<1> axes[3];
  if (through_cdus) {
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
  out.rr_counts[0] = cdu_counts_of<A>(arctan2<A>(l[0], l[2]));
  out.rr_counts[1] = cdu_counts_of<A>(fx::arcsin(-l[1]));
  return out;
}

}  // namespace lgc::programs
