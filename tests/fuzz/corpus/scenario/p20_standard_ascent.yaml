# P20 rendezvous navigation flown by the emulated LGC after R-446 Vol. II's standard ascent
# (Figs. 7.26-7.29, Fig. 7.30 case 1), without midcourse corrections.
#
# Geometry (Fig. 7.26, rebuilt as tests/acceptance/test_rndz_mid_support.hpp make_geometry does,
# r446 Moon 1741.6 km, mu 4.904e12): injection at 50,600 ft, 5594 fps, +0.26 deg, 2.2 deg from the
# CSM plane (wedge 2.985 deg); free fall of 132.51 deg to the CSM's 80 nm circular orbit (MCI x-y
# plane, aim point on +x at T_A = 2539.6 s). Range at injection 166.9 nm.
# Truth LEM = nominal + Fig. 7.27's injection errors on its local axes at injection (X downrange,
# Y up, Z along the angular momentum): 2580, 1810, 2730 ft; 3.5, 6.5, 6.6 fps (4170 ft, 10.0 fps).
# The LGC's load is the nominal state (lem.lgc.load below). The test checks these numbers against
# make_geometry (tests/acceptance/test_lgc_rendezvous.cpp).
# REFSMMAT: SM y along the nominal LEM orbit normal (a rotation of 92.985 deg about MCI x), so the
# pointing attitude (body Y along minus the normal) keeps the middle gimbal near 0. The body
# starts aligned with the SM; P20 slews it (body +Z toward the CSM, +X up) at its first cycle.
# RR: Fig. 7.27's errors (1 mr random, 5 mr fixed bias, 0.33% RSS 1 fps range rate).
# The run ends at 2100 s, near the nominal 25 nm point (2065 s).
name: r446_p20_standard_ascent
description: "P20 in the LGC: RR rendezvous navigation after R-446's standard ascent (Figs. 7.26/7.27), no midcourse corrections"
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
