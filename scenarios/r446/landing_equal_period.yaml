# R-446 Fig. 8.12 (equal period): the powered landing flown by the LGC from perilune to touchdown.
# Written by tools/proto/landing_scenario.py equal_period (its docstring gives the geometry); the target
# set, W0 and ZOOMTIME are docs/descent-guidance.md section 7's. LEADTIME -0.5 s: the bench's
# measured delay from PIPTIME to the pass's commands (0.34 s) plus the DECA's throttle drive.
name: r446_landing_equal_period
description: "R-446 Fig. 8.12 (equal period): P63-P66 in the LGC from perilune to touchdown"
seed: 1
duration_s: 640.0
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
    programs: [servicer, p63]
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

