# The CSM monitoring the LEM (R-446 7.7, 9.2; issue 16 item 2, docs/csm-computer.md): the flight
# of scenarios/r446/p20_standard_ascent.yaml (R-446 Fig. 7.30 case 1's standard ascent injection
# with Fig. 7.27's injection errors in the truth and the nominal state in the LGC, no midcourse
# corrections) with the CSM's computer running the same rendezvous navigation with the roles
# swapped: the CSM's RR tracks the LEM, the CMC's navigator estimates the LEM's state from the same
# nominal injection state and (E_LEM)_0. summary.json csm_cmc: the CMC's estimate against the
# truth; tests/tools/test_cmc_monitor.cpp compares the two computers' estimates.
name: r446_cmc_monitor_case01
description: "The CMC monitors the LGC: both computers navigate the LEM with the same 7.2 navigation after R-446's standard ascent (Fig. 7.30 case 1, no corrections), the CSM's RR with 9.2.3's accuracies"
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
    programs: [servicer, p20]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: true, publish_rr_cmd: true}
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
    programs: [cmc_monitor]
    bus: {require_cdu: true, publish_effectors: true, publish_rr_cmd: true}
    # What the CMC knows at injection: its own state (exact: the CSM's orbit is its own) and the
    # LEM's nominal injection state, the one the LGC is loaded with; the same (E_LEM)_0.
    load:
      from_scenario: false
      lem: {r_mci_m: [-1187219.239973, -1293480.038290, -67448.258880], v_mci_mps: [1251.684043, -1156.223008, -60.291018], epoch_s: 0.0}
      csm: {r_mci_m: [-1057743.830650, -1566004.740198, 0.0], v_mci_mps: [1334.929483, -901.666124, 0.0], epoch_s: 0.0}
      q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]
    rendezvous: {arithmetic: flight, mark_interval_s: 60.0, first_mark_s: 60.0}
