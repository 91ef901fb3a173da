# CSM retrieval of the LEM after an abort on the Hohmann descent (R-446 Vol. II 9.3.3.1, Fig. 9.11:
# "limit condition for direct retrieval orbit"; issue 16 item 6; docs/csm-computer.md, "CSM
# retrieval by the CSM's own aim point (9.3.2, Fig. 9.9)", Fig. 9.11's part). The second flight of
# the same capability as retrieval_fig9_9.yaml (cmc_retrieval with retrieval.aim_point).
#
# R-446: "Figure 9.11 illustrates the sector or time interval after LEM injection on a Hohmann
# descent at Point A where a direct retrieval orbit could be accomplished within the SPS 455 fps
# Delta V capability ... Point B' of this figure indicates the position of the CSM at the limiting
# case. The LEM phasing at this point is 5.6 degrees ahead of the CSM at Point B. This limiting
# case occurs 600 seconds before the LEM arrives at the perilune or ignition point of the descent
# orbit. The limiting retrieval trajectory of Fig. 9.11 would be determined by the aim point
# program of Sections 5.4 and 8.2."
#
# What is flown here:
# - The LEM: injected at A (t = 0) on the bench's Hohmann descent (landing_hohmann.yaml's: the
#   80 nm x 50,000 ft transfer, its perilune at the powered descent's TIG), the state at A by the
#   test-independent two-body back-propagation of that TIG state (tools: /tmp python, recorded
#   here): apolune at (-1889760, 0, 0) m. Its propulsion failed after the injection (R-446 9.3.3.1:
#   "LEM aborts prior to the powered landing maneuver"): it makes no maneuver and carries no
#   computer here.
# - The CSM: on its 80 nm circular orbit, phased so that the LEM is 5.6 deg ahead at B' (R-446's
#   figure; 0.68 nm from the LEM at A: the descent injection made beside the CSM). The bench's
#   landing_hohmann phasing puts the LEM 7.5 deg ahead at B', not R-446's 5.6; R-446's is used.
# - The CSM's computer: tracks the LEM from A (cmc_monitor, R-446 9.2.3's RR accuracies, the LEM's
#   nominal injection state loaded); at B' (600 s before the LEM's perilune, 2892.7 s after A;
#   R-446: "over a 2886 second interval after LEM descent injection") it burns the Delta V1 of the
#   8.2 search made lead_s before on its LEM estimate (both of Fig. 5.7's families: the two walks
#   are ~225 trials on the CMC's cycles, so lead 400 s), then the midcourse logic (none under
#   10 fps) and the Fig. 9.8 terminal phase on the SPS.
#
# R-446's figures: initial CSM maneuver 106.5 fps; the trajectory covered 280 deg with a perilune
# of 10.7 nm and an apolune of 81.5 nm; terminal rendezvous at C requiring 346 fps; the total "very
# close to the 455 fps limit". tests/acceptance/test_csm_retrieval_fig9_11.cpp compares them.
name: r446_retrieval_fig9_11
description: "R-446 9.3.3.1 Fig. 9.11: the limiting direct retrieval after a Hohmann descent abort: the CMC's own aim point (8.2, roles swapped) at B', Delta V1 on the SPS, midcourse logic, two SPS terminal thrust periods"
seed: 1
duration_s: 9000.0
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
      r_mci_m: [-1889759.579620, 1260.489180, 0.000000]
      v_mci_mps: [-1.074495, -1610.911968, 0.000000]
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
      csm: {r_mci_m: [-1889759.579620, 1260.489180, 0.000000], v_mci_mps: [-1.074495, -1610.911968, 0.000000], epoch_s: 0.0}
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
      aim_point:
        enabled: true
        t_ignition_s: 2892.7   # B': 600 s before the LEM's perilune (3492.7 s)
        lead_s: 400.0          # both walks (~225 trials) with the monitoring's marks and SERVICER
        orient_lead_s: 60.0
        mirror_family: true
        # The LEM here is 600 s before its perilune, faster than its mean rate: the walk's Point 1
        # from its rate at t1 is clear of a revolution from the abort's 340 deg.
        search: {dv_limit_fps: 455.0, perilune_min_ft: 27950.0, phi_start_deg: 340.0, phi_stop_deg: 185.0}
        arithmetic: flight
