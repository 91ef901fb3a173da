# Two emulated computers in one run: the default surface phase (CSM in an 80 nm circular orbit,
# LEM at its landing site with its IMU, CDUs, rendezvous radar and LGC running SERVICER) plus the
# CSM's computer slot (R-446 Ch. 9's CMC). The CMC is the same emulated computer on the CSM_*
# channels, with its own erasable, Executive, Waitlist and restarts; it has no programs yet (P00)
# and no IMU or CDUs (the CSM back-up issue brings them), so it runs its TIME3/Waitlist cycle,
# counts its duty and reports itself on CSM_DOWNLINK (summary.json `csm_cmc`). In a udpm run each
# computer is its own process (nodes `lgc` and `cmc`).
name: two_computers
description: default surface phase plus the CSM's computer in P00 (the CSM computer slot, R-446 Ch. 9)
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
lem:
  imu: {enabled: true, preset: perfect}
  cdu: {enabled: true}
  rr: {enabled: true}
  lr: {enabled: false, site: {latitude_deg: 0.0, longitude_deg: 23.5}}
  lgc: {enabled: true}
csm:
  # The CSM's computer: no programs (P00), no sensors to wait for; downlink once a second.
  cmc: {enabled: true}
