#include "sim/truth/cvode_integrator.hpp"

#include <stdexcept>

#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

namespace sim {

CvodeIntegrator::CvodeIntegrator(const IntegratorConfig& config, const OdeSystem& system)
    : system_(system), sv_(config), rtol_(config.rtol) {
  mem_ = CVodeCreate(CV_ADAMS, sv_.context());
  if (!mem_) throw std::runtime_error("sim: CVodeCreate failed");
}

CvodeIntegrator::~CvodeIntegrator() {
  if (mem_) CVodeFree(&mem_);
  if (nls_) SUNNonlinSolFree(nls_);
}

namespace {
void check(int flag, const char* what) { check_flag(flag, "CVODE", what); }
}  // namespace

void CvodeIntegrator::reset(double t0_s, const StateVector& y0, double stop_s, bool roots) {
  sv_.load(y0);
  ++resets_;
  if (!initialised_) {
    check(CVodeInit(mem_, ode_rhs, t0_s, sv_.y()), "CVodeInit");
    check(CVodeSVtolerances(mem_, rtol_, sv_.atol()), "CVodeSVtolerances");
    check(CVodeSetUserData(mem_, user_data(system_)), "CVodeSetUserData");
    nls_ = SUNNonlinSol_FixedPoint(sv_.y(), 0, sv_.context());
    if (!nls_) throw std::runtime_error("sim: SUNNonlinSol_FixedPoint failed");
    check(CVodeSetNonlinearSolver(mem_, nls_), "CVodeSetNonlinearSolver");
    // A test may integrate hours in one call; frames never come near this bound.
    check(CVodeSetMaxNumSteps(mem_, 1000000), "CVodeSetMaxNumSteps");
    initialised_ = true;
  } else {
    long n = 0;
    CVodeGetNumSteps(mem_, &n);
    steps_before_ += n;
    check(CVodeReInit(mem_, t0_s, sv_.y()), "CVodeReInit");
  }
  if (roots != roots_on_) {
    if (roots) {
      check(CVodeRootInit(mem_, OdeSystem::kRoots, ode_roots), "CVodeRootInit");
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
  const int flag = CVode(mem_, tout_s, sv_.y(), &t, CV_NORMAL);
  check(flag, "CVode");
  sv_.store();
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
