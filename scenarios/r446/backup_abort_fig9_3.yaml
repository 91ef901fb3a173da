# R-446 9.2.3.1, Fig. 9.3: the early abort (theta_0 1.4 deg) under the LEM's back-up G&N, with the CSM in tracking
# range, flown in the loop (docs/emergency-launch.md, "Figs. 9.3/9.4 in the loop"). This file's
# row: alpha_co 0, INCL 0, t_phi1 780 s; the others by --set sim.lem.injection.flight_path_deg=A
# --set sim.lem.injection.out_of_plane_deg=I --set csm.cmc.backup_targeting.t1_s=T (R-446's
# alpha_co, INCL, t_phi1), as tests/acceptance/test_backup_abort_fig9_3_loop.cpp does.
#
# The LEM is injected (H_co 50,000 ft, V_co 5,500 fps, alpha_co, INCL) with no LGC (the primary
# G&N failed); the CSM is in its 80 nm circular orbit theta_0 = 1.4 deg AHEAD of the LEM (the sign
# R-446's own numbers fix, docs/emergency-launch.md). From injection the CMC navigates the LEM
# from its RR's marks every 60 s (cmc_monitor, R-446 9.2.3's radar: preset r446_sec9_2_3); at
# t_phi1 - lead_s it runs the aim point search on its own words (cmc_backup_targeting) and shows
# the pad; the crew reads it to the LEM (voice_pad, 30 s); the back-up G&N burns Delta V1 along the
# pad's vector with the ascent engine, centred on t_phi1, cut off on its sensed Delta V. The run
# ends 120 s after the pad's intercept time t_A. summary.json lem_backup_abort has the columns.
name: r446_backup_abort_fig9_3
description: "R-446 Fig. 9.3 in the loop: the CMC's first correction Delta V1 for the LEM's back-up G&N (this file: alpha_co 0, INCL 0, t_phi1 780 s)"
seed: 1
duration_s: 9000.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: injection
    staged: true
    injection: {altitude_ft: 50000.0, speed_fps: 5500.0, flight_path_deg: 0.0, out_of_plane_deg: 0.0}
    # The ascent stage with R-446 9.2.1's 630 fps rendezvous budget in its tank (as emergency_launch_5500.yaml).
    mass: {ascent_dry_lb: 5100.0, ascent_propellant_lb: 370.0, rcs_propellant_lb: 500.0}
    thrust_termination_sigma_fps: 0.0
  csm:
    enabled: true
    initial: orbit
    orbit: {altitude_nm: 80.0, inclination_deg: 0.0, node_deg: 0.0, phase_deg: 1.4}
lem:
  backup_gn:
    enabled: true
    guidance: voice_pad
    pad: {budget_fps: 630.0, stage_mass_lb: 5970.0, thrust_lbf: 3500.0, isp_s: 306.0, min_lead_s: 20.0}
csm:
  imu: {enabled: true, preset: perfect, initial_q_sm_to_mci: [1.0, 0.0, 0.0, 0.0]}
  cdu: {enabled: true}
  rr: {enabled: true, mount_euler_deg: [0.0, 0.0, 0.0], errors: {preset: r446_sec9_2_3}}
  cmc:
    enabled: true
    programs: [cmc_monitor, cmc_backup_targeting]
    bus: {require_cdu: true, publish_effectors: true, publish_rr_cmd: true}
    # What the CMC knows at injection (the ground's load): its own state and the LEM's injection.
    load: {from_scenario: true}
    rendezvous: {arithmetic: flight, mark_interval_s: 60.0, first_mark_s: 60.0}
    backup_targeting: {t1_s: 780.0, lead_s: 500.0, arithmetic: flight}
voice_pad: {read_s: 30.0}
