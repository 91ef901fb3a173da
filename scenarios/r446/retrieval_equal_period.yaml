# CSM retrieval after a LEM abort on the equal-period descent orbit (R-446 Vol. II 9.3.3.1, Fig.
# 9.6 retrieval case 1a; issue 16; docs/csm-computer.md, "Fig. 9.6 case 1a: the equal-period
# descent abort").
#
# R-446 9.3.3.1: "In the case of equiperiod descent orbits, the CSM merely waits one period, and
# then performs a terminal rendezvous maneuver." (8.2 for the LEM's own: "If an abort condition
# arose between injection and perilune of such a trajectory, the powered landing maneuver would not
# be initiated and the LEM would be allowed to free fall to the initial injection point where a
# terminal rendezvous maneuver would be performed.")
#
# What is flown here:
# - The LEM: on the bench's equal-period descent orbit (descent_case's kind equal_period,
#   docs/descent-guidance.md and docs/lgc-abort.md "The equal-period natural abort"): injected at
#   r = a on the CSM's 80 nm orbit, the velocity turned down at constant speed so that its
#   perilune is 50,000 ft: flight path angle -asin(1 - r_p / a) = -4.0333 deg, 371.97 fps. Here
#   the DOI is impulsive at t = 0 (the bench's is a 31 s burn): LEM velocity = the CSM's circular
#   1610.912 m/s turned 4.0333 deg towards the Moon (two-body, numbers below). The abort is at
#   t = 0: its propulsion failed at the DOI's cutoff, before the landing maneuver, so it makes no
#   burn and carries no computer; it free-falls back to the DOI point one period later (the two
#   orbits' periods are equal, 7370.8 s, because their semi-major axes are). An abort later in the
#   coast, the LEM making no burn, leaves its orbit and so the CSM's wait unchanged.
# - The CSM: on its 80 nm circular orbit, beside the LEM at the DOI point.
# - The CSM's computer: tracks the LEM from t = 0 (cmc_monitor, R-446 9.2.3's RR accuracies, the
#   LEM's nominal post-DOI state loaded), then cmc_retrieval: the midcourse logic of 9.3.2 with the
#   equal-period orbit as the reference (C*'s) and the arrival one period after the DOI at the
#   CSM's own position (the DOI point), corrections under the SPS's 10 fps held (R-446: the CSM
#   "merely waits": the test asserts none is made); the final correction armed once the range has
#   been seen above 25 nm (the vehicles start together); then the Fig. 9.8 terminal phase on the
#   SPS: 5 nm to -80 fps, 0.25 nm to -5 fps, to 500 ft.
#
# tests/acceptance/test_csm_retrieval_equal_period.cpp checks it against its own two-body
# propagation of these states (the period, the relative speed at 5 nm).
name: r446_retrieval_equal_period
description: "R-446 9.3.3.1 Fig. 9.6 case 1a: the LEM aborts on the equal-period descent orbit (propulsion failed); the CSM waits one period and flies the Fig. 9.8 terminal phase on the SPS"
seed: 1
duration_s: 8000.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: state
    staged: true
    state:
      r_mci_m: [-1889760.000000, 0.000000, 0.000000]
      v_mci_mps: [113.306698, -1606.922561, 0.000000]
    attitude: {q_body_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
  csm:
    enabled: true
    initial: state
    state:
      r_mci_m: [-1889760.000000, 0.000000, 0.000000]
      v_mci_mps: [0.000000, -1610.912326, 0.000000]
    attitude: {q_body_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
    # Representative lunar-orbit CSM (public figures, not R-446): 26,000 lb dry, 10,000 lb of SPS
    # propellant; SPS 20,500 lbf, Isp 314 s; Fig. 6.17's 0.5 fps cutoff impulse sigma.
    mass: {dry_lb: 26000.0, sps_propellant_lb: 10000.0}
lem:
  lgc: {enabled: false}
csm:
  imu: {enabled: true, preset: perfect, initial_q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
  cdu: {enabled: true}
  rr: {enabled: true, mount_euler_deg: [0.0, 0.0, 0.0], errors: {preset: r446_sec9_2_3}}
  cmc:
    enabled: true
    programs: [servicer, cmc_monitor, cmc_retrieval]
    bus: {require_cdu: true, require_imu: true, publish_effectors: true, publish_rr_cmd: true}
    servicer: {vehicle: csm, start_s: 0.0}
    # What the CMC knows at the DOI: its own state and the LEM's nominal post-DOI state.
    load:
      from_scenario: false
      lem: {r_mci_m: [-1889760.000000, 0.000000, 0.000000], v_mci_mps: [113.306698, -1606.922561, 0.000000], epoch_s: 0.0}
      csm: {r_mci_m: [-1889760.000000, 0.000000, 0.000000], v_mci_mps: [0.000000, -1610.912326, 0.000000], epoch_s: 0.0}
      q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]
    rendezvous:
      arithmetic: flight
      mark_interval_s: 60.0
      first_mark_s: 60.0
      midcourse:
        enabled: true
        logic: {schedule: svc, ratio: 0.3, band_deg: 20.0, band_policy: default, final_range_nm: 25.0}
        target:
          t_injection_s: 0.0
          r_ref0_mci_m: [-1889760.000000, 0.000000, 0.000000]
          v_ref0_mci_mps: [113.306698, -1606.922561, 0.000000]
          t_arrival_s: 7370.799808   # one period: 2 pi sqrt(a^3 / mu), a = 1889.76 km
          aim_point: csm_ephemeris
      terminal:
        enabled: true
        mass_lb: 36000.0
        program:
          # Fig. 9.8: two thrust periods on the SPS, 5 nm to -80 fps and 0.25 nm to -5 fps.
          criteria: {kind: fixed_schedule, schedule_range_nm: [5.0, 0.25], schedule_rdot_fps: [-80.0, -5.0]}
          engines: {rcs_capability_fps: 0.0, ascent_thrust_lbf: 20500.0, ascent_isp_s: 314.0}
          burn: {steering: delta_v, countdown_from_sensed: true}
          nav: {start_range_nm: 5.0, inflate_range_nm: 5.0}
    retrieval: {min_correction_fps: 10.0, terminal_lead_s: 30.0}
