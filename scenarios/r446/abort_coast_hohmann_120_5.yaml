# R-446 Fig. 8.2: an abort at point B of the Hohmann descent's coast, phi_1 = 120.5 deg from the DOI
# (point A), flown by P70 with R-446 8.2's aim point search. Written by
# tools/proto/abort_coast_scenarios.py (its docstring): B at 2430.8 s (A at 23.8 s + 2407.0 s of
# coast), the crew's ABORT 90 s before it (the search's lead).
name: r446_abort_coast_hohmann_120_5
description: "R-446 Fig. 8.2: abort in the Hohmann coast at phi_1 = 120.5 deg, P70 with the search"
seed: 1
duration_s: 2520.8
descent_case: {enabled: true, kind: hohmann, start: doi, doi_ignition_s: 20.0}
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    thrust_termination_sigma_fps: 0.0   # the guidance's own cutoff only (no Fig. 6.17 dispersion)
lem:
  imu: {enabled: true, preset: perfect}
  cdu: {enabled: true}
  lgc:
    enabled: true
    programs: [servicer, doi, p63, abort]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: false, auto_throttle: true}
    landing: {lead_time_s: -0.5}
    abort:
      coast_search: {lead_s: 90.0}
crew:
  - {button: abort, at_s: 2340.8}
