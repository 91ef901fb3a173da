# R-446 Vol. II Ch. 8, the descent: Hohmann descent (R-446 8.2, 8.3.1): the DOI 180 deg before
# perilune, 97.2 fps retrograde, 7.6 s at full thrust; coast 3,492.7 s to the 50,000 ft perilune
# (5,580.4 fps), the CSM 9.41 deg behind (docs/descent-guidance.md section 5).
#
# Flown by the emulated LGC: SERVICER navigates from the IMU's PIPA pulses and CDU angles; the DOI
# is P12's E guidance (R-446 6.1: "the ascent guidance equations could be used for the LEM Hohmann
# descent injection maneuver if no engine throttling is performed"), free altitude, fixed targets
# rdot_D, v_theta_D, on the descent engine at full thrust, cut off from the Waitlist; then SERVICER
# navigates the coast. `descent_case` builds the CSM orbit, the separated LEM with it at the DOI
# attitude, the site (section 7's range downrange of perilune at the hover time, with the Moon's
# rotation), the mass split (R-446 8.3.2), the landing REFSMMAT, lem.lgc.doi and lem.lgc.landing
# (TIG at perilune, W0, ZOOMTIME, the section 7 targets): tools/ground/descent_case_section.hpp.
# Then P63-P66 land from perilune (docs/lgc-landing.md; LEADTIME -0.5 s as in landing_*.yaml) with
# R12 reading the landing radar over the flat terrain and updating SERVICER's state; the run ends
# about 30-50 s after the touchdown. tests/acceptance/test_lgc_doi.cpp checks the perilune (the
# run cut before TIG), test_lgc_landing.cpp the landing's Fig. 8.4 / 8.12 points from the DOI.
name: r446_descent_hohmann
description: "R-446 Ch. 8: hohmann descent-orbit injection flown by the LGC, coast to the 50,000 ft perilune"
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
  lr: {enabled: true}
  lgc:
    enabled: true
    programs: [servicer, doi, r12, p63]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: false, auto_throttle: true, publish_lr_cmd: true}
    landing: {lead_time_s: -0.5}
