"""R-446 Fig. 9.3, alpha_co 6 deg / INCL 2 deg: why phi_2 = 52 deg (and Delta V_T 563 fps)?

The exact two-body search (least Delta V_T over t_A at R-446's t_phi1 = 600 s, perilune after
Delta V1 >= 50,000 ft, Delta V_T <= 630 fps; R-446 9.2.3) finds phi_2 86 deg, 533.7 fps; R-446's
point, 52 deg, lies on that curve at 565.2 fps. This script tests the candidate explanations over
ALL eight rows of Figs. 9.3 and 9.4 (a rule counts only if it keeps the other rows reproduced).

Independent of the bench's code: numpy and the Kepler / Lambert / conic routines of the two other
prototypes (tools/proto/fig9_3_backup_abort.py, tools/proto/fig9_4_ha2_geometry.py), two-body on
the r446 Moon.

Part 1, R-446's printed numbers alone (no search, no t_phi1): a row's H_P1, H_A1 (the injection
orbit, in a plane INCL from the CSM's with its node at the injection point), phi_1 (the burn
point), phi_2 (the intercept on the CSM's 80 nm circle) and H_P2 fix the transfer conic in the
plane of the burn point and the intercept, so they fix the velocity before and after Delta V1 and
at the intercept: Delta V1 and Delta V2 follow. Each number is taken over its rounding interval
(Fig. 9.3's H_P1/H_P2 decimal misprints read as the registry reads them); the printed Delta V2 is
Delta V_T - Delta V1, +/- 1 fps.

Part 2, the rules at R-446's own t_phi1 on every row: the search on the exact 3-D state; on the
LEM's state with its out-of-plane part dropped (a coplanar search, as a plane change done apart
from the two burns would give); on the position projected into the CSM's plane (R-446 7.4's
technique); the CSM behind; INCL read as a turned velocity; the least Delta V1; the least Delta V2;
the earliest intercept within the limits; the first acceptable trial of Fig. 5.6's sequencer
walking t_A down; a cap on t_A. Cells: R-446 / ours, '*' outside the tolerance (phi_2 5 deg,
Delta V 15 fps, heights 1 nm, H_P2 with the misprint read).

Part 3, the out-of-plane state the search would have to see: the LEM's out-of-plane position and
velocity at t_phi1 scaled by (kz, kv), for the two INCL rows.

Part 4, tracking along the transfer (range, line of sight past the Moon) at 52 and 86 deg.

    /work/main/.venv/bin/python tools/proto/fig9_3_incl_phi2.py [--check]

--check: exits 1 unless the findings still stand (parts 1, 3 and the first two rules of part 2;
about 40 s; the whole run about 100 s).
"""
import itertools
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import fig9_3_backup_abort as fb  # noqa: E402  (Kepler, Lambert, injection, CSM: numpy, no bench code)
import fig9_4_ha2_geometry as fg  # noqa: E402  (the printed rows, rounding, conics: math only)

R_MOON, MU, NM, FT = fb.R_MOON, fb.MU, fb.NM, fb.FT
R_CSM = fb.R_CSM
Z = fb.Z
PERILUNE_NM, BUDGET = fb.PERILUNE_NM, fb.BUDGET

# (fig, theta_0, row of fb, printed strings of fg, H_P1 read, H_P2 read)
ROWS = []
for fig, th0, rows, srows in (("9.3", 1.4, fb.FIG93, fg.FIG93), ("9.4", 13.9, fb.FIG94, fg.FIG94)):
    for row, srow in zip(rows, srows):
        hp1, hp2 = srow[2], srow[7]
        if fig == "9.3" and row[0] != 0:  # the decimal-point misprints (registry fig9_3.*.h_p1_nm, h_p2_nm)
            hp1 = {3: "-35", 6: "-85"}[row[0]] if row[1] == 0 else "-84"
            hp2 = {(3, 0): "25", (6, 0): "54", (6, 2): "15"}[(row[0], row[1])]
        ROWS.append((fig, th0, row, srow, hp1, hp2))
NAMES = [f"{f} ({r[0]},{r[1]})" for f, _, r, _, _, _ in ROWS]
INCL_ROWS = [i for i, x in enumerate(ROWS) if x[2][1] != 0]  # Fig. 9.3 (6,2), Fig. 9.4 (6,2)
ROW93, ROW94 = INCL_ROWS


# ------------------------------------------------------------- part 1: the printed split
def transfer_conic(r1, hp2, dth, ha2_target):
    """(p, e, w) of the conics with perilune hp2 through r1 (anomaly -w) and dth on the CSM's radius;
    the root nearest the printed H_A2 (as fg.implied_ha2, keeping the conic)."""
    rp, u1, u2 = R_MOON + hp2 * NM, 1 / r1, 1 / R_CSM

    def res(w):
        den = u1 * rp - math.cos(w)
        if abs(den) < 1e-12:
            return None
        e = (1 - u1 * rp) / den
        if not 0 <= e < 1:
            return None
        p = rp * (1 + e)
        return u2 * p - (1 + e * math.cos(dth - w)), (p, e, w)

    sols, n, prev = [], 3600, res(0.0)
    for k in range(1, n + 1):
        w = 2 * math.pi * k / n
        cur = res(w)
        if prev and cur and prev[0] * cur[0] <= 0:
            lo, hi, flo = 2 * math.pi * (k - 1) / n, w, prev[0]
            for _ in range(60):
                m = 0.5 * (lo + hi)
                fm = res(m)
                if fm is None:
                    break
                if fm[0] * flo <= 0:
                    hi = m
                else:
                    lo, flo = m, fm[0]
            sols.append(res(0.5 * (lo + hi))[1])
        prev = cur
    if not sols:
        return None
    return min(sols, key=lambda s: abs(s[0] / (1 - s[1]) - R_MOON - ha2_target * NM))


def implied_split(alpha, incl_deg, hp1, ha1, phi1, hp2, phi2, ha2_target):
    """Delta V1, Delta V2 [fps] and H_A2 [nm] that the row's geometry implies."""
    a, e, p = fg.conic(hp1, ha1)
    nu0 = fg.injection_anomaly(p, e, alpha)
    if nu0 is None:
        return None
    u = math.radians(phi1)
    r1, vr, vh = fg.state_at(p, e, nu0 + u)
    i = math.radians(incl_deg)
    ex, ey = np.array([1.0, 0, 0]), np.array([0, math.cos(i), math.sin(i)])  # node at injection
    rhat = math.cos(u) * ex + math.sin(u) * ey
    that = -math.sin(u) * ex + math.cos(u) * ey
    R1, Vm = r1 * rhat, vr * rhat + vh * that

    def ang(w):  # the prograde 3-D central angle from the burn point to the CSM's circle at w
        q = np.array([math.cos(w), math.sin(w), 0.0])
        cr = np.cross(rhat, q)
        th = math.atan2(np.linalg.norm(cr), np.dot(rhat, q))
        return th if cr[2] >= 0 else 2 * math.pi - th

    w0, dth = u + math.radians(phi2), math.radians(phi2)
    for _ in range(50):
        d = (ang(w0) - dth + math.pi) % (2 * math.pi) - math.pi
        w0 -= d
        if abs(d) < 1e-13:
            break
    q = np.array([math.cos(w0), math.sin(w0), 0.0])
    sol = transfer_conic(r1, hp2, dth, ha2_target)
    if sol is None:
        return None
    pt, et, wt = sol
    n = np.cross(R1, R_CSM * q)
    n = (n if dth < math.pi else -n) / np.linalg.norm(n)

    def vel(rh, nu):
        k = math.sqrt(MU / pt)
        return k * et * math.sin(nu) * rh + k * (1 + et * math.cos(nu)) * np.cross(n, rh)

    vc = math.sqrt(MU / R_CSM) * np.array([-math.sin(w0), math.cos(w0), 0.0])
    dv1 = np.linalg.norm(vel(rhat, -wt) - Vm) / FT
    dv2 = np.linalg.norm(vc - vel(q, dth - wt)) / FT
    return dv1, dv2, (pt / (1 - et) - R_MOON) / NM


def split_row(k):
    fig, _, row, srow, hp1, hp2 = ROWS[k]
    keys = [hp1, srow[3], srow[4], hp2, srow[9]]
    grids = [[lo + (hi - lo) * j / 2 for j in range(3)] for _, lo, hi in map(fg.interval, keys)]
    out = [x for x in (implied_split(row[0], row[1], *v[:4], v[4], row[8]) for v in itertools.product(*grids)) if x]
    mid = implied_split(row[0], row[1], *[float(x) for x in keys], row[8])
    lo = [min(o[j] for o in out) for j in range(3)]
    hi = [max(o[j] for o in out) for j in range(3)]
    dv1, dvt = row[6], row[10]
    off1 = max(lo[0] - (dv1 + 0.5), (dv1 - 0.5) - hi[0], 0.0)
    off2 = max(lo[1] - (dvt - dv1 + 1), (dvt - dv1 - 1) - hi[1], 0.0)
    return dict(mid=mid, lo=lo, hi=hi, off1=off1, off2=off2)


# ------------------------------------------------------------- part 2: the rules
class Row:
    """One row's case with the options a rule needs."""

    def __init__(self, k, sign=+1, reading="added", kz=1.0, kv=1.0, proj_pos=False):
        fig, th0, row, _, _, _ = ROWS[k]
        self.k, self.row, self.fig = k, row, fig
        self.case = fb.Case(row[0], row[1], sign * th0, reading)
        self.t1 = row[5]
        self.kz, self.kv, self.proj_pos = kz, kv, proj_pos

    def states(self):
        r1, v1 = self.case.coast(self.t1)
        rs, vs = r1.copy(), v1.copy()  # the state the search sees
        rs[2] *= self.kz
        vs[2] *= self.kv
        if self.proj_pos:
            rs[2] = 0.0
        return (r1, v1), (rs, vs)

    def eval(self, ta):
        """(search's own trial, the exact 3-D trial at the same aim point) or None."""
        (r1, v1), (rs, vs) = self.states()
        r2, v2c = fb.csm_at(self.case.theta0, self.t1 + ta)
        out = []
        for rr, vv in ((rs, vs), (r1, v1)):
            sol = fb.lambert(rr, r2, ta, Z)
            if sol is None:
                return None
            a, b = sol
            hp, ha = fb.apsides(rr, a)
            d1, d2 = np.linalg.norm(a - vv) / fb.FPS, np.linalg.norm(b - v2c) / fb.FPS
            out.append(dict(ta=ta, dV1=d1, dV2=d2, dVT=d1 + d2, HP2=hp, HA2=ha,
                            phi2=math.degrees(fb.transfer_angle(r1, r2, Z))))
        return out

    def ta(self, phi2):
        return fb.ta_for_phi2(self.case, self.t1, phi2)


def acceptable(s):
    return s["HP2"] >= PERILUNE_NM and s["dVT"] <= BUDGET and abs(s["phi2"] - 180) >= 5


def scan(rw, step=0.5):
    out = []
    for p in np.arange(5.0, 355.0 + 1e-9, step):
        if abs(p - 180) < 5:
            continue
        x = rw.eval(rw.ta(p))
        if x is not None:
            out.append(x)
    return out


def refine(rw, best, key, step=0.5):
    """Golden section in t_A around best (the search's own value of key)."""
    h = math.radians(step) / fb.W_CSM
    def f(ta):
        x = rw.eval(ta)
        return (x[0][key], x) if x is not None and acceptable(x[0]) else (1e9, None)

    v, x = fb.golden_min(f, best[0]["ta"] - h, best[0]["ta"] + h)
    return x if x is not None and v < best[0][key] else best


def least(rw, key="dVT", ta_cap=None):
    cand = [x for x in scan(rw) if acceptable(x[0]) and (ta_cap is None or x[0]["ta"] <= ta_cap)]
    if not cand:
        return None
    best = min(cand, key=lambda x: x[0][key])
    return best if ta_cap is not None else refine(rw, best, key)


def earliest(rw):
    """The smallest t_A with both checks met (the earliest intercept within the limits)."""
    cand = [x for x in scan(rw) if acceptable(x[0])]
    return min(cand, key=lambda x: x[0]["ta"]) if cand else None


def first_walking_down(rw):
    """Fig. 5.6's sequencer lowering t_A from the top of each family (175 and 355 deg): the first
    trial meeting both checks, the lower Delta V_T of the two families."""
    got = []
    for top, bottom in ((175.0, 5.0), (355.0, 185.0)):
        for p in np.arange(top, bottom - 1e-9, -0.5):
            x = rw.eval(rw.ta(p))
            if x is not None and acceptable(x[0]):
                got.append(x)
                break
    return min(got, key=lambda x: x[0]["dVT"]) if got else None


TOL = dict(phi2=5.0, dV1=15.0, dVT=15.0, HP2=1.0, HA2=1.0)
CELLS = ["phi2", "dV1", "dVT", "HP2", "HA2"]


def ref_of(k):
    _, _, row, _, _, hp2 = ROWS[k]
    return dict(phi2=row[9], dV1=row[6], dVT=row[10], HP2=float(hp2), HA2=row[8])


def within(x, k):
    ref = ref_of(k)
    ok = {}
    for c in CELLS:
        d = x[c] - ref[c]
        if c == "phi2":
            d = (d + 180) % 360 - 180
        ok[c] = abs(d) <= TOL[c]
    ok["HA2"] = ok["HA2"] or k == ROW94  # Fig. 9.4 (6,2)'s H_A2 109: R-446's own inconsistency (fig9_4_ha2_geometry)
    return ok


RULES = [
    ("least dVT, exact 3-D state (the bench's rule)", lambda k: least(Row(k))),
    ("least dVT, LEM's out-of-plane state dropped", lambda k: least(Row(k, kz=0.0, kv=0.0))),
    ("least dVT, position projected (R-446 7.4)", lambda k: least(Row(k, proj_pos=True))),
    ("least dVT, CSM behind (-theta_0)", lambda k: least(Row(k, sign=-1))),
    ("least dVT, INCL as a turned velocity", lambda k: least(Row(k, reading="rotated"))),
    ("least dV1 within the limits", lambda k: least(Row(k), key="dV1")),
    ("least dV2 within the limits", lambda k: least(Row(k), key="dV2")),
    ("earliest intercept within the limits", lambda k: earliest(Row(k))),
    ("first acceptable, t_A walked down", lambda k: first_walking_down(Row(k))),
]


def rule_table(verbose=True, rules=None):
    res = {}
    for name, f in (RULES if rules is None else RULES[:rules]):
        res[name] = [f(k) for k in range(len(ROWS))]
    # a cap on t_A: the one that puts Fig. 9.3 (6,2) at 52 deg
    if rules is None:
        cap = Row(ROW93).ta(52.5)
        res[f"least dVT, t_A <= {cap:.0f} s"] = [least(Row(k), ta_cap=cap) for k in range(len(ROWS))]
    if verbose:
        print("\nPart 2. The rules at R-446's t_phi1, every row: phi_2 / Delta V1 / Delta V_T / H_P2 / H_A2 of the")
        print("aim point each rule picks, evaluated on the exact 3-D trajectory (for a rule that searches on another")
        print("state, the search's own Delta V_T in brackets). '*' = outside the tolerance of R-446's cell.")
        print("  R-446:  " + " | ".join(f"{NAMES[k]} {r['phi2']:.0f}/{r['dV1']:.0f}/{r['dVT']:.0f}/{r['HP2']:g}/{r['HA2']:.0f}"
                                      for k in range(len(ROWS)) for r in [ref_of(k)]))
        for name, got in res.items():
            print(f"  {name}:")
            cells, n_ok = [], 0
            for k, x in enumerate(got):
                if x is None:
                    cells.append(f"{NAMES[k]} none")
                    continue
                ex, own = x[1], x[0]
                ok = within(ex, k)
                n_ok += all(ok.values())
                s = f"{NAMES[k]} " + "/".join(f"{ex[c]:.1f}{'' if ok[c] else '*'}" for c in CELLS)
                if abs(own["dVT"] - ex["dVT"]) > 0.05:
                    s += f" [{own['dVT']:.1f}]"
                cells.append(s)
            for i in range(0, len(cells), 4):
                print("      " + " | ".join(cells[i:i + 4]))
            print(f"      rows with every cell within tolerance: {n_ok} of 8")
    return res


# ------------------------------------------------------------- part 3: the out-of-plane state
def kz_kv_grid(k, kzs, kvs, lo, hi):
    out = {}
    for kz in kzs:
        for kv in kvs:
            rw = Row(k, kz=kz, kv=kv)
            best = None
            for p in np.arange(lo, hi + 1e-9, 1.0):
                x = rw.eval(rw.ta(p))
                if x is None or not acceptable(x[0]):
                    continue
                if best is None or x[0]["dVT"] < best[0]["dVT"]:
                    best = x
            out[(kz, kv)] = best
    return out


# ------------------------------------------------------------- part 4: tracking
def tracking(k, phi2, n=60):
    """Greatest LEM-CSM range [nm] along the transfer and the least clearance [nm] of the line of
    sight above the surface."""
    rw = Row(k)
    ta = rw.ta(phi2)
    (r1, v1), _ = rw.states()
    r2, _ = fb.csm_at(rw.case.theta0, rw.t1 + ta)
    a, _ = fb.lambert(r1, r2, ta, Z)
    rmax, clear = 0.0, 1e9
    for j in range(n + 1):
        t = ta * j / n
        rl, _ = fb.kepler(r1, a, t)
        rc, _ = fb.csm_at(rw.case.theta0, rw.t1 + t)
        d = rc - rl
        rmax = max(rmax, np.linalg.norm(d))
        s = max(0.0, min(1.0, -np.dot(rl, d) / np.dot(d, d)))
        clear = min(clear, (np.linalg.norm(rl + s * d) - R_MOON))
    return rmax / NM, clear / NM


def main(check=False):
    findings = {}
    print("r446 Moon: R %.1f km, mu %.4e; tolerances phi_2 5 deg, Delta V 15 fps, heights 1 nm" % (R_MOON / 1e3, MU))
    # part 1
    print("\nPart 1. Delta V1 and Delta V2 implied by each row's own H_P1, H_A1, phi_1, H_P2, phi_2 (INCL its")
    print("plane's tilt, node at injection) over their rounding intervals; printed Delta V2 = Delta V_T - Delta V1")
    offs = []
    for k in range(len(ROWS)):
        s = split_row(k)
        row = ROWS[k][2]
        offs.append((s["off1"], s["off2"]))
        print(f"  Fig. {NAMES[k]:<9s} printed dV1 {row[6]:4d} dV2 {row[10] - row[6]:4d} | implied dV1 {s['mid'][0]:6.1f} "
              f"[{s['lo'][0]:6.1f}, {s['hi'][0]:6.1f}]  dV2 {s['mid'][1]:6.1f} [{s['lo'][1]:6.1f}, {s['hi'][1]:6.1f}]  "
              f"dVT {s['mid'][0] + s['mid'][1]:6.1f} (printed {row[10]})  outside by {s['off1']:.1f} / {s['off2']:.1f} fps")
    others = max(max(o) for i, o in enumerate(offs) if i != ROW93)
    findings["split"] = min(offs[ROW93]) > 10.0 and others < 2.5
    print(f"  -> Fig. 9.3 (6,2)'s split is {offs[ROW93][0]:.1f} / {offs[ROW93][1]:.1f} fps outside what its own geometry allows;"
          f" every other row's within {others:.1f} fps")

    # part 2
    res = rule_table(verbose=True, rules=2 if check else None)
    ex3d = res[RULES[0][0]]
    cop = res[RULES[1][0]]
    findings["3d_93"] = abs(ex3d[ROW93][1]["phi2"] - 86.0) < 1.0
    findings["3d_others"] = all(within(ex3d[k][1], k)["phi2"] and within(ex3d[k][1], k)["dVT"]
                                for k in range(len(ROWS)) if k != ROW93)
    findings["cop_93"] = abs(cop[ROW93][1]["phi2"] - 52.0) < 1.0
    findings["cop_94_breaks"] = not within(cop[ROW94][1], ROW94)["phi2"]
    # no rule of part 2 reproduces phi_2 on every row
    if not check:
        findings["no_rule"] = not any(all(x is not None and within(x[1], k)["phi2"] for k, x in enumerate(got))
                                      for got in res.values())

    # part 3
    print("\nPart 3. The search on a LEM state whose out-of-plane position and velocity at t_phi1 are kz and kv")
    print("times the true ones (the in-plane state exact): phi_2 of the least Delta V_T [the search's Delta V_T]")
    ks = (0.0, 0.25, 0.5, 0.75, 1.0) if check else (0.0, 0.25, 0.5, 0.75, 1.0, 1.25)
    g93 = kz_kv_grid(ROW93, ks, ks, 20.0, 170.0)
    g94 = kz_kv_grid(ROW94, ks, ks, 190.0, 350.0)
    for k, g, lo, hi in ((ROW93, g93, 47, 57), (ROW94, g94, 306, 316)):
        r = ref_of(k)
        print(f"  Fig. {NAMES[k]} (R-446 phi_2 {r['phi2']}, dVT {r['dVT']}); rows kz, columns kv " + " ".join(f"{v:>13.2f}" for v in ks))
        for kz in ks:
            print(f"     kz {kz:4.2f}  " + " ".join(
                (f"{g[(kz, kv)][0]['phi2']:5.1f}{'+' if lo <= g[(kz, kv)][0]['phi2'] <= hi else ' '}[{g[(kz, kv)][0]['dVT']:5.1f}]"
                 if g[(kz, kv)] else "         none") for kv in ks))
    both = [kk for kk in g93 if g93[kk] and g94[kk] and 47 <= g93[kk][0]["phi2"] <= 57 and 306 <= g94[kk][0]["phi2"] <= 316]
    own = [kk for kk in g93 if g93[kk] and 47 <= g93[kk][0]["phi2"] <= 57 and abs(g93[kk][0]["dVT"] - 563) <= 15]
    print("  '+': phi_2 within 5 deg of R-446's. (kz, kv) reproducing both rows' phi_2: "
          + (", ".join(map(str, both)) if both else "none")
          + "; reproducing Fig. 9.3 (6,2)'s phi_2 with its Delta V_T 563 +/- 15 as the search's own: "
          + (", ".join(map(str, own)) if own else "none"))
    findings["k_disjoint"] = not both
    findings["k_own"] = not own

    # part 4
    print("\nPart 4. Tracking along the Fig. 9.3 (6,2) transfer (no lighting data in R-446 to test)")
    for p in (52.0, 86.0):
        rmax, clear = tracking(ROW93, p)
        print(f"  phi_2 {p:4.0f} deg: greatest LEM-CSM range {rmax:5.1f} nm, line of sight at least {clear:5.1f} nm above the surface")

    print("\nFindings: " + ", ".join(f"{k} {'yes' if v else 'NO'}" for k, v in findings.items()))
    if check:
        ok = all(findings.values())
        print("fig9_3 INCL phi_2: " + ("ok" if ok else "finding moved"))
        return 0 if ok else 1
    return 0


if __name__ == "__main__":
    sys.exit(main(check="--check" in sys.argv[1:]))
