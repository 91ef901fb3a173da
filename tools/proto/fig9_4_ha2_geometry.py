"""R-446 Figs. 9.3 and 9.4: does each row's printed H_A2 follow from its own other numbers?

Independent of the bench's code (two-body on the r446 Moon, no library but math). After the first
correction Delta V1 the LEM flies a conic from the burn point to the intercept with the CSM on
its 80 nm circle, phi_2 of central angle on (R-446 Fig. 9.2). Two radii, the angle between them
and the conic's perilune H_P2 fix the conic, so its apolune H_A2 is implied:

    1/r = (1 + e cos(theta - w)) / p,  r(0) = r_1,  r(phi_2) = R + 80 nm,  p / (1 + e) = R + H_P2

The burn point's radius r_1 comes from the row too: the injection at H_co = 50,000 ft on the
rising branch of its (H_P1, H_A1) orbit (at alpha_co 0 the injection is the perilune), then
phi_1 of central angle on. Every printed number is taken over its rounding interval (half a unit
of its last digit); the row holds if the implied H_A2's range meets the printed one's.

A second, weaker check: the least in-plane burn from the injection orbit onto any orbit of the
printed (H_P2, H_A2) through the burn point (min over the radial sign of the velocity
difference), which the printed Delta V1 must exceed.

    /work/main/.venv/bin/python tools/proto/fig9_4_ha2_geometry.py [--check]

--check (the ctest fig9_4_ha2_geometry): exits 1 unless the finding still stands, every row
holding (Fig. 9.3 with its misprints read) but Fig. 9.4's alpha_co 6, INCL 2, which cannot.
"""
import itertools
import math
import sys

R_MOON = 1741.6e3  # the r446 profile (sim/core/moon_profile; the bench's R-446 Moon)
MU = 4.904e12
FT = 0.3048
NM = 1852.0
H_CO = 50000 * FT

# alpha_co, INCL, HP1, HA1, phi1, t_phi1, dV1, HP2, HA2, phi2 (R-446's rows, as printed)
FIG93 = [
    (0, 0, "8.2", "21", "43", "780", "146", "8.6", "125", "241"),
    (3, 0, "3.5", "65", "62", "1200", "126", "2.5", "92", "140"),
    (6, 0, "-8.5", "115", "59", "1200", "270", "5.4", "107", "313"),
    (6, 2, "-8.4", "116", "31", "600", "431", "1.5", "81", "52"),
]
FIG94 = [
    (0, 0, "8.2", "21", "75", "1380", "96", "9.7", "80", "159"),
    (3, 0, "-35", "65", "121", "2400", "130", "39.5", "80", "267"),
    (6, 0, "-85", "115", "40", "800", "506", "33.8", "80", "327"),
    (6, 2, "-84", "116", "59", "1200", "286", "15", "109", "311"),
]


def interval(text):
    """A printed number and its rounding interval (half a unit of its last digit)."""
    digits = len(text.split(".")[1]) if "." in text else 0
    half = 0.5 * 10.0**-digits
    v = float(text)
    return v, v - half, v + half


def conic(hp_nm, ha_nm):
    rp, ra = R_MOON + hp_nm * NM, R_MOON + ha_nm * NM
    a = 0.5 * (rp + ra)
    e = (ra - rp) / (ra + rp)
    return a, e, a * (1 - e * e)


def state_at(p, e, nu):
    """r, v_r, v_h at true anomaly nu of the conic (p, e)."""
    k = math.sqrt(MU / p)
    return p / (1 + e * math.cos(nu)), k * e * math.sin(nu), k * (1 + e * math.cos(nu))


def injection_anomaly(p, e, alpha_deg):
    c = (p / (R_MOON + H_CO) - 1) / e
    if abs(c) > 1:
        return None  # the injection radius is not on this conic
    nu = math.acos(c)  # rising branch: 0..pi
    return nu if alpha_deg > 0 else 0.0


def anomaly_after(a, e, nu0, t):
    """Kepler: the true anomaly t seconds after nu0 on the ellipse (a, e)."""
    n = math.sqrt(MU / a**3)
    E0 = 2 * math.atan(math.sqrt((1 - e) / (1 + e)) * math.tan(nu0 / 2))
    M = E0 - e * math.sin(E0) + n * t
    E = M
    for _ in range(50):
        E -= (E - e * math.sin(E) - M) / (1 - e * math.cos(E))
    return 2 * math.atan2(math.sqrt(1 + e) * math.sin(E / 2), math.sqrt(1 - e) * math.cos(E / 2))


def least_burn(r, vr, vh, hp2_nm, ha2_nm):
    """Eq. (1): the least Delta V [fps] from (r, vr, vh) onto any orbit (hp2, ha2); None if r is off it."""
    a2, e2, p2 = conic(hp2_nm, ha2_nm)
    v2sq = MU * (2 / r - 1 / a2)
    vh2 = math.sqrt(MU * p2) / r
    vr2sq = v2sq - vh2 * vh2
    if vr2sq < -1e-6:
        return None
    vr2 = math.sqrt(max(vr2sq, 0.0))
    return min(math.hypot(vr - s * vr2, vh - vh2) for s in (1, -1)) / FT


def row_bound(row, use_time):
    alpha, _incl, hp1, ha1, phi1, t1, dv1, hp2, ha2 = row[:9]
    ranges = [interval(x)[1:] for x in (hp1, ha1, phi1 if not use_time else t1, hp2, ha2)]
    best, where = math.inf, None
    # The bound is smooth in each number over its small interval: its least lies on a corner or
    # inside; corners plus a 5-point grid per axis are enough at this rounding.
    grids = [[lo + (hi - lo) * k / 4 for k in range(5)] for lo, hi in ranges]
    for hp1v, ha1v, place, hp2v, ha2v in itertools.product(*grids):
        a, e, p = conic(hp1v, ha1v)
        nu0 = injection_anomaly(p, e, alpha)
        if nu0 is None:
            continue
        nu = anomaly_after(a, e, nu0, place) if use_time else nu0 + math.radians(place)
        r, vr, vh = state_at(p, e, nu)
        b = least_burn(r, vr, vh, hp2v, ha2v)
        if b is not None and b < best:
            best, where = b, (hp1v, ha1v, place, hp2v, ha2v)
    return best, where, interval(dv1)


def implied_ha2(r1, hp2_nm, dtheta):
    """The apolunes [nm] of the conics with perilune hp2 through r1 and, dtheta of central angle on,
    the CSM's radius (the intercept, R-446 Fig. 9.2's phi_2): the Lambert geometry fixes HA2 once
    HP2 is given. On the conic 1/r = (1 + e cos(theta - w)) / p with r1 at theta = 0, the
    perilune fixes e and p for each argument w; the intercept's radius fixes w."""
    rp, r2 = R_MOON + hp2_nm * NM, R_MOON + 80 * NM
    u1, u2 = 1 / r1, 1 / r2

    def residual(w):
        den = u1 * rp - math.cos(w)
        if abs(den) < 1e-12:
            return None, None
        e = (1 - u1 * rp) / den
        if not 0 <= e < 1:
            return None, None
        p = rp * (1 + e)
        return u2 * p - (1 + e * math.cos(dtheta - w)), p / (1 - e)

    out, n = [], 3600
    prev = residual(0.0)
    for k in range(1, n + 1):
        w = 2 * math.pi * k / n
        cur = residual(w)
        if prev[0] is not None and cur[0] is not None and prev[0] * cur[0] <= 0:
            lo, hi, flo = 2 * math.pi * (k - 1) / n, w, prev[0]
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                fm = residual(mid)[0]
                if fm is None:
                    break
                if fm * flo <= 0:
                    hi = mid
                else:
                    lo, flo = mid, fm
            out.append((residual(0.5 * (lo + hi))[1] - R_MOON) / NM)
        prev = cur
    return out


def ha2_range(row):
    """The HA2 the row's own HP1, HA1, phi_1, HP2 and phi_2 imply, over their rounding box: the
    root nearest the printed HA2, its least and greatest."""
    alpha, _incl, hp1, ha1, phi1, _t1, _dv1, hp2, ha2, phi2 = row
    target = float(ha2)
    lo, hi = math.inf, -math.inf
    grids = [[x0 + (x1 - x0) * k / 2 for k in range(3)] for _, x0, x1 in map(interval, (hp1, ha1, phi1, hp2, phi2))]
    for hp1v, ha1v, phi1v, hp2v, phi2v in itertools.product(*grids):
        a, e, p = conic(hp1v, ha1v)
        nu0 = injection_anomaly(p, e, alpha)
        if nu0 is None:
            continue
        r1, _, _ = state_at(p, e, nu0 + math.radians(phi1v))
        roots = implied_ha2(r1, hp2v, math.radians(phi2v))
        if roots:
            v = min(roots, key=lambda x: abs(x - target))
            lo, hi = min(lo, v), max(hi, v)
    return lo, hi


def geometry_verdict(row):
    lo, hi = ha2_range(row)
    _, plo, phi = interval(row[8])
    return lo, hi, "holds" if lo <= phi and hi >= plo else "CANNOT HOLD"


def main():
    print("H_A2 implied by each row's own H_P1, H_A1, phi_1 (the burn point), H_P2 and phi_2 (the")
    print("intercept on the CSM's 80 nm circle), over every printed number's rounding interval\n")
    for row in FIG94:
        lo, hi, verdict = geometry_verdict(row)
        print(f"Fig. 9.4 alpha_co {row[0]} INCL {row[1]}: printed H_A2 {row[8]:>4} nm; implied {lo:6.1f} .. {hi:6.1f}  -> {verdict}")
    # Fig. 9.3 prints H_P1 3.5, -8.5, -8.4 where Fig. 9.4 prints -35, -85, -84 for the same
    # injection, and H_P2 2.5, 5.4, 1.5 where its own 50,000 ft perilune floor needs 25, 54, 15:
    # decimal-point misprints (the registry's fig9_3.*.h_p1_nm and h_p2_nm). As printed, and read so.
    for row in FIG93:
        lo, hi, verdict = geometry_verdict(row)
        print(f"Fig. 9.3 alpha_co {row[0]} INCL {row[1]}: printed H_A2 {row[8]:>4} nm; implied {lo:6.1f} .. {hi:6.1f}  -> {verdict} (as printed)")
    for row, hp1, hp2 in zip(FIG93[1:], ("-35", "-85", "-84"), ("25", "54", "15")):
        lo, hi, verdict = geometry_verdict(row[:2] + (hp1,) + row[3:7] + (hp2,) + row[8:])
        print(f"Fig. 9.3 alpha_co {row[0]} INCL {row[1]}: printed H_A2 {row[8]:>4} nm; implied {lo:6.1f} .. {hi:6.1f}  -> {verdict} "
              f"(H_P1 {hp1}, H_P2 {hp2} nm)")
    a, e, p = conic(-84, 116)
    r1, _, _ = state_at(p, e, injection_anomaly(p, e, 6) + math.radians(59))
    print(f"\nFig. 9.4 alpha_co 6 INCL 2 at the printed values: every conic of perilune 15 nm from the burn point "
          f"(r {(r1 - R_MOON) / NM:.2f} nm) to the 80 nm circle 311 deg on has H_A2 "
          + ", ".join(f"{x:.1f}" for x in implied_ha2(r1, 15, math.radians(311))) + " nm")

    print("\nThe weaker check: the least in-plane Delta V1 [fps] from the printed injection orbit onto the")
    print("printed orbit after the burn (the printed Delta V1 must be at least this; Fig. 9.3 as printed)\n")
    for fig, rows in (("9.3", FIG93), ("9.4", FIG94)):
        for row in rows:
            by_phi, _, dv = row_bound(row, use_time=False)
            by_t, _, _ = row_bound(row, use_time=True)
            verdict = "holds" if dv[2] >= min(by_phi, by_t) else "CANNOT HOLD"
            print(f"Fig. {fig} alpha_co {row[0]} INCL {row[1]}: printed Delta V1 {row[6]:>4} fps; "
                  f"least by phi_1 {by_phi:7.1f}, by t_phi1 {by_t:7.1f}  -> {verdict}")


def check():
    rows = [(r, f"Fig. 9.4 {r[0]}/{r[1]}") for r in FIG94] + [
        (r[:2] + (hp1,) + r[3:7] + (hp2,) + r[8:], f"Fig. 9.3 {r[0]}/{r[1]} read")
        for r, hp1, hp2 in zip(FIG93[1:], ("-35", "-85", "-84"), ("25", "54", "15"))] + [(FIG93[0], "Fig. 9.3 0/0")]
    wrong = [name for row, name in rows if (geometry_verdict(row)[2] == "holds") == (row is FIG94[3])]
    print("fig9_4 H_A2 geometry: " + ("ok" if not wrong else "finding moved: " + ", ".join(wrong)))
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(check() if "--check" in sys.argv[1:] else main())
