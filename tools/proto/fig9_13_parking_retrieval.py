"""R-446 Sec. 9.3.3.3, Fig. 9.13: the CSM's retrieval of the LEM in a low parking orbit. The
initial states of scenarios/r446/retrieval_fig9_13.yaml and what two-body conics give for them.

Independent of the bench's code: numpy and tools/proto/fig9_3_backup_abort.py's universal-variable
Kepler and Lambert (written there), two-body on the r446 Moon (R 1741.6 km, mu 4.904e12 m^3/s^2).

Geometry (R-446's text; the rest ours, said where):
- the CSM on its 80 nm circular orbit in the MCI x-y plane, +z normal (the bench's convention);
- the LEM on a 15.2 nm x 3.4 nm orbit inclined 2 deg to it, its ascending node on +x;
- at Point 1 (t1) the CSM is 109 deg before the node and the LEM 8.5 deg behind the CSM (the
  angle of its position projected into the CSM's plane);
- the LEM's argument of perilune is not in R-446. Ours: the LEM is at 15.1 nm, the altitude of
  R-446's terminal rendezvous, at 13 deg beyond the node, where R-446's retrieval orbit meets it,
  chosen so that the minimum-Delta V_T transfer from Point 1 has R-446's perilune, 3400 ft: the
  LEM's true anomaly is 194.4 deg at 13 deg beyond the node (--f). The intercept's angle from the
  node, the LEM's altitude there and Delta V1 are then outputs: at --f 170 .. 210 the minimum lies
  12.3 .. 13.2 deg beyond the node at 14.4 .. 15.2 nm with Delta V1 119.5 .. 122.5 fps, while its
  perilune runs from 25,700 ft to below the surface (the one figure the LEM's orientation moves);
- the states at t = 0 are those at t1 carried back t1 by Kepler.

Then the minimum Delta V_T = |Delta V1| + |Delta V2| over the intercept time from Point 1 (the
8.2 criterion, the two-impulse transfer to the LEM's position), each with its transfer's
perilune, the intercept's angle from the node and the LEM's altitude there.

    /work/main/.venv/bin/python tools/proto/fig9_13_parking_retrieval.py [--t1 600] [--f 170]
"""
import argparse
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fig9_3_backup_abort import MU, R_MOON, NM, FT, kepler, lambert, apsides  # noqa: E402

D2R = math.pi / 180


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def lem_orbit(f_at_13_deg):
    rp, ra = R_MOON + 3.4 * NM, R_MOON + 15.2 * NM
    a = (rp + ra) / 2
    e = (ra - rp) / (ra + rp)
    p = a * (1 - e * e)
    w = (13.0 - f_at_13_deg) * D2R  # argument of perilune from the node

    def at_u(u):
        f = u - w
        r = p / (1 + e * math.cos(f))
        h = math.sqrt(MU * p)
        vr, vt = MU / h * e * math.sin(f), h / r
        pos = np.array([r * math.cos(u), r * math.sin(u), 0.0])
        vel = np.array([vr * math.cos(u) - vt * math.sin(u), vr * math.sin(u) + vt * math.cos(u), 0.0])
        m = rot_x(2.0 * D2R)
        return m @ pos, m @ vel

    return at_u, a, e, w


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--t1", type=float, default=600.0)
    ap.add_argument("--f", type=float, default=194.4)
    args = ap.parse_args()
    rc = R_MOON + 80 * NM
    vc = math.sqrt(MU / rc)
    lam = -109 * D2R
    r_c1 = np.array([rc * math.cos(lam), rc * math.sin(lam), 0.0])
    v_c1 = np.array([-vc * math.sin(lam), vc * math.cos(lam), 0.0])
    at_u, a, e, w = lem_orbit(args.f)

    def lag(u):  # the LEM's angle behind the CSM, projected into the CSM's plane
        r, _ = at_u(u)
        return math.degrees(lam - math.atan2(r[1], r[0]))

    lo, hi = lam - 20 * D2R, lam
    for _ in range(100):
        m = 0.5 * (lo + hi)
        if lag(m) > 8.5:
            lo = m
        else:
            hi = m
    u1 = 0.5 * (lo + hi)
    r_l1, v_l1 = at_u(u1)
    print(f"Point 1: LEM u {math.degrees(u1):.4f} deg (8.5 deg behind), argument of perilune {math.degrees(w):.2f} deg, "
          f"range {np.linalg.norm(r_l1 - r_c1) / NM:.2f} nm")
    r_c0, v_c0 = kepler(r_c1, v_c1, -args.t1)
    r_l0, v_l0 = kepler(r_l1, v_l1, -args.t1)
    fmt = lambda x: ", ".join(f"{c:.6f}" for c in x)  # noqa: E731
    print(f"t = 0 (t1 = {args.t1:.1f} s):\n  CSM r [{fmt(r_c0)}] v [{fmt(v_c0)}]\n  LEM r [{fmt(r_l0)}] v [{fmt(v_l0)}]")
    down = -r_l0 / np.linalg.norm(r_l0)
    print(f"  the CMC's LEM load (10 fps radial, towards the Moon) v [{fmt(v_l0 + 10 * FT * down)}]")
    print(f"  range {np.linalg.norm(r_l0 - r_c0) / NM:.2f} nm; LEM period {2 * math.pi * math.sqrt(a ** 3 / MU):.1f} s, "
          f"CSM {2 * math.pi * math.sqrt(rc ** 3 / MU):.1f} s")
    n = np.cross(r_l1, v_l1)
    n /= np.linalg.norm(n)
    best = None
    print("t_A (s)  phi (deg)  u_int (deg)  h_LEM (nm)  dV1  dV2  dVT (fps)  perilune (ft)")
    for ta in np.arange(600.0, 4000.0, 2.0):
        r_l2, v_l2 = kepler(r_l1, v_l1, ta)
        sol = lambert(r_c1, r_l2, ta, n)
        if sol is None:
            continue
        v1, v2 = sol
        dv1 = np.linalg.norm(v1 - v_c1) / FT
        dv2 = np.linalg.norm(v_l2 - v2) / FT
        hp, _ = apsides(r_c1, v1)
        # the intercept's angle from the node (+x) in the LEM's plane
        x_node = np.array([1.0, 0.0, 0.0])
        u_int = math.degrees(math.atan2(np.dot(np.cross(x_node, r_l2), n), np.dot(x_node, r_l2)))
        phi = math.degrees(math.atan2(np.dot(np.cross(r_c1, r_l2), n), np.dot(r_c1, r_l2))) % 360
        row = (ta, phi, u_int, (np.linalg.norm(r_l2) - R_MOON) / NM, dv1, dv2, dv1 + dv2, hp * NM / FT)
        if best is None or row[6] < best[6]:
            best = row
        if int(ta) % 200 == 0 or abs(ta - 2412) < 1:
            print("%7.0f %9.2f %10.2f %10.2f %6.1f %6.1f %6.1f %10.0f" % row)
    print("minimum: t_A %.0f s phi %.2f deg, %.2f deg beyond the node at %.2f nm; dV1 %.1f dV2 %.1f dVT %.1f fps; perilune %.0f ft" % best)


if __name__ == "__main__":
    main()
