#pragma once
// Ground/analysis case (lgcb::ground): the geometry of R-446 Fig. 8.2, "LEM abort trajectories
// prior to lunar landing" (Sec. 8.2). The CSM is in its 80 nm circular orbit; the LEM enters the
// Hohmann descent at Point A (impulsively: the LEM and the CSM are together at A at t = 0) and
// coasts 180 deg to the perilune P at 50,000 ft; an abort at Point B, a central angle phi_1 from A
// along the descent, is an impulsive burn there. Built on descent_case (the same Hohmann ellipse,
// frames and lunar constants): MCI, the orbits in the x-y plane, motion about +z, the perilune on
// +x, so A is on -x.
//
// theta_0 of Fig. 8.2 is the phase angle between the vehicles at B, positive with the LEM ahead of
// the CSM (at A they are together; at P the CSM is 9.4 deg behind: R-446 8.3.1 / Fig. 8.4). This is
// the opposite sign of Sec. 5.4's theta_0 (the CSM's lead), which lgc/targeting reports.
#include "lgc/targeting/abort_aimpoint.hpp"
#include "tools/ground/descent_case.hpp"

namespace ground {

struct AbortFig8_2Spec {
  double csm_altitude_nm = 80.0;          // R-446 8.2
  double perilune_altitude_ft = 50000.0;  // R-446 8.2
  double moon_radius_m = 1741.6e3;        // profile r446
  double mu_m3ps2 = 4.904e12;
  double phi1_deg = 0.0;                  // central angle A -> B along the descent, [0, 180]
};

struct AbortFig8_2Case {
  DescentCase descent;                    // the Hohmann descent (a, e, coast A -> P, CSM lag at P)
  double phi1_deg = 0.0;
  double t_b_s = 0.0;                     // time of B after A (the DOI at t = 0)
  double theta0_fig8_2_deg = 0.0;         // LEM's lead over the CSM at B (Fig. 8.2's sign)
  PlanarState lem_b;                      // the LEM at B, before the abort burn
  PlanarState csm_t0;                     // the CSM at t = 0, at A
  double lem_altitude_b_nm = 0.0;
};

// Throws std::invalid_argument naming the field (phi1_deg outside [0, 180], a perilune not below
// the CSM orbit).
AbortFig8_2Case make_abort_fig8_2_case(const AbortFig8_2Spec& spec);

// The abort aim point's inputs for the case: r1, V'_LEM at t1 = t_B, the CSM at t = 0.
lgc::targeting::AbortAimInputs abort_inputs(const AbortFig8_2Case& c, const AbortFig8_2Spec& spec);

}  // namespace ground
