# R-446 Vol. II Fig. 7.30 case 1 flown by the emulated LGC: P20 rendezvous navigation with the
# midcourse corrections (R-446 7.2.4.1, 7.4.2, Figs. 7.12, 7.13, 7.27-7.30).
#
# The flight of scenarios/r446/p20_standard_ascent.yaml (its header has the geometry: the
# standard ascent injection of Fig. 7.26 with Fig. 7.27's injection errors in the truth, the
# nominal state in the LGC; RR with Fig. 7.27's errors, the actual angle bias 5 mr, the filter's
# prior 10 mr), plus the midcourse target and corrections:
#  - target: T_A = 2539.5826 s (the free-fall time of the Fig. 7.26 reference ascent,
#    tests/acceptance/test_rndz_mid_support.hpp make_geometry), the aim point R_CM(T_A) from the
#    LGC's CSM ephemeris (it lands on +x at 80 nm), the original reference trajectory for C* the
#    nominal injection state at t = 0 (= the LGC's load);
#  - the SVC decision after every mark cycle (ratio 0.3), the 180 +/- 20 deg band, the final
#    correction when the estimated range reaches 25 nm;
#  - each correction flown with the four +X RCS jets after the attitude settles, cut off by a
#    Waitlist task timed from the PIPA-measured acceleration; Fig. 7.27's 10 mr pointing error
#    as the truth's RCS thrust misalignment (sim.lem.rcs.thrust_misalignment_mr: two seeded
#    normal angles per firing), since the bench's attitude path alone points to well under 1 mr.
# The run ends at 2200 s, after the final (25 nm, ~2060 s) correction; the test flies both truth
# states on from there to the closest approach (tests/acceptance/test_lgc_rendezvous_midcourse.cpp).
name: r446_p20_case01
description: "P20 in the LGC with midcourse corrections: R-446 Fig. 7.30 case 1 (standard ascent, Fig. 7.27 errors)"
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
