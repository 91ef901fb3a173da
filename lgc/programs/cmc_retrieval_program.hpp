#pragma once
// The CSM's retrieval of the LEM after a normal ascent (program `cmc_retrieval`, R-446 Vol. II
// 9.3.2, Fig. 9.6 retrieval case 2, "LEM injection --- CSM mid-course and terminal rendezvous";
// docs/csm-computer.md, "CSM retrieval after a normal ascent (9.3.2)"). The LEM, its RCS failed,
// makes no maneuver after injection; the CMC flies the rendezvous with the SPS on the same
// midcourse and terminal logic as the LGC's P20, the roles swapped:
//
// - **Navigation**: the LEM's estimate is cmc_monitor's (the same 7.2.2-7.2.3 navigator on the
//   CMC's words, the CSM's RR); the CSM's own state is SERVICER's on the CSM's IMU
//   (servicer.vehicle csm: RN, VN from its PIPAs, stored in RCSM, VCSM, TCSM each cycle, so that
//   the monitoring's known end of the line of sight follows the CSM's burns).
// - **Midcourse** (7.2.4.1 with 9.3.2's modifications): after each mark cycle the statistical
//   correction logic of P20 (midcourse_svc.hpp's MidcourseSvc on the monitoring navigator's W, X and
//   C* along the LEM's original reference) computes the *LEM's* correction Delta-V-hat to intercept
//   the CSM at T_A (the ascent's time of arrival is kept); the CSM applies it with the sign
//   reversed (9.3.2: "the sign or direction of these corrections could be reversed and applied by
//   the CSM to intercept the LEM at Point B with negligible difference in overall Delta V"). The
//   aim point is the CSM's own position at T_A from its state at the decision (R_CSM(T_A): point A
//   before the first correction; after one, the CSM's arrival point moved towards B, and the LEM's
//   correction to it is what is left to correct). A correction is not made unless it is over
//   retrieval.min_correction_fps (10 fps: "the minimum midcourse correction this system can
//   provide"), the final one at 25 nm included.
// - **Burn**: body +X (the SPS's thrust axis) along the CSM's Delta-V through CALCGA and the IMU
//   error counters, settled, Delta-V-hat solved again at ignition, the SPS on through channel 11
//   (the bus adapter's CSM wiring), cut off by a Waitlist task at |Delta-V| / (F / m) with the
//   CMC's mass estimate (a 10 fps correction is 0.5 s of SPS: inside one SERVICER period); the
//   sensed Delta-V is summed from SERVICER's PIPA counts.
// - **Terminal** (9.3.2, Fig. 9.8): P20's terminal room (terminal_thrusting.hpp, TerminalPhase on
//   the CMC's words) with the CSM active (RN, VN) and the LEM passive (the monitoring's estimate by
//   Kepler), configured from csm.cmc.rendezvous.terminal: two thrust periods on the SPS (the R-R
//   schedule of 7.2.4 with only two points, 5 nm to -80 fps and 0.25 nm to -5 fps; no RCS
//   translation, engines.rcs_capability_fps 0, the ascent_* engine figures the SPS's). Between the
//   thrust periods the CSM tracks the LEM (its RR looks along body +Z; the braking attitude puts
//   -X on the line of sight), and the braking attitude is taken retrieval.terminal_lead_s before
//   the next thrust point (the estimated range over the closing rate).
//
// While a midcourse burn or a terminal thrust period orients or thrusts (and in the lead), RTFLAG's
// hold bit (cmc_monitor_program.hpp, kRetrievalHolds) keeps the monitoring from pointing the CSM
// or marking.
//
// Erasable block:
//   name      words  scale        what
//   RTFLAG    SP     B14          1 started, 2 holds the CSM (kRetrievalHolds), 4 loaded (target,
//                                 X_0, C*), 8 a decision in progress, 16 a burn orienting, 32 the
//                                 SPS on, 64 the burn's tail being measured, 128 midcourse over
//                                 (final decision made), 256 terminal phase started
//   RTSKIP    SP     B14          monitoring mark cycles skipped while held
//   RTDECCNT  SP     B14          decisions made (SVC tests and the final)
//   RTMCCNT   SP     B14          midcourse corrections made by the CSM
//   RTHELD    SP     B14          corrections called for but below the minimum
//   RTTDEC    DP     B28 cs       the last decision's mark time
//   RTKIND    SP     B14          the last correction's kind (1 svc, 2 scheduled, 3 final)
//   RTTIGN    DP     B28 cs       the last midcourse ignition
//   RTTCUT    DP     B28 cs       its cutoff
//   RTDVCMD   DP x3  B7 m/cs      its Delta-V (the CSM's: minus the LEM's), reference axes
//   RTDVMEAS  DP x3  B7 m/cs      its sensed Delta-V (PIPAs through REFSMMAT^T)
//   RTDVSUM   DP     B7 m/cs      the midcourse corrections' sensed |Delta-V|, summed
//   RTMASS    DP     B16 kg       the CMC's CSM mass estimate (rocket equation on the sensed Delta-V)
//   RTLASTDV  DP     B7 m/cs      the last decision's |Delta-V-hat| (made or not)
// and MidcourseSvc's (RREF0 .. MCDELVX, midcourse_svc.hpp), TerminalPhase's (TRMFLAG .. TRMMCT,
// terminal_phase.hpp), P20Common's RRFLAG and RNDCDUC.
// Restart protection: only the terminal room's (group 3 phase 2, as P20's); the midcourse room has
// none yet (docs/csm-computer.md, "What is left").
#include <memory>

#include "lgc/programs/program_registry.hpp"

namespace lgc::programs {

std::unique_ptr<Started> start_cmc_retrieval(StartContext& ctx);

}  // namespace lgc::programs
