#include "sim/truth/erk_integrator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <arkode/arkode_erkstep.h>

namespace sim {

namespace {
constexpr double kMaxStep_s = 0.1;
void check(int flag, const char* what) { check_flag(flag, "ARKODE", what); }
}  // namespace

ErkIntegrator::ErkIntegrator(const IntegratorConfig& config, const OdeSystem& system)
    : system_(system), sv_(config), rtol_(config.rtol) {}

ErkIntegrator::~ErkIntegrator() {
  if (mem_) ERKStepFree(&mem_);
}

long ErkIntegrator::steps_since_reset() const {
  if (!mem_) return 0;
  long n = 0;
  ERKStepGetNumSteps(mem_, &n);
  return n;
}

void ErkIntegrator::reset(double t0_s, const StateVector& y0, double stop_s) {
  sv_.load(y0);
  ++resets_;
  double h_last = 0.0;
  if (!initialised_) {
    mem_ = ERKStepCreate(ode_rhs, t0_s, sv_.y(), sv_.context());
    if (!mem_) throw std::runtime_error("sim: ERKStepCreate failed");
    check(ERKStepSetTableNum(mem_, ARKODE_VERNER_8_5_6), "ERKStepSetTableNum");
    check(ERKStepSVtolerances(mem_, rtol_, sv_.atol()), "ERKStepSVtolerances");
    check(ERKStepSetUserData(mem_, user_data(system_)), "ERKStepSetUserData");
    check(ERKStepSetMaxNumSteps(mem_, 1000000), "ERKStepSetMaxNumSteps");
    // The embedded error estimate is asymptotic: a first step of many seconds after a restart
    // (the kept step of a smooth burn) can pass it while being centimetres off, and so can
    // the Hermite output across it. Short segments are what this integrator is for.
    check(ERKStepSetMaxStep(mem_, kMaxStep_s), "ERKStepSetMaxStep");
    check(ERKStepRootInit(mem_, OdeSystem::kRoots, ode_roots), "ERKStepRootInit");
    int dirs[OdeSystem::kRoots] = {+1, -1};  // arm while rising; impact only while descending
    check(ERKStepSetRootDirection(mem_, dirs), "ERKStepSetRootDirection");
    check(ERKStepSetNoInactiveRootWarn(mem_), "ERKStepSetNoInactiveRootWarn");
    initialised_ = true;
  } else {
    // The step the controller would take next; ReInit forgets it, so it is passed back as the
    // first step of the new segment (after a stop time, the larger of it and the kept one).
    ERKStepGetCurrentStep(mem_, &h_last);
    if (std::isfinite(h_last) && h_last > 0.0)
      h_keep_s_ = last_hit_stop_ ? std::max(h_keep_s_, h_last) : h_last;
    h_last = h_keep_s_;
    steps_before_ += steps_since_reset();
    check(ERKStepReInit(mem_, ode_rhs, t0_s, sv_.y()), "ERKStepReInit");
  }
  // Bounded by the segment so the first step is not cut back by the stop time at once; 0 lets
  // ARKODE estimate it (the first segment).
  const double span = stop_s - t0_s;
  double h0 = std::isfinite(h_last) && h_last > 0.0 ? std::min({h_last, span, kMaxStep_s}) : 0.0;
  check(ERKStepSetInitStep(mem_, h0), "ERKStepSetInitStep");
  check(ERKStepSetStopTime(mem_, stop_s), "ERKStepSetStopTime");
}

ErkIntegrator::Status ErkIntegrator::advance(double tout_s, double& t_reached_s) {
  sunrealtype t = 0.0;
  const int flag = ERKStepEvolve(mem_, tout_s, sv_.y(), &t, ARK_NORMAL);
  check(flag, "ERKStepEvolve");
  sv_.store();
  t_reached_s = t;
  last_hit_stop_ = flag == ARK_TSTOP_RETURN;
  if (flag == ARK_ROOT_RETURN) return Status::root;
  if (flag == ARK_TSTOP_RETURN) return Status::stop_time;
  return Status::reached;
}

int ErkIntegrator::root_index() const {
  int found[OdeSystem::kRoots] = {0, 0};
  ERKStepGetRootInfo(mem_, found);
  return found[1] != 0 ? 1 : 0;
}

}  // namespace sim
