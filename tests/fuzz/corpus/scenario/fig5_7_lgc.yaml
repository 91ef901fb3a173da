# R-446 Vol. II Fig. 5.7 (lunar launch window, I_0 = 0.5 deg, Sec. 5.4) computed by the emulated
# LGC on the surface: the geometry of scenarios/r446/fig5_7.yaml (CSM 80 nm circular in the MCI x-y
# plane, phase -2 deg at t = 0; site 0.5 deg out of that plane; injection at 50,000 ft), with the
# LGC running SERVICER and the prelaunch aim point program (lgc/programs/aimpoint_program.hpp).
# The program's inputs are the LGC's own pre-launch load (RCSM, VCSM, TCSM, RLS, MUM, filled from
# this scenario's initial conditions by lgc.load.from_scenario); t_ref = TCSM = 0.
# The search (both families) is a priority-5 job behind SERVICER's 2 s cycles: its result words
# are on LEM_DOWNLINK (summary.json lem_lgc.values: AIMFLAG, RAIMA.x_ft, TNDLA_s, ...) from about
# 342 s of emulated time; the run lasts 360 s.
# Run: lgc-bench run scenarios/r446/fig5_7_lgc.yaml --out DIR  (or: lgc-calc aimpoint on fig5_7.yaml)
name: r446_fig5_7_lgc
description: "R-446 Fig. 5.7: prelaunch aim point and launch window computed by the LGC on the surface, I0 = 0.5 deg"
seed: 1
duration_s: 360.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: on_surface
    site: {latitude_deg: 0.5, longitude_deg: 0.0, altitude_ft: 0.0, heading_deg: 90.0}
  csm:
    initial: orbit
    orbit: {altitude_nm: 80.0, inclination_deg: 0.0, node_deg: 0.0, phase_deg: -2.0}
lem:
  imu: {enabled: true, preset: perfect}
  cdu: {enabled: true}
  lgc:
    enabled: true
    programs: [servicer, aimpoint]
    bus: {require_imu: true}
    aimpoint:
      t_ref_s: -1.0            # the CSM state's epoch (TCSM = 0)
      moon_radius_m: 1741600.0 # profile r446
      choose: above            # R-446's worked example: "assume that an aim point greater than 180 deg is desired"
      dv_limit_fps: 5900.0
      perilune_min_ft: 35000.0
      ascent_arc_deg: 10.0
      ascent_time_s: 420.0
      injection_altitude_ft: 50000.0
      theta0_initial_deg: 8.5
      family: both
      phi_start_above_deg: 270.0
      phi_start_below_deg: 90.0
