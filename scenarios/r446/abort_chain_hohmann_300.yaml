# R-446 Ch. 8 end to end: separation in the CSM's 80 nm orbit, the Hohmann DOI, the coast, P63
# from perilune, an abort staged at 300 s of the landing (P71, the precomputed aim point), then
# P20 from the injection: the midcourse corrections (SVC, Fig. 7.27's radar) and the terminal
# phase to 500 ft (R-446 8.5). descent_hohmann.yaml's descent; the abort of abort_hohmann_300.yaml.
name: r446_abort_chain_hohmann_300
description: "R-446 Ch. 8: separation, DOI, P63, abort at 300 s (P71), P20 to 500 ft from the CSM"
seed: 1
duration_s: 10500.0
descent_case: {enabled: true, kind: hohmann, start: doi, doi_ignition_s: 20.0}
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    thrust_termination_sigma_fps: 0.0   # the guidance's own cutoff only (no Fig. 6.17 dispersion)
lem:
  imu: {enabled: true, preset: perfect}
  cdu: {enabled: true}
  lr: {enabled: true}
  rr: {enabled: true, errors: {preset: r446_fig7_27}}
  lgc:
    enabled: true
    programs: [servicer, doi, r12, p63, abort, p20]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: false, auto_throttle: true, publish_lr_cmd: true, publish_rr_cmd: true}
    landing: {lead_time_s: -0.5}
    abort:
      # tools/proto/abort_polynomial.py scenarios/r446/landing_hohmann.yaml (the same
      # landing from perilune: the polynomial's argument is the time from TIG)
      toa_poly_s: [5711.384, 586.687, 1990.222, -3079.590]
      toa_span_s: 460.0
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
  - {button: abort_stage, cue: landing_ignition, delay_s: 300.0}
