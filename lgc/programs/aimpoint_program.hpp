#pragma once
// The prelaunch aim point and launch window program (R-446 Sec. 5.4, Fig. 5.6) inside the LGC.
// Started at power-up (`lem.lgc.programs: [servicer, aimpoint]`), it takes its inputs from the
// computer's own pre-launch load only: SERVICER's RCSM, VCSM, TCSM (the CSM state vector), RLS (the
// landing site, Moon-fixed), LUNROTR/LUNROT and MUM (the LGC's lunar constants), and the settings
// of `lem.lgc.aimpoint` (aimpoint_program_config.hpp). Three Executive jobs at that priority
// (default 5; SERVICER's 20 pre-empts them):
//   AIMSETUP  reads the load, advances the CSM to t_ref with the LGC's Kepler (when t_ref differs
//             from TCSM), rotates the site to t_ref (SERVICER's surface formula), stores the
//             program's inputs (the *AIM words below, at lgc/targeting's scales) and starts
//   AIMPOINT  lgc::targeting::make_aimpoint_job on those words: step 0 the above-180 family,
//             step 1 the below-180 family (R-446 Figs. 5.6/5.7), then a store step that writes
//             the result words and sets AIMFLAG. Everything is released at the emulated time its
//             MCTs complete (docs/lgc-executive.md).
// Restart group 4, phase 1 re-runs AIMSETUP (the search starts over); the store step ends the group.
//
// Erasable (besides SERVICER's):
//   name       words  scale        what
//   AIMFLAG    SP     B14          1 inputs stored (search running), 2 done, 4 above-180 aim point
//                                  found, 8 below-180 found, 16 inputs refused (nothing searched)
//   AIMSEL     SP     B14          the chosen family: 1 above 180, 2 below 180, 0 none
//   TAIMSTRT   DP     B28 cs       when AIMSETUP was dispatched
//   TAIMDONE   DP     B28 cs       when the search's last step completed (its result released)
//   TREFAIM    DP     B28 cs       t_ref, the search's reference time
//   RCSMAIM    DP x3  B27 m        R_CM at t_ref, reference (MCI) axes
//   VCSMAIM    DP x3  B7 m/cs      V_CM at t_ref
//   RLSAIM     DP x3  B27 m        R_LEM, the landing site at t_ref, reference axes
// and one table per family, suffix A (central angle above 180 deg) or B (below 180 deg), valid
// when AIMFLAG has the family's bit (4 or 8):
//   RAIMx      DP x3  B27 m        aim point R_CM(t_A), reference axes (Point 3 of Fig. 5.7)
//   TARRx      DP     B28 cs       time of arrival at the aim point t_1 + t_A (sim time)
//   TINJx      DP     B28 cs       injection time t_1 at theta0_initial (sim time)
//   PHIx       DP     B0 rev       central angle phi from R'_LEM to the aim point
//   TH0x       DP     B0 rev       separation angle theta_0 of the aim point (theta0_initial)
//   TH0MINx    DP     B0 rev       theta_0 at the window's start (Point 4)
//   TH0MAXx    DP     B0 rev       theta_0 at the window's end (Point 5)
//   V1x        DP     B7 m/cs      |Delta V1| = injection velocity at the aim point
//   DV2x       DP     B7 m/cs      |Delta V2|, terminal rendezvous closing velocity
//   DVTx       DP     B7 m/cs      Delta V_T = |Delta V1| + |Delta V2|
//   HPERx      DP     B22 m        perilune altitude of the coast
//   TNDLx      DP     B28 cs       t_ndl, nominal direct launch time (sim time)
//   TLDLx      DP     B28 cs       t_ldl, latest direct launch time
//   TLPOx      DP     B28 cs       t_lpo, latest parking-orbit launch time
// Each is the scale lgc/targeting computes the quantity at (docs/lgc-aimpoint.md "Scales"), so
// storing the result loses nothing: one LSB is 0.5 m (B27 m), 1 cs (B28 cs), 2^-28 rev (B0),
// 4.8e-7 m/cs (B7 m/cs), 1.6e-2 m (B22 m).
#include <memory>

#include "lgc/downlink/downlink_list.hpp"
#include "lgc/exec/computer.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/servicer.hpp"
#include "lgc/targeting/aimpoint_result.hpp"

namespace lgc::programs {

// What the program did (for tests and reports; the numbers are also in erasable).
struct AimpointReadout {
  bool inputs_stored = false, done = false, refused = false;
  double t_start_s = -1, t_done_s = -1;  // AIMSETUP dispatched; the search's result released
  mct_t mct = 0;                         // MCTs charged by the program's job steps
  int chosen = 0;                        // AIMSEL
  targeting::AimpointResult result;      // as the search reported it, before the store
};

class AimpointProgram {
 public:
  // Allocates the erasable above. Needs SERVICER's load (RCSM, VCSM, TCSM, RLS, LUNROTR, LUNROT,
  // MUM): construct the Servicer first.
  AimpointProgram(Computer& c, const LgcConfig& cfg);
  ~AimpointProgram();
  AimpointProgram(const AimpointProgram&) = delete;
  AimpointProgram& operator=(const AimpointProgram&) = delete;
  // Registers the restart entry and starts AIMSETUP on the Executive.
  void start();
  const AimpointReadout& readout() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The words above on the downlink list, in R-446's units (ft, fps, deg, s): AIMFLAG, AIMSEL,
// TAIMSTRT_s, .., RAIMA.x_ft, TNDLA_s, PHIB_deg, ... Call after the program is constructed.
void add_aimpoint_downlink(downlink::List& list, const ErasableRegistry& reg);

// The registry's start (program_table.cpp): the program on SERVICER's load (listed before it),
// started, its words on the downlink (add_aimpoint_downlink).
std::unique_ptr<Started> start_aimpoint(StartContext& ctx);

}  // namespace lgc::programs
