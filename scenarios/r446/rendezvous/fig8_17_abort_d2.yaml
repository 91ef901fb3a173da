# R-446 Vol. II Fig. 8.17 (8.5): abort trajectory D-2 (Sec. 7.5, Fig. 7.40 item 5). Abort after
# 150 s of the powered landing from an equal-period descent, injection at 60,000 ft (8.4.1), coplanar
# (Fig. 7.40: I = 0), the LEM 7 deg ahead of the CSM at injection (8.5; Fig. 8.12 case 2: -7.0),
# 237 deg from injection to the terminal aim point on the CSM's 80 nm circular orbit.
# R-446: closing velocity at the terminal phase 336 fps; 3 midcourse corrections, 17.3 fps, the
# first at 219 nm, the last at 105 nm, miss < 500 ft; uncorrected closest approach 12.2 nm.
# Geometry: V_co and alpha_co are the two-point (Lambert) solution from the injection point to the
# CSM 237 deg on, the CSM advanced 244 deg (237 + 7) to the arrival time, on the r446 Moon
# (1741.6 km, 4.904e12): T_A 4995.8 s, perilune 34,390 ft (minimum 30,000), apolune 137.5 nm,
# arrival descending, relative velocity at the aim point 341.6 fps. Recomputed and checked by
# tests/acceptance/test_rndz_mid_abort.cpp (RndzMidAbort.InjectionState).
# Injection errors: Fig. 8.17 lists its own, "similar to those in Fig. 8.13 when a positive sign is
# chosen for all components"; Fig. 8.13's numbers are not in our copy. Used: Fig. 8.7's 1-sigma
# values (the abort at 150 s of the Hohmann landing, the same abort time; 8.4.1-8.4.2: the two
# descents' abort results are "very similar", "the same effects ... apply"), all positive.
# The filter's (E_LEM)_0, tracking and execution are Fig. 7.27's (8.5: "used the standard LEM
# ascent injection matrix (listed in Fig. 7.27)"; "tracking parameters ... again those of
# Fig. 7.27"); SVC (8.5: "used the statistical criteria").
# Loaded by tests/acceptance/test_rndz_mid_case.hpp; flown by test_rndz_mid_support.hpp.
name: fig8_17_abort_d2
description: "R-446 Fig. 8.17: abort trajectory D-2 (equal-period descent, abort at 150 s)"
seed: 1
geometry:
  injection_altitude_ft: 60000.0
  injection_velocity_fps: 5641.146783
  flight_path_angle_deg: 1.31556174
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
  position_ft: [3280.0, 2280.0, 1830.0]
  velocity_fps: [4.0, 5.9, 4.1]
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
