# R-446 9.2.2, Table 9.1: emergency launch with the CSM not visible.
# V_co = 5500 fps, Delta V_1 = 200 fps at t = 1865 s; this file's row alpha_co = 4 deg,
# alpha_1 = -5 deg, the others by --set sim.lem.injection.flight_path_deg=A --set
# lem.backup_gn.alpha_1_deg=B (Table 9.1's layout: alpha_co 8 with alpha_1 0; 7 .. 0 with -5, +5).
# Written by tools/proto/emergency_launch_scenarios.py (its docstring): the LEM at injection
# (H_co = 50,000 ft), the primary G&N failed (no LGC), the back-up G&N's Delta V_1 on the ascent
# engine centred on t: 5970 lb at injection, T_b = 10.496 s, ignition 5.248 s before t.
# summary.json `lem_emergency_launch` gives the table's columns (docs/emergency-launch.md).
name: r446_emergency_launch_5500
description: "R-446 Table 9.1: emergency launch, V_co 5500 fps (this file: alpha_co 4 deg, alpha_1 -5 deg)"
seed: 1
duration_s: 1925.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  csm: {enabled: false}   # not visible, and not needed: the LEM flies alone
  lem:
    initial: injection
    staged: true
    injection: {altitude_ft: 50000.0, speed_fps: 5500.0, flight_path_deg: 4.0}
    mass: {ascent_dry_lb: 5100.0, ascent_propellant_lb: 370.0, rcs_propellant_lb: 500.0}
    thrust_termination_sigma_fps: 0.0   # R-446 applies exactly 200 fps; its one stated error is alpha_1
lem:
  backup_gn: {enabled: true, t_dv1_s: 1865.0, dv1_fps: 200.0, alpha_1_deg: -5.0, ignition_lead_s: 5.248}
