# R-446 Fig. 8.2: an abort at point B of the Hohmann descent's coast, phi_1 = 120.5 deg from the DOI
# (point A), flown by P70 with R-446 8.2's aim point search. Written by
# tools/proto/abort_coast_scenarios.py (its docstring): B at 2430.8 s (A at 23.8 s + 2407.0 s of
# coast), the crew's ABORT 90 s before it (the search's lead).
name: r446_abort_chain_hohmann_coast
description: "R-446 Ch. 8: DOI, coast abort at phi_1 = 120.5 deg (P71, R-446 8.2's search), P20 to 500 ft"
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
  rr: {enabled: true, errors: {preset: r446_fig7_27}}
  lgc:
    enabled: true
    programs: [servicer, doi, p63, abort, p20]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: false, auto_throttle: true, publish_rr_cmd: true}
    landing: {lead_time_s: -0.5}
    abort:
      coast_search: {lead_s: 90.0}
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
  - {button: abort_stage, at_s: 2340.8}
