# R-446 Ch. 8, the Hohmann descent of descent_hohmann.yaml (the DOI, the coast, P63-P66 with R12)
# with the landing radar over cratered terrain: a strip along the ground track from 150 km
# uprange of the site, where the beams first meet the ground within the LR's range, to 15 km
# beyond it, 10 km wide, on the reference sphere, and level within 500 m of the site (the truth
# lands on the sphere, docs/sim.md "Touchdown"; the craters fade in up to 1 km). The mesh,
# terrain/cratered_track.ply, is built with the tree by lgcb-terrain (tools/terrain/CMakeLists.txt
# gives its arguments). The LR's errors are the `nominal` preset (0.5 % + 2 ft on the altimeter,
# 0.5 % + 0.5 fps per Doppler beam, 1 sigma; docs/sensors-radar.md), so the readings carry the
# noise the check compares with the model. R12 weighs in the LR's height above the local relief
# against HCALC above the site's radius. tests/acceptance/test_lgc_landing_terrain.cpp: the LR's
# altitude against the truth's height above the terrain under the beam (bias and noise as
# modelled), and the touchdown.
name: r446_descent_cratered
description: "R-446 Ch. 8: hohmann descent flown by the LGC, the landing radar over a cratered strip along the track"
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
  lr: {enabled: true, noise: {preset: nominal}, terrain_file: terrain/cratered_track.ply}
  lgc:
    enabled: true
    programs: [servicer, doi, r12, p63]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: false, auto_throttle: true, publish_lr_cmd: true}
    landing: {lead_time_s: -0.5}
