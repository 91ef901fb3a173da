# R-446 Vol. II Fig. 6.18 (and Fig. 6.16's first row): IMU powered-ascent injection uncertainties.
# The Fig. 6.8 ascent flown by the LGC with the IMU model's Fig. 6.17 error preset (1 mr initial
# misalignment, 0.2 cm/s^2 accelerometer bias, 100 ppm scale factor, 0.1 mr input-axis
# non-orthogonality, gyro drifts); every run of `lgc-bench montecarlo` draws the errors from its
# own seed. The injection error is the LGC's navigated state minus the truth at the first SERVICER
# reading after cutoff (summary.json lem_ascent.nav_error_at_injection), by component.
# R-446 1-sigma (RSS of all IMU sources): range 638 ft, altitude 1015 ft, track 1086 ft;
# 3.5, 6.5, 6.6 fps. Thrust termination (Fig. 6.17 item 8) and the landing-site uncertainty
# (items 1-2) are not in that row and are off here.
name: r446_fig6_18
description: "R-446 Fig. 6.18: IMU powered-ascent injection errors, Fig. 6.8 ascent with the Fig. 6.17 IMU errors"
seed: 618
duration_s: 446.0
ascent_case: {enabled: true, phi_ff_deg: 153.5, i0_deg: 0.5, theta0_deg: 8.5, ignition_s: 20.0}
log: {enabled: false}
sim:
  profile: r446
  lem:
    staged: true
    thrust_termination_sigma_fps: 0.0
lem:
  imu: {enabled: true, preset: r446_fig6_17}
  cdu: {enabled: true}
  lgc:
    enabled: true
    programs: [servicer, p12]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: true}
