# The default bench scenario: the CSM coasting in an 80 nm circular lunar orbit while the LEM
# rests at its landing site (R-446 Ch. 5, the surface phase before launch). No computer flies
# yet: this run exercises the truth simulation, the bus, the log and the summary.
name: default
description: CSM in an 80 nm circular orbit, LEM resting at a landing site (R-446 Ch. 5 surface phase)
seed: 1
duration_s: 1800
sim:
  profile: r446
  lem:
    initial: on_surface
    site: {latitude_deg: 0.0, longitude_deg: 23.5, altitude_ft: 0.0}
  csm:
    initial: orbit
    orbit: {altitude_nm: 80.0, inclination_deg: 0.0, node_deg: 0.0, phase_deg: 0.0}
# The LEM's hardware, powered on the surface: the IMU, its CDUs, and the rendezvous radar
# tracking the CSM's transponder whenever the CSM is above the site's horizon (R-446 5.3).
lem:
  imu: {enabled: true, preset: perfect}
  cdu: {enabled: true}
  rr: {enabled: true}
  # Off here; its terrain is placed at the same site as the LEM (a scenario check keeps them equal).
  lr: {enabled: false, site: {latitude_deg: 0.0, longitude_deg: 23.5}}
  # The LGC, running SERVICER from its pre-launch load; it reports itself on LEM_DOWNLINK.
  lgc: {enabled: true}
