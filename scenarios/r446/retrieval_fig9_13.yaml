# CSM retrieval of the LEM in a low-altitude parking orbit, 2 deg out of the CSM's plane (R-446
# Vol. II 9.3.3.3, Figs. 9.13-9.15; issue 16; docs/csm-computer.md, "Fig. 9.13: the LEM in a low
# parking orbit"). The third flight of the CSM's own aim point (cmc_retrieval with
# retrieval.aim_point, as retrieval_fig9_9.yaml and retrieval_fig9_11.yaml).
#
# R-446: "Figure 9.13 illustrates an example of a CSM retrieval of the LEM in a low altitude
# parking orbit of perilune altitude (h_p) 3.4 nm and apolune altitude (h_a) 15.2 nm. It was
# assumed that this LEM parking orbit was inclined 2 degrees to the CSM orbital plane ... the CSM
# was 8.5 degrees ahead of the LEM and 109 degrees from the intersection or node of the two
# orbital planes. A retrieval trajectory was initiated at Point 1 of Fig. 9.13, with a velocity
# correction of 121 fps. It was assumed that the orbital and injection velocity uncertainties in
# this example were 10 fps. Two CSM midcourse corrections were required ... The uncorrected point
# of closest approach for this trajectory was 7.7 nm ... The final terminal rendezvous maneuver
# ... involved two thrust periods (#4 and #5 of the overall retrieval operation) ... The overall
# retrieval Delta V requirement was 434 fps ... the CSM retrieval orbit of Fig. 9.13 does not
# intersect the LEM orbit at its node with the original CSM orbit, but 13 degrees beyond this
# point. The perilune altitude of this retrieval orbit is very low (3400 feet) ... the CSM
# achieved the terminal rendezvous at Points 4 and 5 of Fig. 9.13 at an altitude of 15.1 nm".
#
# The initial states: a two-body calculation, tools/proto/fig9_13_parking_retrieval.py (numpy,
# a universal-variable Kepler and Lambert of its own; run it to get these digits):
# - the CSM on its 80 nm circular orbit in the MCI x-y plane (+z normal); the LEM on the 15.2 x
#   3.4 nm orbit inclined 2 deg to it about the x axis, its ascending node on +x;
# - at Point 1 (t1 = 600 s) the CSM 109 deg before the node, the LEM 8.5 deg behind the CSM
#   (its position's angle in the CSM's plane), 165.9 nm apart;
# - the LEM's argument of perilune (R-446 gives none; -181.4 deg from the node): chosen so that
#   the minimum-Delta V_T two-impulse transfer from Point 1 to the LEM (8.2's criterion on the
#   true conics) has R-446's perilune, 3400 ft (3449 ft). Everything else R-446 gives is an output:
#   that minimum lies 12.90 deg beyond the node (R-446: 13) with the LEM at 15.01 nm (R-446:
#   15.1), Delta V1 120.2 fps (R-446: 121), Delta V2 282.3 fps, t_A 2412 s. Over the LEM's
#   orientations (true anomaly 160 .. 210 deg at 13 deg beyond the node) the intercept stays
#   12.3 .. 13.2 deg beyond the node and Delta V1 119.5 .. 122.5 fps; only the perilune moves
#   (25,700 ft to below the surface);
# - the states at t = 0, 600 s before Point 1 (so that the CMC has marked before its search), by
#   Kepler backwards from t1.
#
# The 10 fps uncertainties (our reading): both are of the LEM's state as the CMC knows it at the
# start of the retrieval. The LEM was "injected into orbit due to emergency launch conditions"
# (9.3.3.3) with "guidance uncertainties", and the CSM was not tracking then: its LEM state comes
# from MSFN, uncertain by the orbit's and the injection's 10 fps. So (E_LEM)_0 carries 10 fps
# (100 fps^2) a local axis, 1000 ft of position (ours: an MSFN-tracked orbit), no cross terms,
# and the CMC's LEM load is the truth with one 10 fps error: radial, towards the Moon. The
# direction is ours (R-446 gives none): it is the one the CMC's marks at 60 and 120 s (before the
# search) do not see, the range rate being along the in-track line of sight. Flown with the same
# 10 fps along the other directions, the uncorrected miss is 1.3 nm (in-track), 3.1 (out of
# plane), 3.5 (radial up), 1.4 (up and out of plane), and 2.3-2.4 nm with 10 fps on each axis,
# against 6.2 nm here and R-446's 7.7 (docs/csm-computer.md). The CSM's RR is R-446 9.2.3's (r446_sec9_2_3). The CSM's own state and
# its SPS burns are as in Figs. 9.9 and 9.11 (a perfect IMU; the SPS's 0.5 fps cutoff sigma).
#
# The search's perilune floor: 1000 ft. Fig. 9.12's 4.6 nm ("the minimum perilune altitude
# allowed by the aim point determination program") would refuse R-446's own 3400 ft retrieval
# orbit; R-446 flew this case with a lower one and notes the perilune "would never be reached"
# because the rendezvous is made first, at 15.1 nm. 1000 ft is ours (below 3400 ft with margin
# for the CMC's estimate; above the datum).
#
# tests/acceptance/test_csm_retrieval_fig9_13.cpp compares R-446's figures.
name: r446_retrieval_fig9_13
description: "R-446 9.3.3.3 Figs. 9.13-9.15: the CSM retrieves the LEM from a 15.2 x 3.4 nm parking orbit 2 deg out of plane: the CMC's aim point at Point 1 (121 fps), midcourse corrections, two SPS terminal thrust periods"
seed: 1
duration_s: 3800.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: state
    staged: true
    state:
      r_mci_m: [-1521068.107534, -863702.716326, -30161.163466]
      v_mci_mps: [824.648525, -1461.331196, -51.030810]
    attitude: {q_body_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]}
  csm:
    enabled: true
    initial: state
    state:
      r_mci_m: [-1411072.836118, -1257006.884933, 0.000000]
      v_mci_mps: [1071.526482, -1202.858895, 0.000000]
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
    # What the CMC knows at t = 0: its own state, and the LEM's with the 10 fps error (above: the
    # truth less 10 fps along its radius, the proto's "the CMC's LEM load").
    load:
      from_scenario: false
      lem: {r_mci_m: [-1521068.107534, -863702.716326, -30161.163466], v_mci_mps: [827.298639, -1459.826391, -50.978261], epoch_s: 0.0}
      csm: {r_mci_m: [-1411072.836118, -1257006.884933, 0.000000], v_mci_mps: [1071.526482, -1202.858895, 0.000000], epoch_s: 0.0}
      q_sm_to_mci: [0.688449688774, 0.725284100217, 0.0, 0.0]
    rendezvous:
      arithmetic: flight
      mark_interval_s: 60.0
      first_mark_s: 60.0
      e_lem0_position_ft2: [1.0e6, 1.0e6, 1.0e6]
      e_lem0_cross_ft_fps: [0.0, 0.0, 0.0]
      e_lem0_velocity_fps2: [100.0, 100.0, 100.0]
      midcourse:
        enabled: true
        # Fig. 7.27's statistical criteria, as in Figs. 9.9 and 9.11 (the target is the search's).
        logic: {schedule: svc, ratio: 0.3, band_deg: 20.0, band_policy: default, final_range_nm: 25.0}
      terminal:
        enabled: true
        mass_lb: 36000.0
        program:
          # Fig. 9.8 (9.3.3.3: "two thrust periods ... as described in Section 7.2"): 5 nm to
          # -80 fps and 0.25 nm to -5 fps, all on the SPS.
          criteria: {kind: fixed_schedule, schedule_range_nm: [5.0, 0.25], schedule_rdot_fps: [-80.0, -5.0]}
          engines: {rcs_capability_fps: 0.0, ascent_thrust_lbf: 20500.0, ascent_isp_s: 314.0}
          burn: {steering: delta_v, countdown_from_sensed: true}
          nav: {start_range_nm: 5.0, inflate_range_nm: 5.0}
    retrieval:
      min_correction_fps: 10.0
      terminal_lead_s: 30.0
      aim_point:
        enabled: true
        t_ignition_s: 600.0    # Point 1
        lead_s: 450.0          # both walks (~225 trials) from the estimate after the marks at 60 and 120 s
        orient_lead_s: 60.0
        mirror_family: true
        # The minimum is in Fig. 5.7's 10 -> 175 deg family (122 deg); the configured walk is the
        # above-180 deg family of Figs. 9.9/9.11.
        search: {dv_limit_fps: 455.0, perilune_min_ft: 1000.0, phi_start_deg: 340.0, phi_stop_deg: 185.0}
        arithmetic: flight
