# R-446 8.2, the equal-period descent's natural abort: an abort in the coast before the landing's
# ignition makes no burn ("the powered landing maneuver would not be initiated and the LEM would be
# allowed to free fall to the initial injection point where a terminal rendezvous maneuver would
# be performed. Small midcourse corrections may be required"). descent_equal_period.yaml's DOI
# and coast; the crew's ABORT at 1,500 s; P70 ends P63 without a burn (lem.lgc.abort.
# free_fall_arrival_s, the DOI plus a period, from descent_case) and P20 navigates and corrects.
name: r446_abort_equal_period_coast
description: "R-446 8.2: the equal-period natural abort (no burn), P20 back to the injection point"
seed: 1
duration_s: 7700.0
descent_case: {enabled: true, kind: equal_period, start: doi, doi_ignition_s: 20.0}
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
    rendezvous:
      arithmetic: flight
      mark_interval_s: 60.0
      first_mark_s: 60.0
      midcourse:
        enabled: true
        logic: {schedule: svc, ratio: 0.3, band_deg: 20.0, band_policy: default, final_range_nm: 25.0}
        target: {reference: at_start, aim_point: csm_ephemeris, arrival: abort}
        rcs_jets: 4369
        accel_guess_fps2: 0.5   # 4 x 100 lbf on the ~27,000 lb LEM (its descent stage still on)
      terminal:
        enabled: true
        program:
          criteria: {kind: fixed_schedule, schedule_range_nm: [5.0, 1.5, 0.25], schedule_rdot_fps: [-100.0, -20.0, -5.0]}
          burn: {steering: delta_v}
          nav: {start_range_nm: 5.0, inflate_range_nm: 5.0}
        mass_lb: 0
crew:
  - {button: abort, at_s: 1500.0}
