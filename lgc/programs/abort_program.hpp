#pragma once
// P70 and P71, the aborts from the descent (R-446 8.3; Luminary 099 P70-P71's entry and checks,
// R-446's targeting): program `abort` (program_table.cpp), configured by `lem.lgc.abort`
// (abort_config.hpp), listed after servicer and, when it aborts a landing, after p63 and r12.
//
// Channel 30 is sampled at each READACCS and every 0.5 s after it within SERVICER's cycle, from
// arm_s (Luminary: R10/R11's check of the LETABORT flag and the ABORT / ABORT STAGE discretes,
// riding on SERVICER's passes; Servicer::add_cycle_task). ABORT starts P70 (the descent engine),
// ABORT STAGE P71 (the ascent engine; the crew's staging is the vehicle's, the LGC only sees the
// discrete), also from P70 (the weight at 11,000 lb: R-446 8.3.2). The abort job:
//   - refuses, with a program alarm, an abort after the LGC judged itself landed (P66, below
//     landed_height_ft: that is a launch, P12), and P70 on a LEM without a descent stage;
//   - ends P63 and R12, sets MODREG, lights the engine (P70: full throttle, THRUST counter to the
//     DECA's stop);
//   - targets: t_A from the pad's polynomial in the abort time since the landing's TIG; the stored
//     CSM state advanced to t_A by Kepler is the aim point (R-446 8.3.2); no CSM state (alarm) or
//     an abort past the polynomial: a parking orbit at the burnout radius;
//   - installs the E guidance (R-446 6.2, the P12 code's equations: Lambert to the aim point each
//     cycle, Eqs. 6.70-6.71) as SERVICER's guidance; while the LEM turns (preselected_hold_s) the
//     thrust is held at the preselected attitude, 45 deg above the horizontal along the motion;
//     the Waitlist cuts the engine at the exact T_go. No vertical rise (R-446 8.3.1).
// An abort in the Hohmann coast earlier than a minute before TIG (R-446 8.2) finds its own aim
// point: a background job ABTSRCH (below SERVICER) runs Figs. 8.1/5.6/5.7's search from SERVICER's
// state predicted to t1 = the abort + coast_search.lead_s and the stored CSM state; the burn is lit
// at t1 along the search's Delta V1 and flown by the same E guidance (docs/lgc-abort.md).
// With `free_fall_arrival_s` (the equal-period descent, R-446 8.2) an abort before the landing's
// ignition makes no burn at all: P63 ends and P20 starts on the time of the return to the
// injection point. Otherwise an abort with the engine off (before the ignition) lights it only once
// the thrust axis is within 10 deg of the preselected attitude: the turn is made first, so the
// engine does not burn back along the track (ours; Luminary's P70/P71 came from a burning engine).
// At staging (P71 from P70) the E guidance's 1/a_T filter starts again on the ascent engine with
// its Isp as the prior, on the same aim point (Luminary's P71 re-entered P12INIT).
//
// Restart group 4 phase 3 (P63's group, taken over at the abort, as Luminary's "4.3SPOT"): a
// restart re-lights the engine and its throttle, puts the cutoff back on the Waitlist and re-runs
// an abort job that had not completed; the sampling comes back with READACCS. P20, listed after
// abort, starts at the abort's cutoff (ABTFLAG's engine-off bit) on its time of arrival TARRABT.
//
// Erasable (besides SERVICER's; TGO, TCUTOFF, VEEST, RDOTD, VTHETAD and UNFC are P12's names,
// shared: abort and p12 are not listed together):
//   ABTFLAG    SP     B14          AbortFlag bits below
//   TABORT     DP     B28 cs       the abort (Luminary's TEVENT); TSTAGE the staging
//   TGUIDABT   DP     B28 cs       the guidance clock's origin: the abort + 1,000 s, so that the
//                                  ~5,800 s to the aim point fits the clock's B19 cs (5,243 s)
//   TARRABT    DP     B28 cs       t_A, the time of arrival at the aim point
//   RAIMABT    DP x3  B24 m        the aim point; UNPLABT DP x3 B1 the target plane's normal
//   ABTSRCH    SP     B14          the coast search: 1 running, 2 found, 4 none (parking orbit)
//   TIGABT     DP     B28 cs       its injection time t1 (the earliest ignition)
//   DV1ABT     DP     B7 m/cs      its impulsive Delta V1 at t1; DV2ABT DP B7 m/cs its Delta V2 at t_A
// and SERVICER's RCSM, VCSM, TCSM: the stored CSM state the aim point is advanced from.
#include <cstdint>
#include <memory>

#include "lgc/exec/computer.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/program_registry.hpp"
#include "lgc/programs/servicer.hpp"

namespace lgc::programs {

namespace abort_flag {
inline constexpr int kP70 = 1, kP71 = 2, kTargeted = 4, kSteering = 8, kCutoff = 16, kEngineOff = 32, kParking = 64,
                     kRefused70 = 128, kRefused71 = 256, kRestartFilter = 512, kRequested70 = 1024,
                     kRequested71 = 2048, kIgnitionPending = 4096, kFreeFall = 8192;
}

// The program alarms of the abort (the bench's codes: Luminary lit OPERATOR ERROR for an illegal
// abort, ABORTALM; the codes make each case visible on the downlink and to tests).
namespace abort_alarm {
inline constexpr int kLanded = 1630;         // abort after touchdown refused: a launch is P12
inline constexpr int kNoDescentStage = 1631; // P70 with no descent stage: press ABORT STAGE
inline constexpr int kNoCsmState = 1632;     // no CSM state loaded: the abort flies to a parking orbit
}  // namespace abort_alarm

struct AbortReadout {
  int major_mode = 0;  // 0 (no abort), 70, 71
  int flags = 0;
  double t_abort_s = -1.0, t_stage_s = -1.0, t_arrival_s = 0.0, t_cutoff_s = -1.0, t_go_s = 0.0;
  double r_aim_mci_m[3] = {0, 0, 0};
  bool targeted() const { return flags & abort_flag::kTargeted; }
  bool parking() const { return flags & abort_flag::kParking; }
  bool engine_off() const { return flags & abort_flag::kEngineOff; }
  int cycles = 0, lambert_failures = 0;
  // The coast abort's search (R-446 8.2): ABTSRCH (1 running, 2 found, 4 none: a parking orbit),
  // the injection time t1 it planned (TIGABT), and, outside the LGC's words, its trials, its MCTs
  // and the sim time its job completed.
  int search_state = 0;
  double t_injection_s = -1.0;
  int search_trials = 0;
  std::int64_t search_mct = 0;
  double search_done_s = -1.0;
};

class AbortProgram {
 public:
  virtual ~AbortProgram() = default;
  virtual void start() = 0;
  virtual AbortReadout readout() const = 0;
};

class LandingProgram;
class R12;
std::unique_ptr<AbortProgram> make_abort_program(Computer& c, Servicer& servicer, const LgcConfig& cfg,
                                                 LandingProgram* landing, R12* r12);

std::unique_ptr<Started> start_abort(StartContext& ctx);

}  // namespace lgc::programs
