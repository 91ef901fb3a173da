"""Which geometry does R-446 mean by I_0, the "noncoplanar launch condition"? A two-body check
written without the bench's code (numpy, a textbook universal-variable Lambert).

R-446's own definition (Sec. 5.3, Table 5.1: "the CSM orbital track passes within 8 nm (~0.5 deg
central angle) of the LEM landing site"; Sec. 5.4, Fig. 5.2: the site "2.2 deg central angle
measured between Points B and C (about 36 nm) away from the track of the CSM orbit") is the
site's angular distance from the CSM orbit plane. Sec. 5.4 / Fig. 5.5 then predicts the
injection point R'_LEM from the site by the powered ascent's 10 deg of central angle, and measures
the separation angle theta_0 ("the CSM reaches a position 13.2 degrees (10 deg plus theta_0 of
3.2 deg) ahead of the launch site") along the CSM's track. The readings compared here:

  wedge            I_0 is the angle between the LEM's trajectory plane and the CSM plane, the
                   planes' node at the aim point (the injection point then lies
                   asin(sin I_0 sin phi) off the CSM plane);
  injection_offset the site is I_0 off the CSM plane; R'_LEM is the site carried 10 deg parallel
                   to the CSM track (still I_0 off); the free fall is the Lambert conic from R'_LEM
                   to the aim point, phi from R'_LEM (Sec. 5.4's words, lgc/targeting's reading);
  site_plane       the site is I_0 off the CSM plane and the whole ascent lies in the plane of the
                   site and the aim point (no out-of-plane steering).

For each R-446 case that prints Delta V2 (or the closing rate) the script solves the free fall
and prints V1, alpha1, Delta V2, perilune for each reading, against R-446's numbers:
  Fig. 6.13 / 6.8  phi_FF 153.5, theta_0 8.5, I_0 0.5, h 60,000 ft:    V1 5576, +0.26, DV2 140
  Fig. 6.10        phi_FF 213.5, theta_0 8.5 (Fig. 6.14's zero delay), I_0 0.5: V1 5580, -0.18, DV2 148
  Sec. 5.4 Fig. 5.7 phi 209, theta_0 3.2 (point 4), I_0 0.5, h 50,000:  5596, +0.82, DV2 204
                    phi 209, theta_0 12.2 (point 5, 184 s later):      5578, -0.76, DV2 129
  Fig. 7.26        phi 132.5, theta 8.5, I 2.2, h 50,600 ft:           5594, +0.26, Rdot_f -319

    .venv/bin/python tools/proto/i0_reading.py [--radius-km 1738 --mu 4.9028e12]
"""
import argparse
import math

import numpy as np

FT = 0.3048
NM = 1852.0
DEG = math.pi / 180.0


def stumpff(z):
    if z > 1e-8:
        s = math.sqrt(z)
        return (1 - math.cos(s)) / z, (s - math.sin(s)) / s**3
    if z < -1e-8:
        s = math.sqrt(-z)
        return (math.cosh(s) - 1) / (-z), (math.sinh(s) - s) / s**3
    return 0.5, 1.0 / 6.0


def lambert(r1, r2, tof, mu, long_way):
    """Curtis, Orbital Mechanics for Engineering Students, Algorithm 5.2 (bisection on z)."""
    n1, n2 = np.linalg.norm(r1), np.linalg.norm(r2)
    dtheta = math.acos(np.clip(np.dot(r1, r2) / (n1 * n2), -1, 1))
    if long_way:
        dtheta = 2 * math.pi - dtheta
    A = math.sin(dtheta) * math.sqrt(n1 * n2 / (1 - math.cos(dtheta)))

    def y(z):
        C, S = stumpff(z)
        return n1 + n2 + A * (z * S - 1) / math.sqrt(C)

    def t_of(z):
        C, S = stumpff(z)
        yy = y(z)
        if yy < 0:
            return -1.0
        return ((yy / C) ** 1.5 * S + A * math.sqrt(yy)) / math.sqrt(mu)

    lo, hi = -4 * math.pi**2, 4 * math.pi**2 - 1e-9
    while t_of(lo) < 0 or y(lo) < 0:
        lo += 0.1
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if t_of(mid) < tof:
            lo = mid
        else:
            hi = mid
    z = 0.5 * (lo + hi)
    yy = y(z)
    f = 1 - yy / n1
    g = A * math.sqrt(yy / mu)
    gdot = 1 - yy / n2
    v1 = (r2 - f * r1) / g
    v2 = (gdot * r2 - r1) / g
    return v1, v2


def unit(lon, lat):
    return np.array([math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)])


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def perilune(r, v, mu):
    h = np.cross(r, v)
    e = np.cross(v, h) / mu - r / np.linalg.norm(r)
    p = np.dot(h, h) / mu
    return p / (1 + np.linalg.norm(e))


def case(reading, phi_deg, theta0_deg, i0_deg, h_inj_ft, R, mu, r_csm, arc_deg=10.0, k=1.0):
    """Free fall from the injection point to the aim point; returns V1, alpha1, DV2, h_per, wedge."""
    n = math.sqrt(mu / r_csm**3)
    vc = math.sqrt(mu / r_csm)
    r_inj = R + h_inj_ft * FT
    phi, th0, i0 = phi_deg * DEG, theta0_deg * DEG, i0_deg * DEG
    if reading == "wedge":
        # LEM plane = x-y, R'_LEM on +x; aim at phi; CSM plane: node at the aim, inclination I0.
        r1 = r_inj * unit(0.0, 0.0)
        lon_aim = phi
        Q = rot_z(lon_aim) @ rot_x(i0)  # CSM frame: x to the aim point, y along its motion
        r2 = r_csm * (Q @ np.array([1.0, 0, 0]))
        v_csm = vc * (Q @ np.array([0, 1.0, 0]))
        # theta_0 along the CSM track from the projection of R'_LEM into the CSM plane.
        nrm = Q @ np.array([0, 0, 1.0])
        u = r1 / r_inj
        up = u - nrm * np.dot(nrm, u)
        up /= np.linalg.norm(up)
        ang = math.atan2(np.dot(np.cross(up, r2 / r_csm), nrm), np.dot(up, r2 / r_csm))
        if ang < 0:
            ang += 2 * math.pi
        tff = (ang - th0) / n
    else:
        # CSM plane = x-y, motion about +z; the aim point on it.
        if reading == "injection_offset":
            r1 = r_inj * unit(0.0, k * i0)
            lam = math.acos(math.cos(phi) / math.cos(k * i0))
            if phi_deg > 180:
                lam = 2 * math.pi - lam
        elif reading == "site_plane":
            site = unit(-arc_deg * DEG, i0)
            # the aim point on the CSM orbit (arc + phi) from the site
            total = (arc_deg + phi_deg) * DEG
            lam = math.acos(math.cos(total) / math.cos(i0)) - arc_deg * DEG
            if arc_deg + phi_deg > 180:
                lam = 2 * math.pi - math.acos(math.cos(total) / math.cos(i0)) - arc_deg * DEG
            a = unit(lam, 0.0)
            nrm = np.cross(site, a)
            if arc_deg + phi_deg > 180:
                nrm = -nrm
            nrm /= np.linalg.norm(nrm)
            b = np.cross(nrm, site)
            u = math.cos(arc_deg * DEG) * site + math.sin(arc_deg * DEG) * b
            r1 = r_inj * u
            # phi is measured from R'_LEM to the aim: recompute the aim so that angle is phi
        else:
            raise ValueError(reading)
        r2 = r_csm * unit(lam, 0.0)
        v_csm = vc * np.array([-math.sin(lam), math.cos(lam), 0.0])
        lon1 = math.atan2(r1[1], r1[0])
        tff = (lam - lon1 - th0) / n
    long_way = phi_deg > 180
    v1, v2 = lambert(r1, r2, tff, mu, long_way)
    rhat = r1 / np.linalg.norm(r1)
    alpha = math.asin(np.dot(v1, rhat) / np.linalg.norm(v1)) / DEG
    dv2 = np.linalg.norm(v_csm - v2)
    hp = (perilune(r1, v1, mu) - R) / FT
    h = np.cross(r1, v1)
    wedge = math.acos(np.clip(h[2] / np.linalg.norm(h), -1, 1)) / DEG if reading != "wedge" else i0_deg
    # in-plane and out-of-plane parts of Delta V2 (out of the LEM's trajectory plane)
    hn = h / np.linalg.norm(h)
    dv = v_csm - v2
    return dict(tff=tff, V1=np.linalg.norm(v1) / FT, alpha=alpha, DV2=dv2 / FT, hper=hp,
                oop=abs(np.dot(dv, hn)) / FT, inplane=np.linalg.norm(dv - hn * np.dot(dv, hn)) / FT,
                wedge=wedge)


CASES = [
    # name, phi, theta0, I0, h_inj ft, R-446 (V1, alpha1, DV2)
    ("Fig. 6.8/6.13 row 0", 153.5, 8.5, 0.5, 60000, (5576, 0.26, 140)),
    ("Fig. 6.10/6.14 row 0", 213.5, 8.5, 0.5, 60000, (5580, -0.18, 148)),
    ("Fig. 5.7 point 4", 209.0, 3.2, 0.5, 50000, (5596, 0.82, 204)),
    ("Fig. 5.7 point 5", 209.0, 12.22, 0.5, 50000, (5578, -0.76, 129)),
    ("Fig. 7.26", 132.5, 8.5, 2.2, 50600, (5594, 0.26, 319)),
]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--radius-km", type=float, default=1741.6)  # profile r446
    ap.add_argument("--mu", type=float, default=4.904e12)
    ap.add_argument("--csm-nm", type=float, default=80.0)
    a = ap.parse_args()
    R = a.radius_km * 1e3
    r_csm = R + a.csm_nm * NM
    print(f"R = {a.radius_km} km, mu = {a.mu:.6g} m^3/s^2, CSM at {a.csm_nm} nm")
    for name, phi, th0, i0, h, ref in CASES:
        print(f"\n{name}: phi {phi}, theta_0 {th0}, I_0 {i0}, h_inj {h} ft; R-446 V1 {ref[0]}, "
              f"alpha1 {ref[1]:+.2f}, DV2 {ref[2]}")
        for reading in ("wedge", "injection_offset", "site_plane"):
            c = case(reading, phi, th0, i0, h, R, a.mu, r_csm)
            print(f"  {reading:17s} t_FF {c['tff']:7.1f} s  V1 {c['V1']:7.1f}  alpha1 {c['alpha']:+.3f}  "
                  f"DV2 {c['DV2']:6.1f} (in {c['inplane']:6.1f}, out {c['oop']:6.1f})  "
                  f"h_per {c['hper']:8.0f} ft  plane {c['wedge']:.3f} deg")


if __name__ == "__main__":
    main()


def solve(f, lo, hi, target, it=80):
    """Bisection for f(x) = target on [lo, hi] (f monotonic there)."""
    flo = f(lo) - target
    for _ in range(it):
        mid = 0.5 * (lo + hi)
        fm = f(mid) - target
        if (fm < 0) == (flo < 0):
            lo, flo = mid, fm
        else:
            hi = mid
    return 0.5 * (lo + hi)


def offset_factor(phi, th0, i0, h, ref, R, mu, r_csm):
    """The injection_offset construction with R'_LEM k I_0 off the CSM plane: theta_0 fitted so
    that alpha1 is R-446's (alpha1, printed to 0.01 deg, pins the in-plane conic far better than
    V1 does), then k so that Delta V2 is R-446's. Returns theta_0, V1 there, k, and k's range for
    R-446's last printed digit (alpha1 +/- 0.005 deg, Delta V2 +/- 0.5 fps)."""
    out = []
    for da, dd in ((0, 0), (-0.005, -0.5), (0.005, 0.5), (-0.005, 0.5), (0.005, -0.5)):
        a_t, d_t = ref[1] + da, ref[2] + dd
        th = solve(lambda t: case("injection_offset", phi, t, i0, h, R, mu, r_csm)["alpha"],
                   th0 - 4, th0 + 4, a_t)
        kk = solve(lambda q: case("injection_offset", phi, th, i0, h, R, mu, r_csm, k=q)["DV2"],
                   0.0, 2.0, d_t)
        out.append((th, case("injection_offset", phi, th, i0, h, R, mu, r_csm, k=kk)["V1"], kk))
    ks = [o[2] for o in out]
    return out[0][0], out[0][1], out[0][2], min(ks), max(ks)


ROWS_6_13 = [(0, 5576, 0.26, 140), (20, 5579, -0.07, 155), (40, 5584, -0.40, 176),
             (60, 5588, -0.74, 200), (80, 5593, -1.08, 227), (100, 5598, -1.42, 255)]


def factor_table(R, mu, r_csm):
    print("\nThe out-of-plane offset of R'_LEM that each R-446 Delta V2 implies, k = offset / I_0"
          " (theta_0 fitted to R-446's alpha1; the range is R-446's last digit):")
    rows = [(n, p, t, i, h, r) for n, p, t, i, h, r in CASES]
    n = math.sqrt(mu / r_csm**3) / DEG
    for d, v1, a1, dv2 in ROWS_6_13[1:]:
        rows.append((f"Fig. 6.13 delay {d} s", 153.5 - n * d * 0 , 8.5 + n * d, 0.5, 60000, (v1, a1, dv2)))
    for name, phi, th0, i0, h, ref in rows:
        th, v1, k, klo, khi = offset_factor(phi, th0, i0, h, ref, R, mu, r_csm)
        print(f"  {name:22s} theta_0 {th:6.2f}  V1 {v1:7.1f} (R-446 {ref[0]})  k {k:5.3f}  [{klo:5.3f}, {khi:5.3f}]")


if __name__ == "__main__":
    a = argparse.ArgumentParser()
    a.add_argument("--radius-km", type=float, default=1741.6)
    a.add_argument("--mu", type=float, default=4.904e12)
    a.add_argument("--csm-nm", type=float, default=80.0)
    o, _ = a.parse_known_args()
    factor_table(o.radius_km * 1e3, o.mu, o.radius_km * 1e3 + o.csm_nm * NM)
