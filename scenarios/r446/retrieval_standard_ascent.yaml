# CSM retrieval after a normal LEM ascent (R-446 Vol. II 9.3.2, Fig. 9.6 retrieval case 2: "LEM
# injection --- CSM mid-course and terminal rendezvous", Figs. 9.7 and 9.8; issue 16 item 6;
# docs/csm-computer.md, "CSM retrieval after a normal ascent (9.3.2)").
#
# The LEM is injected on the Fig. 7.28 standard ascent (132.5 deg) with Fig. 7.24 / 7.27's
# injection errors (the truth below; the same injection as cmc_monitor_case01 and p20_case01:
# uncorrected, it passes the CSM at about 8.4 nm), then its RCS fails: the LEM makes no midcourse
# or terminal maneuver. It carries no computer here (its failure leaves nothing to fly). The CSM's
# computer tracks it with the CSM's RR (cmc_monitor, R-446 9.2.3's accuracies), computes the LEM's
# velocity corrections to intercept the CSM at the ascent's time of arrival T_A by P20's
# statistical logic (Fig. 7.27) and applies them reversed with the SPS, none below 10 fps
# (cmc_retrieval); then the terminal phase on the SPS in two thrust periods (Fig. 9.8): at 5 nm
# to -80 fps, at 0.25 nm (the 7.2.4 schedule's last point) to -5 fps, to 500 ft.
#
# R-446's figures for this case: two CSM midcourse corrections totalling 28 fps; terminal initial
# closing velocity 319 fps; the first thrust period to 80 fps, the second about 75 fps (at least
# 3 s of SPS) to -5 fps at 1000-1500 ft; 5-6 minutes from 5 nm to 500 ft; the retrieval budget
# 455 fps. tests/acceptance/test_csm_retrieval.cpp compares them; summary.json csm_retrieval.
name: r446_retrieval_standard_ascent
description: "R-446 9.3.2: the CSM retrieves the LEM after the standard ascent (LEM RCS failed): CMC midcourse corrections reversed, >= 10 fps, two SPS terminal thrust periods to 500 ft"
seed: 1
duration_s: 3200.0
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
        logic: {schedule: svc, ratio: 0.3, band_deg: 20.0, band_policy: default, final_range_nm: 25.0}
        target:
          t_injection_s: 0.0
          r_ref0_mci_m: [-1187219.239973, -1293480.038290, -67448.258880]
          v_ref0_mci_mps: [1251.684043, -1156.223008, -60.291018]
          t_arrival_s: 2539.582570
          aim_point: csm_ephemeris
      terminal:
        enabled: true
        mass_lb: 36000.0
        program:
          # Fig. 9.8: two thrust periods, the 7.2.4 schedule's first and last ranges; the first
          # only to -80 fps (9.3.2: "The first velocity correction reduced the closing velocity to
          # 80 fps").
          criteria: {kind: fixed_schedule, schedule_range_nm: [5.0, 0.25], schedule_rdot_fps: [-80.0, -5.0]}
          # No RCS translation (9.3.2): every thrust period on the SPS, the main engine along +X.
          engines: {rcs_capability_fps: 0.0, ascent_thrust_lbf: 20500.0, ascent_isp_s: 314.0}
          # The SPS is lit at the guidance step's completion (1.5 s after PIPTIME) when the thrust
          # point was not found ahead: the steering hold and the cutoff count from the first
          # cycle that sensed the thrust (terminal_config.hpp, countdown_from_sensed).
          burn: {steering: delta_v, countdown_from_sensed: true}
          nav: {start_range_nm: 5.0, inflate_range_nm: 5.0}
    retrieval: {min_correction_fps: 10.0, terminal_lead_s: 30.0}
