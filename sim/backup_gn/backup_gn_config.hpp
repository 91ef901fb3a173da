#pragma once
// The LEM's back-up G&N (scenario key `lem.backup_gn`) flying R-446 9.2.2's one velocity
// correction of the emergency launch with the CSM not visible: the primary G&N (the LGC) has
// failed, the LEM was injected by the back-up system, coasts, and at t seconds after injection
// applies Delta V_1 (200 fps) "horizontally", with an angular error alpha_1 (+/-5 deg, positive
// above the local horizontal). R-446 describes no more of the back-up system than that, so the
// model is only that: a commanded attitude held with a stated error, and thrust on until the
// commanded Delta V is sensed by its accelerometers (sim/backup_gn/backup_gn.hpp).
#include <cstdint>

#include "sim/core/config.hpp"

namespace sim::backup_gn {

// What the back-up G&N flies: R-446 9.2.2's horizontal Delta V_1 at t_dv1_s (the CSM not
// visible), or R-446 9.2.3's Delta V1 computed by the CSM and read to the LEM by voice (the pad on
// LEM_VOICE_PAD, lgcb::voice_pad_t): attitude along the pad's vector, the ascent engine.
enum class Guidance : std::int8_t { horizontal, voice_pad };
constexpr auto enum_names(Guidance) { return cfg::names("horizontal", "voice_pad"); }

// The voice pad's burn (guidance voice_pad). R-446 9.2.3 says only that the correction is sent to
// the LEM; not which engine burns it. The ascent engine: Delta V1 is 96-506 fps in Figs. 9.3/9.4,
// 5-27 s on the ascent engine (3,500 lbf on the 5,970 lb stage) against 2-4 min on the four +X
// jets; 9.2.2's own back-up burn is the ascent engine's. The burn is centred on the pad's time (the
// crew ignites half the checklist burn time before it: the rocket equation on the stage's mass).
struct VoicePadBurn {
  double budget_fps = 630.0;      // R-446 9.2.3: a pad asking more than the whole budget is refused
  double stage_mass_lb = 5970.0;  // the checklist's stage at injection (docs/emergency-launch.md)
  double thrust_lbf = 3500.0;     // the ascent engine (R-446 6.3)
  double isp_s = 306.0;
  double min_lead_s = 20.0;       // a pad whose ignition is nearer than this is refused (the slew: 18 s for 180 deg)
  template <class A>
  void visit(A& a) {
    a.field("budget_fps", budget_fps, "a pad's |Delta V1| above this is refused [fps] (R-446 9.2.3: 630)");
    a.check(budget_fps > 0.0 && budget_fps <= 2000.0, "must be within (0, 2000] fps");
    a.field("stage_mass_lb", stage_mass_lb, "the stage's mass on the crew's checklist, for the burn time [lb]");
    a.check(stage_mass_lb > 1000.0 && stage_mass_lb < 40000.0, "must be within (1000, 40000) lb");
    a.field("thrust_lbf", thrust_lbf, "the ascent engine's thrust on the checklist [lbf]");
    a.check(thrust_lbf > 0.0, "must be positive");
    a.field("isp_s", isp_s, "its specific impulse on the checklist [s]");
    a.check(isp_s > 0.0, "must be positive");
    a.field("min_lead_s", min_lead_s, "a pad is refused when its ignition is nearer than this [s]");
    a.check(min_lead_s >= 0.0 && min_lead_s <= 600.0, "must be within 0..600 s");
  }
};

struct BackupGnConfig {
  Guidance guidance = Guidance::horizontal;
  VoicePadBurn pad;
  // R-446 Table 9.1's t (1865 s; Table 9.2: 2261 s): the time of Delta V_1 after injection. The run
  // starts at injection (sim.lem.initial: injection), so this is sim time.
  double t_dv1_s = 1865.0;
  double dv1_fps = 200.0;      // R-446 9.2.2: "arbitrarily selected to be 200 fps"
  double alpha_1_deg = 0.0;    // R-446 9.2.2: the stated error, +/-5 deg, positive above the horizontal
  // A seeded attitude error on top of alpha_1 (per axis: in the orbital plane, added to alpha_1, and
  // out of it), drawn once per run on the stream "lem.backup_gn.pointing". R-446 states none: 0.
  double pointing_sigma_deg = 0.0;
  // R-446's Delta V_1 is impulsive at t; the ascent engine takes ~10-16 s for 200 fps. The crew
  // ignites this long before t (half the checklist burn time) so the burn is centred on t; 0
  // ignites at t. The scenario states the arithmetic (rocket equation on its stage).
  double ignition_lead_s = 0.0;
  // The attitude is commanded this long before ignition, so that the slew (10 deg/s) is over.
  double attitude_lead_s = 60.0;

  template <class A>
  void visit(A& a) {
    a.field("guidance", guidance, "horizontal (R-446 9.2.2's Delta V_1) or voice_pad (9.2.3: the CSM's, on LEM_VOICE_PAD) [-]");
    a.child("pad", pad);
    a.field("t_dv1_s", t_dv1_s, "R-446 9.2.2's t: Delta V_1 this long after injection (the run's start) [s]");
    a.check(t_dv1_s > 0.0, "must be positive (the run starts at injection)");
    a.field("dv1_fps", dv1_fps, "Delta V_1, sensed by the back-up's accelerometers [fps] (R-446 9.2.2: 200)");
    a.check(dv1_fps > 0.0 && dv1_fps <= 2000.0, "must be within (0, 2000] fps");
    a.field("alpha_1_deg", alpha_1_deg, "thrust direction above the local horizontal, R-446's alpha_1 [deg] (+/-5)");
    a.check(alpha_1_deg > -90.0 && alpha_1_deg < 90.0, "must be within (-90, 90)");
    a.field("pointing_sigma_deg", pointing_sigma_deg,
            "seeded attitude error per axis on top of alpha_1, drawn once per run [deg] (R-446: none)");
    a.check(pointing_sigma_deg >= 0.0 && pointing_sigma_deg <= 30.0, "must be within 0 .. 30 deg");
    a.field("ignition_lead_s", ignition_lead_s, "ignition this long before t_dv1_s (half the burn centres it) [s]");
    a.check(ignition_lead_s >= 0.0, "must not be negative");
    a.check(ignition_lead_s < t_dv1_s, "must be less than t_dv1_s (ignition after injection)");
    a.field("attitude_lead_s", attitude_lead_s, "the burn attitude is commanded this long before ignition [s]");
    a.check(attitude_lead_s >= 0.0, "must not be negative");
  }
};

}  // namespace sim::backup_gn
