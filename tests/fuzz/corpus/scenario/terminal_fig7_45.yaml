# R-446 Vol. II Fig. 7.45 case 1 flown by the emulated LGC: P20's terminal phase with the ascent
# engine (R-446 7.2.4.2, 7.6.2). At 5 nm the closing rate is 319 fps, above the RCS's 200 fps
# capability, so the first correction (to -100 fps) is made with the ascent engine, "8.9 seconds"
# at 4480 lb; the later ones with the two +Z axis jets.
#
# Start (R-446 gives none; the terminal harness's construction, tests/acceptance/
# test_rndz_term_support.hpp make_start(kFig745)): the Fig. 7.28 ascent (phi_FF 132.5 deg,
# theta_0 8.5 deg, injection at 50,600 ft), the CSM in an 80 nm circular orbit, the LEM injected at
# t = 0 on the two-body collision course to the aim point (as after a perfect last midcourse
# correction), with the wedge between the planes solved for R-446's -319 fps at 5 nm (2.950 deg).
# The states below are that construction's output at injection. The LGC is loaded with them (no
# injection error), P20 tracks the CSM with the RR from 60 s (Fig. 7.27's errors) without
# midcourse corrections and starts the terminal phase inside 5 nm (at about 2444 s).
# Weight 4480 lb at 5 nm (7.6.2), 200 lb of it ascent propellant, as the harness's Fig. 7.45 runs.
# While the ascent engine brakes (body +X away from the CSM) the CSM is behind the LEM, outside
# the RR's coverage: the marks resume after it.
name: r446_terminal_fig7_45
description: "P20's terminal phase in the LGC, R-446 Fig. 7.45 case 1: the ascent engine brakes from -319 fps"
seed: 1
duration_s: 3250.0
log: {periodic_every_n_frames: 100}
sim:
  profile: r446
  lem:
    initial: state
    staged: true
    state:
      r_mci_m: [1730329.754444, 305103.821231, 0.0]
      v_mci_mps: [-288.818492, 1680.494408, 0.0]
    attitude: {q_body_to_mci: [1.0, 0.0, 0.0, 0.0]}
    mass: {ascent_dry_lb: 3980.0, ascent_propellant_lb: 200.0, rcs_propellant_lb: 300.0}
    thrust_termination_sigma_fps: 0.0
  csm:
    enabled: true
    initial: state
    state:
      r_mci_m: [1790840.675546, 597983.106787, -80614.740632]
      v_mci_mps: [-511.876432, 1526.719538, -46.351858]
lem:
  imu: {enabled: true, preset: perfect, initial_q_sm_to_mci: [1.0, 0.0, 0.0, 0.0]}
  cdu: {enabled: true}
  rr: {enabled: true, errors: {preset: r446_fig7_27}}
  lgc:
    enabled: true
    programs: [servicer, p20]
    bus: {require_imu: true, publish_effectors: true, ascent_stage: true, publish_rr_cmd: true}
    load:
      from_scenario: false
      lem_initial: orbit
      lem: {r_mci_m: [1730329.754444, 305103.821231, 0.0], v_mci_mps: [-288.818492, 1680.494408, 0.0], epoch_s: 0.0}
      csm: {r_mci_m: [1790840.675546, 597983.106787, -80614.740632], v_mci_mps: [-511.876432, 1526.719538, -46.351858], epoch_s: 0.0}
      q_sm_to_mci: [1.0, 0.0, 0.0, 0.0]
    rendezvous:
      arithmetic: flight
      mark_interval_s: 60.0
      first_mark_s: 60.0
      terminal:
        enabled: true
        program:
          criteria: {kind: fixed_schedule, schedule_range_nm: [5.0, 1.5, 0.25], schedule_rdot_fps: [-100.0, -20.0, -5.0]}
          engines: {high_rate_plan: ascent, ascent_propellant_lb: 200.0}
          burn: {steering: delta_v}
          nav: {start_range_nm: 5.0, inflate_range_nm: 5.0}
        mass_lb: 4480.0
