"""Writes scenarios/r446/emergency_launch_<V_co>.yaml: R-446 9.2.2's emergency launch from the lunar
surface under the LEM back-up guidance (the CSM not visible), one file per table: Table 9.1
(V_co 5,500 fps, t = 1865 s) and Table 9.2's conditions (V_co 5,600 fps, t = 2261 s; that table's
values are withheld from our copy of R-446: its runs report ours for it to be judged against).
A row is the file with two overrides, its alpha_co and alpha_1 (Table 9.1's layout: alpha_co 8 deg
with alpha_1 0; 7 .. 0 deg with alpha_1 -5 and +5):

    lgc-bench run scenarios/r446/emergency_launch_5500.yaml \
        --set sim.lem.injection.flight_path_deg=4 --set lem.backup_gn.alpha_1_deg=-5

One file per table rather than per row: every scenario file is probed key by key by the bad-input
test (tests/tools/test_bad_input.cpp, ~3 s of CPU a file), and 34 files would add ~2 min to it.

Each run starts at injection (sim.lem.initial: injection; H_co = 50,000 ft, V_co, alpha_co above the
local horizontal), the ascent stage alone with the primary G&N failed (no LGC fitted). The back-up
G&N (sim/backup_gn, lem.backup_gn) applies Delta V_1 = 200 fps alpha_1 above the local horizontal
with the ascent engine (3500 lb, Isp 306 s: the sim's defaults, R-446 Sec. 6.3), cut off on its
accelerometers, centred on R-446's t (ignition half the burn time before it).

The stage at injection: the sim's default ascent stage (dry 5100 lb with the crew, RCS 500 lb) with
R-446 9.2.1's 630 fps rendezvous budget left in the ascent tank (P = M0 (1 - exp(-630 / v_e))):
370 lb, M0 = 5970 lb. The burn time for 200 fps, T_b = M0 (1 - exp(-200 / v_e)) / mdot, and the
ignition lead T_b / 2 are printed below and written into each file.

    python3 tools/proto/emergency_launch_scenarios.py
"""
import math
import os

G0 = 9.80665
FT = 0.3048
V_E_FPS = 306.0 * G0 / FT          # ascent engine exhaust velocity [fps]
MDOT_LBPS = 3500.0 / 306.0         # 3500 lbf at Isp 306 s [lb/s]
DRY_LB, RCS_LB = 5100.0, 500.0     # the sim's default ascent stage (sim/truth/sim_config.hpp)
BUDGET_FPS, DV1_FPS = 630.0, 200.0  # R-446 9.2.1's budget; 9.2.2's Delta V_1

k = 1.0 - math.exp(-BUDGET_FPS / V_E_FPS)
PROP_LB = round((DRY_LB + RCS_LB) * k / (1.0 - k))  # 370 lb
M0_LB = DRY_LB + RCS_LB + PROP_LB
T_BURN_S = M0_LB * (1.0 - math.exp(-DV1_FPS / V_E_FPS)) / MDOT_LBPS
LEAD_S = round(T_BURN_S / 2.0, 3)

TABLES = [  # (table, V_co [fps], t [s])
    ("9.1", 5500, 1865.0),
    ("9.2", 5600, 2261.0),
]
# The file's own row (the others by --set): alpha_co 4 deg, alpha_1 -5 deg.
ALPHA_CO, ALPHA_1 = 4, -5


def text(table, v_co, t, alpha_co, alpha_1):
    name = f"emergency_launch_{v_co}"
    withheld = "\n# (Table 9.2's values are withheld from our copy of R-446: these runs report ours.)" if table == "9.2" else ""
    return f"""# R-446 9.2.2, Table {table}: emergency launch with the CSM not visible.{withheld}
# V_co = {v_co} fps, Delta V_1 = 200 fps at t = {t:.0f} s; this file's row alpha_co = {alpha_co} deg,
# alpha_1 = {alpha_1:+d} deg, the others by --set sim.lem.injection.flight_path_deg=A --set
# lem.backup_gn.alpha_1_deg=B (Table 9.1's layout: alpha_co 8 with alpha_1 0; 7 .. 0 with -5, +5).
# Written by tools/proto/emergency_launch_scenarios.py (its docstring): the LEM at injection
# (H_co = 50,000 ft), the primary G&N failed (no LGC), the back-up G&N's Delta V_1 on the ascent
# engine centred on t: {M0_LB:.0f} lb at injection, T_b = {T_BURN_S:.3f} s, ignition {LEAD_S} s before t.
# summary.json `lem_emergency_launch` gives the table's columns (docs/emergency-launch.md).
name: r446_{name}
description: "R-446 Table {table}: emergency launch, V_co {v_co} fps (this file: alpha_co {alpha_co} deg, alpha_1 {alpha_1:+d} deg)"
seed: 1
duration_s: {t + 60.0:.1f}
log: {{periodic_every_n_frames: 100}}
sim:
  profile: r446
  csm: {{enabled: false}}   # not visible, and not needed: the LEM flies alone
  lem:
    initial: injection
    staged: true
    injection: {{altitude_ft: 50000.0, speed_fps: {v_co:.1f}, flight_path_deg: {alpha_co:.1f}}}
    mass: {{ascent_dry_lb: {DRY_LB:.1f}, ascent_propellant_lb: {PROP_LB:.1f}, rcs_propellant_lb: {RCS_LB:.1f}}}
    thrust_termination_sigma_fps: 0.0   # R-446 applies exactly 200 fps; its one stated error is alpha_1
lem:
  backup_gn: {{enabled: true, t_dv1_s: {t:.1f}, dv1_fps: 200.0, alpha_1_deg: {alpha_1:.1f}, ignition_lead_s: {LEAD_S}}}
""", name


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = os.path.join(here, "..", "..", "scenarios", "r446")
    print(f"ascent propellant {PROP_LB} lb, M0 {M0_LB} lb, T_b {T_BURN_S:.4f} s, lead {LEAD_S} s")
    for table, v_co, t in TABLES:
        body, name = text(table, v_co, t, ALPHA_CO, ALPHA_1)
        with open(os.path.join(out_dir, name + ".yaml"), "w") as f:
            f.write(body)
        print("wrote", name)


if __name__ == "__main__":
    main()
