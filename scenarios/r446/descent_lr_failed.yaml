# R-446 Ch. 8, the Hohmann descent of descent_hohmann.yaml with the landing radar failed: the unit
# is powered and read by R12 as in descent_hohmann.yaml, but it never locks (fault loss_of_lock
# on all beams for the whole run: every reading comes back data-not-good, channel 33's data-good
# bits never set), so R12 incorporates nothing and the LGC lands on SERVICER's IMU navigation
# alone. This is the failed radar as the LGC would meet it, rather than the LGC told to ignore it
# (lem.lgc.lr_update.enabled=false, R12 bypassed) or a radar that is not there
# (lem.lr.enabled=false). Issue 14: "With the LR failed, the altitude error at low gate is
# reported and is larger: the LR must matter" (tests/acceptance/test_lgc_landing_terrain.cpp).
name: r446_descent_lr_failed
description: "R-446 Ch. 8: the hohmann descent flown by the LGC with the landing radar failed (never locks)"
seed: 1
duration_s: 4120.0
descent_case: {enabled: true, kind: hohmann, start: doi, doi_ignition_s: 20.0}
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    thrust_termination_sigma_fps: 0.0   # the guidance's own cutoff only (no Fig. 6.17 dispersion)
lem:
  imu: {enabled: true, preset: perfect}
  cdu: {enabled: true}
  lr:
    enabled: true
    faults: [{kind: loss_of_lock, channel: all, start_s: 0.0, end_s: 1.0e9}]
  lgc:
    enabled: true
    programs: [servicer, doi, r12, p63]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: false, auto_throttle: true, publish_lr_cmd: true}
    landing: {lead_time_s: -0.5}
