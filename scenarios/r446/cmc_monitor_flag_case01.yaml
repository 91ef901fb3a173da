# The disagreement flag (R-446 7.7; issue 16 item 3, docs/csm-computer.md): the monitoring of
# scenarios/r446/cmc_monitor_case01.yaml (Fig. 7.30 case 1's standard ascent, both computers
# navigating the LEM) with the two solutions compared over the data link: the LGC sends its LEM
# state and its sigma to the CMC every 20 s (lem_report); the CMC compares it with its own estimate
# after each of its marks, on its words, against 3 RSS sigmas of the two filters, and sends its flag
# back every 20 s (monitor_flag): MONFLAG on both downlinks. A deliberately wrong LGC state:
# --set lem.lgc.state_fault.at_s=900 --set 'lem.lgc.state_fault.dr_m=[10000,0,0]'
# (tests/tools/test_cmc_monitor.cpp).
name: r446_cmc_monitor_flag_case01
description: "The two computers compare their LEM solutions over the data link (R-446 7.7): the LGC reports its state every 20 s, the CMC judges it at each mark and sends its flag back (Fig. 7.30 case 1, no corrections)"
seed: 1
duration_s: 2100.0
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
lem:
  imu: {enabled: true, preset: perfect, initial_q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
  cdu: {enabled: true}
  rr: {enabled: true, errors: {preset: r446_fig7_27}}
  lgc:
    enabled: true
    programs: [servicer, p20, uplink, uplink_send]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: true, publish_rr_cmd: true, uplink: true, uplink_tx: true}
    # The LGC's report (its LEM state RLEM, VLEM at TLEM and P20's SIGPOS) every 20 s, 129
    # characters at one a frame; the monitoring's test sets state_fault (docs/csm-computer.md).
    uplink_send:
      char_interval_cs: 1
      loads: [{at_s: 30.0, load: lem_report, repeat_s: 20.0}]
    load:
      from_scenario: false
      lem_initial: orbit
      lem: {r_mci_m: [-1187219.239973, -1293480.038290, -67448.258880], v_mci_mps: [1251.684043, -1156.223008, -60.291018], epoch_s: 0.0}
      csm: {r_mci_m: [-1057743.830650, -1566004.740198, 0.0], v_mci_mps: [1334.929483, -901.666124, 0.0], epoch_s: 0.0}
      q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]
    rendezvous: {arithmetic: flight, mark_interval_s: 60.0, first_mark_s: 60.0}
csm:
  # The CSM's IMU and CDUs (its gimbal angles) and its RR tracking the LEM's transponder with the
  # accuracies of R-446 9.2.3 (preset r446_sec9_2_3), mounted as the LM's (nav base = body, the
  # zero-angle boresight along body +Z: the CMC points +Z at the LEM as P20 points the LM's).
  imu: {enabled: true, preset: perfect, initial_q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
  cdu: {enabled: true}
  rr: {enabled: true, mount_euler_deg: [0.0, 0.0, 0.0], errors: {preset: r446_sec9_2_3}}
  cmc:
    enabled: true
    programs: [cmc_monitor, uplink, uplink_send]
    bus: {require_cdu: true, publish_effectors: true, publish_rr_cmd: true, uplink: true, uplink_tx: true}
    # The comparison at each mark with the LGC's last report (3 RSS sigmas); the flag back every
    # 20 s (63 characters).
    monitor: {compare: true, flag_k_sigma: 3.0}
    uplink_send:
      char_interval_cs: 1
      loads: [{at_s: 65.0, load: monitor_flag, repeat_s: 20.0}]
    # What the CMC knows at injection: its own state (exact: the CSM's orbit is its own) and the
    # LEM's nominal injection state, the one the LGC is loaded with; the same (E_LEM)_0.
    load:
      from_scenario: false
      lem: {r_mci_m: [-1187219.239973, -1293480.038290, -67448.258880], v_mci_mps: [1251.684043, -1156.223008, -60.291018], epoch_s: 0.0}
      csm: {r_mci_m: [-1057743.830650, -1566004.740198, 0.0], v_mci_mps: [1334.929483, -901.666124, 0.0], epoch_s: 0.0}
      q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]
    rendezvous: {arithmetic: flight, mark_interval_s: 60.0, first_mark_s: 60.0}
