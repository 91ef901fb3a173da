# R-446 Vol. II Fig. 7.30, case 7: [E_LEM]_0 = 10 x standard.
# R-446: 9.9 fps, 8.4 nm, 4 corrections, final miss 425 ft, total 60.6 fps.
# Read as: the filter's (E_LEM)_0 matrix x10 (as the table writes it; X_0 = (E_LEM)_0 with
# it), the injection errors standard. The other reading (sigmas x10, the matrix x100) is
# e_lem0.scale: 100; docs/lgc-rendezvous.md reports both.
# Common to every R-446 midcourse case (Figs. 7.26, 7.27, standard conditions): the ascent of
# Fig. 7.26 (cut-off at 50,600 ft, 5594 fps, +0.26 deg, 2.2 deg out of plane; free fall of
# 132.5 deg to the CSM's 80 nm circular orbit, CSM 8.5 deg ahead, perilune 49,000 ft), marks every
# 60 s, SVC ratio 0.3, corrections flown with a 10 mr pointing error, the last at 25 nm.
# Loaded by tests/acceptance/test_rndz_mid_case.hpp (schema and readings: docs/lgc-rendezvous.md,
# "Midcourse"); the closed loop is tests/acceptance/test_rndz_mid_support.hpp.
name: fig7_30_case07
description: "R-446 Fig. 7.30 case 7: (E_LEM)_0 = 10 x std"
seed: 1
geometry:
  injection_altitude_ft: 50600.0
  injection_velocity_fps: 5594.0
  flight_path_angle_deg: 0.26
  out_of_plane_deg: 2.2
  out_of_plane_reading: injection_offset
  arrival: ascending
  csm_altitude_nm: 80.0
  moon_radius_m: 1741600.0
  local_z: orbit_normal
mu:
  lgc_mu_m3ps2: 4.904e12
  truth_over_lgc: 1.0
injection_errors:
  position_ft: [2580.0, 1810.0, 2730.0]
  velocity_fps: [3.5, 6.5, 6.6]
  scale: 1.0
  draw: false
e_lem0:
  position_ft2: [6.66e6, 3.28e6, 7.43e6]
  cross_ft_fps: [2010.0, 5938.0, 6451.0]
  velocity_fps2: [12.25, 42.25, 43.56]
  scale: 10.0
csm_ephemeris_error:
  position_ft: [0.0, 0.0, 0.0]
  velocity_fps: [0.0, 0.0, 0.0]
tracking:
  kind: radar
  interval_s: 60.0
  actual:
    angle_noise_mr: 1.0
    angle_bias_mr: [5.0, 5.0]
    angle_bias_sd_mr: 0.0
    range_rate_pct: 0.33
    range_rate_floor_fps: 1.0
    range_rate_bias_fps: 0.0
  estimated:
    angle_noise_mr: 1.0
    angle_bias_sd_mr: 10.0
    range_rate_pct: 0.33
    range_rate_floor_fps: 1.0
    range_rate_bias_sd_fps: 0.0
    estimate_biases: true
midcourse:
  schedule: svc
  ratio: 0.3
  band_deg: 20.0
  band_policy: default
  fixed_times_min: [10.0, 25.0, 40.0]
  repeat_interval_min: 20.0
  min_dv_fps: -1.0
  final_range_nm: 25.0
execution:
  pointing_error_mr: 10.0
