# Exercises every engine of the truth simulation from a scripted sequence (no computer):
# LEM descent engine at 60 % throttle, staging, the ascent engine, an RCS translation, an
# attitude slew at the 10 deg/s limit, and a CSM SPS burn.
name: engines
description: every engine in turn - descent at 60 %, staging, ascent, RCS, attitude slew, CSM SPS
seed: 7
duration_s: 120
sim:
  profile: r446
  lem:
    initial: orbit
    orbit: {altitude_nm: 60.0, inclination_deg: 0.0, phase_deg: 30.0}
  csm:
    initial: orbit
    orbit: {altitude_nm: 80.0}
sequence:
  - {t_s: 5,   vehicle: lem, action: descent_engine_on, throttle: 0.6}
  - {t_s: 25,  vehicle: lem, action: descent_engine_off}
  - {t_s: 30,  vehicle: lem, action: stage}
  - {t_s: 35,  vehicle: lem, action: ascent_engine_on}
  - {t_s: 50,  vehicle: lem, action: ascent_engine_off}
  - {t_s: 55,  vehicle: lem, action: rcs, rcs_jets: 0x5555}
  - {t_s: 60,  vehicle: lem, action: rcs_off}
  - {t_s: 65,  vehicle: lem, action: attitude, q_body_to_mci: [0.7071067811865476, 0.0, 0.7071067811865476, 0.0]}
  - {t_s: 80,  vehicle: csm, action: sps_on}
  - {t_s: 90,  vehicle: csm, action: sps_off}
