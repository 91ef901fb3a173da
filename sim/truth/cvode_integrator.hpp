#pragma once
// One CVODE instance for one vehicle's translational state (dependencies.md call order):
// Adams-Moulton with the fixed-point nonlinear solver, which suits non-stiff orbital motion and
// lets a coasting vehicle take long internal steps while frames only interpolate (CV_NORMAL
// dense output). Discontinuities (engine on/off, staging, cutoff impulse) are handled by the
// owner with a stop time and reset(), so no step straddles one.
#include <cvode/cvode.h>
#include <sundials/sundials_nonlinearsolver.h>

#include "sim/truth/ode_system.hpp"
#include "sim/truth/sim_config.hpp"
#include "sim/truth/sundials_state.hpp"

namespace sim {

class CvodeIntegrator {
 public:
  enum class Status { reached, stop_time, root };

  CvodeIntegrator(const IntegratorConfig& config, const OdeSystem& system);
  ~CvodeIntegrator();
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  // Restarts at (t0, y0): CVodeInit the first time, CVodeReInit after. stop_s bounds every
  // later step (an event time, or +huge when there is none). With roots false the root
  // functions are switched off for this segment (a coast whose conic cannot reach the surface),
  // which saves their evaluation at every output time.
  void reset(double t0_s, const StateVector& y0, double stop_s, bool roots = true);
  // Integrates toward tout; returns where it stopped (tout, the stop time, or an impact root).
  Status advance(double tout_s, double& t_reached_s);
  // After Status::root: which root function crossed (0 or 1).
  int root_index() const;
  const StateVector& state() const { return sv_.state(); }
  // Internal steps since construction (CVodeReInit zeroes CVODE's own counter).
  long steps() const;
  // reset() calls so far (each one restarts CVODE at order 1; for benchmarks).
  long resets() const { return resets_; }

 private:
  const OdeSystem& system_;
  SundialsState sv_;
  void* mem_ = nullptr;
  SUNNonlinearSolver nls_ = nullptr;
  bool initialised_ = false;
  bool roots_on_ = false;
  double rtol_;
  long resets_ = 0;
  long steps_before_ = 0;  // steps of the segments before the current one
};

}  // namespace sim
