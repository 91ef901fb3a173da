# R-446 8.5, Fig. 8.17 (abort trajectory D-2): the equal-period landing from perilune, an abort
# staged at 150 s (P71, the precomputed aim point, burnout at 60,000 ft), then P20 from the
# injection: midcourse corrections (SVC, Fig. 7.27's radar) and the terminal phase to 500 ft.
# abort_equal_period_150.yaml's abort; abort_chain_hohmann_300.yaml's P20.
name: r446_abort_chain_equal_period_150
description: "R-446 Fig. 8.17 (D-2): abort at 150 s of the equal-period landing, P20 to 500 ft"
seed: 1
duration_s: 6900.0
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
  rr: {enabled: true, errors: {preset: r446_fig7_27}}
  lgc:
    enabled: true
    programs: [servicer, p63, abort, p20]
    bus: {require_imu: true, publish_effectors: true, auto_throttle: true, publish_rr_cmd: true}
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
    rendezvous:
      arithmetic: flight
      mark_interval_s: 60.0
      first_mark_s: 60.0
      midcourse:
        enabled: true
        logic: {schedule: svc, ratio: 0.3, band_deg: 20.0, band_policy: default, final_range_nm: 25.0}
        target: {reference: at_start, aim_point: csm_ephemeris, arrival: abort}
        rcs_jets: 4369
        accel_guess_fps2: 2.1   # 4 x 100 lbf on the ~7,400 lb ascent stage left after the abort
      terminal:
        enabled: true
        program:
          criteria: {kind: fixed_schedule, schedule_range_nm: [5.0, 1.5, 0.25], schedule_rdot_fps: [-100.0, -20.0, -5.0]}
          burn: {steering: delta_v}
          nav: {start_range_nm: 5.0, inflate_range_nm: 5.0}
        mass_lb: 0
crew:
  - {button: abort_stage, at_s: 190.0}
