#pragma once
// What the two SUNDIALS integrators (CvodeIntegrator for coasts, ErkIntegrator for thrusting
// flight) share: the SUNDIALS context, the state and absolute-tolerance vectors laid out as
// StateVector, the ODE callbacks (their user data is the OdeSystem) and the flag check.
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include "sim/truth/ode_system.hpp"
#include "sim/truth/sim_config.hpp"

namespace sim {

class SundialsState {
 public:
  explicit SundialsState(const IntegratorConfig& config);
  ~SundialsState();
  SundialsState(const SundialsState&) = delete;
  SundialsState& operator=(const SundialsState&) = delete;

  SUNContext context() const { return ctx_; }
  N_Vector y() const { return y_; }
  N_Vector atol() const { return atol_; }
  // y0 into the solver's vector (a restart).
  void load(const StateVector& y0);
  // The solver's vector as the current state (after a step).
  void store();
  const StateVector& state() const { return y_now_; }

 private:
  SUNContext ctx_ = nullptr;
  N_Vector y_ = nullptr;
  N_Vector atol_ = nullptr;
  StateVector y_now_{};
};

// The ODE right-hand side and root functions for CVODE and ARKODE; user data: the OdeSystem.
int ode_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* system);
int ode_roots(sunrealtype t, N_Vector y, sunrealtype* g, void* system);
inline void* user_data(const OdeSystem& system) { return const_cast<OdeSystem*>(&system); }

// Throws "sim: SOLVER WHAT failed, flag N" for a negative SUNDIALS return flag.
void check_flag(int flag, const char* solver, const char* what);

}  // namespace sim
