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
// - **The CSM's own aim point** (retrieval.aim_point, R-446 9.3.2 Fig. 9.9: "the CSM primary G&N
//   system determined a new aim point (D) by the technique described in Sections 5.4 and 8.2";
//   the same tool for Figs. 9.11-9.13; docs/csm-computer.md, "CSM retrieval by the CSM's own aim
//   point"): no target load at the start; lead_s before t_ignition_s the 8.2 search with the
//   roles swapped (cmc_retrieval_aim.hpp: the CSM at t1 the maneuvering vehicle, the monitoring's
//   LEM estimate the target; Fig. 5.7's configured family and its mirror, the lower Delta V_T),
//   in a job below SERVICER; Delta V1 burned by the burn room above (oriented orient_lead_s before
//   t1, Lambert from the CSM's state to D in T_A - now solved again at ignition, the cutoff timed
//   at the burn's mean mass); then the midcourse target re-begun (RTRETGT: the LEM's estimated
//   orbit at the ignition as the reference for C*, the search's T_A and D, X_0 from W now) and the
//   midcourse and terminal rooms as after the ascent, the final correction armed once the range
//   has been seen above the final range (the vehicles are inside it at C, separating).
//
// - **The catch-up orbit** (retrieval.catch_up, R-446 9.3.3.1 Fig. 9.12: "inject the CSM on a
//   Hohmann descent orbit at Point B' ... At Point C, the CSM initiated its direct retrieval
//   orbit"; cmc_retrieval_catch_up.cpp): before the aim point, at catch_up.t_ignition_s, the burn
//   room burns the horizontal Delta-V making the CSM's navigated position the apolune of a conic
//   of perilune catch_up.perilune_ft (vis-viva on the words), solved again at ignition; the aim
//   point's search is then made at C (aim_point.t_ignition_s) from the state after it.
//
// The files: this program's room is declared in cmc_retrieval_room.hpp and defined in
// cmc_retrieval_program.cpp (the start, the midcourse room and its burn room, the terminal phase,
// the registration) and cmc_retrieval_aim_room.cpp (the CSM's own aim point: the search, Delta V1's
// scheduling and restarts, the retarget) and cmc_retrieval_catch_up.cpp (the catch-up injection).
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
//                                 (final decision made), 256 terminal phase started; the aim point:
//                                 512 search running, 1024 the burn is Delta V1, 2048 Delta V1 done
//                                 (retargeted), 4096 final correction armed, 8192 no aim point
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
//   RTFLAG2   SP     B14          the second flag word: 1 X's update pending, 2 the rest of a
//                                 correction a restart cut short pending, 4 the burn is the
//                                 catch-up injection, 8 the catch-up injection done
//   RTTNB     DP     B28 cs       the pending correction's ignition not before (the final's time)
// With the aim point, cmc_retrieval_aim.hpp's RTATIG .. RTATRL (the search's result) and
//   RTAIGN    DP     B28 cs       Delta V1's (first) ignition
//   RTATDON   DP     B28 cs       the search's end (its last step's completion)
//   RTADVC    DP x3  B7 m/cs      Delta V1 as commanded at ignition (solved again), reference axes
//   RTADVM    DP x3  B7 m/cs      Delta V1 as sensed (PIPAs through REFSMMAT^T)
// With the catch-up orbit
//   RTCUTIG   DP     B28 cs       the injection's planned time (catch_up.t_ignition_s)
//   RTCUIGN   DP     B28 cs       its (first) ignition
//   RTCUDVC   DP x3  B7 m/cs      its Delta-V as commanded at ignition (solved again), reference axes
//   RTCUDVM   DP x3  B7 m/cs      its Delta-V as sensed (PIPAs through REFSMMAT^T)
// and MidcourseSvc's (RREF0 .. MCDELVX, midcourse_svc.hpp), TerminalPhase's (TRMFLAG .. TRMMCT,
// terminal_phase.hpp), P20Common's RRFLAG and RNDCDUC.
// Restart protection (groups on the CMC: SERVICER 1 and 2, the terminal room 3, this midcourse
// room 4, the monitoring 5, the aim-point room 6): the terminal room's (group 3 phase 2, as P20's),
// the midcourse room's (group 4, as P20's midcourse: phase 1 between corrections, from the load or
// the retarget on: a decision in progress is lost and the next mark cycle decides, the load
// scheduled again if not made, X's update or a correction's rest made again if pending; 2 a
// correction pending, oriented or not: the burn job started again from RTDVCMD and RTTNB,
// oriented again; 3 the SPS on: the SPS cut off, the part burned a correction made (counted,
// summed, X updated), the rest solved again from the CSM's moved arrival point and burned if over
// the minimum) and the aim-point room's
// (group 6): phase 1 from the start to the search's end (a restart waits for the search's time
// again, or runs the search again from its words: it is a function of RCSM .. CMTMARK), 2 Delta V1
// pending (the burn scheduled again from RTADV1 and t1, the attitude given back first), 3 the SPS
// on (the SPS cut off at once, what was burned kept, and the rest burned again as Delta V1
// pending: Lambert to D from the state then), 4 the retarget (run again), and before phase 1 the
// catch-up's 5 (the injection pending: scheduled again, the attitude given back) and 6 (the SPS
// on: cut off, the tail measured, then the rest from the state that holds it); 0 after it. The
// monitoring's navigator commit and the SVC core are as their own rooms keep them.
#include <memory>

#include "lgc/programs/program_registry.hpp"

namespace lgc::programs {

std::unique_ptr<Started> start_cmc_retrieval(StartContext& ctx);

}  // namespace lgc::programs
