#pragma once
// P20's configuration (scenario key `lem.lgc.rendezvous`): the mark schedule and the statistics the
// rendezvous navigation assumes (R-446 Vol. II 7.2.2, Fig. 7.27's "estimated" column), loaded
// before the program starts as the ground would have.
#include <array>
#include <string>

#include "lgc/programs/terminal_phase_config.hpp"
#include "lgc/programs/arithmetic_choice.hpp"
#include "lgc/rendezvous/midcourse.hpp"
#include "sim/core/config.hpp"

namespace lgc::programs {

// Where the midcourse target's original reference trajectory comes from (target.reference).
enum class ReferenceSource : std::int8_t { given, at_start };
constexpr auto enum_names(ReferenceSource) { return cfg::names("given", "at_start"); }
// Where T_A comes from (target.arrival): as loaded, or the abort's (P70/P71's TARRABT, the time of
// arrival it flew the injection to).
enum class ArrivalSource : std::int8_t { given, abort };
constexpr auto enum_names(ArrivalSource) { return cfg::names("given", "abort"); }
// Where the aim point R_CM(T_A) comes from (target.aim_point).
enum class AimPointSource : std::int8_t { csm_ephemeris, given };
constexpr auto enum_names(AimPointSource) { return cfg::names("csm_ephemeris", "given"); }

// The midcourse target (scenario key `lem.lgc.rendezvous.midcourse.target`, R-446 7.2.4.1,
// Fig. 7.12): the aim point R_CM(T_A) and the arrival time T_A, and the ORIGINAL reference
// trajectory for C* (Fig. 7.13): the nominal injection state (R_LEM)_0, (V_LEM)_0 at t_injection_s.
// Times are the LGC's (sim seconds); the midcourse logic counts from t_injection_s.
// reference: given takes t_injection_s, r_ref0, v_ref0 as loaded. at_start takes them from the
// LGC's own navigated state (SERVICER's RN, VN at PIPTIME) when P20 starts: after P12 flew the
// ascent (the whole chain, docs/lgc-rendezvous.md) the actual injection is known only on board,
// and P20 starts at the first 2 s cycle after the cutoff, so that state is the injection state.
struct MidcourseTargetConfig {
  ReferenceSource reference = ReferenceSource::given;
  double t_injection_s = 0.0;                  // epoch of the reference state (t = 0 of the logic)
  std::array<double, 3> r_ref0_mci_m{0, 0, 0};  // (R_LEM)_0, nominal injection position
  std::array<double, 3> v_ref0_mci_mps{0, 0, 0};  // (V_LEM)_0
  double t_arrival_s = 0.0;                    // T_A (LGC time)
  ArrivalSource arrival = ArrivalSource::given;  // abort: T_A is the abort's TARRABT at P20's start
  // csm_ephemeris: R_CM(T_A) from the LGC's CSM state (RCSM, VCSM at TCSM) by its Kepler at P20's
  // start; given: r_aim_mci_m as loaded.
  AimPointSource aim_point = AimPointSource::csm_ephemeris;
  std::array<double, 3> r_aim_mci_m{0, 0, 0};

  template <class A>
  void visit(A& a) {
    a.field("reference", reference, "given (t_injection_s, r_ref0, v_ref0 as loaded) | at_start (the LGC's state when P20 starts) [-]");
    a.field("t_injection_s", t_injection_s, "epoch of the original reference state [s]");
    a.field("r_ref0_mci_m", r_ref0_mci_m, "(R_LEM)_0: nominal injection position, MCI [m]");
    a.field("v_ref0_mci_mps", v_ref0_mci_mps, "(V_LEM)_0: nominal injection velocity, MCI [m/s]");
    a.field("t_arrival_s", t_arrival_s, "T_A, the arrival time at the aim point [s]");
    a.check(t_arrival_s >= t_injection_s, "must not be before t_injection_s");
    a.field("arrival", arrival, "given (t_arrival_s as loaded) | abort (the abort program's time of arrival, TARRABT) [-]");
    a.field("aim_point", aim_point, "csm_ephemeris (R_CM(T_A) from the CSM state) | given [-]");
    a.field("r_aim_mci_m", r_aim_mci_m, "R_CM(T_A) when aim_point is given, MCI [m]");
  }
};

// Midcourse corrections flown by P20 (R-446 7.2.4.1, 7.4): the decision (lgc/rendezvous/midcourse.hpp)
// after every mark cycle, the RCS burn along Delta-V-hat (docs/lgc-rendezvous.md, "P20 in the LGC").
struct MidcourseExecConfig {
  bool enabled = false;
  rendezvous::MidcourseConfig logic;  // SVC ratio 0.3, the 180 +/- 20 deg band, final at 25 nm
  MidcourseTargetConfig target;
  // The translation jets, effector bit i = jet i (sim/truth/rcs.hpp): jets 4q+0 thrust +X ("the four
  // -X axis RCS jets", R-446 7.6: their exhaust is along -X), channel 5 bits 0, 4 and 6 bits 0, 4.
  int rcs_jets = 0x1111;
  double settle_mr = 1.0;           // CDU readings within this of the commanded angles: settled
  double settle_timeout_s = 60.0;   // give the correction up if not settled by then
  double repoint_mr = 3.0;          // re-orient when Delta-V-hat recomputed at ignition turned more
  double accel_guess_fps2 = 2.0;    // first cutoff estimate before the PIPAs measured the burn
  // (Fig. 7.27's 10 mr thrust-pointing error is the truth's: sim.lem.rcs.thrust_misalignment_mr.
  // P20 points body +X along Delta-V-hat as it computes it.)
  // The decision's jobs (P20SVC, P20CSTAR, P20XUPD: midcourse_correction.hpp), below SERVICER's
  // 20: one decision is about 0.32M MCT (4 s), the C* rows' seeding 5.0M (59 s at 3000 s to go).
  int decision_priority = 15;
  // The C* rows seeded again by the direct integration when the time to go falls to this
  // (word_cstar.hpp: the carried rows' error grows toward T_A; 1.5M MCT once at 600 s).
  double cstar_reseed_s = 600.0;

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "fly midcourse corrections [-]");
    a.child("logic", logic);
    a.child("target", target);
    a.field("rcs_jets", rcs_jets, "translation jets fired, effector bit mask (sim/truth/rcs.hpp) [-]");
    a.check(rcs_jets > 0 && rcs_jets <= 0xFFFF, "must name at least one of the 16 jets");
    a.field("settle_mr", settle_mr, "CDU settle threshold [mr]");
    a.check(settle_mr > 0.0, "must be positive");
    a.field("settle_timeout_s", settle_timeout_s, "attitude settle timeout [s]");
    a.field("repoint_mr", repoint_mr, "re-orient when Delta-V-hat turned more than this at ignition [mr]");
    a.field("accel_guess_fps2", accel_guess_fps2, "first cutoff estimate of the RCS acceleration [fps^2]");
    a.check(accel_guess_fps2 > 0.0, "must be positive");
    a.field("decision_priority", decision_priority, "the decision's jobs' priority (below SERVICER's 20) [-]");
    a.check(decision_priority >= 1 && decision_priority < 20, "must be in [1, 20): below SERVICER");
    a.field("cstar_reseed_s", cstar_reseed_s, "time to go at which the C* rows are seeded again [s]");
    a.check(cstar_reseed_s >= 0.0, "must not be negative");
  }
};

struct RendezvousConfig {
  // flight: WordNavigator<FlightArith> (the navigation on the LGC's words: state, W and its
  // extrapolation, the mark geometry, Kepler, CALCGA; docs/lgc-rendezvous.md, "P20's navigation on
  // the words"). reference: the same source on RefArith (double, no cycle cost).
  Arithmetic arithmetic = Arithmetic::flight;
  double mark_interval_s = 60.0;  // R-446 Fig. 7.27: marks every 60 s
  double first_mark_s = 60.0;     // first mark cycle after P20 starts (the slew and the lock-on)
  int priority = 26;              // Luminary's rendezvous navigation (lgc/exec/job.hpp)
  // The job that carries W and the estimate across the mark cycles a correction or the terminal
  // phase skips (rendezvous_navigation.hpp): below SERVICER's 20, so a long hold's extrapolation
  // never delays SERVICER.
  int carry_priority = 15;
  // alpha^2 per mark (R-446 Fig. 7.27): range rate 0.33 % RSS a 1 fps floor, angles 1 mr.
  double range_rate_pct = 0.33;
  double range_rate_floor_fps = 1.0;
  double angle_noise_mr = 1.0;
  // (E_BIAS)_0 (R-446 Fig. 7.27): angle biases 10 mr (read as mr^2 = 100), range rate none.
  double angle_bias_sd_mr = 10.0;
  double range_rate_bias_sd_fps = 0.0;
  // (E_LEM)_0 (R-446 Fig. 7.27) on the local axes of the loaded LEM state at P20's start: X
  // downrange, Y up, Z along the angular momentum (docs/lgc-rendezvous.md, "Readings" 3).
  std::array<double, 3> e_lem0_position_ft2{6.66e6, 3.28e6, 7.43e6};
  std::array<double, 3> e_lem0_cross_ft_fps{2010.0, 5938.0, 6451.0};
  std::array<double, 3> e_lem0_velocity_fps2{12.25, 42.25, 43.56};
  // RR acquisition (lgc/programs/rr_acquisition.hpp): the LEM holds the commanded attitude when
  // its CDUs read it to within this, and the antenna the designation likewise. Our choice: half the
  // 2 deg half beam (R-446 7.4's ~4 deg beam).
  double rr_held_deg = 1.0;
  // A double twin of the navigator on the same marks (bench instrument, rendezvous_instruments.hpp).
  bool twin = false;
  MidcourseExecConfig midcourse;
  TerminalExecConfig terminal;

  template <class A>
  void visit(A& a) {
    a.field("arithmetic", arithmetic, "flight (fixed-point W) or reference (double) [-]");
    a.field("mark_interval_s", mark_interval_s, "time between mark cycles [s]");
    a.check(mark_interval_s >= 10.0 && mark_interval_s <= 162.0, "must be within 10..162 s (one Waitlist call)");
    a.field("first_mark_s", first_mark_s, "first mark cycle after P20 starts [s]");
    a.check(first_mark_s >= 1.0 && first_mark_s <= 162.0, "must be within 1..162 s");
    a.field("priority", priority, "Executive priority of the mark job [-]");
    a.check(priority >= 1 && priority <= 40, "must be within 1..40");
    a.field("carry_priority", carry_priority, "Executive priority of the job carrying W across skipped mark cycles (below SERVICER's 20) [-]");
    a.check(carry_priority >= 1 && carry_priority < 20, "must be in [1, 20): below SERVICER");
    a.field("range_rate_pct", range_rate_pct, "range-rate sigma, proportional part [%]");
    a.field("range_rate_floor_fps", range_rate_floor_fps, "range-rate sigma floor, RSS [fps]");
    a.check(range_rate_floor_fps > 0.0, "must be positive (the fixed-point gain needs it, docs/lgc-rendezvous.md)");
    a.field("angle_noise_mr", angle_noise_mr, "RR angle sigma [mr]");
    a.check(angle_noise_mr > 0.0, "must be positive");
    a.field("angle_bias_sd_mr", angle_bias_sd_mr, "a-priori angle-bias sigma [mr]");
    a.field("range_rate_bias_sd_fps", range_rate_bias_sd_fps, "a-priori range-rate bias sigma [fps]");
    a.field("e_lem0_position_ft2", e_lem0_position_ft2, "(E_LEM)_0 position variances, local X Y Z [ft^2]");
    a.field("e_lem0_cross_ft_fps", e_lem0_cross_ft_fps, "(E_LEM)_0 position-velocity covariances [ft fps]");
    a.field("e_lem0_velocity_fps2", e_lem0_velocity_fps2, "(E_LEM)_0 velocity variances [fps^2]");
    a.field("rr_held_deg", rr_held_deg, "attitude and antenna held when the CDUs read the commanded angles to within this [deg]");
    a.check(rr_held_deg > 0.0 && rr_held_deg <= 10.0, "must be within 0..10 deg");
    a.field("twin", twin, "fly a WordNavigator<RefArith> twin on the same marks, downlinked as TWDR/TWDV (bench instrument) [-]");
    a.child("midcourse", midcourse);
    a.child("terminal", terminal);
  }
};

}  // namespace lgc::programs
