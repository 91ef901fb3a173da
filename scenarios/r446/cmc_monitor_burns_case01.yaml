# The LEM's burns reported to the CMC (R-446 7.7; issue 16 item 3; docs/csm-computer.md, "The
# LEM's burns reported to the CMC"): scenarios/r446/p20_case01.yaml's flight (Fig. 7.30 case 1's
# standard ascent, Fig. 7.27's injection errors in the truth, the nominal state in both computers;
# the LGC's P20 flies its midcourse corrections with Fig. 7.27's 10 mr pointing error) monitored by
# the CMC as in cmc_monitor_flag_case01.yaml (the LGC's lem_report every 20 s, the CMC's flag back
# every 20 s). New: after each correction the LGC sends its PIPA-sensed Delta-V and the burn's mid
# time as a maneuver load (uplink_send.burn_reports), and the CMC takes it into its LEM estimate
# (monitor.take_maneuvers, the flown CMC's P76). Without them:
#   --set lem.lgc.uplink_send.burn_reports.enabled=false
# (tests/tools/test_cmc_monitor_burns.cpp).
name: r446_cmc_monitor_burns_case01
description: "The LGC's P20 midcourse corrections reported to the CMC over the data link and taken into its LEM estimate (R-446 7.7, Fig. 7.30 case 1 with corrections)"
seed: 1
duration_s: 2200.0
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
lem:
  imu: {enabled: true, preset: perfect, initial_q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
  cdu: {enabled: true}
  rr: {enabled: true, errors: {preset: r446_fig7_27}}
  lgc:
    enabled: true
    programs: [servicer, p20, uplink, uplink_send]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: true, publish_rr_cmd: true, uplink: true, uplink_tx: true}
    # The LGC's report every 20 s (129 characters at one a frame) and, after each correction, its
    # maneuver load (81 characters).
    uplink_send:
      char_interval_cs: 1
      loads: [{at_s: 30.0, load: lem_report, repeat_s: 20.0}]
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
    programs: [cmc_monitor, uplink, uplink_send]
    bus: {require_cdu: true, publish_effectors: true, publish_rr_cmd: true, uplink: true, uplink_tx: true}
    # The comparison at each mark (3 RSS sigmas), the flag back every 20 s, and the LGC's burn
    # reports taken into the LEM estimate.
    monitor: {compare: true, flag_k_sigma: 3.0, take_maneuvers: true}
    uplink_send:
      char_interval_cs: 1
      loads: [{at_s: 65.0, load: monitor_flag, repeat_s: 20.0}]
    load:
      from_scenario: false
      lem: {r_mci_m: [-1187219.239973, -1293480.038290, -67448.258880], v_mci_mps: [1251.684043, -1156.223008, -60.291018], epoch_s: 0.0}
      csm: {r_mci_m: [-1057743.830650, -1566004.740198, 0.0], v_mci_mps: [1334.929483, -901.666124, 0.0], epoch_s: 0.0}
      q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]
    rendezvous: {arithmetic: flight, mark_interval_s: 60.0, first_mark_s: 60.0}
