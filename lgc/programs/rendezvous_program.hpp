#pragma once
// P20, rendezvous navigation with the rendezvous radar (R-446 Vol. II 7.2.2-7.2.3, 7.4), flown in
// the emulated LGC. Started at power-up, or (with P12) when P12's engine-off flag is seen. Every
// mark interval a Waitlist task starts the mark job (priority 26), which
//   step 0  advances the CSM ephemeris (RCSM, VCSM, TCSM) to SERVICER's PIPTIME with lgc/orbit's
//           Kepler, points the LEM (CALCGA: body +Z along the line of sight projected into the
//           LEM's orbit plane, +Y along minus the orbit normal, +X up) through the IMU CDU error
//           counters, designates the RR along the line of sight through the OPTX/OPTY error
//           counters, and, until the RR reports data good (channel 33), looks again every 2 s:
//           designate, autotrack, and the spiral search if those do not lock, with loss of lock
//           and reacquisition (lgc/programs/rr_acquisition.hpp); once data good it tracks (error
//           counters off) and requests a range-rate reading (channel 13 select + radar activity);
//   RADARUPT stores RNRAD and the OPTX, OPTY, CDUX, CDUY, CDUZ counters and the time (the mark);
//   step 1  waits for the mark (up to 1 s);
//   step 2  incorporates the range rate and the two RR angles one at a time in the rendezvous
//           navigator (lgc/rendezvous ScaledNavigator), the angles taken to R-446's beta, theta on
//           measurement axes i along the estimated line of sight, j toward the CSM orbit normal,
//           k = i x j, through the IMU gimbals and REFSMMAT. The state change is left for
//           SERVICER: its guidance step adds it to RN, VN (and RLEM, VLEM) in the same job as
//           Average-G, so no SERVICER cycle overwrites it.
//
// Erasable (besides SERVICER's):
//   name       words  scale        what
//   RRFLAG     SP     B14          1 started, 2 IMU error counters ours, 4 RR error counters ours,
//                                  8 reading requested, 16 reading in, 32 update for SERVICER;
//                                  64 range mark, 128 its high scale (terminal phase);
//                                  256..4096 the acquisition's (rr_acquisition.hpp)
//   MARKCNT    SP     B14          mark cycles incorporated
//   MARKMISS   SP     B14          mark cycles without a reading (no lock / no answer)
//   TRADAR     DP     B28 cs       time of the last reading (RADARUPT)
//   RDOTWORD   SP     B14          RNRAD of that reading (range-rate counts)
//   MARKCDU    SP x5  B-1 rev      OPTX (shaft), OPTY (trunnion), CDUX, CDUY, CDUZ at the reading
//   DELRN      DP x3  B24 m        position change of the last mark cycle, at TMARK
//   DELVN      DP x3  B7 m/cs      velocity change
//   TMARK      DP     B28 cs       time of DELRN, DELVN (the mark's time)
//   RNMARK     DP x3  B24 m        the LEM estimate after the last mark cycle, at TMARK
//   VNMARK     DP x3  B7 m/cs
//   SIGPOS     DP     B24 m        the filter's position sigma sqrt(trace E_rr) after the marks
//   SIGVEL     DP     B7 m/cs      velocity sigma sqrt(trace E_vv)
//   RNDCDUC    SP x3  B-1 rev      the angles the IMU CDU error counters have been driven to
//   RNDRRC     SP x2  B-1 rev      the angles the RR CDU error counters have been driven to
//   MCFLAG     SP     B14          midcourse: 1 orienting, 2 burning, 4 cut off, 8 final (25 nm)
//                                  correction scheduled, 16 midcourse phase over
//   MCCNT      SP     B14          corrections completed
//   MCSKIP     SP     B14          mark cycles skipped while a correction held the attitude
//   MCKIND     SP     B14          the last one's kind (lgc::rendezvous::CorrectionKind: 1 svc, 3 final)
//   MCTDEC     DP     B28 cs       its decision time; TDECMC the one in progress
//   MCTIME     DP     B28 cs       its ignition; TIGNMC, TCUTMC the one in progress
//   DVCMD      DP x3  B7 m/cs      Delta-V-hat (re-solved at ignition), reference axes
//   DVMEAS     DP x3  B7 m/cs      the PIPA-measured change (DELVNAV through REFSMMAT^T)
//   MCRATIO    DP     B7           the last sqrt(DELU / DELV)
//   RRSRCH, RRLOSS, RRACQ, TRRSRCH, TRRLOSS, TRRACQ: the acquisition's (rr_acquisition.hpp)
// The covariance (W, 9x9) and the bias estimates are the navigator's, held in the program object
// and committed at the completion of the step that changed them (like P12's Core).
//
// Midcourse corrections (lem.lgc.rendezvous.midcourse, R-446 7.2.4.1, Fig. 7.12): after step 2's
// marks a shadow Navigator<RefArith> (E and X in double) takes the same marks and the flight
// estimate, and lgc/rendezvous MidcourseLogic decides (SVC, the 180 deg band); otherwise the
// 25 nm crossing before the next cycle gets a Waitlist task (P20FINAL). A correction (job P20MC)
// points body +X along Delta-V-hat by CALCGA, waits for the CDUs to settle, re-solves Delta-V-hat
// by Lambert, fires the +X jets (channels 5/6) and is cut off by a Waitlist task timed in
// SERVICER's guidance step from the PIPA-measured acceleration; the measured change goes into X
// with C* (apply_velocity_correction). Mark cycles during a correction are skipped. The shadow
// and the logic are held in the program object.
//
// Terminal phase (lem.lgc.rendezvous.terminal, R-446 7.2.4.2, 7.6; terminal_phase.hpp): after the
// midcourse phase, inside 5 nm, SERVICER's guidance step runs the terminal program every cycle
// and P20 flies its attitude, jets, ascent engine and cutoffs; the mark job freezes the biases,
// inflates W and takes range instead of range rate.
//
// Restart group 5: the restart job re-establishes the mark cycle, the counters P20 drives, a
// correction in progress and any cutoff (docs/lgc-rendezvous.md, "Restarts").
#include <memory>

#include "lgc/exec/computer.hpp"
#include "lgc/lgc_config.hpp"
#include "lgc/programs/servicer.hpp"

namespace lgc::programs {

// What P20 did, decoded (tests and reports).
struct RendezvousReadout {
  int marks = 0, misses = 0;
  int rr_searches = 0, rr_losses = 0, rr_reacquisitions = 0;  // lgc/programs/rr_acquisition.hpp
  double t_mark_s = -1;
  double sigma_pos_m = 0, sigma_vel_mps = 0;
  double bias_rdot_mps = 0, bias_beta_rev = 0, bias_theta_rev = 0;
  double last_residual[3] = {0, 0, 0};  // range rate [m/s], beta, theta [rev]
};

class RendezvousProgram {
 public:
  virtual ~RendezvousProgram() = default;
  // Schedules the start (now, or when P12's ASCFLAG engine-off bit is seen). Call after
  // servicer.start() and after P12's start().
  virtual void start() = 0;
  virtual RendezvousReadout readout() const = 0;
};

std::unique_ptr<RendezvousProgram> make_rendezvous_program(Computer& c, Servicer& servicer, const LgcConfig& cfg);

}  // namespace lgc::programs
