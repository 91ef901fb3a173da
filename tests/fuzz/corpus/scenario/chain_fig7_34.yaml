# The whole chain (issue 6): one run from lift-off to the start of the terminal phase flown entirely
# by the emulated LGC. P12 flies the powered ascent of R-446 Vol. II Fig. 7.34 (7.4.3: phi_FF =
# 153.5 deg, theta_0 = 8.5 deg, injection at 60,000 ft after 10 deg and 421 s of powered flight,
# the CSM in an 80 nm circular orbit); at the first 2 s cycle after its cutoff P20 starts, tracks
# the CSM with the RR every 60 s and flies the midcourse corrections (SVC ratio 0.3, the
# 180 +/- 20 deg band, the final correction at 25 nm, R-446 7.2.4.1, 7.4.3) with the +X RCS jets.
#
# Out-of-plane launch: R-446 gives I0 = 0.5 deg, the site's offset from the CSM plane
# (tools/ground/ascent_case.hpp). As the terminal harness does (tests/acceptance/
# test_rndz_term_support.hpp make_start), I0 is solved for the Fig. 7.43 range rate at 5 nm
# (-143 fps): 0.428 deg, the planes 0.960 deg apart (with 0.5 deg the closing velocity is 154.5 fps
# against R-446's 140; R-446's own 0.5 deg numbers behave as 0.8 I0: docs/lgc-ascent.md, "The I0 reading").
#
# Targets, all from the same case (ascent_case, tools/lgc-bench/ascent_case_section.cpp): P12's
# aim point, arrival time and plane; P20's T_A = P12's t_arrival_s (filled by ascent_case because
# programs has p20), its aim point R_CM(T_A) from the LGC's CSM ephemeris, and the original
# reference trajectory for C* the injection state the LGC navigated when P20 starts
# (reference: at_start; the actual injection is known only on board after P12).
# The LGC navigates from the perfect IMU (no Fig. 6.17 dispersions); P20's filter starts with
# Fig. 7.27's (E_LEM)_0 anyway. RR: Fig. 7.27's errors (1 mr random, 5 mr bias, 0.33 % RSS 1 fps).
# The run ends after the final (25 nm) correction; tests/acceptance/test_lgc_chain.cpp flies the
# truth states on to the closest approach.
name: r446_chain_fig7_34
description: "The whole chain in the LGC: P12 ascent of R-446 Fig. 7.34, then P20 navigation and midcourse corrections to 25 nm"
seed: 1
duration_s: 3900.0   # 500 ft is reached at about 3860 s (injection at 442 s + 57 min)
ascent_case: {enabled: true, phi_ff_deg: 153.5, i0_deg: 0.4283, theta0_deg: 8.5, ignition_s: 20.0}
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    staged: true                        # the ascent stage alone, 10,500 lb
    thrust_termination_sigma_fps: 0.0   # the guidance's own cutoff only (no Fig. 6.17 dispersion)
lem:
  imu: {enabled: true, preset: perfect}
  cdu: {enabled: true}
  rr: {enabled: true, errors: {preset: r446_fig7_27}}
  lgc:
    enabled: true
    programs: [servicer, p12, p20]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: true, publish_rr_cmd: true}
    rendezvous:
      arithmetic: flight
      mark_interval_s: 60.0
      first_mark_s: 60.0
      midcourse:
        enabled: true
        logic: {schedule: svc, ratio: 0.3, band_deg: 20.0, band_policy: default, final_range_nm: 25.0}
        target:
          reference: at_start   # (R_LEM)_0, (V_LEM)_0: the LGC's state at P20's start
          aim_point: csm_ephemeris
          # t_arrival_s: P12's, filled by ascent_case
        rcs_jets: 4369          # 0x1111: jets 0, 4, 8, 12, the four +X thrusters (sim/truth/rcs.hpp)
        accel_guess_fps2: 2.267 # 4 x 100 lbf x 32.174 / 5676 lb, the mass left after the ascent (P12 burned 4824 lb)
        pointing_error_mr: 10.0 # Fig. 7.27
        pointing_seed: 1
      terminal:
        enabled: true           # from 5 nm to 500 ft at -5 fps (R-446 7.2.4.2, 7.6, Fig. 7.43)
        program:
          criteria: {kind: fixed_schedule, schedule_range_nm: [5.0, 1.5, 0.25], schedule_rdot_fps: [-100.0, -20.0, -5.0]}
          burn: {steering: delta_v}   # Delta-V-hat as the IMU measures it (the mode Fig. 7.43's numbers follow)
          nav: {start_range_nm: 5.0, inflate_range_nm: 5.0}
        mass_lb: 0              # from the midcourse burns' measured acceleration
