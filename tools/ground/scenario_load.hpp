#pragma once
// Ground planning (lgcb::ground): the LGC's pre-launch erasable load from the scenario's initial
// conditions. This is the one path by which a scenario's world reaches the computer: the ground
// computes the load here (lgc::PrelaunchLoad, in the LGC's own config), the LGC's programs write
// it into erasable at power-up (SERVICER: RN/VN or the site, RCSM/VCSM, REFSMMAT), and at run time
// the LGC reads nothing but its bus inputs.
#include <array>

#include "lgc/lgc_config.hpp"
#include "sim/truth/sim_config.hpp"

namespace ground {

// The pre-launch load from the scenario's initial conditions (if cfg.load.from_scenario; else
// nothing changes): the LEM's orbit or state at t = 0 (epoch servicer.start_s must then be 0) or
// its landing site, the CSM's state at t = 0, and REFSMMAT from the IMU's intended stable-member
// orientation. This is the ground's knowledge before the run, computed from the same formulas
// the truth starts from (sim/truth/initial_state.hpp).
void apply_scenario_load(lgc::LgcConfig& cfg, const sim::SimConfig& sim, const std::array<double, 4>& q_sm_to_mci);

}  // namespace ground
