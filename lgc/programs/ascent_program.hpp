#pragma once
// P12, powered ascent (R-446 Vol. II Sec. 6.2-6.3): lift-off at TLIFTOFF, a vertical rise, then
// E guidance steering through the IMU CDU error counters until the Waitlist cuts the ascent
// engine off at the exact T_go. Runs as the guidance of the SERVICER job (Luminary's AVEGEXIT):
// after each 2 s Average-G cycle, step 0 the targeting (R-446 Eqs. 6.70-6.71: Lambert from the
// predicted burnout point to the aim point), step 1 the E guidance cycle and the attitude command.
//
// Erasable (besides SERVICER's):
//   name       words  scale        what
//   TIGNOM     DP     B28 cs       nominal ignition: the guidance clock's origin
//   TARRIVE    DP     B28 cs       time of arrival at the aim point (intercept)
//   RAIM       DP x3  B24 m        aim point, reference axes
//   UNPLANE    DP x3  B1           unit normal of the target plane
//   RDESIRED   DP     B24 m        target burnout radius
//   RDOTD      DP     B7 m/cs      radial-rate target of the present cycle
//   VTHETAD    DP     B7 m/cs      horizontal-velocity target of the present cycle
//   TGO        DP     B17 cs       time to go to burnout
//   TCUTOFF    DP     B28 cs       engine cutoff put on the Waitlist (negative: none yet)
//   UNFC       DP x3  B1           commanded thrust direction, reference axes
//   VEEST      DP     B6 m/cs      exhaust velocity estimate (App. B)
//   CDUD       SP x3  B-1 rev      desired gimbal angles (outer, inner, middle), CDU counts
//   CDUC       x3     2^15/rev     the angles the CDU error counters have been driven to, in the
//                                   counters' 15-bit two's-complement form (cdu_angles.hpp)
//   UNITXOLD   DP x3  B1           body X at the previous reading (pitch-over detection)
//   ASCFLAG    SP     B14          1 ignition, 2 steering, 4 cutoff scheduled, 8 engine off
// The E guidance's own filter and loop state (the 1/a_T line, c1, c2, the burnout prediction)
// is held in the program object at the same scales, committed at each step's completion so a
// restart re-enters from the last completed cycle.
#include <functional>
#include <memory>
#include <string>

#include "lgc/exec/computer.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/servicer.hpp"

namespace lgc::programs {

// What the program did, decoded (for tests and the run summary).
struct AscentReadout {
  bool ignited = false, steering = false, cutoff_scheduled = false, engine_off = false;
  double t_go_s = 0, t_cutoff_s = -1, ve_mps = 0, rdot_d_mps = 0, vtheta_d_mps = 0;
  int cycles = 0, lambert_failures = 0;
};

class AscentProgram {
 public:
  virtual ~AscentProgram() = default;
  // Schedules the ignition task and installs the guidance on SERVICER. Call after servicer.start().
  virtual void start() = 0;
  virtual AscentReadout readout() const = 0;
  // The crew's go for the engine (PINBALL's flashing V99, lgc.dsky.p12_go_no_go): with `ask` set
  // before start(), it runs lead_s before the ignition time; the engine lights at that time only
  // after go(ctx, true), or at once on a later go; go(ctx, false) (V34) keeps it off.
  virtual void set_go_no_go(std::function<void(Context&)> ask, double lead_s) = 0;
  virtual void go(Context& ctx, bool proceed) = 0;
};

// One E-guidance burn as P12 flies it: the targets and constants, the ignition time and the key
// that holds it (for the error naming it), and where it is lit. A lift-off (P12) starts on the
// surface at lgc.servicer.liftoff_s; a burn in flight (the DOI, R-446 6.1) is lit from orbit, its
// TIG loaded into TLIFTOFF, the LGC's ignition time (SERVICER reads it only on the surface).
struct AscentBurn {
  AscentConfig guidance;
  double t_ignition_s = -1.0;
  std::string ignition_key;  // "lgc.servicer.liftoff_s", "lgc.doi.t_ignition_s"
  std::string program;       // "P12", "DOI"
  bool in_flight = false;
  bool t_go_from_speed = false;  // EGuidanceParams::t_go_from_speed (the DOI)
};

// Allocates P12's erasable and loads its targets from cfg.ascent (the lift-off) or from `burn`.
// Throws std::invalid_argument when the load cannot be flown (no ignition time, targets outside
// the scales, a burn in flight on a LEM loaded on the surface).
std::unique_ptr<AscentProgram> make_ascent_program(Computer& c, Servicer& servicer, const LgcConfig& cfg);
std::unique_ptr<AscentProgram> make_ascent_program(Computer& c, Servicer& servicer, const LgcConfig& cfg,
                                                   const AscentBurn& burn);

// P12's start for any E-guidance burn: inside the SERVICER listed before it, started, its words
// on the downlink. `name` is the program's name in the list (for the error).
std::unique_ptr<Started> start_e_guidance_burn(StartContext& ctx, const AscentBurn& burn, const char* name,
                                              const std::function<void(AscentProgram&)>& before_start = {});

// The registry's start (program_table.cpp): P12 inside the SERVICER listed before it, started,
// its words (TGO, TCUTOFF, RDOTD, VTHETAD, VEEST, UNFC, CDUD, ASCFLAG) on the downlink.
std::unique_ptr<Started> start_ascent(StartContext& ctx);

}  // namespace lgc::programs
