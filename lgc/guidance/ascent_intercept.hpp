#pragma once
// Powered ascent to intercept (R-446 Sec. 6.2.5, Eqs. 6.70-6.71), over the arithmetic policy.
// Each guidance cycle, before the E guidance step: T_ff = TOF - (t + T_go) with the burnout time
// and position predicted on the previous cycle (Sec. 6.2.6); Lambert (lgc/orbit) from the
// predicted burnout point to the aim point in T_ff gives the velocity required at burnout, whose
// radial and horizontal components become the E guidance targets r'_D and v_theta_D. A launch
// delay shortens T_ff, so the time of arrival stays fixed.
#include "lgc/guidance/e_guidance.hpp"
#include "lgc/orbit/orbit.hpp"

namespace lgc::guidance {

template <class A>
class AscentIntercept {
 public:
  using G = EGuidance<A>;
  // aim point (B24 m as the guidance holds positions), time of arrival from the nominal ignition
  AscentIntercept(typename G::Pos r_aim, typename G::Clock tof, orbit::Mu<A> mu)
      : r_aim_(fx::rescale<27>(r_aim)), tof_(tof), mu_(mu) {}

  // Sets tg.rdot_d and tg.vtheta_d for the cycle at time t. Before the first guidance output,
  // the present position and `t_bo_guess` stand in for the burnout prediction (Sec. 6.2.5: "the
  // starting value is not critical"). Returns the Lambert status.
  orbit::Status update(typename G::Clock t, typename G::Targets& tg) {
    if (!have_prediction_) return orbit::Status::bad_input;
    // Eq. 6.71 (t_bo = t + T_go). With the predicted burnout at or after the clock's origin the
    // difference stays inside B19 cs (5,242.8 s) and is formed there, then rescaled. An abort's
    // clock starts 1,000 s after the abort (abort_program.hpp): its burnout comes before that
    // origin and its free fall (~5,700 s) is longer than B19 reaches, so with a burnout before the
    // origin it is formed at B28 from the two times, each rounded to the centisecond first.
    const auto t_ff = t_bo_ < typename G::Clock{} ? fx::rescale<28>(tof_) - fx::rescale<28>(t_bo_)
                                                  : fx::rescale<28>(tof_ - t_bo_);
    orbit::LambertOptions<A> opt;
    opt.transfer = orbit::Transfer::by_normal;
    opt.has_normal = true;
    opt.normal = tg.n_plane;
    const auto l = orbit::lambert<A>(fx::rescale<27>(r_bo_), r_aim_, t_ff, mu_, opt);
    last_status_ = l.status;
    if (l.status != orbit::Status::ok) return l.status;  // keep the previous targets
    const auto rhat = fx::unit(r_bo_);
    const auto that = fx::unit(fx::rescale<1>(fx::cross(tg.n_plane, rhat)));
    tg.rdot_d = fx::rescale<7>(fx::dot(l.v1, rhat));
    tg.vtheta_d = fx::rescale<7>(fx::dot(l.v1, that));
    (void)t;
    return l.status;
  }
  // The burnout prediction to use next cycle: position and time (t + T_go).
  void predict(typename G::Pos r_bo, typename G::Clock t_bo) {
    r_bo_ = r_bo;
    t_bo_ = t_bo;
    have_prediction_ = true;
  }
  orbit::Status last_status() const { return last_status_; }

 private:
  orbit::Pos<A> r_aim_;
  typename G::Clock tof_;
  orbit::Mu<A> mu_;
  typename G::Pos r_bo_{};
  typename G::Clock t_bo_{};
  bool have_prediction_ = false;
  orbit::Status last_status_ = orbit::Status::bad_input;
};

}  // namespace lgc::guidance
