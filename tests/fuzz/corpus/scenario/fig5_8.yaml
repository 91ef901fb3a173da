# R-446 Vol. II Fig. 5.8: lunar launch window, I_0 = 2.0 deg (Sec. 5.4).
# The CSM in an 80 nm circular orbit (R-446 Table 5.1, Sec. 8) in the MCI x-y plane; the landing
# site 2.0 deg out of that plane (the "noncoplanar launch condition"); injection at 50,000 ft, the
# altitude of Fig. 5.5 (and the perilune of the zero flight-path-angle ascents of Sec. 5.4: "50,000
# feet at zero injection flight path angle"). The CSM phase puts it 8.5 deg ahead of the injection
# point about 420 s after t_ref, the first separation angle of Fig. 5.7's worked example; Fig. 5.8
# uses "the same Delta V and perilune criteria".
# Run: lgc-calc aimpoint scenarios/r446/fig5_8.yaml
name: r446_fig5_8
description: "R-446 Fig. 5.8: prelaunch aim point and direct-ascent launch window, I0 = 2.0 deg"
t_ref_s: 0.0
sim:
  profile: r446
  lem:
    initial: on_surface
    site: {latitude_deg: 2.0, longitude_deg: 0.0, altitude_ft: 0.0, heading_deg: 90.0}
  csm:
    initial: orbit
    orbit: {altitude_nm: 80.0, inclination_deg: 0.0, node_deg: 0.0, phase_deg: -2.0}
aimpoint:
  dv_limit_fps: 5900.0
  perilune_min_ft: 35000.0
  ascent_arc_deg: 10.0
  ascent_time_s: 420.0
  injection_altitude_ft: 50000.0
  theta0_initial_deg: 8.5
  family: both
  phi_start_above_deg: 270.0
  phi_start_below_deg: 90.0
