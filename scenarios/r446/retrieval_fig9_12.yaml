# CSM retrieval of the LEM aborted at the start of its landing maneuver, by a catch-up (phasing)
# orbit (R-446 Vol. II 9.3.3.1, Fig. 9.12: "CSM retrieval for LEM abort at the start of landing
# maneuver (retrieval Delta V req's. = 298 fps)"; issue 16; docs/csm-computer.md, "Fig. 9.12: the
# catch-up orbit (9.3.3.1)"). Built as retrieval_fig9_11.yaml, with cmc_retrieval's catch_up.
#
# R-446: "CSM retrievals initiated after Point B' of Fig. 9.11, but before the LEM starts the
# landing maneuver, require a CSM phasing or catch-up orbit procedure as shown in Fig. 9.12. In
# this example, the CSM retrieval operation was started when the LEM was at the descent perilune,
# Point B, and the CSM was 9.4 degrees behind at Point B'. No clear perilune direct retrieval orbit
# could be initiated under these conditions within the 455 fps limit. The procedure used in Fig.
# 9.12 was to inject the CSM on a Hohmann descent orbit at Point B'. When the CSM reaches the
# perilune of this catch-up orbit, the LEM is at the apolune of its orbit and the vehicle phasing
# has reversed from the initial conditions at Points B. At Point C, the CSM initiated its direct
# retrieval orbit (Delta V = 101 fps) that had an apolune (h_ap) of 12.3 nm, and perilune (h_per)
# of 4.6 nm which is the minimum perilune altitude allowed by the aim point determination
# program. The final rendezvous was made at Point D on the LEM orbit (altitude of 8.37 nm) for a
# total Delta V requirement of 298 fps independent of nominal midcourse corrections."
#
# What is flown here, and its derivation (two-body, profile r446: mu 4.904e12 m^3/s^2, R 1741.6 km;
# python, recorded here):
# - The LEM: injected at A (t = 0) on retrieval_fig9_11.yaml's Hohmann descent (80 nm x 50,000 ft:
#   r_a = 1889760 m, r_p = 1756840 m; v_a = sqrt(2 mu r_p / (r_a (r_a + r_p))) = 1581.2806 m/s),
#   the same state at A. Its half period pi sqrt(a^3 / mu) = 3492.70 s puts it at its perilune B
#   (+x) at t_B = 3492.70 s; its propulsion failed there ("LEM abort at the start of landing
#   maneuver"): it makes no maneuver, carries no computer, and coasts on to its apolune.
# - The CSM: on its 80 nm circular orbit (v_c = sqrt(mu / r_a) = 1610.9123 m/s, n = v_c / r_a),
#   phased to be 9.4 deg behind the LEM at t_B (R-446's B'): its angle at A is
#   -9.4 deg - n t_B = 180.0115 deg (0.20 nm from the LEM at A, ahead of it: the LEM, lower,
#   gains 9.4 deg by B).
# - The CSM's computer: tracks the LEM from A (cmc_monitor, 9.2.3's RR accuracies, the LEM's
#   nominal state loaded); at B' (t_B) burns the catch-up injection (retrieval.catch_up: the
#   Hohmann descent from its own navigated state to a 50,000 ft perilune, ~97 fps); at its perilune
#   C, a half period later (t_B + 3492.7 s = 6985.4 s), the Delta V1 of the 8.2 search made lead_s
#   before on its LEM estimate (the search's perilune limit 4.6 nm, R-446's); then the midcourse
#   logic (none under 10 fps) and the Fig. 9.8 terminal phase on the SPS.
# - The catch-up perilune, 50,000 ft (8.23 nm): the LEM's own descent perilune (R-446: "a Hohmann
#   descent orbit", the LEM's kind; "Other CSM catch-up orbits ... had perilunes at Point C higher
#   than 8.3 nm": the example's is about 8.3 nm).
#
# tests/acceptance/test_csm_retrieval_fig9_12.cpp compares R-446's figures.
name: r446_retrieval_fig9_12
description: "R-446 9.3.3.1 Fig. 9.12: the catch-up orbit retrieval after a LEM abort at its descent perilune: the CMC injects the CSM on a Hohmann descent at B', its own aim point (8.2, roles swapped, 4.6 nm perilune) at the catch-up perilune C, Delta V1 on the SPS, midcourse logic, two SPS terminal thrust periods"
seed: 1
duration_s: 12000.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: state
    staged: true
    state:
      r_mci_m: [-1889760.000000, 0.000000, 0.000000]
      v_mci_mps: [-0.000000, -1581.280605, 0.000000]
    attitude: {q_body_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
  csm:
    enabled: true
    initial: state
    state:
      r_mci_m: [-1889759.961868, -379.630979, 0.000000]
      v_mci_mps: [0.323614, -1610.912294, 0.000000]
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
    # What the CMC knows at the descent injection: its own state and the LEM's nominal state.
    load:
      from_scenario: false
      lem: {r_mci_m: [-1889760.000000, 0.000000, 0.000000], v_mci_mps: [-0.000000, -1581.280605, 0.000000], epoch_s: 0.0}
      csm: {r_mci_m: [-1889759.961868, -379.630979, 0.000000], v_mci_mps: [0.323614, -1610.912294, 0.000000], epoch_s: 0.0}
      q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]
    rendezvous:
      arithmetic: flight
      mark_interval_s: 60.0
      first_mark_s: 60.0
      midcourse:
        enabled: true
        # Fig. 7.27's statistical criteria, as 9.3.2's first case (the target is the search's).
        logic: {schedule: svc, ratio: 0.3, band_deg: 20.0, band_policy: default, final_range_nm: 25.0}
      terminal:
        enabled: true
        mass_lb: 36000.0
        program:
          # Fig. 9.8 (9.3.2: "The terminal rendezvous would be performed by the technique presented
          # in Section 7.6, with the modifications described for Fig. 9.8"): two thrust periods,
          # 5 nm to -80 fps and 0.25 nm to -5 fps, all on the SPS.
          criteria: {kind: fixed_schedule, schedule_range_nm: [5.0, 0.25], schedule_rdot_fps: [-80.0, -5.0]}
          engines: {rcs_capability_fps: 0.0, ascent_thrust_lbf: 20500.0, ascent_isp_s: 314.0}
          # The SPS is lit at the guidance step's completion (1.5 s after PIPTIME) when the thrust
          # point was not found ahead: the steering hold and the cutoff count from the first
          # cycle that sensed the thrust (terminal_config.hpp, countdown_from_sensed).
          burn: {steering: delta_v, countdown_from_sensed: true}
          nav: {start_range_nm: 5.0, inflate_range_nm: 5.0}
    retrieval:
      min_correction_fps: 10.0
      terminal_lead_s: 30.0
      # Fig. 9.12's B': the LEM at its descent perilune (t_B = 3492.7 s), the CSM 9.4 deg behind.
      catch_up: {enabled: true, t_ignition_s: 3492.7, perilune_ft: 50000.0}
      aim_point:
        enabled: true
        t_ignition_s: 6985.4   # C: the catch-up orbit's perilune, a half period after B'
        lead_s: 400.0          # both walks with the monitoring's marks and SERVICER (as Fig. 9.11)
        orient_lead_s: 60.0
        mirror_family: true
        # R-446's 4.6 nm: "the minimum perilune altitude allowed by the aim point determination
        # program" (the search's default, written out).
        search: {dv_limit_fps: 455.0, perilune_min_ft: 27950.0, phi_start_deg: 340.0, phi_stop_deg: 185.0}
        arithmetic: flight
