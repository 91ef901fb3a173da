"""R-446 Sec. 9.3.3.1, Fig. 9.12: the CSM's catch-up orbit retrieval. Which retrieval orbits exist when
the CSM starts up to 10 minutes before its catch-up perilune C ("the CSM retrieval orbit could have
been initiated prior to the perilune Point C within a time interval of 10 minutes and still have kept
the total Delta V requirement below 455 fps"), and which of them a Fig. 5.7 walk from phi_start
340 deg can reach.

Independent of the bench's code: numpy and tools/proto/fig9_3_backup_abort.py's universal-variable
Kepler/Lambert, two-body on the r446 Moon (R 1741.6 km, mu 4.904e12 m^3/s^2), coplanar.

Geometry (R-446 9.3.3.1; scenarios/r446/retrieval_fig9_12.yaml builds the same): the LEM injected at
A (apolune, 80 nm) on the Hohmann descent to 50,000 ft, at its perilune B at t_B (a half period,
3492.70 s), then coasting on (its propulsion failed); the CSM on its 80 nm circle, 9.4 deg behind at
B (B'), where it injects on a Hohmann descent of perilune 50,000 ft (the bench's choice: R-446 prints
only "a Hohmann descent orbit" and that higher perilunes "at Point C higher than 8.3 nm" did not help);
C is that orbit's perilune, t_B later. At t1 = C - dt the CSM's Delta V1 takes it by Lambert to the
LEM's position at t1 + t_A; Delta V_T = Delta V1 + Delta V2 (R-446 8.2 / 5.4, the roles swapped:
the CSM maneuvers, the LEM's orbit is the target); the conic's perilune >= 4.6 nm ("the minimum
perilune altitude allowed by the aim point determination program"); Delta V_T <= 455 fps (9.3).

Part 1: the least Delta V_T over t_A in each family (phi 185-340 deg and 10-175 deg) for t1 = C - dt.
Part 2: the walk of Fig. 5.7 as docs/lgc-abort-targeting.md states it: Point 1's t_A is formed from
the target's angular rate at t1, t_A = (phi_start - theta_0) / omega (plus one revolution's time if not
positive), then steps of 1 deg / omega toward phi_stop while the trial's angle stays inside
(phi > phi_stop walking down); the first acceptable trial, then on while Delta V_T falls (0.1 fps
margin). The LEM near its apolune turns slower than its mean rate, so Point 1 from 340 deg carries it
past a revolution: the trial's angle wraps to a few degrees, outside the band, and the walk ends.

    /work/main/.venv/bin/python tools/proto/fig9_12_early_start.py [--check]

--check: exit 1 unless the findings printed at the end still stand.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fig9_3_backup_abort import MU, R_MOON, NM, FT, kepler, lambert, apsides, transfer_angle, golden_min  # noqa: E402

Z = np.array([0.0, 0.0, 1.0])
R_A, R_P = R_MOON + 80 * NM, R_MOON + 50000 * FT
V_APO = math.sqrt(2 * MU * R_P / (R_A * (R_A + R_P)))   # the Hohmann descent's apolune speed
V_CIRC = math.sqrt(MU / R_A)
T_HALF = math.pi * math.sqrt((0.5 * (R_A + R_P)) ** 3 / MU)
T_B, T_C = T_HALF, 2 * T_HALF
PERILUNE_NM, DVT_LIMIT = 4.6, 455.0
FAMILIES = {"185-340": (185.0, 340.0), "10-175": (10.0, 175.0)}
R446 = dict(dv1=101, ha=12.3, hp=4.6, d_alt=8.37, total=298)   # Fig. 9.12's text
# The bench's CMC search, recorded (summary.json csm_retrieval.aim_point, main 8baf86e): at C as
# configured (phi_start 340); at C - 600 s as configured (none), and with
# --set csm.cmc.retrieval.aim_point.search.phi_start_deg=320 (and lead_s 600 at C).
BENCH = {"C, 340": (161.9, 99.3, 216.4, 4.60), "C, 320": (186.6, 100.9, 200.3, 4.60),
         "C-600, 340": None, "C-600, 320": (228.6, 140.0, 233.4, 6.73)}


def states(t1):
    """(CSM r, v, LEM r, v) at t1 >= t_B: the LEM from A, the CSM after its catch-up injection at B'."""
    r_l0, v_l0 = np.array([-R_A, 0.0, 0.0]), np.array([0.0, -V_APO, 0.0])
    u0 = math.radians(-9.4) - V_CIRC / R_A * T_B      # 9.4 deg behind the LEM's perilune (+x) at t_B
    r_c0 = R_A * np.array([math.cos(u0), math.sin(u0), 0.0])
    v_c0 = V_CIRC * np.array([-math.sin(u0), math.cos(u0), 0.0])
    r_cb, v_cb = kepler(r_c0, v_c0, T_B)
    v_cb = v_cb / np.linalg.norm(v_cb) * V_APO          # the catch-up injection: horizontal, at apolune
    r_c, v_c = kepler(r_cb, v_cb, t1 - T_B)
    r_l, v_l = kepler(r_l0, v_l0, t1)
    return r_c, v_c, r_l, v_l


CATCH_UP_FPS = (V_CIRC - V_APO) / FT


def trial(st, t_a):
    r_c, v_c, r_l, v_l = st
    r_d, v_d = kepler(r_l, v_l, t_a)
    sol = lambert(r_c, r_d, t_a, Z)
    if sol is None:
        return None
    v1, v2 = sol
    hp, ha = apsides(r_c, v1)
    dv1, dv2 = np.linalg.norm(v1 - v_c) / FT, np.linalg.norm(v_d - v2) / FT
    return dict(t_a=t_a, phi=math.degrees(transfer_angle(r_c, r_d, Z)), dv1=dv1, dv2=dv2, dvt=dv1 + dv2,
                hp=hp, ha=ha, d_alt=(np.linalg.norm(r_d) - R_MOON) / NM)


def ok(tr, family=None, hp_min=PERILUNE_NM, dvt_max=DVT_LIMIT):
    if tr is None or tr["hp"] < hp_min or tr["dvt"] > dvt_max:
        return False
    if family is None:
        return True
    lo, hi = FAMILIES[family]
    return lo <= tr["phi"] <= hi


def least(st, family, hp_min=PERILUNE_NM):
    """Least Delta V_T over t_A (0-one LEM period, 10 s scan, golden section), inside the family."""
    f = lambda ta: (lambda tr: (tr["dvt"], tr) if ok(tr, family, hp_min) else (1e9, tr))(trial(st, ta))  # noqa: E731
    grid = np.arange(200.0, 2 * T_C / 2 + 1.0, 10.0)
    vals = [f(t)[0] for t in grid]
    i = int(np.argmin(vals))
    if vals[i] >= 1e9:
        return None
    v, tr = golden_min(f, grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)])
    return tr if v < 1e9 and v <= vals[i] else f(grid[i])[1]


def angular_rate(r, v):
    return np.linalg.norm(np.cross(r, v)) / np.dot(r, r)


def walk(st, phi_start, phi_stop, step_deg=1.0, margin=0.1):
    """The walk as docs/lgc-abort-targeting.md states it (see the docstring). (first trial, result)."""
    r_c, _, r_l, v_l = st
    omega = angular_rate(r_l, v_l)
    theta0 = math.degrees(transfer_angle(r_c, r_l, Z))     # the LEM's lead over the CSM at t1
    t_a = math.radians(phi_start - theta0) / omega
    if t_a <= 0:
        t_a += 2 * math.pi / omega
    dt = math.radians(step_deg) / omega * (-1 if phi_stop < phi_start else 1)
    first, best = None, None
    for _ in range(720):
        if t_a <= 0:
            break
        tr = trial(st, t_a)
        if tr is not None and first is None:
            first = tr
        if tr is not None:
            inside = tr["phi"] > phi_stop if dt < 0 else tr["phi"] < phi_stop
            if not inside:
                break
            if ok(tr):
                if best is None or tr["dvt"] < best["dvt"]:
                    best = tr
                elif tr["dvt"] > best["dvt"] + margin:
                    break
            elif best is not None:
                break
        t_a += dt
    return first, best, theta0, math.degrees(omega)


def row(tr):
    if tr is None:
        return "none within the limits"
    return ("phi %6.1f  dV1 %6.1f  dV2 %6.1f  dVT %6.1f  total %6.1f  h_p %5.2f  h_a %5.2f  D %5.2f nm"
            % (tr["phi"], tr["dv1"], tr["dv2"], tr["dvt"], tr["dvt"] + CATCH_UP_FPS, tr["hp"], tr["ha"], tr["d_alt"]))


def main(check=False):
    found = {}
    print("r446 Moon R %.1f km, mu %.4e; LEM 80 nm x 50,000 ft (half period %.2f s); CSM catch-up %.2f fps at B' "
          "(t %.1f s), C at %.1f s; limits: perilune %.1f nm, Delta V_T %.0f fps; total = catch-up + Delta V_T"
          % (R_MOON / 1e3, MU, T_HALF, CATCH_UP_FPS, T_B, T_C, PERILUNE_NM, DVT_LIMIT))
    print("\nPart 1. Least Delta V_T over t_A in each family, t1 = C - dt")
    res = {}
    for dt in (0, 120, 300, 600, 900, 1200):
        st = states(T_C - dt)
        for fam in FAMILIES:
            tr = least(st, fam)
            res[(dt, fam)] = tr
            print("  C - %4d s  %-7s  %s" % (dt, fam, row(tr)))
    c = res[(0, "185-340")]
    print("  R-446 at C: dV1 %d, h_a %.1f, h_p %.1f, D %.2f nm, total %d fps" % (R446["dv1"], R446["ha"], R446["hp"], R446["d_alt"], R446["total"]))
    found["c_185_family_is_r446"] = (abs(c["dv1"] - R446["dv1"]) <= 3 and abs(c["ha"] - R446["ha"]) <= 1 and
                                     abs(c["hp"] - R446["hp"]) <= 0.5 and abs(c["d_alt"] - R446["d_alt"]) <= 1 and
                                     abs(c["dvt"] + CATCH_UP_FPS - R446["total"]) <= 15)
    m = res[(0, "10-175")]
    found["c_mirror_is_bench"] = m is not None and abs(m["phi"] - BENCH["C, 340"][0]) < 3 and abs(m["dvt"] - BENCH["C, 340"][2]) < 5
    e = res[(600, "185-340")]
    found["c600_exists_185_family"] = e is not None and e["dvt"] + CATCH_UP_FPS < 455 and e["hp"] > PERILUNE_NM + 1
    found["c600_mirror_exists"] = res[(600, "10-175")] is not None
    found["c600_matches_bench_320"] = e is not None and abs(e["phi"] - BENCH["C-600, 320"][0]) < 2 and abs(e["dvt"] - BENCH["C-600, 320"][2]) < 3

    print("\nPart 2. The walk's first trial and its result (docs/lgc-abort-targeting.md's rule, 1 deg steps)")
    walks = {}
    for dt in (0, 300, 600):
        st = states(T_C - dt)
        for ps in (340.0, 330.0, 320.0):
            first, best, th0, om = walk(st, ps, 185.0)
            walks[(dt, ps)] = (first, best)
            print("  C - %3d s  phi_start %3.0f: theta_0 %5.2f deg, the LEM's rate %.5f deg/s; Point 1 t_A %6.0f s lands at "
                  "phi %6.1f deg -> %s" % (dt, ps, th0, om, first["t_a"], first["phi"],
                                          "ends at once" if best is None and first["phi"] < 185 else row(best)))
        first, mirror, th0, om = walk(st, 10.0, 175.0)
        walks[(dt, 10.0)] = (first, mirror)
        print("  C - %3d s  mirror 10 -> 175: Point 1 t_A %6.0f s (%s) lands at phi %5.1f deg -> %s"
              % (dt, first["t_a"], "theta_0 > 10 deg: one more revolution" if th0 > 10.0 else "theta_0 < 10 deg",
                 first["phi"], row(mirror)))
    found["walk340_wraps"] = all(walks[(dt, 340.0)][0]["phi"] < 20 and walks[(dt, 340.0)][1] is None for dt in (0, 300, 600))
    found["walk320_finds"] = all(walks[(dt, 320.0)][1] is not None for dt in (0, 300, 600))
    found["mirror_walk_late_before_c"] = (walks[(0, 10.0)][1] is not None and walks[(600, 10.0)][1] is None
                                          and walks[(600, 10.0)][0]["t_a"] > 2 * T_HALF)
    print("  (the bench's CMC, recorded: at C phi_start 340 %s; 320 %s; at C - 600 s 340 none, 320 %s: phi, dV1, dVT, h_p)"
          % (BENCH["C, 340"], BENCH["C, 320"], BENCH["C-600, 320"]))

    print("\nFindings: " + ", ".join("%s %s" % (k, "yes" if v else "NO") for k, v in found.items()))
    if check:
        good = all(found.values())
        print("fig9_12 early start: " + ("ok" if good else "finding moved"))
        return 0 if good else 1
    return 0


if __name__ == "__main__":
    sys.exit(main(check="--check" in sys.argv[1:]))
