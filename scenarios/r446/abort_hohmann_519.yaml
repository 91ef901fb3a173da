# R-446 Figs. 8.4-8.6: abort at 519 s of the hohmann landing, staged at the abort, flown by P70/P71.
# Written by tools/proto/abort_scenarios.py (its docstring); the landing is landing_hohmann.yaml's.
name: r446_abort_hohmann_519
description: "R-446 Figs. 8.4-8.6: abort at TIG + 519 s, staged at the abort"
seed: 1
duration_s: 979.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: state
    site: {latitude_deg: 0.0, longitude_deg: 13.821599834, altitude_ft: 0.0}
    state: {r_mci_m: [1755569.080826616613, -68020.314483081995, 0.000000000000], v_mci_mps: [63.537458362241, 1699.687600279505, 0.000000000000]}
    mass: {ascent_dry_lb: 3900.0, ascent_propellant_lb: 4435.0, rcs_propellant_lb: 500.0, descent_dry_lb: 2165.0, descent_propellant_lb: 15290.3}
    attitude: {q_body_to_mci: [0.490225356232, -0.490225356232, 0.509587185972, -0.509587185972]}
  csm:
    enabled: true
    orbit: {altitude_nm: 80.0, phase_deg: -11.363655}
lem:
  imu: {enabled: true, preset: perfect, initial_q_sm_to_mci: [0.701964893343, -0.701964893343, -0.085119260536, 0.085119260536]}
  cdu: {enabled: true}
  lgc:
    enabled: true
    programs: [servicer, p63, abort]
    bus: {require_imu: true, publish_effectors: true, auto_throttle: true}
    load:
      site_fixed_m: [1691170.729540217901, 416067.450717317523, 0.000000000000]
    landing:
      t_ignition_s: 40.0
      zoom_s: 64.66
      mass_ignition_lb: 26290.3
      braking: {r_ft: [5605.400000000000, 0.000000000000, -497.500000000000], v_fps: [-161.790000000000, 0.000000000000, 507.250000000000], a_fps2: [-0.872800000000, 0.000000000000, -15.071400000000], j_z_fps3: -0.032090, t_end_s: 36.18, t_cgf_s: 20.0}
      approach: {r_ft: [200.000000000000, 0.000000000000, 0.000000000000], v_fps: [0.000000000000, 0.000000000000, 0.000000000000], a_fps2: [0.000000000000, 0.000000000000, 0.000000000000], j_z_fps3: 0.002769, t_end_s: 12.02, t_cgf_s: 20.0}
      lead_time_s: -0.5
    abort:
      toa_poly_s: [5711.384, 586.687, 1990.222, -3079.590]
      toa_span_s: 460.0
      r_burnout_m: 1756840.0000
crew:
  - {button: abort_stage, at_s: 559.0}
