"""R-446 Sec. 9.2.3.1, Figs. 9.3 and 9.4: aborts from the landing under the LEM back-up G&N, the
first midcourse correction Delta V1 computed by the CSM ("the aim point minimum Delta V,
two-impulse program (Section 5.4)"). Which choice of (t_phi1, t_A) reproduces R-446's rows?

Independent of the bench's code: numpy, a universal-variable Kepler and a universal-variable
Lambert written here, two-body on the r446 Moon (R 1741.6 km, mu 4.904e12 m^3/s^2).

Geometry (the bench's conventions of Table 9.1, docs/emergency-launch.md): the LEM injected at
H_co = 50,000 ft, V_co = 5,500 fps, alpha_co above the local horizontal, prograde in the CSM's
plane (MCI x-y, +z normal); INCL turns the velocity's horizontal part by INCL about the radius
(out of the CSM's plane; the injection point is in it). The CSM circular at 80 nm, theta_0 ahead
of the LEM (positive) or behind (negative) at injection. Delta V1 at t1 after injection (R-446's
t_phi1) takes the LEM on the Lambert conic to the CSM's position at t1 + t_A; Delta V2 there is
the velocity difference; Delta V_T = Delta V1 + Delta V2. phi_1 is the central angle from the
injection point to the Delta V1 point, phi_2 from the Delta V1 point to the intercept (prograde).
HP2/HA2 are the transfer conic's perilune/apolune altitudes above R (even when the intercept
comes before its perilune).

    /work/main/.venv/bin/python tools/proto/fig9_3_backup_abort.py [--quick]
"""
import math
import sys

import numpy as np

R_MOON = 1741.6e3
MU = 4.904e12
FT = 0.3048
NM = 1852.0
FPS = FT
H_CO = 50000 * FT
V_CO = 5500 * FPS
R_CSM = R_MOON + 80 * NM
W_CSM = math.sqrt(MU / R_CSM**3)  # rad/s
T_CSM = 2 * math.pi / W_CSM

# R-446's rows: alpha_co, INCL, HP1, HA1, phi1, t_phi1, dV1, HP2, HA2, phi2, dVT
FIG93 = [
    (0, 0, 8.2, 21, 43, 780, 146, 8.6, 125, 241, 450),
    (3, 0, 3.5, 65, 62, 1200, 126, 2.5, 92, 140, 275),
    (6, 0, -8.5, 115, 59, 1200, 270, 5.4, 107, 313, 408),
    (6, 2, -8.4, 116, 31, 600, 431, 1.5, 81, 52, 563),
]
FIG94 = [
    (0, 0, 8.2, 21, 75, 1380, 96, 9.7, 80, 159, 189),
    (3, 0, -35, 65, 121, 2400, 130, 39.5, 80, 267, 184),
    (6, 0, -85, 115, 40, 800, 506, 33.8, 80, 327, 568),
    (6, 2, -84, 116, 59, 1200, 286, 15, 109, 311, 578),
]
FIGS = [("9.3", 1.4, FIG93), ("9.4", 13.9, FIG94)]
COLS = ["HP1", "HA1", "phi1", "t1", "dV1", "HP2", "HA2", "phi2", "dVT"]


# ---------------------------------------------------------------- two-body
def stumpff(z):
    if z > 1e-8:
        s = math.sqrt(z)
        return (1 - math.cos(s)) / z, (s - math.sin(s)) / (s**3)
    if z < -1e-8:
        s = math.sqrt(-z)
        return (math.cosh(s) - 1) / (-z), (math.sinh(s) - s) / (s**3)
    return 0.5 - z / 24 + z * z / 720, 1 / 6 - z / 120 + z * z / 5040


def kepler(r0, v0, dt, mu=MU):
    """Universal-variable Kepler: state after dt (Newton on chi), for gravitational parameter mu."""
    if dt == 0:
        return r0.copy(), v0.copy()
    rn = np.linalg.norm(r0)
    vr = np.dot(r0, v0) / rn
    alpha = 2 / rn - np.dot(v0, v0) / mu
    sm = math.sqrt(mu)
    chi = sm * abs(alpha) * dt if alpha > 0 else sm * dt / rn
    for _ in range(100):
        z = alpha * chi * chi
        c, s = stumpff(z)
        f = rn * vr / sm * chi * chi * c + (1 - alpha * rn) * chi**3 * s + rn * chi - sm * dt
        fp = rn * vr / sm * chi * (1 - z * s) + (1 - alpha * rn) * chi * chi * c + rn
        d = f / fp
        chi -= d
        if abs(d) < 1e-9:
            break
    z = alpha * chi * chi
    c, s = stumpff(z)
    f = 1 - chi * chi / rn * c
    g = dt - chi**3 / sm * s
    r = f * r0 + g * v0
    r1n = np.linalg.norm(r)
    fd = sm / (r1n * rn) * (alpha * chi**3 * s - chi)
    gd = 1 - chi * chi / r1n * c
    return r, fd * r0 + gd * v0


def golden_min(f, a, b, iterations=40):
    """Golden-section search of f(x) = (value, payload) on [a, b]: (value, payload) at the middle
    of the last interval."""
    g = (math.sqrt(5) - 1) / 2
    for _ in range(iterations):
        c, d = b - g * (b - a), a + g * (b - a)
        if f(c)[0] < f(d)[0]:
            b = d
        else:
            a = c
    return f(0.5 * (a + b))


def transfer_angle(r1, r2, n):
    """Central angle from r1 to r2 in the prograde sense about n, in [0, 2 pi)."""
    c = np.dot(r1, r2) / (np.linalg.norm(r1) * np.linalg.norm(r2))
    th = math.acos(max(-1.0, min(1.0, c)))
    if np.dot(np.cross(r1, r2), n) < 0:
        th = 2 * math.pi - th
    return th


def lambert(r1, r2, tof, n):
    """Zero-revolution universal-variable Lambert, prograde about n. Returns (v1, v2) or None."""
    r1n, r2n = np.linalg.norm(r1), np.linalg.norm(r2)
    th = transfer_angle(r1, r2, n)
    A = math.sin(th) * math.sqrt(r1n * r2n / (1 - math.cos(th)))
    if abs(A) < 1e-6:
        return None

    def y_of(z):
        c, s = stumpff(z)
        return r1n + r2n + A * (z * s - 1) / math.sqrt(c)

    def t_of(z):
        c, s = stumpff(z)
        y = y_of(z)
        if y < 0:
            return None
        return ((y / c) ** 1.5 * s + A * math.sqrt(y)) / math.sqrt(MU)

    lo, hi = -4 * math.pi**2, 4 * math.pi**2 * 0.9999
    if y_of(lo) < 0:  # (A > 0) y < 0 below some z: start just above its root
        a, b = lo, hi
        for _ in range(100):
            m = 0.5 * (a + b)
            if y_of(m) < 0:
                a = m
            else:
                b = m
        lo = b
    tl, th_ = t_of(lo), t_of(hi)
    if tl is None or th_ is None or not (tl <= tof <= th_):
        return None
    for _ in range(200):
        m = 0.5 * (lo + hi)
        tm = t_of(m)
        if tm is None or tm < tof:
            lo = m
        else:
            hi = m
        if hi - lo < 1e-12:
            break
    z = 0.5 * (lo + hi)
    y = y_of(z)
    f = 1 - y / r1n
    g = A * math.sqrt(y / MU)
    gd = 1 - y / r2n
    v1 = (r2 - f * r1) / g
    v2 = (gd * r2 - r1) / g
    return v1, v2


def apsides(r, v):
    """Perilune and apolune altitudes above R [nm] of the conic through (r, v)."""
    rn = np.linalg.norm(r)
    e_vec = ((np.dot(v, v) - MU / rn) * r - np.dot(r, v) * v) / MU
    e = np.linalg.norm(e_vec)
    a = 1 / (2 / rn - np.dot(v, v) / MU)
    return (a * (1 - e) - R_MOON) / NM, (a * (1 + e) - R_MOON) / NM


# ---------------------------------------------------------------- the case
Z = np.array([0.0, 0.0, 1.0])


INCL_READING = "added"  # "added": V_co cos(alpha) tan(INCL) out of the plane; "rotated": |V| = V_co


def injection(alpha_deg, incl_deg, reading=None):
    """The LEM at injection. INCL "added" (default): the in-plane velocity is the nominal V_co at
    alpha_co and an out-of-plane component V_co cos(alpha_co) tan(INCL) is added (R-446: "a 2
    degree out-of-plane velocity component"); "rotated": the velocity's horizontal part turned by
    INCL about the radius, |V| = V_co. R-446's H_P1/H_A1 decide (see main)."""
    reading = reading or INCL_READING
    r = np.array([R_MOON + H_CO, 0.0, 0.0])
    a, i = math.radians(alpha_deg), math.radians(incl_deg)
    if reading == "added":
        v = V_CO * np.array([math.sin(a), math.cos(a), math.cos(a) * math.tan(i)])
    else:
        v = V_CO * np.array([math.sin(a), math.cos(a) * math.cos(i), math.cos(a) * math.sin(i)])
    return r, v


def csm_at(theta0_deg, t):
    u = math.radians(theta0_deg) + W_CSM * t
    return (R_CSM * np.array([math.cos(u), math.sin(u), 0.0]),
            R_CSM * W_CSM * np.array([-math.sin(u), math.cos(u), 0.0]))


class Case:
    def __init__(self, alpha, incl, theta0, reading=None):
        self.r0, self.v0 = injection(alpha, incl, reading)
        self.theta0 = theta0
        self._coast = {}

    def coast(self, t1):
        k = round(t1, 3)
        if k not in self._coast:
            self._coast[k] = kepler(self.r0, self.v0, t1)
        return self._coast[k]

    def trial(self, t1, ta):
        """Delta V1 at t1, intercept of the CSM at t1 + ta. Dict or None."""
        r1, v1m = self.coast(t1)
        if np.linalg.norm(r1) < R_MOON:  # the coast has hit the surface
            return None
        r2, v2c = csm_at(self.theta0, t1 + ta)
        sol = lambert(r1, r2, ta, Z)
        if sol is None:
            return None
        v1, v2 = sol
        dv1 = np.linalg.norm(v1 - v1m) / FPS
        dv2 = np.linalg.norm(v2 - v2c) / FPS
        hp, ha = apsides(r1, v1)
        # does the transfer pass its perilune before the intercept? (the perilune that matters)
        rdot1 = np.dot(r1, v1)
        rdot2 = np.dot(r2, v2)
        pass_per = rdot1 < 0 and rdot2 > 0 or (rdot1 < 0 and rdot2 < 0 and transfer_angle(r1, r2, Z) > math.pi)
        hmin = min(np.linalg.norm(r1), np.linalg.norm(r2)) / NM - R_MOON / NM
        if pass_per:
            hmin = min(hmin, hp)
        return dict(t1=t1, ta=ta, dV1=dv1, dV2=dv2, dVT=dv1 + dv2, HP2=hp, HA2=ha,
                    phi1=math.degrees(transfer_angle(self.r0, r1, Z)),
                    phi2=math.degrees(transfer_angle(r1, r2, Z)), hmin=hmin)


def lead_at(case, t1):
    """CSM's lead over the LEM (deg, in the CSM plane) at t1."""
    r1, _ = case.coast(t1)
    rc, _ = csm_at(case.theta0, t1)
    return math.degrees(transfer_angle(np.array([r1[0], r1[1], 0.0]), rc, Z))


def ta_for_phi2(case, t1, phi2_deg):
    """t_A for which the CSM reaches the point phi2 ahead of the LEM's t1 position (first pass)."""
    travel = (phi2_deg - lead_at(case, t1)) % 360.0
    return math.radians(travel) / W_CSM


def perilune_ok(tr, limit_nm, which):
    if limit_nm is None:
        return True
    h = tr["HP2"] if which == "conic" else tr["hmin"]
    return h >= limit_nm


def fmt(tr):
    return [tr["phi1"], tr["t1"], tr["dV1"], tr["HP2"], tr["HA2"], tr["phi2"], tr["dVT"]]


def min_over_ta(case, t1, limit_nm=None, which="conic", phi_lo=5.0, phi_hi=355.0, excl=5.0, dphi=1.0):
    """Least Delta V_T over t_A at a fixed t1 (a scan of phi_2 by dphi, refined by golden section)."""
    best = None
    cand = []
    for p in np.arange(phi_lo, phi_hi + 1e-9, dphi):
        if abs(p - 180.0) < excl:
            continue
        tr = case.trial(t1, ta_for_phi2(case, t1, p))
        if tr is None or not perilune_ok(tr, limit_nm, which):
            continue
        cand.append(tr)
        if best is None or tr["dVT"] < best["dVT"]:
            best = tr
    if best is None:
        return None
    # refine around the best in t_A
    ta0 = best["ta"]
    step = math.radians(dphi) / W_CSM
    a, b = ta0 - step, ta0 + step

    def f(ta):
        tr = case.trial(t1, ta)
        if tr is None or not perilune_ok(tr, limit_nm, which) or abs(tr["phi2"] - 180) < excl:
            return 1e9, None
        return tr["dVT"], tr

    v, tr = golden_min(f, a, b)
    if tr is not None and v < best["dVT"]:
        best = tr
    return best


def walk(case, t1, phi_start, phi_stop, step=1.0, limit_nm=None, which="conic", margin=0.1):
    """Fig. 5.6/5.7's walk (abort_aimpoint.hpp): t_A from phi_start toward phi_stop in steps of CSM
    travel; the first acceptable trial, then on while Delta V_T falls (a rise within margin is a
    flat step); the first local minimum. Returns the best trial or None."""
    down = phi_stop < phi_start
    ta = ta_for_phi2(case, t1, phi_start)
    dt = math.radians(step) / W_CSM * (-1 if down else 1)
    best, prev_ok = None, False
    while True:
        tr = case.trial(t1, ta)
        if tr is None:
            ta += dt
            if ta <= 0:
                break
            continue
        if (down and tr["phi2"] < phi_stop) or (not down and tr["phi2"] > phi_stop):
            break
        ok = perilune_ok(tr, limit_nm, which) and abs(tr["phi2"] - 180) >= 5
        if ok:
            if best is None or tr["dVT"] < best["dVT"]:
                best = tr
            elif tr["dVT"] > best["dVT"] + margin:
                break
        elif best is not None:
            break
        ta += dt
        if ta <= 0:
            break
    return best


def global_min(case, t1_grid, limit_nm=None, which="conic", dphi=2.0):
    best = None
    for t1 in t1_grid:
        tr = min_over_ta(case, t1, limit_nm, which, dphi=dphi)
        if tr is not None and (best is None or tr["dVT"] < best["dVT"]):
            best = tr
    return best


PERILUNE_NM = 50000 * FT / NM  # R-446 9.2.3: not below 50,000 ft after Delta V1
BUDGET = 630.0                 # R-446 9.2.3: Delta V_T within 630 fps
TOL = dict(phi1=1.0, t1=60.0, dV1=15.0, HP2=1.0, HA2=1.0, phi2=5.0, dVT=15.0)
KEYS = ["phi1", "t1", "dV1", "HP2", "HA2", "phi2", "dVT"]
# Fig. 9.3's H_P column read with the decimal point restored (the same injections as Fig. 9.4's
# rows print -35, -85, -84 for its 3.5, -8.5, -8.4; its H_P2 2.5, 5.4, 1.5 would break the 50,000 ft
# = 8.2 nm perilune limit R-446 states). Used only in the "cells within tolerance" count, beside
# the count on the print.
HP2_READ = {("9.3", 3, 0): 25.0, ("9.3", 6, 0): 54.0, ("9.3", 6, 2): 15.0}


def ref_dict(row):
    alpha, incl, hp1, ha1, phi1, t1, dv1, hp2, ha2, phi2, dvt = row
    return dict(phi1=phi1, t1=t1, dV1=dv1, HP2=hp2, HA2=ha2, phi2=phi2, dVT=dvt)


def agree(tr, ref, keys=KEYS):
    """The cells of tr within the tolerances of R-446's (phi2 modulo 360)."""
    ok = []
    for k in keys:
        d = tr[k] - ref[k]
        if k == "phi2":
            d = (d + 180.0) % 360.0 - 180.0
        ok.append(abs(d) <= TOL[k])
    return ok


def line(label, tr, ref):
    if tr is None:
        return f"  {label:<46s} none"
    s = f"  {label:<46s}"
    for k, ok in zip(KEYS, agree(tr, ref)):
        s += f"{tr[k]:8.1f}{' ' if ok else '*'}"
    return s


def t_a_min(case, t1, limit=PERILUNE_NM, dphi=1.0):
    tr = min_over_ta(case, t1, limit, dphi=dphi)
    return tr if tr is not None and tr["dVT"] <= BUDGET else None


def over_t1(case, grid, limit=PERILUNE_NM, dphi=2.0):
    out = []
    for t1 in grid:
        tr = t_a_min(case, t1, limit, dphi)
        if tr is not None:
            out.append(tr)
    return out


def main():
    quick = "--quick" in sys.argv
    print(f"r446 Moon: R {R_MOON/1e3} km, mu {MU:.4e}; CSM 80 nm circular: period {T_CSM:.1f} s, "
          f"{math.degrees(W_CSM):.5f} deg/s")
    print("A '*' marks a cell outside the tolerance of R-446's (phi1 1 deg, t1 60 s, Delta V 15 fps, "
          "heights 1 nm, phi2 5 deg).")
    print("Perilune limit 50,000 ft and the 630 fps budget on every search unless the label says other.")
    hdr = "  " + " " * 46 + "".join(f"{k:>8s} " for k in KEYS)
    summary = []
    grid60 = np.arange(600.0, 3601.0, 60.0)
    for fig, theta0_abs, rows in FIGS:
        for row in rows:
            alpha, incl = row[0], row[1]
            ref = ref_dict(row)
            print(f"\nFig. {fig}  alpha_co {alpha}  INCL {incl}  theta_0 {theta0_abs}")
            for reading in (("added", "rotated") if incl else ("added",)):
                c0 = Case(alpha, incl, theta0_abs, reading)
                hp, ha = apsides(c0.r0, c0.v0)
                print(f"  injection orbit H_P1/H_A1 ({reading if incl else 'in plane'}): ours {hp:.2f} / {ha:.2f} nm, "
                      f"R-446 {row[2]} / {row[3]}")
            print(hdr)
            print("  " + f"{'R-446':<46s}" + "".join(f"{ref[k]:8.1f} " for k in KEYS))
            res = {}
            for sgn in (+1, -1):
                case = Case(alpha, incl, sgn * theta0_abs)
                tr = case.trial(row[5], ta_for_phi2(case, row[5], row[9]))
                lab = f"R-446's (t1, phi2), CSM {'ahead' if sgn > 0 else 'behind'}"
                print(line(lab, tr, ref))
                res[lab] = tr
            case = Case(alpha, incl, +theta0_abs)
            for lim, name in ((None, "none"), (0.0, "0 ft"), (30000 * FT / NM, "30,000 ft"), (PERILUNE_NM, "50,000 ft")):
                tr = t_a_min(case, row[5], lim)
                lab = f"least dVT over t_A at R-446 t1, H_P2 {name}"
                print(line(lab, tr, ref))
                res[lab] = tr
            for ps, pe in ((340.0, 185.0), (10.0, 175.0)):
                tr = walk(case, row[5], ps, pe, limit_nm=PERILUNE_NM)
                lab = f"Fig. 5.6 walk {ps:.0f}->{pe:.0f} at R-446 t1"
                print(line(lab, tr, ref))
                res[lab] = tr
            if not quick:
                for lim, name in ((PERILUNE_NM, "H_P2 50,000 ft"), (None, "no H_P2 limit")):
                    curve = over_t1(case, grid60, lim)
                    tr = min(curve, key=lambda t: t["dVT"]) if curve else None
                    lab = f"least dVT over (t1 60 s grid, t_A), {name}"
                    print(line(lab, tr, ref))
                    res[lab] = tr
                curve = over_t1(case, grid60)
                for g in (100.0, 200.0, 600.0):
                    sub = [t for t in over_t1(case, np.arange(600.0, 3601.0, g))]
                    tr = min(sub, key=lambda t: t["dVT"]) if sub else None
                    lab = f"least dVT over (t1 {g:.0f} s grid, t_A)"
                    print(line(lab, tr, ref))
                    res[lab] = tr
                for cap in (630.0, 610.0):
                    tr = next((t for t in curve if t["dVT"] <= cap), None)
                    lab = f"earliest t1 (60 s grid) with dVT <= {cap:.0f}"
                    print(line(lab, tr, ref))
                    res[lab] = tr
                print("  least dVT over t_A against t1 (60 s grid): " +
                      " ".join(f"{t['t1']:.0f}:{t['dVT']:.0f}" for t in curve[::3]))
            summary.append(((fig, alpha, incl), ref, res))
    # which criterion reproduces which row: cells within tolerance (t1 excluded where it is R-446's)
    print("\nCells within tolerance per criterion (of phi1, dV1, HP2, HA2, phi2, dVT; and t1 where the "
          "criterion chooses it); HP2 as printed / with Fig. 9.3's decimal point restored")
    labels = list(summary[0][2].keys())
    for lab in labels:
        cells = []
        for key, ref, res in summary:
            tr = res.get(lab)
            if tr is None:
                cells.append("  -  ")
                continue
            keys = [k for k in KEYS if k != "t1" or "over (t1" in lab or "earliest" in lab]
            n = sum(agree(tr, ref, keys))
            ref2 = dict(ref, HP2=HP2_READ.get(key, ref["HP2"]))
            n2 = sum(agree(tr, ref2, keys))
            cells.append(f"{n}/{n2}:{len(keys)}")
        print(f"  {lab:<46s} " + " ".join(f"{c:>7s}" for c in cells))
    print("  (rows: " + ", ".join(f"{k[0]} a{k[1]} i{k[2]}" for k, _, _ in summary) + ")")


if __name__ == "__main__":
    main()
