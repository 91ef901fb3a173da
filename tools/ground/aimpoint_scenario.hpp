#pragma once
// Ground planning (lgcb::ground). An aim point scenario (scenarios/r446/fig5_*.yaml): the world in the bench's own `sim` terms (the
// CSM orbit, the landing site, the lunar profile) and the program's `aimpoint` settings. The
// prelaunch load handed to the program is that world at the reference time, with no navigation
// error (R-446 Sec. 5.4 takes its inputs from the surface tracking of Sec. 5.3).
#include <string>
#include <vector>

#include "lgc/targeting/aimpoint_config.hpp"
#include "lgc/targeting/aimpoint_inputs.hpp"
#include "sim/core/config.hpp"
#include "sim/truth/sim_config.hpp"

namespace ground {

struct AimpointScenario {
  std::string name = "unnamed";
  std::string description;
  double t_ref_s = 0.0;  // reference time of the prelaunch load (sim time)
  sim::SimConfig sim;
  lgc::targeting::AimpointConfig aimpoint;

  template <class A>
  void visit(A& a) {
    a.field("name", name, "scenario name");
    a.field("description", description, "what it shows, and the R-446 figure it reproduces");
    a.field("t_ref_s", t_ref_s, "reference time of the prelaunch load [s]");
    a.check(t_ref_s >= 0.0, "must not be negative");
    a.child("sim", sim);
    a.child("aimpoint", aimpoint);
  }
};

// Loads a scenario; `sets` are `key.path=value` overrides applied to the YAML first. Throws
// cfg::Error naming the file, the key path and the reason.
AimpointScenario load_aimpoint_scenario(const std::string& path, const std::vector<std::string>& sets = {});
AimpointScenario parse_aimpoint_scenario(const std::string& yaml_text, const std::string& file_name,
                                         const std::vector<std::string>& sets = {});
std::string dump_aimpoint_scenario(AimpointScenario& s);

// The CSM state and the site vector at t_ref in MCI, with the profile's lunar constants.
// Throws std::invalid_argument if the scenario has no CSM orbit or no LEM on the surface.
lgc::targeting::AimpointInputs prelaunch_load(const AimpointScenario& s);

}  // namespace ground
