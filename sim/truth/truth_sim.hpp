#pragma once
// The truth simulation of both vehicles (DESIGN.md: sim/). Each vehicle has its own CVODE
// instance, so a coasting CSM takes long steps while the LEM burns. Commands, engine cutoffs,
// propellant depletion, staging, lift-off and impact are exact events. The LGC never sees this.
#include <cstdint>
#include <memory>

#include "lgcb/effector_cmd_t.hpp"
#include "lgcb/truth_state_t.hpp"
#include "sim/truth/events.hpp"
#include "sim/truth/moon.hpp"
#include "sim/truth/sim_config.hpp"
#include "sim/core/time.hpp"

namespace sim {

class VehicleTruth;

class TruthSim {
 public:
  // Validates the config (sim::validate): throws std::invalid_argument naming the field.
  TruthSim(const SimConfig& config, std::uint64_t scenario_seed);
  ~TruthSim();
  TruthSim(const TruthSim&) = delete;
  TruthSim& operator=(const TruthSim&) = delete;

  // Applies from max(now(), cmd.t_ns) on: a command stamped later than now is held and applied
  // exactly at its time inside the next advance_to (at most 8 pending per vehicle). Throws
  // std::invalid_argument if the scenario has no such vehicle.
  void command(Vehicle vehicle, const lgcb::effector_cmd_t& cmd);
  // Integrates both vehicles to t_end (>= now()). After an impact the impacted vehicle stays
  // frozen at its impact state (phase 2) and the result says the run has ended.
  AdvanceResult advance_to(time_ns t_end);
  // State at now(). Fills every field except `frame`, which belongs to the bus.
  void fill_truth(Vehicle vehicle, lgcb::truth_state_t& out) const;
  time_ns now() const { return now_; }
  bool has(Vehicle vehicle) const;
  const MoonProfile& moon() const { return moon_; }
  // The vehicle's landing (nullptr before one); its revision grows at each update (contact, the
  // crew's engine stop), so a publisher can tell a new record from one already sent.
  const Touchdown* touchdown(Vehicle vehicle) const;
  int touchdown_revision(Vehicle vehicle) const;
  // Internal CVODE steps taken so far by a vehicle's integrator (for benchmarks).
  long integrator_steps(Vehicle vehicle) const;
  // Integrator restarts so far (CVodeInit/CVodeReInit: each begins again at order 1).
  long integrator_resets(Vehicle vehicle) const;

 private:
  VehicleTruth& get(Vehicle vehicle) const;

  MoonProfile moon_;
  std::unique_ptr<VehicleTruth> lem_;
  std::unique_ptr<VehicleTruth> csm_;
  time_ns now_ = 0;
  AdvanceResult pending_;  // events raised inside command(), reported by the next advance_to
};

}  // namespace sim
