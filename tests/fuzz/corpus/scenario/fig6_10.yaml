# R-446 Vol. II Figs. 6.10 and 6.11: powered ascent to intercept (Sec. 6.2-6.3), phi_FF = 213.5 deg,
# I0 = 0.5 deg, theta_0 = 8.5 deg, 10,500 lb at lift-off (3500 lbf, Isp 306 s), burnout at 60,000 ft.
# R-446: burn 421 s; injection 5580 fps at -0.18 deg; perilune 59,540 ft before the aim point;
# Delta V2 148 fps.
#
# Flown by the emulated LGC: SERVICER navigates from the IMU's PIPA pulses and CDU angles, P12 runs
# the E guidance to intercept in fixed point every 2 s, steers through the CDU error counters and
# cuts the ascent engine off from the Waitlist. The LEM stands on the surface until the nominal
# ignition at t = 20 s; `ascent_case` builds the site, the CSM orbit and the LGC's target load from
# R-446's phi_FF, I0, theta_0 (lgc::guidance::make_ascent_case, docs/lgc-ascent.md). The run ends
# just after the time of arrival, where summary.json's lem_ascent gives Delta V2 and the miss.
name: r446_fig6_10
description: "R-446 Figs. 6.10/6.11: powered ascent to intercept flown by the LGC, phi_FF = 213.5 deg, I0 = 0.5 deg, theta0 = 8.5 deg"
seed: 1
duration_s: 4639.0
ascent_case: {enabled: true, phi_ff_deg: 213.5, i0_deg: 0.5, theta0_deg: 8.5, ignition_s: 20.0}
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    staged: true                        # the ascent stage alone, 10,500 lb
    thrust_termination_sigma_fps: 0.0   # the guidance's own cutoff only (no Fig. 6.17 dispersion)
lem:
  imu: {enabled: true, preset: perfect}
  cdu: {enabled: true}
  lgc:
    enabled: true
    programs: [servicer, p12]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: true}
