# CSM retrieval by the CSM's own aim point after an aborted terminal rendezvous (R-446 Vol. II
# 9.3.2, second case, Fig. 9.9 and Fig. 9.10; issue 16 item 6; docs/csm-computer.md, "CSM retrieval
# by the CSM's own aim point (9.3.2, Fig. 9.9)").
#
# R-446: "normal LEM controlled launch and midcourse corrections, with failure of the LEM system
# prior to the terminal rendezvous phase ... The LEM was injected on the 132.5 degree ascent
# trajectory (Fig. 7.28) at Point A, with the initial aim point at Point B. The terminal rendezvous
# was not initiated at 5 nm before B, and the two vehicles were allowed to pass each other and
# separate to a range of 24 nm during an additional five minutes, as shown by Point C. During this
# five minute interval, the CSM primary G&N system determined a new aim point (D) by the technique
# described in Sections 5.4 and 8.2."
#
# What is flown here:
# - The LEM: on the Fig. 7.28 standard ascent's *nominal* injection state (the truth below is the
#   reference trajectory itself, the CMC's load.lem). This is our stand-in for "the LEM made its
#   midcourse corrections": P20's corrections put the LEM back on an intercept of B, which the
#   nominal trajectory is without them (what a corrected LEM misses by is not modelled here), and
#   the LEM then makes no maneuver (its system failed before the terminal phase). It carries no computer here. The nominal trajectory passes 8 m from the CSM at
#   B (2539.5 s, the test's own two-body integration): the truth has no collision; the CSM's RR
#   and the CMC's marks see the pass as any other. The LEM's orbit is inclined 2.98 deg to the
#   CSM's (the Fig. 7.28 injection state's; R-446: "a non-coplanar problem since the initial LEM
#   ascent trajectory was launched with an out-of-plane condition of 2.2 deg"). Flying the LEM's own P20 midcourse with
#   Fig. 7.27's injection errors instead needs the CMC's monitoring to follow the LEM's burns
#   (cmc_monitor takes only the back-up pad's Delta V1, not P20's corrections) - docs/csm-computer.md,
#   what is left.
# - The CSM's computer: tracks the LEM with the CSM's RR from injection (cmc_monitor, R-446
#   9.2.3's accuracies, from the same nominal state and (E_LEM)_0: R-446's "prolonged tracking over
#   A to C"), and makes no maneuver until the aim point. At t_ignition_s - lead_s (B) it starts the
#   8.2 aim-point search with the roles swapped (cmc_retrieval with retrieval.aim_point): the CSM
#   the maneuvering vehicle at t_ignition_s (point C), the LEM's estimated orbit the target; one
#   walk of Fig. 5.7's above-180 deg family (R-446's 297 deg) and its mirror below 180 deg, the
#   lower Delta V_T kept (as cmc_backup_targeting), Delta V_T limit the 455 fps retrieval
#   budget, perilune limit 4.6 nm (Fig. 9.12's "minimum perilune altitude allowed by the aim point
#   determination program"). It burns the resulting Delta V1 on the SPS at C (Lambert to D solved
#   again at ignition), then runs the midcourse logic of 9.3.2 (the LEM's correction to intercept
#   the CSM at the new T_A by P20's statistical test, reversed, none under 10 fps; the final one on
#   the approach through 25 nm), then the Fig. 9.8 terminal phase on the SPS to 500 ft.
# - Point C: R-446's two figures disagree on our trajectory. Its LEM passes the CSM at the
#   standard ascent's 319 fps closing speed (9.3.2, "as before"), so 24 nm is reached 460 s after
#   B, not five minutes (B + 300 s is 15.3 nm). The five minutes is the one R-446 ties to the aim
#   point's computation; C here is B + 300 s (t_ignition_s 2840), and the test flies the 24 nm
#   reading (3000 s) as well (tests/acceptance/disagreements.yaml sec9_3_2_fig9_9.*).
#
# R-446's figures for this case: CSM trajectory 297 deg, apolune 81.4 nm, perilune 17.25 nm;
# initial correction 220 fps; terminal closing velocity 130 fps at D on the LEM's ascent trajectory
# at 53.9 nm altitude; never separated over 38 nm; no midcourse correction (10 fps SPS minimum);
# total Delta V 350 fps; the retrieval budget 455 fps. tests/acceptance/test_csm_retrieval_fig9_9.cpp
# compares them; summary.json csm_retrieval.aim_point.
name: r446_retrieval_fig9_9
description: "R-446 9.3.2 Fig. 9.9: after the LEM passes B with no terminal phase, the CMC computes its own aim point D (8.2, roles swapped), burns Delta V1 on the SPS at C, midcourse logic, two SPS terminal thrust periods to 500 ft"
seed: 1
duration_s: 9800.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: state
    staged: true
    state:
      r_mci_m: [-1187219.239973, -1293480.038290, -67448.258880]
      v_mci_mps: [1251.684043, -1156.223008, -60.291018]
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
