# R-446 Vol. II Fig. 8.18 (8.5): abort trajectory D-8 (Sec. 7.5, Figs. 7.23 and 7.40 item 4). Abort
# from the hover of the landing from a Hohmann descent (Fig. 8.3: 459 s), injection at 50,000 ft
# (8.3.1), coplanar (Fig. 7.40: I = 0), the CSM 12.4 deg ahead at injection (8.5), 206 deg from
# injection to the terminal aim point on the CSM's 80 nm circular orbit.
# R-446: 4 midcourse corrections, 48.4 fps, the first delayed by the 180 +/- 20 deg band to within
# 160 deg of the aim point, at 125 nm; uncorrected closest approach 10.8 nm; a low closing velocity
# (below the 100 fps of 7.6); Fig. 7.23: 25 nm at 2520 s, 74 fps at 25 nm without midcourse
# corrections.
# Geometry: V_co and alpha_co are the two-point (Lambert) solution from the injection point to the
# CSM 206 deg on, the CSM advanced 193.6 deg (206 - 12.4) to the arrival time, on the r446 Moon:
# T_A 3963.9 s, perilune 34,180 ft (minimum 30,000), apolune 80.08 nm (the CSM's radius is met
# just after apolune, descending), relative velocity at the aim point 101.6 fps. Recomputed and
# checked by tests/acceptance/test_rndz_mid_abort.cpp (RndzMidAbort.InjectionState).
# Injection errors: Fig. 8.18 lists its own; they are not in our copy (nor are Fig. 8.9's for the
# hover abort). Used: Fig. 7.27's standard ascent errors, all positive (as Fig. 7.30 case 1), on
# 8.3.3's finding that the hover-abort injection errors are "only slightly larger than those of the
# ascent injection".
# The filter's (E_LEM)_0, tracking and execution are Fig. 7.27's (8.5: "All system parameters and
# initial E matrices, with the exception of the injection errors, are the same as those listed in
# Fig. 7.27"); SVC (8.5).
# Loaded by tests/acceptance/test_rndz_mid_case.hpp; flown by test_rndz_mid_support.hpp.
name: fig8_18_abort_d8
description: "R-446 Fig. 8.18: abort trajectory D-8 (Hohmann descent, abort from the hover)"
seed: 1
geometry:
  injection_altitude_ft: 50000.0
  injection_velocity_fps: 5577.110833
  flight_path_angle_deg: -0.79753643
  out_of_plane_deg: 0.0
  out_of_plane_reading: injection_offset
  arrival: descending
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
  scale: 1.0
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
