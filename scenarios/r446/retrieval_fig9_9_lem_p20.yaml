# R-446 9.3.2 Fig. 9.9 with the LEM's own P20 midcourse corrections (issue 16 item 3;
# docs/csm-computer.md, "CSM retrieval by the CSM's own aim point" and "The LEM's burns reported
# to the CMC"): retrieval_fig9_9.yaml's CSM, but the LEM injected with Fig. 7.27's errors (the
# truth of p20_case01.yaml) and flying P20's midcourse corrections (Fig. 7.27's criteria, 10 mr
# pointing error) to the final one at 25 nm, then failing before its terminal phase (no terminal
# phase in its P20); its LGC reports each correction to the CMC (uplink_send.burn_reports), and the
# CMC's monitoring takes them (monitor.take_maneuvers) so that its LEM estimate, from which its aim
# point search starts at B, holds the corrected trajectory. R-446's "normal LEM controlled launch
# and midcourse corrections, with failure of the LEM system prior to the terminal rendezvous phase".
name: r446_retrieval_fig9_9_lem_p20
description: "R-446 9.3.2 Fig. 9.9 with the LEM's own P20 midcourse corrections (Fig. 7.27 errors) reported to the CMC over the data link; then the CMC's aim point D, Delta V1 at C, midcourse logic, two SPS terminal thrust periods"
seed: 1
duration_s: 9800.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: state
    staged: true
    state:
      r_mci_m: [-1187012.310770, -1294460.147631, -66666.131975]
      v_mci_mps: [1251.131768, -1158.506136, -58.395659]
    attitude: {q_body_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
    rcs: {thrust_misalignment_mr: 10.0}   # Fig. 7.27's thrust-pointing error
  csm:
    enabled: true
    initial: state
    state:
      r_mci_m: [-1057743.830650, -1566004.740198, 0.0]
      v_mci_mps: [1334.929483, -901.666124, 0.0]
    attitude: {q_body_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
    # Representative lunar-orbit CSM (public figures, not R-446): 26,000 lb dry, 10,000 lb of SPS
    # propellant; SPS 20,500 lbf, Isp 314 s; Fig. 6.17's 0.5 fps cutoff impulse sigma.
    mass: {dry_lb: 26000.0, sps_propellant_lb: 10000.0}
lem:
  imu: {enabled: true, preset: perfect, initial_q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
  cdu: {enabled: true}
  rr: {enabled: true, errors: {preset: r446_fig7_27}}
  lgc:
    enabled: true
    programs: [servicer, p20, uplink_send]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: true, publish_rr_cmd: true, uplink_tx: true}
    # Each correction's sensed Delta-V and mid time to the CMC (81 characters at one a frame).
    uplink_send:
      char_interval_cs: 1
      burn_reports: {enabled: true, poll_s: 1.0}
    load:
      from_scenario: false
      lem_initial: orbit
      lem: {r_mci_m: [-1187219.239973, -1293480.038290, -67448.258880], v_mci_mps: [1251.684043, -1156.223008, -60.291018], epoch_s: 0.0}
      csm: {r_mci_m: [-1057743.830650, -1566004.740198, 0.0], v_mci_mps: [1334.929483, -901.666124, 0.0], epoch_s: 0.0}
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
          r_ref0_mci_m: [-1187219.239973, -1293480.038290, -67448.258880]
          v_ref0_mci_mps: [1251.684043, -1156.223008, -60.291018]
          t_arrival_s: 2539.582570
          aim_point: csm_ephemeris
        rcs_jets: 4369   # 0x1111: jets 0, 4, 8, 12, the four +X thrusters (sim/truth/rcs.hpp)
        accel_guess_fps2: 1.2  # 4 x 100 lbf on the 10,500 lb ascent stage
csm:
  imu: {enabled: true, preset: perfect, initial_q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
  cdu: {enabled: true}
  rr: {enabled: true, mount_euler_deg: [0.0, 0.0, 0.0], errors: {preset: r446_sec9_2_3}}
  cmc:
    enabled: true
    programs: [servicer, cmc_monitor, uplink, cmc_retrieval]
    bus: {require_cdu: true, require_imu: true, publish_effectors: true, publish_rr_cmd: true, uplink: true}
    # The LGC's burn reports taken into the monitoring's LEM estimate.
    monitor: {take_maneuvers: true}
    servicer: {vehicle: csm, start_s: 0.0}
    # What the CMC knows at injection: its own state and the LEM's nominal injection state.
    load:
      from_scenario: false
      lem: {r_mci_m: [-1187219.239973, -1293480.038290, -67448.258880], v_mci_mps: [1251.684043, -1156.223008, -60.291018], epoch_s: 0.0}
      csm: {r_mci_m: [-1057743.830650, -1566004.740198, 0.0], v_mci_mps: [1334.929483, -901.666124, 0.0], epoch_s: 0.0}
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
        t_ignition_s: 2840.0   # C = B + 5 min (B: the nominal pass at 2539.5 s)
        lead_s: 300.0          # the search from B (9.3.2: "During this five minute interval")
        orient_lead_s: 60.0
        mirror_family: true
        # The walk's Point 1 is timed from the target's angular rate at t1 (8.2: the CSM's, on its
        # near-circular orbit). Here the target is the LEM near the apolune of its ascent ellipse
        # (e 0.044), 7 % below its mean rate: from 340 deg the first trial carries the LEM past a
        # whole revolution and the walk ends at once (no acceptable trial). 320 deg is clear of it;
        # the minimum found is the same from any start in 310..330 (lgc-calc abortaim on the
        # two-body states at C).
        search: {dv_limit_fps: 455.0, perilune_min_ft: 27950.0, phi_start_deg: 320.0, phi_stop_deg: 185.0}
        arithmetic: flight
