#pragma once
// Surface tracking (R-446 5.3.2, Table 5.2): the LEM on the lunar surface updates the CSM orbit
// from rendezvous-radar marks. It is the rendezvous navigation of 7.2.2-7.2.3 with the roles of
// the two vehicles exchanged: the CSM state is estimated, the LEM (the landing site, moving with
// the Moon) is taken as known. "The same navigation" (5.3.2), so this is an adapter over an
// existing navigator (Navigator<A> or ScaledNavigator<A>), not a second filter.
//
// How the exchange is made without touching measurement.hpp. The navigators estimate the state
// held in NavState::r_lem_m/v_lem_mps and form the relative vector as (CsmState - NavState).
// Here NavState holds the CSM estimate and CsmState the known LEM, so they form
// R_LEM - R_CM = -R_CL (Fig. 7.9's R_CL = R_CM - R_LEM). The measurement frame is handed to them
// negated (i, j, k -> -i, -j, -k): every component they take, (-R_CL) . (-i) = R_CL . i and so on
// for the velocity, is then the component of the true R_CL, V_CL on the true axes. So q-hat
// (range, range rate, beta, theta and the rates) is the measurement of Fig. 7.9 unchanged. And b:
// measurement.hpp returns minus the gradient with respect to the relative vector it formed, which
// is R_LEM - R_CM here, so d/dR_CM of it is -I and that minus sign makes b = dq/dX the gradient
// with respect to the CSM state, the deviation estimated. The bias slots keep their meaning.
// tests/lgc/test_rndz_surface.cpp holds q-hat and b to a direct evaluation and central
// differences with respect to the CSM state.
//
// Measurement frame: theta's asin branch needs R_CL . i > 0 (measurement.hpp); for a LEM on the
// surface, i = the landing-site vertical keeps every line of sight above the horizon on that side.
#include <utility>

#include "lgc/rendezvous/measurement.hpp"

namespace lgc::rendezvous {

// The known LEM: the landing site's inertial position and velocity (omega x r of the Moon's
// rotation) at the mark time.
template <class A>
struct SiteState {
  Vec<A> r_lem_m;
  Vec<A> v_lem_mps;
};

template <class A>
MeasFrame<A> negated(const MeasFrame<A>& f) {
  return {f.i * Scalar<A>(-1.0), f.j * Scalar<A>(-1.0), f.k * Scalar<A>(-1.0)};
}

// q-hat and b = dq/d[dr_CSM, dv_CSM, BIAS] of one mark, exactly as SurfaceNavigator::mark has the
// navigator form them (for tests and for a caller that wants the residual's geometry).
template <class A>
MeasGeometry<A> surface_geometry(Meas type, const CsmState<A>& csm, const SiteState<A>& site, const MeasFrame<A>& frame,
                                 int bias_slot) {
  const NavState<A> s{csm.r_cm_m, csm.v_cm_mps, {}};
  return geometry<A>(type, s, CsmState<A>{site.r_lem_m, site.v_lem_mps}, negated<A>(frame), bias_slot);
}

// Nav: a navigator over policy A's NavState (Navigator<A>, ScaledNavigator<A>); its state is the
// CSM here. The covariance, root and X of the navigator are the CSM's (dX = [dr_CSM, dv_CSM, BIAS]).
template <class Nav, class A>
class SurfaceNavigator {
 public:
  template <class... Args>
  explicit SurfaceNavigator(Args&&... nav_args) : nav_(std::forward<Args>(nav_args)...) {}

  // The NavState a navigator is constructed with, from the CSM estimate and the bias estimates.
  static NavState<A> initial_state(const CsmState<A>& csm) { return {csm.r_cm_m, csm.v_cm_mps, {}}; }

  CsmState<A> csm() const { return {nav_.state().r_lem_m, nav_.state().v_lem_mps}; }
  const Scalar<A>* bias() const { return nav_.state().bias; }
  const Nav& navigator() const { return nav_; }
  Nav& navigator() { return nav_; }

  // The CSM estimate and its Phi to the next mark time (free fall: the navigators' R'' = -mu R/R^3).
  // Returns what the navigator's extrapolate returns (Navigator: Phi).
  decltype(auto) extrapolate(Scalar<A> dt_s) { return nav_.extrapolate(dt_s); }

  // One RR mark Q taken from the LEM at `site` (alpha2 its random-error variance), angles against
  // `frame` (axes of the LEM's stable member, as the rendezvous navigation takes them).
  auto mark(Meas type, Scalar<A> q, Scalar<A> alpha2, const SiteState<A>& site, const MeasFrame<A>& frame,
            int bias_slot) {
    return nav_.mark(type, q, alpha2, CsmState<A>{site.r_lem_m, site.v_lem_mps}, negated<A>(frame), bias_slot);
  }

 private:
  Nav nav_;
};

}  // namespace lgc::rendezvous
