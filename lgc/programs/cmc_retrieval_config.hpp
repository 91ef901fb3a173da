#pragma once
// The CSM's retrieval (scenario key `csm.cmc.retrieval`, program cmc_retrieval, R-446 9.3.2;
// docs/csm-computer.md). The midcourse and terminal logic themselves are P20's, configured under
// csm.cmc.rendezvous.midcourse and csm.cmc.rendezvous.terminal; these are what the retrieval adds.
#include "lgc/programs/arithmetic_choice.hpp"
#include "lgc/programs/cmc_retrieval_catch_up_config.hpp"
#include "lgc/targeting/abort_aimpoint.hpp"
#include "sim/core/config.hpp"
#include "sim/core/units.hpp"

namespace lgc::programs {

// The CSM's own retrieval aim point (key `csm.cmc.retrieval.aim_point`; R-446 9.3.2 Fig. 9.9,
// 9.3.3.1 Figs. 9.11/9.12, 9.3.3.3 Fig. 9.13: "determined by the aim point program of Sections
// 5.4 and 8.2"): the 8.2 single near-optimum Delta V_T search with the roles swapped, the CSM the
// maneuvering vehicle at t_ignition_s, the target the LEM's orbit as the monitoring navigator
// estimates it. Its Delta V1 is burned on the SPS at t_ignition_s; then the midcourse logic runs
// on the new T_A and aim point D (the LEM's position at T_A), and the SPS terminal phase.
struct RetrievalAimPointConfig {
  bool enabled = false;
  // Delta V1's time (Fig. 9.9's point C; the search's impulsive burn point t1), sim time.
  double t_ignition_s = 0.0;
  // The search starts this long before t_ignition_s on the LEM estimate of then (Fig. 9.9: "During
  // this five minute interval [B to C], the CSM primary G&N system determined a new aim point").
  // Two of Fig. 5.7's walks take ~280 Fig. 5.6 trials at ~1.3 s of the CMC's cycles each
  // (cmc_backup_targeting's measure): ~6 min with the monitoring's marks pre-empting them.
  double lead_s = 300.0;
  // The burn job takes the SPS attitude this long before ignition (while oriented the monitoring
  // does not mark: RTFLAG's hold). Ours; R-446 gives none.
  double orient_lead_s = 60.0;
  // R-446 8.2's search (lgc/targeting/abort_aimpoint.hpp): its phi_start_deg .. phi_stop_deg is the
  // first walk (Fig. 5.7's vertical line), the above-180 deg family by default (Fig. 9.9: 297 deg,
  // Fig. 9.11: 280 deg). Delta V_T limit: the retrieval budget (9.3.2: "The maximum CSM Delta V
  // allocated for retrieval ... was 455 fps in the SPS"). Perilune limit: Fig. 9.12's "4.6 nm
  // which is the minimum perilune altitude allowed by the aim point determination program".
  targeting::AbortAimConfig search = [] {
    targeting::AbortAimConfig c;
    c.dv_limit_fps = 455.0;
    c.perilune_min_ft = 4.6 * sim::units::kNmToM / sim::units::kFtToM;
    return c;
  }();
  // Also walk Fig. 5.7's mirror family (10 -> 175 deg) and keep the lower Delta V_T, as
  // cmc_backup_targeting does (R-446 names no family).
  bool mirror_family = true;
  double moon_radius_m = 1741.6e3;  // the perilune's datum (profile r446, DESIGN.md)
  // A background job below SERVICER (20) and the midcourse decisions (15): a walk is one step of
  // seconds of the CMC's cycles, and SERVICER's FINDVAC every 2 s must not queue behind it (at 20
  // five queued SERVICER jobs took every VAC area in 10 s: alarm 1201 and a restart).
  int priority = 10;
  // flight: the search on the CMC's words, its MCT charged; reference: the same search in double
  // from the same words (no cycles charged), its result stored as words.
  Arithmetic arithmetic = Arithmetic::flight;

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "compute the CSM's own retrieval aim point and burn its Delta V1 (R-446 9.3.2 Fig. 9.9, 8.2) [-]");
    a.field("t_ignition_s", t_ignition_s, "time of the CSM's Delta V1, the search's injection point (Fig. 9.9's C) [s]");
    a.check(!enabled || (t_ignition_s > 0.0 && t_ignition_s < 40000.0), "must be within (0, 40000) s");
    a.field("lead_s", lead_s, "the search starts this long before t_ignition_s [s]");
    a.check(!enabled || (lead_s > 0.0 && lead_s < t_ignition_s), "must be positive and less than t_ignition_s (the search runs after the run's start)");
    a.field("orient_lead_s", orient_lead_s, "the SPS attitude is taken this long before ignition [s]");
    a.check(orient_lead_s >= 5.0 && orient_lead_s <= 600.0, "must be within 5..600 s");
    a.check(!enabled || orient_lead_s < lead_s, "must be less than lead_s (the attitude after the search)");
    a.child("search", search);
    a.field("mirror_family", mirror_family, "also walk Fig. 5.7's 10 -> 175 deg family and keep the lower Delta V_T [-]");
    a.field("moon_radius_m", moon_radius_m, "the perilune altitude's datum [m]");
    a.check(moon_radius_m > 1.0e6 && moon_radius_m < 2.0e6, "must be within 1e6..2e6 m");
    a.field("priority", priority, "the search job's priority [-]");
    a.check(priority >= 1 && priority <= 14, "must be within 1..14 (below the midcourse decisions' 15 and SERVICER's 20)");
    a.field("arithmetic", arithmetic, "flight (fixed point, MCTs charged) or reference (double) [-]");
  }
};

struct RetrievalConfig {
  // R-446 9.3.2: "the minimum midcourse correction this system [the SPS] can provide is on the
  // order of 10 fps (approximately 0.5 seconds thrust time) ... a velocity correction was not made
  // by the CSM unless it was over 10 fps".
  double min_correction_fps = 10.0;
  // The braking attitude (SPS +X against the line of sight) is taken this long before the next
  // terminal thrust point, at the estimated closing rate; between, the CSM tracks the LEM.
  double terminal_lead_s = 30.0;
  int burn_priority = 27;  // the midcourse burn's job (above the monitoring's mark job, 26)
  RetrievalAimPointConfig aim_point;
  RetrievalCatchUpConfig catch_up;  // Fig. 9.12's catch-up orbit before the aim point

  template <class A>
  void visit(A& a) {
    a.field("min_correction_fps", min_correction_fps, "no CSM midcourse correction below this [fps] (R-446 9.3.2: 10, the SPS's minimum)");
    a.check(min_correction_fps >= 0.0 && min_correction_fps <= 100.0, "must be within 0..100 fps");
    a.field("terminal_lead_s", terminal_lead_s, "take the braking attitude this long before a terminal thrust point [s]");
    a.check(terminal_lead_s >= 0.0 && terminal_lead_s <= 300.0, "must be within 0..300 s");
    a.field("burn_priority", burn_priority, "Executive priority of the midcourse burn's job [-]");
    a.check(burn_priority >= 1 && burn_priority <= 40, "must be within 1..40");
    a.child("aim_point", aim_point);
    a.child("catch_up", catch_up);
    a.check(!catch_up.enabled || aim_point.enabled, "catch_up is followed by the aim point's search at C: enable aim_point");
    a.check(!catch_up.enabled || catch_up.t_ignition_s < aim_point.t_ignition_s - aim_point.lead_s,
            "catch_up.t_ignition_s must come before the aim point's search (aim_point.t_ignition_s - lead_s)");
  }
};

}  // namespace lgc::programs
