"""Writes scenarios/r446/abort_coast_hohmann_<phi1>.yaml: R-446 Fig. 8.2's aborts from the coast of
the Hohmann descent, flown by the LGC's P70 with R-446 8.2's aim point search (abort_program.hpp,
lem.lgc.abort.coast_search), and abort_chain_hohmann_coast.yaml: the same abort at phi_1 = 120.5 deg
staged (ABORT STAGE: P71 on the ascent engine, as the chain from the landing, abort_chain_hohmann_300)
and followed by P20 to 500 ft.

Fig. 8.2's point B lies phi_1 along the descent from A, the descent-orbit injection (DOI). The
scenario is descent_hohmann.yaml's (the DOI lit at 20 s, 7.6 s at full thrust: A is its midpoint,
23.8 s); the time from A to B is the ellipse's (80 nm x 50,000 ft on the r446 profile: Kepler's
equation from apolune). The crew presses ABORT lead_s (90 s) before B, so that the search's
injection time, the abort + lead_s, is B.

    .venv/bin/python tools/proto/abort_coast_scenarios.py
"""
import math

MU = 4.904e12
R_MOON = 1741.6e3
NM, FT = 1852.0, 0.3048
R_A = R_MOON + 80.0 * NM
R_P = R_MOON + 50000.0 * FT
A_S = 20.0 + 7.6 / 2  # the DOI's midpoint: Fig. 8.2's point A
LEAD_S = 90.0
ROWS = [28.9, 58.4, 88.9, 120.5, 153.3, 175.5]  # Fig. 8.2's phi_1 [deg]
CHAIN_ROW = 120.5

a = 0.5 * (R_A + R_P)
e = (R_A - R_P) / (R_A + R_P)
n = math.sqrt(MU / a**3)


def t_from_apolune(phi1_deg):
    """Time from apolune (true anomaly 180 deg) to true anomaly 180 deg + phi_1."""
    nu = math.pi + math.radians(phi1_deg)
    E = 2.0 * math.atan(math.sqrt((1 - e) / (1 + e)) * math.tan(nu / 2))
    if E < 0:
        E += 2 * math.pi
    M = E - e * math.sin(E)
    return (M - math.pi) / n


assert abs(t_from_apolune(180.0 - 1e-9) - math.pi / n) < 1e-3  # A to P: half a period (3492.7 s)

HEAD = """# R-446 Fig. 8.2: an abort at point B of the Hohmann descent's coast, phi_1 = {phi1} deg from the DOI
# (point A), flown by P70 with R-446 8.2's aim point search. Written by
# tools/proto/abort_coast_scenarios.py (its docstring): B at {t_b:.1f} s (A at {a_s:.1f} s + {dt:.1f} s of
# coast), the crew's ABORT {lead:.0f} s before it (the search's lead).
"""

BODY = """name: r446_{name}
description: "{desc}"
seed: 1
duration_s: {duration:.1f}
descent_case: {{enabled: true, kind: hohmann, start: doi, doi_ignition_s: 20.0}}
log: {{periodic_every_n_frames: 100}}
sim:
  profile: r446
  lem:
    thrust_termination_sigma_fps: 0.0   # the guidance's own cutoff only (no Fig. 6.17 dispersion)
lem:
  imu: {{enabled: true, preset: perfect}}
  cdu: {{enabled: true}}
{sensors}  lgc:
    enabled: true
    programs: [{programs}]
    bus: {{require_imu: true, publish_effectors: true, ascent_stage: false, auto_throttle: true{bus_extra}}}
    landing: {{lead_time_s: -0.5}}
    abort:
      coast_search: {{lead_s: {lead:.1f}}}
{rest}crew:
  - {{button: {button}, at_s: {press:.1f}}}
"""

CHAIN_REST = """    rendezvous:
      arithmetic: flight
      mark_interval_s: 60.0
      first_mark_s: 60.0
      midcourse:
        enabled: true
        logic: {schedule: svc, ratio: 0.3, band_deg: 20.0, band_policy: default, final_range_nm: 25.0}
        target: {reference: at_start, aim_point: csm_ephemeris, arrival: abort}
        rcs_jets: 4369
        accel_guess_fps2: 2.1   # 4 x 100 lbf on the ~7,400 lb ascent stage left after the abort
      terminal:
        enabled: true
        program:
          criteria: {kind: fixed_schedule, schedule_range_nm: [5.0, 1.5, 0.25], schedule_rdot_fps: [-100.0, -20.0, -5.0]}
          burn: {steering: delta_v}
          nav: {start_range_nm: 5.0, inflate_range_nm: 5.0}
        mass_lb: 0
"""


def write(phi1, chain):
    dt = t_from_apolune(phi1)
    t_b = A_S + dt
    press = t_b - LEAD_S
    tag = ("%.1f" % phi1).replace(".", "_")
    if chain:
        name = "abort_chain_hohmann_coast"
        desc = "R-446 Ch. 8: DOI, coast abort at phi_1 = %.1f deg (P71, R-446 8.2's search), P20 to 500 ft" % phi1
        duration = 10500.0
        sensors = "  rr: {enabled: true, errors: {preset: r446_fig7_27}}\n"
        programs = "servicer, doi, p63, abort, p20"
        bus_extra = ", publish_rr_cmd: true"
        rest = CHAIN_REST
        button = "abort_stage"
    else:
        name = "abort_coast_hohmann_%s" % tag
        desc = "R-446 Fig. 8.2: abort in the Hohmann coast at phi_1 = %.1f deg, P70 with the search" % phi1
        duration = t_b + 90.0
        sensors, programs, bus_extra, rest = "", "servicer, doi, p63, abort", "", ""
        button = "abort"
    text = HEAD.format(phi1=phi1, t_b=t_b, a_s=A_S, dt=dt, lead=LEAD_S) + BODY.format(
        name=name, desc=desc, duration=duration, sensors=sensors, programs=programs, bus_extra=bus_extra,
        lead=LEAD_S, rest=rest, press=press, button=button)
    open("scenarios/r446/%s.yaml" % name, "w").write(text)
    print(name, "B at %.1f s, press at %.1f s" % (t_b, press))


for phi1 in ROWS:
    write(phi1, False)
write(CHAIN_ROW, True)
