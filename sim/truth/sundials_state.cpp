#include "sim/truth/sundials_state.hpp"

#include <stdexcept>
#include <string>

#include "sim/truth/serial_ops.hpp"

namespace sim {

SundialsState::SundialsState(const IntegratorConfig& config) {
  check_flag(SUNContext_Create(nullptr, &ctx_), "SUNDIALS", "SUNContext_Create");
  y_ = N_VNew_Serial(kStateSize, ctx_);
  atol_ = N_VNew_Serial(kStateSize, ctx_);
  if (!y_ || !atol_) throw std::runtime_error("sim: N_VNew_Serial failed");
  // Before any solver clones y_: every vector CVODE/ARKODE work on gets the compiled kernels
  // (bit-identical to the library's, serial_ops.hpp says why).
  install_serial_ops(y_);
  install_serial_ops(atol_);
  double* a = N_VGetArrayPointer(atol_);
  for (int i = 0; i < 3; ++i) a[i] = config.atol_position_m;
  for (int i = 3; i < 6; ++i) a[i] = config.atol_velocity_mps;
  a[6] = config.atol_mass_kg;
  for (int i = 7; i < 10; ++i) a[i] = config.atol_dv_sensed_mps;
}

SundialsState::~SundialsState() {
  if (atol_) N_VDestroy(atol_);
  if (y_) N_VDestroy(y_);
  if (ctx_) SUNContext_Free(&ctx_);
}

void SundialsState::load(const StateVector& y0) {
  double* y = N_VGetArrayPointer(y_);
  for (int i = 0; i < kStateSize; ++i) y[i] = y0[i];
  y_now_ = y0;
}

void SundialsState::store() {
  const double* y = N_VGetArrayPointer(y_);
  for (int i = 0; i < kStateSize; ++i) y_now_[i] = y[i];
}

int ode_rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* system) {
  static_cast<const OdeSystem*>(system)->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int ode_roots(sunrealtype t, N_Vector y, sunrealtype* g, void* system) {
  static_cast<const OdeSystem*>(system)->root_functions(t, N_VGetArrayPointer(y), g);
  return 0;
}

void check_flag(int flag, const char* solver, const char* what) {
  if (flag < 0)
    throw std::runtime_error(std::string("sim: ") + solver + " " + what + " failed, flag " + std::to_string(flag));
}

}  // namespace sim
