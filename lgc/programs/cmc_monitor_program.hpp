#pragma once
// The CMC's monitoring navigation of the LEM (program `cmc_monitor`, R-446 Vol. II 7.7, 9.2;
// docs/csm-computer.md): the same rendezvous navigation as the LGC's P20 (7.2.2-7.2.3: the word
// navigator of lgc/rendezvous/word_navigator.hpp on the flight arithmetic, its W, extrapolation,
// mark geometry and update), instantiated with the roles swapped: the CSM's rendezvous radar is
// the tracker, the navigator's state is the LEM's, the CSM's own state (its load, on a conic: the
// CSM coasts) is the known end of the line of sight. The CSM radar measures the line of sight
// CSM -> LEM; the navigator's geometry is LEM -> CSM, so the measured line of sight is negated
// before its angles are taken on the mark axes (the range rate is the same from either end).
//
// Every mark interval (csm.cmc.rendezvous.mark_interval_s) a Waitlist task starts the mark job
// (CMMARK, priority 26), which
//   step 0  points the CSM (CALCGA: body +Z along the line of sight projected into the CSM's
//           orbit plane, +Y along minus its orbit normal) through the IMU CDU error counters and
//           designates the RR along the line of sight through OPTX/OPTY (the CSM's RR mounted with
//           its nav base on the body, csm.rr.mount_euler_deg [0, 0, 0]: the same boresight formula
//           as the LM's), looking every 2 s with rr_acquisition.hpp's designate / autotrack /
//           search until data good, then requests a range-rate reading;
//   RADARUPT stores RNRAD, OPTX, OPTY, CDUX, CDUY, CDUZ and the time;
//   step 1  waits for it (up to 1 s);
//   step 2  extrapolates the navigator to the mark and takes the range rate and the two angles
//           (Fig. 7.27's alpha^2 and W_0 from csm.cmc.rendezvous, as the LGC's P20 takes them).
// The LEM's estimate between marks is the navigator's own extrapolation (conic): the monitoring
// holds through a coast. With csm.cmc.monitor.take_maneuvers the LGC's burn reports (maneuver
// loads: UPDELV, UPTIG, the burn's sensed Delta-V and mid time) are taken at the next mark step
// after their TIG (the flown CMC's P76): the navigator carried to TIG by its Kepler, the Delta-V
// added, W kept; a mark taken between the burn and the report is undone (docs/csm-computer.md,
// "The LEM's burns reported to the CMC"). A LEM maneuver it is not told of is outside it.
//
// Erasable block:
//   name      words  scale        what
//   CMFLAG    SP     B14          1 started, 2 IMU error counters ours, 8 reading requested,
//                                 16 reading in; RrAcquisition's 4, 256..4096
//   CMCDUC    SP x3  B-1 rev      the angles the IMU CDU error counters have been driven to
//   CMRRC     SP x2  B-1 rev      the angles the RR CDU error counters have been driven to
//   CMTRAD    DP     B28 cs       time of the last reading
//   CMRDOT    SP     B14          RNRAD of that reading
//   CMMCDU    SP x5  B-1 rev      OPTX, OPTY, CDUX, CDUY, CDUZ at the reading
//   CMMARKS   SP     B14          mark cycles incorporated
//   CMMISS    SP     B14          mark cycles without a reading
//   CMTMARK   DP     B28 cs       time of the estimate below
//   CMRLEM    DP x3  B24 m        the CMC's LEM position estimate after the last marks
//   CMVLEM    DP x3  B7 m/cs      its velocity
//   CMSIGP    DP     B24 m        sqrt(trace E_rr) of the CMC's filter after the marks
//   CMSIGV    DP     B7 m/cs      sqrt(trace E_vv)
//   CMMTIG    DP     B28 cs       (take_maneuvers) the UPTIG of the last burn report taken
//   CMMANV    SP     B14          (take_maneuvers) burn reports taken
//   CMMUNDO   SP     B14          (take_maneuvers) marks undone: taken between a burn and its report
//   RRSRCH, RRLOSS, RRACQ, TRRSRCH, TRRLOSS, TRRACQ: the acquisition's (rr_acquisition.hpp)
// Its own state words RCSM (B27 m), VCSM (B5 m/cs), TCSM (B28 cs), the LEM's prior RLEM, VLEM,
// TLEM and REFSMMAT (B1) are written at power-up from csm.cmc.load: load.csm is the CSM's own
// state, load.lem the LEM's as the CMC knows it.
// Restart group 5: the mark cycle re-established (channels 12-14 were reset); the navigator as
// the last completed mark step left it. A burn report is taken in the mark step with CMMTIG and CMMANV, all
// released at the step's completion: a restart before it drops the three together and the next
// mark takes the report again; after it, UPTIG is CMMTIG and it is not taken twice.
#include <cstdint>
#include <functional>
#include <memory>

#include "lgc/exec/computer.hpp"
#include "lgc/programs/program_registry.hpp"
#include "lgc/rendezvous/word_navigator.hpp"

namespace lgc::programs {

struct CmcMonitorReadout {
  int marks = 0, misses = 0;
  double t_mark_s = -1;
  double r_lem_m[3] = {0, 0, 0}, v_lem_mps[3] = {0, 0, 0};
  double sigma_pos_m = 0, sigma_vel_mps = 0;
};

// The CSM's retrieval (cmc_retrieval_program.hpp, R-446 9.3.2) reads the monitoring navigation:
// the navigator after each mark cycle's marks (its W for the statistical correction logic, its
// LEM estimate), on the flight arithmetic only.
using FlightNavigator = rendezvous::word::WordNavigator<lgc::fixed::FlightArith>;
using MarkListener = std::function<void(Context& ctx, const FlightNavigator& nav, std::int32_t t_mark_cs)>;

// The retrieval's hold on the CSM (its erasable word RTFLAG, bit kRetrievalHolds): while it is
// set the retrieval orients or thrusts the CSM with the SPS, and the monitoring neither points
// the CSM nor takes marks (the CSM's own state is being changed by the burn); the skipped cycles
// are counted in RTSKIP. When it clears, the monitoring takes the IMU error counters again from
// the CDUs.
constexpr int kRetrievalHolds = 2;
// CMFLAG's bit "the IMU error counters are the monitoring's": the retrieval clears it when it
// hands the CSM back, so that the monitoring's next look takes the counters from the CDUs.
constexpr int kMonitorImuOurs = 2;

class CmcMonitorProgram {
 public:
  virtual ~CmcMonitorProgram() = default;
  virtual void start() = 0;
  virtual CmcMonitorReadout readout() const = 0;
  // Called in the mark step after the marks, with the navigator before it is committed (flight
  // arithmetic; with the reference arithmetic never called).
  virtual void set_mark_listener(MarkListener fn) = 0;
  // The navigator as the last completed mark step left it, and its time (null before the start,
  // or with the reference arithmetic).
  virtual const FlightNavigator* flight_navigator() const = 0;
  virtual std::int32_t navigator_time_cs() const = 0;
};

std::unique_ptr<CmcMonitorProgram> make_cmc_monitor_program(Computer& c, const LgcConfig& cfg);
std::unique_ptr<Started> start_cmc_monitor(StartContext& ctx);

}  // namespace lgc::programs
