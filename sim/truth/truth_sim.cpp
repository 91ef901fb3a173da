#include "sim/truth/truth_sim.hpp"

#include <stdexcept>

#include "sim/truth/vehicle_truth.hpp"

namespace sim {

TruthSim::TruthSim(const SimConfig& config, std::uint64_t scenario_seed)
    : moon_((validate(config), moon_profile(config.profile))) {
  if (config.lem.enabled)
    lem_ = std::make_unique<VehicleTruth>(Vehicle::lem, config, moon_, scenario_seed);
  if (config.csm.enabled)
    csm_ = std::make_unique<VehicleTruth>(Vehicle::csm, config, moon_, scenario_seed);
}

TruthSim::~TruthSim() = default;

bool TruthSim::has(Vehicle vehicle) const {
  return vehicle == Vehicle::lem ? lem_ != nullptr : csm_ != nullptr;
}

VehicleTruth& TruthSim::get(Vehicle vehicle) const {
  VehicleTruth* v = vehicle == Vehicle::lem ? lem_.get() : csm_.get();
  if (!v)
    throw std::invalid_argument(std::string("sim: the scenario has no ") +
                                (vehicle == Vehicle::lem ? "LEM" : "CSM"));
  return *v;
}

void TruthSim::command(Vehicle vehicle, const lgcb::effector_cmd_t& cmd) {
  get(vehicle).command(cmd, pending_);
}

AdvanceResult TruthSim::advance_to(time_ns t_end) {
  if (t_end < now_)
    throw std::invalid_argument("sim: advance_to(" + std::to_string(t_end) +
                                " ns) is before now (" + std::to_string(now_) + " ns)");
  AdvanceResult result;
  if (pending_.count > 0 || pending_.dropped > 0) {
    result = pending_;
    pending_.count = 0;
    pending_.dropped = 0;
  }
  if (lem_) lem_->advance_to(t_end, result);
  if (csm_) csm_->advance_to(t_end, result);
  now_ = t_end;
  return result;
}

void TruthSim::fill_truth(Vehicle vehicle, lgcb::truth_state_t& out) const {
  get(vehicle).fill(out);
}

const Touchdown* TruthSim::touchdown(Vehicle vehicle) const { return get(vehicle).touchdown(); }

int TruthSim::touchdown_revision(Vehicle vehicle) const { return get(vehicle).touchdown_revision(); }

long TruthSim::integrator_steps(Vehicle vehicle) const { return get(vehicle).steps(); }

long TruthSim::integrator_resets(Vehicle vehicle) const { return get(vehicle).resets(); }

}  // namespace sim
