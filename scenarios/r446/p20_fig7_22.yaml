# R-446 Vol. II Fig. 7.22 (ascent trajectory, midcourse phase: statistical performance) flown by
# the emulated LGC: P20's rendezvous navigation and midcourse corrections after the standard
# ascent, as a Monte Carlo over seeds:
#   lgc-bench montecarlo scenarios/r446/p20_fig7_22.yaml --runs 200 --jobs 2 --set log.enabled=false
# montecarlo.json's `lem_rendezvous_midcourse` has the figure's numbers (per-correction median
# time and rms Delta-V, their sum = Fig. 7.22's "total Delta-V requirement", the final miss).
#
# The flight of p20_case01.yaml (geometry, REFSMMAT, target, SVC logic, +X jets, Waitlist cutoff:
# see its header), in R-446's statistical setting (7.4.1; docs/lgc-rendezvous.md "Readings" 9, as
# the double harness flies it, tests/acceptance/test_rndz_mid_fig7_22.cpp):
#  - the truth LEM starts on the NOMINAL injection state (= the LGC's load) plus an injection
#    error drawn per seed from (E_LEM)_0 of Fig. 7.27 on the local axes (X downrange, Y up, Z along
#    the angular momentum): sim.lem.state.dispersion, the filter's own initial covariance, so the
#    filter's statistics are right, as a covariance study assumes;
#  - RR angle biases drawn per seed from the filter's 10 mr prior (bias_sigma_mr), no fixed bias,
#    and with the random error fixed on the line of sight (angle_error_axes: line_of_sight, R-446's
#    errors on the measured angles; on the gimbal angles a shaft bias moves the line of sight by
#    only x cos(trunnion), which the filter's constant bias states cannot follow: 3 x the sigma);
#  - the row's random angle error and range-rate accuracy on both the RR and the filter's alpha^2
#    (first row: 1 mr, 0.33 % RSS 1 fps);
#  - the 10 mr pointing error, the truth's RCS thrust misalignment, drawn per seed (its stream
#    follows the scenario seed).
# The other rows by overrides (both sides of each accuracy):
#   --set lem.rr.errors.angle_noise_mr=2 --set lem.lgc.rendezvous.angle_noise_mr=2          (2 mr)
#   --set lem.rr.errors.range_rate_noise_frac=0.01 --set lem.lgc.rendezvous.range_rate_pct=1 (1 %)
# The run ends at 2300 s, after the final (25 nm) correction (2050-2100 s); summary.json's
# lem_rendezvous.final_miss_ft is then both truths coasting on to their closest approach.
# R-446 Fig. 7.22, first row: 540 s / 13.8 fps, 1380 s / 7.7 fps, 2050 s / 5.5 fps, total 27 fps.
name: r446_p20_fig7_22
description: "P20 in the LGC, R-446 Fig. 7.22: standard ascent midcourse phase, injection errors drawn per seed"
seed: 1
duration_s: 2300.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: state
    staged: true
    state:
      r_mci_m: [-1187219.239973, -1293480.038290, -67448.258880]
      v_mci_mps: [1251.684043, -1156.223008, -60.291018]
      dispersion:   # (E_LEM)_0 of Fig. 7.27 (= lem.lgc.rendezvous.e_lem0_*)
        position_ft2: [6.66e6, 3.28e6, 7.43e6]
        velocity_fps2: [12.25, 42.25, 43.56]
        cross_ft_fps: [2010.0, 5938.0, 6451.0]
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
  rr:
    enabled: true
    errors: {preset: r446_fig7_27, shaft_bias_mr: 0.0, trunnion_bias_mr: 0.0, bias_sigma_mr: 10.0, angle_error_axes: line_of_sight}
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
      angle_noise_mr: 1.0
      range_rate_pct: 0.33
      range_rate_floor_fps: 1.0
      angle_bias_sd_mr: 10.0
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
