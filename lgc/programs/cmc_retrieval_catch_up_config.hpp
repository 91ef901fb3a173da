#pragma once
// The CSM's catch-up (phasing) orbit before its own aim point (scenario key
// `csm.cmc.retrieval.catch_up`; R-446 Vol. II 9.3.3.1, Fig. 9.12; docs/csm-computer.md, "Fig. 9.12:
// the catch-up orbit (9.3.3.1)"). R-446: "CSM retrievals initiated after Point B' of Fig. 9.11, but
// before the LEM starts the landing maneuver, require a CSM phasing or catch-up orbit procedure
// ... The procedure used in Fig. 9.12 was to inject the CSM on a Hohmann descent orbit at Point B'.
// When the CSM reaches the perilune of this catch-up orbit ... At Point C, the CSM initiated its
// direct retrieval orbit". The CMC burns, at t_ignition_s, the horizontal Delta-V that makes its
// navigated position the apolune of an orbit of perilune altitude perilune_ft (vis-viva on its
// flight words, cmc_retrieval_catch_up.cpp); the aim point's search (retrieval.aim_point) is then
// made at C, its t_ignition_s.
#include "sim/core/units.hpp"

namespace lgc::programs {

struct RetrievalCatchUpConfig {
  bool enabled = false;
  // The catch-up injection (Fig. 9.12's B': the LEM at its descent perilune B), sim time.
  double t_ignition_s = 0.0;
  // The catch-up orbit's perilune altitude above the aim point's datum (aim_point.moon_radius_m).
  // R-446 gives "a Hohmann descent orbit", the LEM's kind (80 nm x 50,000 ft, 9.3.3.1), and "Other
  // CSM catch-up orbits were investigated which had perilunes at Point C higher than 8.3 nm":
  // 50,000 ft (8.23 nm) by default.
  double perilune_ft = 50000.0;

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "inject the CSM on a Hohmann descent (catch-up) orbit before its aim point (R-446 9.3.3.1 Fig. 9.12) [-]");
    a.field("t_ignition_s", t_ignition_s, "time of the catch-up injection (Fig. 9.12's B') [s]");
    a.check(!enabled || (t_ignition_s > 0.0 && t_ignition_s < 40000.0), "must be within (0, 40000) s");
    a.field("perilune_ft", perilune_ft, "the catch-up orbit's perilune altitude [ft]");
    a.check(perilune_ft >= 10000.0 && perilune_ft <= 300000.0,
            "must be within 10,000..300,000 ft (a descent orbit: below the CSM's 80 nm, above the 4.6 nm the search allows)");
  }
};

}  // namespace lgc::programs
