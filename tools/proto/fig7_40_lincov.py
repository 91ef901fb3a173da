#!/usr/bin/env python3
"""Fig. 7.40 items 1-5, Figs. 7.22/7.23/7.41, 8.17/8.18: an independent linear-covariance analysis.

Issue 18: trace the aborts D-2 (Fig. 7.40 item 5) and D-8 (item 4). Written from textbook methods
only (numpy), not from the bench's C++:

* geometry: two-body conics (universal-variable Kepler), the LEM's reference from its injection
  state to the CSM's 80 nm circle (T_A at the first crossing on the stated branch), the CSM on a
  circular orbit through that aim point at T_A, its plane turned about the aim point so that the
  injection point lies I off it (the aim point is the node);
* Phi(t2, t1) by central differences of the Kepler map (no variational equations to get wrong);
* marks every 60 s from t = 60 s: range rate (0.33 % RSS 1 fps) and two LOS angles (1 mr) on the
  axes i = LOS, j toward the CSM orbit normal, k = i x j, plus two constant angle biases;
* a Kalman filter E (Joseph-free form E = (I - K H) E, scalar marks), R-446's X recursion and the
  SVC test sqrt(DELU / DELV) < 0.3 with DELU = tr(B E B^T), DELV = tr(B (X - E) B^T),
  B = [C*, -I], C* = -Phi_rv(T_A, t)^-1 Phi_rr(T_A, t) (the linearised Lambert retarget to the
  fixed intercept time); the 180 +/- 20 deg band holds SVC; fixed-time corrections inside the band
  retarget from the projection into the reference plane (7.5.2: C*_zz = 0); a last correction at
  the nominal 25 nm time; 10 mr pointing error normal to each correction (IMU-measured, fed back);
* a joint covariance of the truth [dr, dv, bias] and the estimate (16 states): the rms of each
  correction is sqrt(tr cov(B x_hat)) of the truth, so the filter's prior (E_LEM)_0 and the
  truth's injection covariance P0 can differ (a "consider" analysis). With P0 = (E_LEM)_0 it is the
  consistent covariance study R-446's statistical figures are.

Runs in well under a minute: .venv/bin/python tools/proto/fig7_40_lincov.py
"""
import numpy as np

FT = 0.3048
NM = 1852.0
MU = 4.904e12
RM = 1741.6e3
R_CSM = RM + 80.0 * NM
MR = 1e-3
DEG = np.pi / 180.0


# ---------------------------------------------------------------- two-body (universal variables)
def stumpff(z):
    if z > 1e-8:
        s = np.sqrt(z)
        return (1 - np.cos(s)) / z, (s - np.sin(s)) / s**3
    if z < -1e-8:
        s = np.sqrt(-z)
        return (np.cosh(s) - 1) / -z, (np.sinh(s) - s) / s**3
    return 0.5 - z / 24.0, 1.0 / 6.0 - z / 120.0


def kepler(r0, v0, dt, mu=MU):
    if dt == 0.0:
        return r0.copy(), v0.copy()
    r0n = np.linalg.norm(r0)
    vr0 = r0 @ v0 / r0n
    alpha = 2.0 / r0n - (v0 @ v0) / mu
    sm = np.sqrt(mu)
    chi = sm * abs(alpha) * dt
    for _ in range(60):
        z = alpha * chi * chi
        C, S = stumpff(z)
        F = r0n * vr0 / sm * chi * chi * C + (1 - alpha * r0n) * chi**3 * S + r0n * chi - sm * dt
        dF = r0n * vr0 / sm * chi * (1 - z * S) + (1 - alpha * r0n) * chi * chi * C + r0n
        d = F / dF
        chi -= d
        if abs(d) < 1e-11 * max(1.0, abs(chi)):
            break
    z = alpha * chi * chi
    C, S = stumpff(z)
    f = 1 - chi * chi / r0n * C
    g = dt - chi**3 * S / sm
    r = f * r0 + g * v0
    rn = np.linalg.norm(r)
    fd = sm / (rn * r0n) * (z * S - 1) * chi
    gd = 1 - chi * chi / rn * C
    return r, fd * r0 + gd * v0


def stm(r0, v0, dt):
    """Phi(t0 + dt, t0) by central differences of the Kepler map."""
    P = np.zeros((6, 6))
    x0 = np.concatenate([r0, v0])
    for j in range(6):
        h = 1.0 if j < 3 else 1e-3
        xp = x0.copy(); xp[j] += h
        xm = x0.copy(); xm[j] -= h
        rp, vp = kepler(xp[:3], xp[3:], dt)
        rm, vm = kepler(xm[:3], xm[3:], dt)
        P[:, j] = (np.concatenate([rp, vp]) - np.concatenate([rm, vm])) / (2 * h)
    return P


def rot(axis, ang):
    a = axis / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(ang) * K + (1 - np.cos(ang)) * K @ K


# ---------------------------------------------------------------- geometry
class Geometry:
    """The LEM reference in the x-y plane (h along +z), injection on +x at t = 0."""

    def __init__(self, name, h_ft, v_fps, gamma_deg, inc_deg, arrival):
        self.name = name
        r0 = RM + h_ft * FT
        v = v_fps * FT
        g = gamma_deg * DEG
        self.r0 = np.array([r0, 0.0, 0.0])
        self.v0 = np.array([v * np.sin(g), v * np.cos(g), 0.0])
        # T_A: first crossing of the CSM radius on the stated branch
        t, dt = 0.0, 20.0
        prev = None
        while True:
            r, vv = self.lem(t)
            f = np.linalg.norm(r) - R_CSM
            rdot = r @ vv
            if prev is not None and np.sign(f) != np.sign(prev[1]):
                want = rdot > 0 if arrival == "ascending" else rdot < 0
                if want:
                    a, b = prev[0], t
                    for _ in range(80):
                        m = 0.5 * (a + b)
                        fm = np.linalg.norm(self.lem(m)[0]) - R_CSM
                        if np.sign(fm) == np.sign(prev[1]):
                            a = m
                        else:
                            b = m
                    self.TA = 0.5 * (a + b)
                    break
            prev = (t, f)
            t += dt
            if t > 3e4:
                raise RuntimeError("no arrival")
        self.rA, self.vA = self.lem(self.TA)
        self.phi = np.arctan2(self.rA[1], self.rA[0]) % (2 * np.pi)
        if self.phi < np.pi / 2 and self.TA > 3000:
            self.phi += 2 * np.pi
        # CSM plane: node at the aim point, wedge w so the injection point is I off it
        s = abs(np.sin(self.phi))
        self.wedge = np.arcsin(min(1.0, np.sin(inc_deg * DEG) / s)) if inc_deg else 0.0
        self.nc = rot(self.rA, self.wedge) @ np.array([0, 0, 1.0])
        self.nw = np.sqrt(MU / R_CSM**3)
        uA = self.rA / np.linalg.norm(self.rA)
        self.uA, self.wA = uA, np.cross(self.nc, uA)
        self.t25 = self.range_crossing(25.0)
        self.t5 = self.range_crossing(5.0)
        r, vv = self.lem(0.0)
        rc, _ = self.csm(0.0)
        self.phase_deg = np.degrees(np.arctan2(np.cross(r, rc) @ np.array([0, 0, 1.0]), r @ rc))
        self._phi0 = {}

    def lem(self, t):
        return kepler(self.r0, self.v0, t)

    def csm(self, t):
        a = self.nw * (t - self.TA)
        r = R_CSM * (np.cos(a) * self.uA + np.sin(a) * self.wA)
        v = R_CSM * self.nw * (-np.sin(a) * self.uA + np.cos(a) * self.wA)
        return r, v

    def rel(self, t):
        r, v = self.lem(t)
        rc, vc = self.csm(t)
        return rc - r, vc - v

    def range_crossing(self, nm):
        ts = np.arange(0.0, self.TA, 10.0)
        rs = np.array([np.linalg.norm(self.rel(t)[0]) for t in ts]) - nm * NM
        i = np.where((rs[:-1] > 0) & (rs[1:] <= 0))[0][-1]
        a, b = ts[i], ts[i + 1]
        for _ in range(60):
            m = 0.5 * (a + b)
            if np.linalg.norm(self.rel(m)[0]) > nm * NM:
                a = m
            else:
                b = m
        return 0.5 * (a + b)

    def phi0(self, t):
        """Phi(t, 0) on the reference."""
        key = round(t, 6)
        if key not in self._phi0:
            self._phi0[key] = stm(self.r0, self.v0, t)
        return self._phi0[key]

    def to_go_deg(self, t):
        r, _ = self.lem(t)
        th = np.arctan2(r[1], r[0]) % (2 * np.pi)
        if th > self.phi + 1e-9:
            th -= 2 * np.pi
        return np.degrees(self.phi - th)

    def cstar(self, t, project=False):
        P = self.phi0(self.TA) @ np.linalg.inv(self.phi0(t))
        C = -np.linalg.solve(P[:3, 3:], P[:3, :3])
        if project:  # 7.5.2: Lambert from the projection into the reference plane
            C[2, :] = 0.0
            C[:, 2] = 0.0
        return C

    def local_axes(self):
        """Columns: X downrange (horizontal), Y up, Z along the angular momentum, at injection."""
        up = self.r0 / np.linalg.norm(self.r0)
        h = np.cross(self.r0, self.v0)
        z = h / np.linalg.norm(h)
        return np.column_stack([np.cross(z, up), up, z])


# ---------------------------------------------------------------- covariances in the local frame
def fig7_27(scale_sigma=1.0, cross=True):
    """(E_LEM)_0 of Fig. 7.27 (ft, fps) -> SI, local axes X, Y, Z."""
    pv = np.array([6.66e6, 3.28e6, 7.43e6]) * FT**2
    vv = np.array([12.25, 42.25, 43.56]) * FT**2
    cv = np.array([2010.0, 5938.0, 6451.0]) * FT**2 if cross else np.zeros(3)
    E = np.zeros((6, 6))
    for a in range(3):
        E[a, a], E[a + 3, a + 3], E[a, a + 3], E[a + 3, a] = pv[a], vv[a], cv[a], cv[a]
    return E * scale_sigma**2


def sigmas(pos_ft, vel_fps, corr=None):
    """Uncorrelated (or per-axis correlated) covariance from 1-sigma values (Figs. 8.7, 8.8)."""
    s = np.concatenate([np.array(pos_ft) * FT, np.array(vel_fps) * FT])
    E = np.diag(s**2)
    if corr is not None:
        for a in range(3):
            E[a, a + 3] = E[a + 3, a] = corr[a] * s[a] * s[a + 3]
    return E


def to_inertial(E_local, geo):
    T = geo.local_axes()
    M = np.zeros((6, 6))
    M[:3, :3] = T
    M[3:, 3:] = T
    return M @ E_local @ M.T


# ---------------------------------------------------------------- the covariance study
class Setting:
    def __init__(self, angle_mr=1.0, rr_pct=0.33, rr_floor_fps=1.0, bias_prior_mr=10.0, bias_true_mr=None,
                 point_mr=10.0, angles=True, range_rate=True, interval=60.0):
        self.angle_mr, self.rr_pct, self.rr_floor = angle_mr, rr_pct, rr_floor_fps * FT
        self.bias_prior = bias_prior_mr * MR
        self.bias_true = (bias_prior_mr if bias_true_mr is None else bias_true_mr) * MR
        self.point = point_mr * MR
        self.angles, self.range_rate, self.interval = angles, range_rate, interval


def meas_rows(geo, t):
    """H rows on [dr, dv, b1, b2] of the LEM's deviation, and the nominal range rate."""
    rho, u = geo.rel(t)
    R = np.linalg.norm(rho)
    i = rho / R
    _, vc = geo.csm(t)
    n = geo.nc
    j = n - (n @ i) * i
    j /= np.linalg.norm(j)
    k = np.cross(i, j)
    rdot = rho @ u / R
    Hr = np.zeros(8)
    Hr[:3] = -(u - rdot * i) / R   # d rho = -dr, d u = -dv
    Hr[3:6] = -i
    Hb = np.zeros(8)
    Hb[:3] = -j / R
    Hb[6] = 1.0
    Ht = np.zeros(8)
    Ht[:3] = k / R
    Ht[7] = 1.0
    return Hr, Hb, Ht, rdot, R


def run(geo, schedule, P0_true, E0_filter, st=Setting(), band_deg=20.0, ratio=0.3, tc_policy="project",
        no_correction=False, t_end=None, trace=False):
    """schedule: 'svc' or a list of fixed times (min), then every 20 min after the last.

    Returns a dict: corrections [(t_s, rms_fps, kind, range_nm)], total, filter quantities."""
    n = 16
    C = np.zeros((n, n))
    C[:6, :6] = P0_true
    C[6:8, 6:8] = np.eye(2) * st.bias_true**2
    E = np.zeros((8, 8))
    E[:6, :6] = E0_filter
    E[6:, 6:] = np.eye(2) * st.bias_prior**2
    X = E0_filter.copy()
    T8 = slice(0, 8)
    S8 = slice(8, 16)
    out = {"corr": [], "marks": []}
    if schedule != "svc":
        fixed = [m * 60.0 for m in schedule]
        while fixed[-1] + 1200.0 < geo.t25:
            fixed.append(fixed[-1] + 1200.0)
        fixed = [f for f in fixed if f < geo.t25]
    t = 0.0
    t_stop = geo.t25 if t_end is None else t_end

    def propagate(t1, t2):
        nonlocal C, E, X
        P6 = geo.phi0(t2) @ np.linalg.inv(geo.phi0(t1))
        P8 = np.eye(8)
        P8[:6, :6] = P6
        A = np.zeros((n, n))
        A[T8, T8] = P8
        A[S8, S8] = P8
        C = A @ C @ A.T
        E = P8 @ E @ P8.T
        X = P6 @ X @ P6.T

    def correct(tc, kind, project=False):
        nonlocal C, X
        Cs = geo.cstar(tc, project)
        B6 = np.hstack([Cs, -np.eye(3)])
        B = np.zeros((3, 8))
        B[:, :6] = B6
        Shat = C[S8, S8]
        Sdv = B @ Shat @ B.T
        rms = np.sqrt(np.trace(Sdv))
        delv_f = np.trace(B6 @ (X - E[:6, :6]) @ B6.T)
        L = np.eye(n)
        L[3:6, S8] += B
        L[11:14, S8] += B
        C = L @ C @ L.T
        Q = st.point**2 * (np.trace(Sdv) * np.eye(3) - Sdv)
        J = np.zeros((n, 3))
        J[3:6] = np.eye(3)
        J[11:14] = np.eye(3)
        C = C + J @ Q @ J.T
        IJB = np.eye(6)
        IJB[3:6, :] += B6
        X = IJB @ (X - E[:6, :6]) @ IJB.T + E[:6, :6]
        out["corr"].append((tc, rms / FT, kind, np.linalg.norm(geo.rel(tc)[0]) / NM, np.sqrt(max(delv_f, 0)) / FT))

    while True:
        tn = t + st.interval
        if tn >= t_stop:
            propagate(t, t_stop)
            t = t_stop
            break
        propagate(t, tn)
        t = tn
        Hr, Hb, Ht, rdot, _ = meas_rows(geo, t)
        rows = []
        if st.range_rate:
            rows.append((Hr, (st.rr_pct / 100 * rdot)**2 + st.rr_floor**2))
        if st.angles:
            rows += [(Hb, (st.angle_mr * MR)**2), (Ht, (st.angle_mr * MR)**2)]
        for H, Rv in rows:
            s = H @ E @ H + Rv
            K = E @ H / s
            E = E - np.outer(K, H @ E)
            G = np.eye(n)
            G[S8, T8] += np.outer(K, H)
            G[S8, S8] -= np.outer(K, H)
            C = G @ C @ G.T
            C[S8, S8] += np.outer(K, K) * Rv
        Cs = geo.cstar(t)
        B6 = np.hstack([Cs, -np.eye(3)])
        delu = np.trace(B6 @ E[:6, :6] @ B6.T)
        delv = np.trace(B6 @ (X - E[:6, :6]) @ B6.T)
        Bt = np.zeros((3, 8))
        Bt[:, :6] = B6
        rms_now = np.sqrt(np.trace(Bt @ C[S8, S8] @ Bt.T)) / FT
        ratio_now = np.sqrt(delu / delv) if delv > 0 else np.inf
        in_band = abs(geo.to_go_deg(t) - 180.0) < band_deg
        out["marks"].append((t, ratio_now, np.sqrt(max(delu, 0)) / FT, np.sqrt(max(delv, 0)) / FT, rms_now, in_band))
        if no_correction:
            continue
        if schedule == "svc":
            if not in_band and delv > 0 and ratio_now < ratio:
                correct(t, "svc")
        else:
            if fixed and t >= fixed[0] - 1e-6:
                fixed.pop(0)
                correct(t, "tc", project=(in_band and tc_policy == "project"))
    # the last correction at 25 nm (or the state at t_end)
    Cs = geo.cstar(t)
    B = np.zeros((3, 8))
    B[:, :6] = np.hstack([Cs, -np.eye(3)])
    Sdv = B @ C[S8, S8] @ B.T
    out["final_cov_fps2"] = Sdv / FT**2
    if t_end is None and not no_correction:
        correct(t, "final")
    out["final_t"] = t
    out["total"] = sum(c[1] for c in out["corr"])
    out["E"], out["C"], out["X"] = E, C, X
    return out


def fmt(res):
    return ", ".join(f"{c[0] / 60:.0f} min {c[1]:.1f}" if c[2] != "final" else f"25 nm {c[1]:.1f}"
                     for c in res["corr"]) + f"; total {res['total']:.1f}"


def mean_norm(S, rng=np.random.default_rng(7), n=200000):
    L = np.linalg.cholesky(S + 1e-12 * np.eye(3))
    x = rng.standard_normal((n, 3)) @ L.T
    return np.linalg.norm(x, axis=1).mean()


def closest_approach(geo, dx, t_max=None):
    """Uncorrected closest approach (nonlinear two-body) of the reference + dx (inertial SI)."""
    r0, v0 = geo.r0 + dx[:3], geo.v0 + dx[3:]
    t_max = geo.TA + 1500 if t_max is None else t_max
    ts = np.arange(0.0, t_max, 5.0)
    d = [np.linalg.norm(kepler(r0, v0, t)[0] - geo.csm(t)[0]) for t in ts]
    i = int(np.argmin(d))
    a, b = ts[max(i - 1, 0)], ts[min(i + 1, len(ts) - 1)]
    f = lambda t: np.linalg.norm(kepler(r0, v0, t)[0] - geo.csm(t)[0])
    for _ in range(60):  # golden section
        m1, m2 = a + 0.382 * (b - a), a + 0.618 * (b - a)
        if f(m1) < f(m2):
            b = m2
        else:
            a = m1
    t = 0.5 * (a + b)
    return f(t) / NM, t


# ---------------------------------------------------------------- the cases
def geometries():
    return {
        "item1": Geometry("item 1 ascent 132.5 deg, I 2.2", 50600.0, 5594.0, 0.26, 2.2, "ascending"),
        "item2": Geometry("item 2 ascent 153.5 deg, I 0.5", 60000.0, 5576.0, 0.26, 0.5, "ascending"),
        "item3": Geometry("item 3 ascent 213 deg, I 0.5", 60000.0, 5580.0, -0.18, 0.5, "descending"),
        "D8": Geometry("item 4 abort D-8 206 deg", 50000.0, 5577.110833, -0.79753643, 0.0, "descending"),
        "D2": Geometry("item 5 abort D-2 237 deg", 60000.0, 5641.146783, 1.31556174, 0.0, "descending"),
    }


R446 = {  # Fig. 7.40 (fps; times min), D-8's TC 5-min entry as its total makes it (15.0, misprinted 1.5)
    "item1": {"svc": ([9, 23], [13.8, 7.7, 5.5]), (5, 20): [10.3, 12.1, 6.6], (10, 25): [14.6, 8.0, 3.8]},
    "item2": {"svc": ([10, 26], [13.2, 7.2, 2.5]), (5, 20): [9.6, 9.6, 4.7], (10, 25): [13.2, 6.7, 2.4]},
    "item3": {"svc": ([17, 28, 37], [18.4, 4.6, 1.3, 1.7]), (5, 20, 40): [10, 7.6, 6.3, 1.2],
              (10, 25, 40): [13.5, 5.4, 3.1, 1.1]},
    "D8": {"svc": ([17, 31], [27.1, 5.8, 2.4]), (5, 20, 40): [15.0, 14.6, 6, 0.2], (10, 25, 40): [21.5, 6.9, 4.2, 0.2]},
    "D2": {"svc": ([25, 43, 71], [10.2, 1.7, 1.4, 0.3]), (5, 20, 40, 60): [2.5, 9.5, 2.8, 0.5, 1.2],
           (10, 25, 40, 60): [5.7, 5.7, 1.5, 0.6, 1.2]},
}
BENCH = {  # the bench's Monte Carlo (200 draws), docs/lgc-rendezvous.md "Results: Fig. 7.40"
    "item1": {"svc": [13.4, 8.0, 5.6], (5, 20): [10.6, 12.0, 7.2], (10, 25): [14.2, 8.3, 4.6]},
    "item2": {"svc": [12.9, 7.7, 2.9], (5, 20): [9.8, 9.7, 5.7], (10, 25): [12.9, 7.3, 3.3]},
    "item3": {"svc": [18.8, 5.0, 1.9, 0.8], (5, 20, 40): [10.0, 9.3, 6.7, 0.8], (10, 25, 40): [11.5, 8.5, 3.8, 0.8]},
    "D8": {"svc": [16.4, 6.3, 2.2], (5, 20, 40): [9.2, 10.7, 6.9, 0.5], (10, 25, 40): [11.6, 8.7, 4.9, 0.5]},
    "D2": {"svc": [20.4, 5.5, 2.6, 2.3], (5, 20, 40, 60): [9.4, 10.0, 7.2, 3.9, 3.1],
           (10, 25, 40, 60): [15.1, 7.3, 4.9, 3.8, 3.1]},
}


def row(res):
    return [c[1] for c in res["corr"]]


def main():
    np.set_printoptions(precision=3, suppress=True, linewidth=140)
    G = geometries()
    print("== Geometry (two-body conics, r446 Moon 1741.6 km, mu 4.904e12) ==")
    for k, g in G.items():
        _, _, _, rd5, _ = meas_rows(g, g.t5)
        print(f"{g.name:34s} phi {np.degrees(g.phi):7.2f} deg  T_A {g.TA:7.1f} s  phasing (CSM ahead +) "
              f"{g.phase_deg:+6.2f} deg  wedge {np.degrees(g.wedge):4.2f}  25 nm at {g.t25:6.1f} s  "
              f"Rdot(5 nm) {rd5 / FT:7.1f} fps")
    print("  R-446: item 1 phi 132.5, CSM 8.5 ahead, Rdot -319; D-2 237, LEM 7 ahead, closing 336; "
          "D-8 206, CSM 12.4 ahead, closing < 100; Fig. 7.23's 25 nm at 2520 s")

    # ------------------------------------------------ (a) validation: items 1-3 and Fig. 7.22
    print("\n== (a) Fig. 7.40, consistent covariance study with Fig. 7.27's (E_LEM)_0 (truth = filter) ==")
    print("   each row: time / rms fps per correction; R-446 | bench Monte Carlo (200 draws) | this script")
    results = {}
    for k, g in G.items():
        P = to_inertial(fig7_27(), g)
        for sch in R446[k]:
            res = run(g, "svc" if sch == "svc" else list(sch), P, P)
            results[(k, sch)] = res
            r446 = R446[k][sch] if sch != "svc" else R446[k][sch][1]
            times = "" if sch != "svc" else " SVC times R-446 " + "/".join(map(str, R446[k][sch][0]))
            label = "SVC" if sch == "svc" else "TC " + "/".join(map(str, sch))
            print(f"{k:5s} {label:14s} R-446 {r446} (sum {sum(r446):.1f}) | bench {BENCH[k][sch]} "
                  f"(sum {sum(BENCH[k][sch]):.1f}) | lincov {fmt(res)}{times}")
    rows = [("0.33%, 1 mr", 1, 0.33, [13.8, 7.7, 5.5], [540, 1380, 2050]),
            ("0.33%, 2 mr", 2, 0.33, [15.1, 9.1, 5.9], [660, 1440, 2050]),
            ("0.33%, 4 mr", 4, 0.33, [18.8, 11.5, 4.6], [900, 1680, 2050]),
            ("1%, 1 mr", 1, 1.0, [14.4, 8.9, 5.5], [600, 1440, 2052]),
            ("1%, 2 mr", 2, 1.0, [15.9, 10.6, 5.7], [720, 1560, 2052]),
            ("1%, 4 mr", 4, 1.0, [18.7, 13.7, 4.7], [900, 1740, 2050])]
    print("\n== (a) Fig. 7.22 (item 1 geometry, SVC) ==")
    g = G["item1"]
    P = to_inertial(fig7_27(), g)
    for lab, a, rr, r446, tr in rows:
        res = run(g, "svc", P, P, Setting(angle_mr=a, rr_pct=rr))
        print(f"  {lab:12s} R-446 {tr} s {r446} sum {sum(r446):.1f} | lincov "
              + ", ".join(f"{c[0]:.0f} s {c[1]:.1f}" for c in res["corr"]) + f"; sum {res['total']:.1f}")
    res = run(g, "svc", P, P, no_correction=True)
    S = res["final_cov_fps2"]
    print(f"  no midcourse correction: Delta V at 25 nm rms {np.sqrt(np.trace(S)):.1f}, mean |dV| "
          f"{mean_norm(S):.1f} fps (R-446 'average' 70; bench mean 70.4, rms 89.0)")

    # ------------------------------------------------ D-8 / D-2 with Fig. 7.27 (the bench's setting)
    print("\n== D-8, D-2 with Fig. 7.27 (truth = filter), the filter's SVC quantities at the marks ==")
    for k in ("D8", "D2"):
        g = G[k]
        P = to_inertial(fig7_27(), g)
        res = run(g, "svc", P, P, no_correction=True)
        sel = [m for m in res["marks"] if int(m[0]) % 120 == 0 or int(m[0]) in (840, 1020, 1500, 1680)]
        print(f"  {k}: no corrections: t s / to-go deg / ratio / sqrt(DELU) / sqrt(DELV) fps (Fig. 7.41's curve)")
        for m in sel:
            if m[0] <= 1800 or int(m[0]) % 600 == 0:
                print(f"     {m[0]:5.0f} {g.to_go_deg(m[0]):6.1f} {m[1]:6.3f} {m[2]:6.2f} {m[3]:7.2f}"
                      f"{'  band' if m[5] else ''}")
        S = res["final_cov_fps2"]
        print(f"  {k}: no midcourse correction: Delta V at 25 nm rms {np.sqrt(np.trace(S)):.1f}, "
              f"mean |dV| {mean_norm(S):.1f} fps" + ("  (R-446 Fig. 7.23 average 74; bench mean 51.9, rms 116.9)"
                                                     if k == "D8" else ""))

    # ------------------------------------------------ (b) scale of the covariance the R-446 numbers imply
    print("\n== (b) Implied scale s: truth and filter both s^2 x Fig. 7.27 (a consistent study) ==")
    scales = [0.25, 0.35, 0.5, 0.7, 1.0, 1.3, 1.6, 2.0, 2.5]
    for k in ("D8", "D2", "item1"):
        g = G[k]
        print(f"  {k}:")
        for sch in R446[k]:
            label = "SVC" if sch == "svc" else "TC " + "/".join(map(str, sch))
            r446 = R446[k][sch] if sch != "svc" else R446[k][sch][1]
            line = []
            for s in scales:
                P = to_inertial(fig7_27(s), g)
                res = run(g, "svc" if sch == "svc" else list(sch), P, P)
                line.append((s, res))
            print(f"    {label:14s} R-446 {r446} total {sum(r446):.1f}")
            for s, res in line:
                print(f"       s {s:4.2f}: {fmt(res)}")
    print("\n== (b') Filter fixed on Fig. 7.27, truth injection covariance s^2 x Fig. 7.27 (8.5: Fig. 8.17 "
          "'used the standard LEM ascent injection matrix') ==")
    for k in ("D8", "D2"):
        g = G[k]
        Pf = to_inertial(fig7_27(), g)
        for sch in R446[k]:
            label = "SVC" if sch == "svc" else "TC " + "/".join(map(str, sch))
            r446 = R446[k][sch] if sch != "svc" else R446[k][sch][1]
            print(f"  {k} {label:14s} R-446 {r446}")
            for s in (0.0, 0.25, 0.5, 1.0, 1.6):
                res = run(g, "svc" if sch == "svc" else list(sch), to_inertial(fig7_27(s), g), Pf)
                print(f"       truth s {s:4.2f}: {fmt(res)}")

    # ------------------------------------------------ (c) single trajectories and the uncorrected misses
    print("\n== (c) Single trajectories: uncorrected closest approach (nonlinear conics) ==")
    for k, errs, lab in (("D2", ([3280, 2280, 1830], [4.0, 5.9, 4.1]), "Fig. 8.7's sigmas, all +"),
                         ("D2", ([2580, 1810, 2730], [3.5, 6.5, 6.6]), "Fig. 7.27's errors, all +"),
                         ("D8", ([2580, 1810, 2730], [3.5, 6.5, 6.6]), "Fig. 7.27's errors, all +"),
                         ("D8", ([3520, 3780, 2830], [5.1, 7.8, 5.3]), "Fig. 8.8's sigmas, all +"),
                         ("item1", ([2580, 1810, 2730], [3.5, 6.5, 6.6]), "Fig. 7.27's errors, all +")):
        g = G[k]
        T = g.local_axes()
        dx = np.concatenate([T @ (np.array(errs[0]) * FT), T @ (np.array(errs[1]) * FT)])
        m, tca = closest_approach(g, dx)
        # the same with Z = X x Y (the other Z sign)
        T2 = T.copy(); T2[:, 2] *= -1
        dx2 = np.concatenate([T2 @ (np.array(errs[0]) * FT), T2 @ (np.array(errs[1]) * FT)])
        m2, _ = closest_approach(g, dx2)
        print(f"  {k:5s} {lab:28s} miss {m:6.2f} nm at {tca - g.TA:+6.0f} s from T_A (other Z sign {m2:6.2f})")
    print("  R-446: item 1 8.4 nm; D-2 12.2 nm (Fig. 8.17); D-8 10.8 nm (Fig. 8.18). "
          "Bench: D-2 24.2 (Fig. 8.7), 21.4 (Fig. 7.27); D-8 4.1 (Fig. 7.27), 8.4 (Fig. 8.8)")
    # statistical size of the uncorrected miss: linear miss at the nominal closest approach
    print("\n  rms uncorrected miss at T_A (linear, position at T_A relative to the aim point) per covariance:")
    for k in ("item1", "D8", "D2"):
        g = G[k]
        Phi = g.phi0(g.TA)
        for lab, El in (("Fig. 7.27", fig7_27()), ("Fig. 8.7 sigmas", sigmas([3280, 2280, 1830], [4.0, 5.9, 4.1])),
                        ("Fig. 8.8 sigmas", sigmas([3520, 3780, 2830], [5.1, 7.8, 5.3]))):
            P = to_inertial(El, g)
            Pm = (Phi @ P @ Phi.T)[:3, :3]
            print(f"     {k:5s} {lab:16s} rms |dr(T_A)| {np.sqrt(np.trace(Pm)) / NM:6.2f} nm")

    # ------------------------------------------------ (d) the readings that fit, and what stays
    print("\n== (d) Angle biases: with the bias states (Fig. 7.27: 10 mr prior, drawn) or without them ==")
    for k in ("item1", "item2", "item3"):
        g = G[k]
        P = to_inertial(fig7_27(), g)
        r = run(g, "svc", P, P, Setting(bias_prior_mr=1e-6))
        print(f"  {k} SVC without bias states: {fmt(r)}   (R-446 {R446[k]['svc'][0]} min "
              f"{R446[k]['svc'][1]}; with them: {fmt(results[(k, 'svc')])})")
    print("  D-8, Fig. 7.23's six rows: R-446 | s = 1.45 without bias states | s = 1.45 with | s = 1 with (the bench)")
    g = G["D8"]
    rows23 = [(1, 0.33, "840 1860 2520: 27.1 5.8 2.4"), (2, 0.33, "840 1860 2526: 26.7 8.3 3.5"),
              (4, 0.33, "960 1860 2525: 26.1 9.6 4.1"), (1, 1.0, "840 1800 2529: 27.0 7.4 3.4"),
              (2, 1.0, "840 1860 2532: 26.6 9.8 4.5"), (4, 1.0, "960 1980 2522: 25.9 12.5 4.7")]
    for a, rr, txt in rows23:
        cells = []
        for s_, bp in ((1.45, 1e-6), (1.45, 10.0), (1.0, 10.0)):
            P = to_inertial(fig7_27(s_), g)
            r = run(g, "svc", P, P, Setting(angle_mr=a, rr_pct=rr, bias_prior_mr=bp))
            cells.append(" ".join(f"{c[0]:.0f}" for c in r["corr"]) + ": " + " ".join(f"{c[1]:.1f}" for c in r["corr"]))
        print(f"    {rr:4.2f}% {a} mr  {txt} | " + " | ".join(cells))
    for k, scl in (("D8", (1.45, 1.6, 1.75)), ("D2", (0.25, 0.35, 0.45))):
        g = G[k]
        for s_ in scl:
            P = to_inertial(fig7_27(s_), g)
            print(f"  {k} s {s_:4.2f} without bias states: " + " | ".join(
                ("SVC " if sch == "svc" else "TC " + "/".join(map(str, sch)) + " ")
                + fmt(run(g, "svc" if sch == "svc" else list(sch), P, P, Setting(bias_prior_mr=1e-6)))
                for sch in R446[k]))
    g = G["D2"]
    for s_ in (0.3, 0.4):
        P = to_inertial(fig7_27(s_), g)
        print(f"  D2 s {s_} TC 5/20/40/60 without the 7.5.2 projection in the band: "
              f"{fmt(run(g, [5, 20, 40, 60], P, P, tc_policy='none'))}  (R-446 2.5, 9.5, 2.8, 0.5, 1.2)")
    print("\n== (e) D-2's late corrections against any injection covariance (consistent study, random shapes) ==")
    print("   sigmas 0.05-3 x Fig. 7.27's per axis (log-uniform), x-xdot, y-ydot, z-zdot correlations in (-0.95, 0.95);")
    print("   kept: TC 10/25/40/60's first correction within 4.5-7 fps (R-446 5.7)")
    rng = np.random.default_rng(446)
    base = np.sqrt(np.diag(fig7_27())) / FT
    for bp in (10.0, 1e-6):
        kept = []
        for _ in range(150):
            m = np.exp(rng.uniform(np.log(0.05), np.log(3.0), 6))
            c = rng.uniform(-0.95, 0.95, 3)
            sg = base * m
            P = to_inertial(sigmas(sg[:3], sg[3:], c), g)
            r = run(g, [10, 25, 40, 60], P, P, Setting(bias_prior_mr=bp))
            v = row(r)
            if 4.5 <= v[0] <= 7.0:
                kept.append(v)
        kept = np.array(kept)
        lab = "with bias states" if bp > 1 else "without bias states"
        if len(kept):
            print(f"  {lab}: {len(kept)} of 150 kept; smallest 25-min {kept[:, 1].min():.1f} (R-446 5.7), 40-min "
                  f"{kept[:, 2].min():.1f} (1.5), 60-min {kept[:, 3].min():.1f} (0.6), 25 nm {kept[:, 4].min():.1f} (1.2) fps")
        for s_ in (0.05,):
            r = run(g, [10, 25, 40, 60], to_inertial(fig7_27(s_), g), to_inertial(fig7_27(s_), g),
                    Setting(bias_prior_mr=bp))
            print(f"    {lab}, s = {s_} (almost no injection error): {fmt(r)}")


if __name__ == "__main__":
    main()
