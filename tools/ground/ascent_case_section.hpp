#pragma once
// Scenario key `ascent_case`: an R-446 powered-ascent case (phi_FF, I0, theta_0; Sec. 5.4, 6.3,
// Figs. 6.8-6.13) from which the run's initial conditions and the LGC's pre-launch target load
// are built by ground::make_ascent_case (docs/lgc-ascent.md). When enabled it sets, after
// the file is read (its values win over the same keys written in the file):
//   sim.lem: on the surface at the case's site;  sim.csm: the case's circular orbit;
//   lem.lgc.ascent: t_ignition_nominal_s, t_arrival_s, r_aim_mci_m, n_plane, r_burnout_m;
//   lem.lgc.servicer.liftoff_s = ignition_s + launch_delay_s (R-446 Fig. 6.13's delay);
//   lem.lgc.rendezvous.midcourse.target.t_arrival_s = P12's t_arrival_s when programs has p20;
//   lem.imu.initial_q_sm_to_mci: the lift-off REFSMMAT, stable-member X up through the site at
//   the nominal ignition and Z downrange in the target plane, so the pitch-over turns the body
//   about SM Y (the inner gimbal) and the middle gimbal stays near zero, far from gimbal lock.
// That is the ground's knowledge before lift-off, exactly: a scenario that wants the LGC's load
// wrong writes lem.lgc.ascent itself and leaves this section off.
#include <array>
#include <string>

#include "lgc/lgc_config.hpp"
#include "sim/core/config.hpp"
#include "sim/truth/sim_config.hpp"
#include "tools/ground/ascent_case.hpp"

namespace ground {
struct AscentCaseSection {
  bool enabled = false;
  double phi_ff_deg = 153.5;
  double i0_deg = 0.5;
  double theta0_deg = 8.5;
  double burnout_altitude_ft = 60000.0;
  double powered_range_deg = 10.0;
  double powered_time_s = 421.0;
  double csm_altitude_nm = 80.0;
  double ignition_s = 20.0;      // nominal ignition (sim time): the LGC navigates on the surface before it
  double launch_delay_s = 0.0;   // actual ignition after the nominal, arrival time held (Fig. 6.13)

  template <class A>
  void visit(A& a) {
    a.field("enabled", enabled, "build the run from this R-446 ascent case [-]");
    a.field("phi_ff_deg", phi_ff_deg, "free-fall central angle, injection to aim point [deg]");
    a.field("i0_deg", i0_deg, "out-of-plane launch condition I0: the site's angle from the CSM orbit plane (R-446 5.3-5.4) [deg]");
    a.check(i0_deg >= 0.0 && i0_deg < 30.0, "must be within 0..30 deg");
    a.field("theta0_deg", theta0_deg, "CSM phase ahead of the LEM at injection [deg]");
    a.check(phi_ff_deg > theta0_deg && phi_ff_deg < 360.0, "phi_ff_deg must lie in (theta0_deg, 360)");
    a.field("burnout_altitude_ft", burnout_altitude_ft, "injection altitude [ft]");
    a.check(burnout_altitude_ft >= 30000.0 && burnout_altitude_ft <= 200000.0, "must be within 30,000..200,000 ft");
    a.field("powered_range_deg", powered_range_deg, "central angle of the powered ascent [deg]");
    a.check(powered_range_deg > 0.0 && powered_range_deg < 30.0, "must be within 0..30 deg");
    a.field("powered_time_s", powered_time_s, "nominal powered-ascent duration [s]");
    a.check(powered_time_s > 100.0 && powered_time_s < 1000.0, "must be within 100..1000 s");
    a.field("csm_altitude_nm", csm_altitude_nm, "CSM circular orbit altitude [nm]");
    a.check(csm_altitude_nm >= 20.0 && csm_altitude_nm <= 200.0, "must be within 20..200 nm");
    a.field("ignition_s", ignition_s, "nominal ignition, sim time [s]");
    a.check(ignition_s >= 2.0, "must be 2 s or more (SERVICER's first cycle is at 0)");
    a.field("launch_delay_s", launch_delay_s, "ignition after the nominal, time of arrival held [s]");
    a.check(launch_delay_s >= 0.0 && launch_delay_s <= 600.0, "must be within 0..600 s");
  }
};

// Applies an enabled section to the sim and LGC configuration (see the header comment).
// Throws std::invalid_argument when the case has no geometry (make_ascent_case's reasons).
void apply_ascent_case(const AscentCaseSection& c, sim::SimConfig& sim, lgc::LgcConfig& lgc,
                       std::array<double, 4>& imu_q_sm_to_mci);

}  // namespace ground
