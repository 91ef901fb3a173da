#pragma once
// A one-step integrator (ARKODE ERKStep, Verner 6(5), 8 stages) for thrusting flight.
//
// Why not CVODE's Adams there: a thrusting vehicle's segments are short (the LGC's CDU drive
// changes the commanded attitude a few times per 2 s guidance cycle and every slew end is a
// kink in the thrust direction), and every segment boundary restarts a multistep method at
// order 1 with a tiny first step; at rtol 1e-12 the climb back to high order costs tens of
// steps per restart. A one-step method has no history: after a restart it goes on with the
// last accepted step size (bounded by the segment), so a restart costs nothing extra.
// Same contract as CvodeIntegrator: stop times are hit exactly, roots are located by ARKODE's
// root finder, frames interpolate (ARK_NORMAL dense output).
#include "sim/truth/cvode_integrator.hpp"
#include "sim/truth/sundials_state.hpp"

namespace sim {

class ErkIntegrator {
 public:
  using Status = CvodeIntegrator::Status;

  ErkIntegrator(const IntegratorConfig& config, const OdeSystem& system);
  ~ErkIntegrator();
  ErkIntegrator(const ErkIntegrator&) = delete;
  ErkIntegrator& operator=(const ErkIntegrator&) = delete;

  // Restarts at (t0, y0) with stop time stop_s; root functions always on (a thrusting vehicle
  // can always reach the surface). The first step is the one the controller had reached,
  // bounded by the segment and by 0.1 s, or ARKODE's own estimate on the first segment.
  void reset(double t0_s, const StateVector& y0, double stop_s);
  Status advance(double tout_s, double& t_reached_s);
  int root_index() const;
  const StateVector& state() const { return sv_.state(); }
  long steps() const { return steps_before_ + steps_since_reset(); }
  long resets() const { return resets_; }

 private:
  long steps_since_reset() const;

  const OdeSystem& system_;
  SundialsState sv_;
  void* mem_ = nullptr;
  bool initialised_ = false;
  double rtol_;
  long resets_ = 0;
  long steps_before_ = 0;  // ERKStepReInit zeroes ARKODE's step counter
  // The step the error controller settled on, kept across restarts. A step cut short by a stop
  // time leaves ARKODE's next step near the cut one, so that one does not replace it.
  double h_keep_s_ = 0.0;
  bool last_hit_stop_ = false;
};

}  // namespace sim
