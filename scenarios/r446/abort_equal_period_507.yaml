# R-446 Fig. 8.12: abort at 507 s of the equal-period landing, staged at the abort, flown by P70/P71.
# Written by tools/proto/abort_scenarios.py (its docstring); the landing is landing_equal_period.yaml's.
name: r446_abort_equal_period_507
description: "R-446 Fig. 8.12: abort at TIG + 507 s, staged at the abort"
seed: 1
duration_s: 967.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: state
    site: {latitude_deg: 0.0, longitude_deg: 11.766999834, altitude_ft: 0.0}
    state: {r_mci_m: [1755569.096401208313, -69123.328367967624, 0.000000000000], v_mci_mps: [63.535901264441, 1727.249682859994, 0.000000000000]}
    mass: {ascent_dry_lb: 3900.0, ascent_propellant_lb: 4435.0, rcs_propellant_lb: 500.0, descent_dry_lb: 2165.0, descent_propellant_lb: 16303.0}
    attitude: {q_body_to_mci: [0.490065490737, -0.490065490737, 0.509740929089, -0.509740929089]}
  csm:
    enabled: true
    orbit: {altitude_nm: 80.0, phase_deg: -10.013655}
lem:
  imu: {enabled: true, preset: perfect, initial_q_sm_to_mci: [0.703378150509, -0.703378150509, -0.072520186058, 0.072520186058]}
  cdu: {enabled: true}
  lgc:
    enabled: true
    programs: [servicer, p63, abort]
    bus: {require_imu: true, publish_effectors: true, auto_throttle: true}
    load:
      site_fixed_m: [1705000.290380814113, 355168.368244329817, 0.000000000000]
    landing:
      t_ignition_s: 40.0
      zoom_s: 4.32
      mass_ignition_lb: 27303.0
      braking: {r_ft: [4863.100000000000, 0.000000000000, -4236.000000000000], v_fps: [-189.710000000000, 0.000000000000, 503.900000000000], a_fps2: [0.358900000000, 0.000000000000, -14.747000000000], j_z_fps3: 0.009441, t_end_s: 35.95, t_cgf_s: 20.0}
      approach: {r_ft: [200.000000000000, 0.000000000000, 0.000000000000], v_fps: [0.000000000000, 0.000000000000, 0.000000000000], a_fps2: [0.000000000000, 0.000000000000, 0.000000000000], j_z_fps3: 0.003582, t_end_s: 11.86, t_cgf_s: 20.0}
      lead_time_s: -0.5
    abort:
      toa_poly_s: [5635.827, 691.095, 552.941, -1514.181]
      toa_span_s: 380.0
      r_burnout_m: 1759888.0000
crew:
  - {button: abort_stage, at_s: 547.0}
