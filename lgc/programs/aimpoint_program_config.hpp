#pragma once
// The prelaunch aim point program in the LGC (scenario key `lem.lgc.aimpoint`, R-446 Sec. 5.4,
// Fig. 5.6): the search settings are lgc/targeting's AimpointConfig, visited flat under the same
// keys `lgc-calc aimpoint` reads under `aimpoint:` (dv_limit_fps, perilune_min_ft, ...), plus what
// the program in the computer needs besides the pre-launch load SERVICER holds (RCSM, VCSM, TCSM,
// RLS, LUNROTR, LUNROT, MUM).
#include <cstdint>

#include "lgc/targeting/aimpoint_config.hpp"
#include "sim/core/config.hpp"

namespace lgc::programs {

// Which family's aim point the program chooses (AimpointProgramConfig::choose).
enum class AimpointChoice : std::int8_t { above, below, min_dv };
constexpr auto enum_names(AimpointChoice) { return cfg::names("above", "below", "min_dv"); }

struct AimpointProgramConfig {
  targeting::AimpointConfig search;
  // Reference time of the search (sim time): the CSM state is advanced to it with the LGC's
  // Kepler and the site rotated to it with the Moon. Negative: the epoch of the loaded CSM state
  // (TCSM), so no advance. The window times are sim times (t_ref + offsets).
  double t_ref_s = -1.0;
  // The LGC's lunar reference radius: the injection and perilune altitudes are above it. Not part
  // of SERVICER's load; defaults to the `r446` profile (sim/truth/moon.hpp).
  double moon_radius_m = 1741.6e3;
  // Which family's aim point is the chosen one (AIMSEL): above | below | min_dv (the family found
  // with the least Delta V_T at its aim point). R-446 Sec. 5.4 leaves the choice to the mission
  // ("assume that an aim point greater than 180 deg is desired"); a chosen family that found
  // nothing falls back to the other.
  AimpointChoice choose = AimpointChoice::min_dv;
  // Executive priority. R-446 computes the aim point in the two hours before launch (Sec. 5.2):
  // a background job that SERVICER (priority 20) pre-empts.
  int priority = 5;

  template <class A>
  void visit(A& a) {
    a.field("t_ref_s", t_ref_s, "reference time of the search, < 0 for the CSM state's epoch TCSM [s]");
    a.check(t_ref_s < 2.0e6, "must be below 2e6 s (B28 cs)");
    a.field("moon_radius_m", moon_radius_m, "lunar reference radius of the altitudes [m]");
    a.check(moon_radius_m > 1.6e6 && moon_radius_m < 1.9e6, "must be within 1.6e6..1.9e6 m");
    a.field("choose", choose, "above | below | min_dv: the family whose aim point is chosen [-]");
    a.field("priority", priority, "Executive priority of the search job [-]");
    a.check(priority >= 1 && priority < 20, "must be within 1..19 (below SERVICER's 20)");
    search.visit(a);
  }
};

}  // namespace lgc::programs
