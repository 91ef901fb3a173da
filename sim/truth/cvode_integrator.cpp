#include "sim/truth/cvode_integrator.hpp"

#include <stdexcept>

#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

namespace sim {

CvodeIntegrator::CvodeIntegrator(const IntegratorConfig& config, const OdeSystem& system)
    : system_(system), rtol_(config.rtol) {
  check(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create");
  y_ = N_VNew_Serial(kStateSize, ctx_);
  atol_ = N_VNew_Serial(kStateSize, ctx_);
  if (!y_ || !atol_) throw std::runtime_error("sim: N_VNew_Serial failed");
  double* a = N_VGetArrayPointer(atol_);
  for (int i = 0; i < 3; ++i) a[i] = config.atol_position_m;
  for (int i = 3; i < 6; ++i) a[i] = config.atol_velocity_mps;
  a[6] = config.atol_mass_kg;
  for (int i = 7; i < 10; ++i) a[i] = config.atol_dv_sensed_mps;
  mem_ = CVodeCreate(CV_ADAMS, ctx_);
  if (!mem_) throw std::runtime_error("sim: CVodeCreate failed");
}

CvodeIntegrator::~CvodeIntegrator() {
  if (mem_) CVodeFree(&mem_);
  if (nls_) SUNNonlinSolFree(nls_);
  if (atol_) N_VDestroy(atol_);
  if (y_) N_VDestroy(y_);
  if (ctx_) SUNContext_Free(&ctx_);
}

void CvodeIntegrator::check(int flag, const char* what) const {
  if (flag < 0) throw std::runtime_error(std::string("sim: CVODE ") + what + " failed, flag " +
                                         std::to_string(flag));
}

int CvodeIntegrator::rhs_cb(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  const auto* self = static_cast<const CvodeIntegrator*>(user);
  self->system_.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  return 0;
}

int CvodeIntegrator::root_cb(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
  const auto* self = static_cast<const CvodeIntegrator*>(user);
  self->system_.root_functions(t, N_VGetArrayPointer(y), g);
  return 0;
}

void CvodeIntegrator::reset(double t0_s, const StateVector& y0, double stop_s, bool roots) {
  double* y = N_VGetArrayPointer(y_);
  for (int i = 0; i < kStateSize; ++i) y[i] = y0[i];
  y_now_ = y0;
  ++resets_;
  if (!initialised_) {
    check(CVodeInit(mem_, rhs_cb, t0_s, y_), "CVodeInit");
    check(CVodeSVtolerances(mem_, rtol_, atol_), "CVodeSVtolerances");
    check(CVodeSetUserData(mem_, this), "CVodeSetUserData");
    nls_ = SUNNonlinSol_FixedPoint(y_, 0, ctx_);
    if (!nls_) throw std::runtime_error("sim: SUNNonlinSol_FixedPoint failed");
    check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
    // A test may integrate hours in one call; frames never come near this bound.
    check(CVodeSetMaxNumSteps(mem_, 1000000), "CVodeSetMaxNumSteps");
    initialised_ = true;
  } else {
    long n = 0;
    CVodeGetNumSteps(mem_, &n);
    steps_before_ += n;
    check(CVodeReInit(mem_, t0_s, y_), "CVodeReInit");
  }
  if (roots != roots_on_) {
    if (roots) {
      check(CVodeRootInit(mem_, OdeSystem::kRoots, root_cb), "CVodeRootInit");
      int dirs[OdeSystem::kRoots] = {+1, -1};  // arm while rising; impact only while descending
      check(CVodeSetRootDirection(mem_, dirs), "CVodeSetRootDirection");
      check(CVodeSetNoInactiveRootWarn(mem_), "CVodeSetNoInactiveRootWarn");
    } else {
      check(CVodeRootInit(mem_, 0, nullptr), "CVodeRootInit");
    }
    roots_on_ = roots;
  }
  check(CVodeSetStopTime(mem_, stop_s), "CVodeSetStopTime");
}

CvodeIntegrator::Status CvodeIntegrator::advance(double tout_s, double& t_reached_s) {
  sunrealtype t = 0.0;
  const int flag = CVode(mem_, tout_s, y_, &t, CV_NORMAL);
  check(flag, "CVode");
  const double* y = N_VGetArrayPointer(y_);
  for (int i = 0; i < kStateSize; ++i) y_now_[i] = y[i];
  t_reached_s = t;
  if (flag == CV_ROOT_RETURN) return Status::root;
  if (flag == CV_TSTOP_RETURN) return Status::stop_time;
  return Status::reached;
}

int CvodeIntegrator::root_index() const {
  int found[OdeSystem::kRoots] = {0, 0};
  CVodeGetRootInfo(mem_, found);
  return found[1] != 0 ? 1 : 0;
}

long CvodeIntegrator::steps() const {
  long n = 0;
  if (initialised_) CVodeGetNumSteps(mem_, &n);
  return steps_before_ + n;
}

}  // namespace sim
