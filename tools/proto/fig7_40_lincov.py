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

Issue 18, second pass (each flag prints its own study instead of the above; about 15 s each):
  --last    Fig. 7.40 items 1-2, the last (25 nm) corrections: R-446, the bench and this study, the 95 %
            range of a 200-run rms, the candidate causes (angle-bias estimation, the 25 nm time, the
            10 mr pointing, the definition of the number), and the relation R-446's own equations impose
            (the last correction is a function of the time of the correction before it alone);
  --fig722  Fig. 7.22 row 1: the distribution of the LGC bench's statistic (a 100-run sum of rms);
  --cases   Figs. 7.30/7.32 cases 1-14 as single runs (fixed errors, drawn noise: a linear Monte Carlo of
            the same linear system), R-446's rank in each and the mean rank, independent or one shared draw.
"""
import os
import sys

import numpy as np

FT = 0.3048
NM = 1852.0
MU = 4.904e12
RM = 1741.6e3
R_CSM = RM + 80.0 * NM
MR = 1e-3
DEG = np.pi / 180.0


# ---------------------------------------------------------------- two-body (universal variables)
# The prototypes' one universal-variable Kepler (tools/proto/fig9_3_backup_abort.py; numpy, no bench
# code), with mu as a parameter for the mu-error cases.
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fig9_3_backup_abort import kepler  # noqa: E402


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
        no_correction=False, t_end=None, trace=False, t_final=None, delay_s=0.0, samples=0, rng=None,
        x0_mean=None, bias_mean=None, angle_true_mr=None, forcing=None, noise_key=None):
    """schedule: 'svc' or a list of fixed times (min), then every 20 min after the last.

    Returns a dict: corrections [(t_s, rms_fps, kind, range_nm, sqrt(DELV) fps)], total, filter quantities.

    Options added for issue 18 (--last, --fig722, --cases; all off by default, the default output
    is unchanged):
      t_final        time of the last (25 nm) correction instead of the nominal 25 nm time geo.t25;
      delay_s        each midcourse correction flown delay_s after the mark that decided it (C* and
                     the estimate extrapolated to then; the mark grid is unchanged);
      samples        a linear Monte Carlo of the same linear system beside the covariance: that many
                     runs of the truth [dr, dv, b] and the estimate, driven by drawn mark noise and
                     pointing errors (out["dv"]: one 3 x samples array per correction, fps);
      x0_mean, bias_mean   fixed (not drawn) injection errors (inertial SI, 6) and angle biases (rad, 2)
                     added to every sample (a single-run case of Figs. 7.30/7.32);
      angle_true_mr  the truth's angle noise when it differs from the filter's (cases 8, 14);
      forcing        g(t): a deterministic 6-vector the truth's relative deviation carries beside
                     Phi (the LEM-minus-CSM deviation of a mu error or a CSM ephemeris error,
                     cases 10-12): between t1 and t2 the truth gains g(t2) - Phi g(t1);
      noise_key      draw each mark's noise (per mark and measurement: range rate, beta, theta) and each
                     correction's pointing from its own stream keyed by (noise_key, kind, index), so that
                     sample i sees the same noise in every case (common random numbers across cases)."""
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
    out = {"corr": [], "marks": [], "dv": []}
    Z = None
    if samples:
        rng = np.random.default_rng(1) if rng is None else rng
        Z = np.zeros((n, samples))
        Lp = np.linalg.cholesky(P0_true + 1e-30 * np.eye(6)) if np.any(P0_true) else np.zeros((6, 6))
        Z[:6] = Lp @ rng.standard_normal((6, samples))
        Z[6:8] = st.bias_true * rng.standard_normal((2, samples))
        if x0_mean is not None:
            Z[:6] += np.asarray(x0_mean)[:, None]
        if bias_mean is not None:
            Z[6:8] += np.asarray(bias_mean)[:, None]
    r_true = None if angle_true_mr is None else (angle_true_mr * MR)**2

    def normals(shape, *key):
        if noise_key is None:
            return rng.standard_normal(shape)
        return np.random.default_rng([noise_key, *key]).standard_normal(shape)
    n_mark = 0
    if schedule != "svc":
        fixed = [m * 60.0 for m in schedule]
        while fixed[-1] + 1200.0 < geo.t25:
            fixed.append(fixed[-1] + 1200.0)
        fixed = [f for f in fixed if f < geo.t25]
    t = 0.0
    t_stop = (geo.t25 if t_final is None else t_final) if t_end is None else t_end

    def propagate(t1, t2):
        nonlocal C, E, X, Z
        P6 = geo.phi0(t2) @ np.linalg.inv(geo.phi0(t1))
        P8 = np.eye(8)
        P8[:6, :6] = P6
        A = np.zeros((n, n))
        A[T8, T8] = P8
        A[S8, S8] = P8
        C = A @ C @ A.T
        E = P8 @ E @ P8.T
        X = P6 @ X @ P6.T
        if Z is not None:
            Z = A @ Z
            if forcing is not None:
                Z[:6] += (forcing(t2) - P6 @ forcing(t1))[:, None]

    def correct(tc, kind, project=False):
        nonlocal C, X, Z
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
        if Z is not None:
            dv = B @ Z[S8]
            out["dv"].append(dv / FT)
            Z = L @ Z
            if st.point > 0:
                w = normals(dv.shape, 2, len(out["dv"]))
                m = np.linalg.norm(dv, axis=0)
                u = dv / np.where(m > 0, m, 1.0)
                err = st.point * m * (w - np.sum(w * u, axis=0) * u)
                Z[3:6] += err
                Z[11:14] += err

    tm = 0.0  # the last mark's time: marks stay on the interval's grid whatever delay_s is
    while True:
        tn = tm + st.interval
        if tn >= t_stop:
            propagate(t, t_stop)
            t = t_stop
            break
        propagate(t, tn)
        t = tm = tn
        n_mark += 1
        Hr, Hb, Ht, rdot, _ = meas_rows(geo, t)
        rows = []
        if st.range_rate:
            rv = (st.rr_pct / 100 * rdot)**2 + st.rr_floor**2
            rows.append((Hr, rv, rv, 0))
        if st.angles:
            ra = (st.angle_mr * MR)**2
            rt = ra if r_true is None else r_true
            rows += [(Hb, ra, rt, 1), (Ht, ra, rt, 2)]
        for H, Rv, Rt, jrow in rows:
            s = H @ E @ H + Rv
            K = E @ H / s
            E = E - np.outer(K, H @ E)
            G = np.eye(n)
            G[S8, T8] += np.outer(K, H)
            G[S8, S8] -= np.outer(K, H)
            C = G @ C @ G.T
            C[S8, S8] += np.outer(K, K) * Rt
            if Z is not None:
                Z = G @ Z
                Z[S8] += np.outer(K, np.sqrt(Rt) * normals(Z.shape[1], 1, n_mark, jrow))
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
        if trace:
            out.setdefault("E_marks", []).append((t, E.copy()))
        if no_correction:
            continue
        fire, kind, proj = False, None, False
        if schedule == "svc":
            if not in_band and delv > 0 and ratio_now < ratio:
                fire, kind = True, "svc"
        else:
            if fixed and t >= fixed[0] - 1e-6:
                fixed.pop(0)
                fire, kind, proj = True, "tc", (in_band and tc_policy == "project")
        if fire:
            if delay_s > 0:
                propagate(t, t + delay_s)
                t = t + delay_s
            correct(t, kind, project=proj)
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


# ---------------------------------------------------------------- issue 18, second pass (flags)
# --last    Fig. 7.40 items 1-2: the last (25 nm) corrections against R-446's, and the candidate causes
# --fig722  Fig. 7.22 row 1: the distribution of a 100-run "sum of per-correction rms" (the LGC bench's statistic)
# --cases   Figs. 7.30/7.32 cases 1-2, 4-14: single runs (fixed errors) as distributions, R-446's rank in each
BENCH_LAST = {  # tests/acceptance/disagreements.yaml "measured" (200 draws), or docs (reproduced rows)
    ("item1", "svc"): (5.6, "reproduced"), ("item1", (5, 20)): (7.2, "reproduced"),
    ("item1", (10, 25)): (4.558413002, "fig7_40.item1_TC_10_25.last_rms"),
    ("item2", "svc"): (2.903197446, "fig7_40.item2_SVC.last_rms"),
    ("item2", (5, 20)): (5.668891849, "fig7_40.item2_TC_5_20.last_rms"),
    ("item2", (10, 25)): (3.316227756, "fig7_40.item2_TC_10_25.last_rms"),
}
LAST_ROWS = [("item1", "svc"), ("item1", (5, 20)), ("item1", (10, 25)),
             ("item2", "svc"), ("item2", (5, 20)), ("item2", (10, 25))]


def _label(sch):
    return "SVC" if sch == "svc" else "TC " + "/".join(map(str, sch))


def _r446_row(k, sch):
    return R446[k][sch] if sch != "svc" else R446[k][sch][1]


def _sched(sch):
    return "svc" if sch == "svc" else list(sch)


def rms_sampling(S_fps2, n_runs, reps=4000, rng=None):
    """2.5 / 50 / 97.5 % of the rms of n_runs draws of a zero-mean Gaussian 3-vector of covariance S."""
    rng = np.random.default_rng(11) if rng is None else rng
    Lc = np.linalg.cholesky(S_fps2 + 1e-12 * np.eye(3))
    x = rng.standard_normal((reps, n_runs, 3)) @ Lc.T
    r = np.sqrt(np.mean(np.sum(x**2, axis=2), axis=1))
    return np.percentile(r, [2.5, 50, 97.5])


def info_curve(geo, st=Setting(), t_final=None):
    """F(t) = tr B25 Phi(t25, t) E(t) Phi^T B25^T (fps^2) at each mark: what the aim-relevant uncertainty
    at 25 nm would be if tracking stopped at t. By R-446's own equations (Figs. 7.11, 7.13: E is not
    changed by a correction, X = (I + JB)(X' - E)(I + JB)^T + E, and B(t25) Phi(t25, t2) (I + J B(t2)) = 0
    for a fixed-T_A retarget), sqrt(DELV) at 25 nm after a correction at t2 is sqrt(F(t2) - F(t25)) plus
    the 10 mr pointing term: a function of t2 alone, whatever came before."""
    P = to_inertial(fig7_27(), geo)
    tf = geo.t25 if t_final is None else t_final
    res = run(geo, "svc", P, P, st, no_correction=True, t_end=tf, trace=True)
    Bf = np.hstack([geo.cstar(tf), -np.eye(3)])
    Ef = res["E"][:6, :6]
    F25 = np.trace(Bf @ Ef @ Bf.T) / FT**2
    F = {}
    for t, E in res["E_marks"]:
        Ph = geo.phi0(tf) @ np.linalg.inv(geo.phi0(t))
        M = Ph @ E[:6, :6] @ Ph.T
        F[round(t)] = np.trace(Bf @ M @ Bf.T) / FT**2
    return F, F25


def last_study():
    G = geometries()
    P = {k: to_inertial(fig7_27(), G[k]) for k in ("item1", "item2")}
    print("== (L1) Fig. 7.40 items 1-2, the last (25 nm) correction: R-446 | bench | this study ==")
    print("   study: the consistent covariance study (Fig. 7.27 truth = filter, bias states, 10 mr pointing),")
    print("   its 95 % range for an rms of 200 draws (the bench's statistic), and R-446's value against it")
    base = {}
    for k, sch in LAST_ROWS:
        g = G[k]
        r = run(g, _sched(sch), P[k], P[k])
        base[(k, sch)] = r
        lo, med, hi = rms_sampling(r["final_cov_fps2"], 200)
        b, bid = BENCH_LAST[(k, sch)]
        r446 = _r446_row(k, sch)[-1]
        print(f"  {k} {_label(sch):9s} R-446 {r446:4.1f} | bench {b:6.3f} ({bid}) | study {r['corr'][-1][1]:5.2f} "
              f"(sqrt DELV {r['corr'][-1][4]:5.2f}), 200-run rms 95 % [{lo:4.2f}, {hi:4.2f}]: bench "
              f"{'inside' if lo <= b <= hi else 'OUTSIDE'}, R-446 {'inside' if lo <= r446 <= hi else 'OUTSIDE'}"
              f" ({100 * (r446 / r['corr'][-1][1] - 1):+.0f} %); earlier {', '.join(f'{c[1]:.1f}' for c in r['corr'][:-1])}"
              f" against R-446 {', '.join(map(str, _r446_row(k, sch)[:-1]))}")

    print("\n== (L2) The last correction depends only on the time t2 of the correction before it ==")
    print("   (R-446's own equations, see info_curve): the study's sqrt(F(t2) - F(t25)) against rows with other first")
    print("   corrections, and the increments F(a) - F(b) (fps^2) R-446's rounded rows imply against the study's")
    for k, t2s, pts in (("item1", (20, 23, 25), {20: 6.6, 23: 5.5, 25: 3.8}),
                        ("item2", (20, 25, 26), {20: 4.7, 25: 2.4, 26: 2.5})):
        g = G[k]
        F, F25 = info_curve(g)
        cells = []
        for m in t2s:
            alt = run(g, [5, m] if m != 5 else [5], P[k], P[k]) if m > 10 else None
            alt2 = run(g, [10, m], P[k], P[k]) if m > 10 else None
            cells.append(f"t2 {m} min: sqrt(F - F25) {np.sqrt(F[m * 60] - F25):4.2f}, TC 5/{m} last "
                         f"{alt['corr'][-1][1]:4.2f}, TC 10/{m} last {alt2['corr'][-1][1]:4.2f}, R-446 {pts[m]}")
        print(f"  {k} (25 nm at {g.t25:.0f} s): " + "; ".join(cells))
        for a, b_ in zip(t2s[:-1], t2s[1:]):
            ra_lo, ra_hi = pts[a] - 0.05, pts[a] + 0.05
            rb_lo, rb_hi = pts[b_] - 0.05, pts[b_] + 0.05
            print(f"     F({a} min) - F({b_} min): R-446 {pts[a]**2 - pts[b_]**2:6.2f} "
                  f"[{ra_lo**2 - rb_hi**2:6.2f}, {ra_hi**2 - rb_lo**2:6.2f} with its rounding] | study "
                  f"{F[a * 60] - F[b_ * 60]:6.2f}   (must be >= 0: tracking only adds information)")
        m = t2s[-1]
        print(f"     F({m} min) - F(25 nm): R-446 {pts[m]**2:6.2f} | study {F[m * 60] - F25:6.2f}")

    print("\n== (L3) Candidate causes, each row's three corrections (R-446 | study under the candidate) ==")

    def rows_under(label, **kw):
        print(f"  {label}")
        for k, sch in LAST_ROWS:
            g = G[k]
            st = kw.get("st", Setting())
            extra = {kk: v for kk, v in kw.items() if kk not in ("st", "dt25")}
            if "dt25" in kw:
                extra["t_final"] = g.t25 + kw["dt25"]
            r = run(g, _sched(sch), P[k], P[k], st, **extra)
            print(f"     {k} {_label(sch):9s} R-446 {_r446_row(k, sch)} | {fmt(r)}")

    rows_under("(a) angle biases: no bias states (biases zero, not estimated)", st=Setting(bias_prior_mr=1e-6))
    for bp in (5.0, 2.0, 1.0):
        rows_under(f"(a) angle biases: prior and actual {bp} mr (Fig. 7.27: 10 mr)", st=Setting(bias_prior_mr=bp))
    rows_under("(a) angle biases: filter prior 10 mr, actual bias 5 mr (Fig. 7.27's 'actual' column)",
               st=Setting(bias_true_mr=5.0))
    rows_under("(b) the 25 nm point 15 s earlier (item 1: 2049 s, R-446's 2050)", dt25=-15.0)
    print("  (b) how much earlier the last correction would have to come to give R-446's value:")
    for k, sch in LAST_ROWS:
        g = G[k]
        target = _r446_row(k, sch)[-1]
        a, b_ = -400.0, 0.0
        f = lambda d: run(g, _sched(sch), P[k], P[k], t_final=g.t25 + d)["corr"][-1][1] - target
        if f(a) > 0:
            print(f"     {k} {_label(sch):9s}: more than 400 s")
            continue
        for _ in range(18):
            mdl = 0.5 * (a + b_)
            if f(mdl) > 0:
                b_ = mdl
            else:
                a = mdl
        d = 0.5 * (a + b_)
        print(f"     {k} {_label(sch):9s}: {d:+6.0f} s (at {np.linalg.norm(g.rel(g.t25 + d)[0]) / NM:4.1f} nm)")
    rows_under("(c) no pointing error (0 mr)", st=Setting(point_mr=0.0))
    rows_under("(c) pointing error 20 mr", st=Setting(point_mr=20.0))
    print("  (d) the definition of the last correction's number (study, 25 nm), R-446 in brackets:")
    for k, sch in LAST_ROWS:
        g = G[k]
        r = base[(k, sch)]
        S = r["final_cov_fps2"]
        t = g.t25
        Ph = g.phi0(g.TA) @ np.linalg.inv(g.phi0(t))
        rl, vl = g.lem(g.TA)
        rc, vc = g.csm(g.TA)
        D = np.linalg.solve(Ph[:3, 3:], vc - vl)  # d(Delta V)/d(T_A) with the aim point moving with the CSM
        Pp = np.eye(3) - np.outer(D, D) / (D @ D)
        # the true required correction B x (truth, before the last correction), not the estimate
        C = run(g, _sched(sch), P[k], P[k], t_end=t)["C"]
        B = np.zeros((3, 8))
        B[:, :6] = np.hstack([g.cstar(t), -np.eye(3)])
        true_req = np.sqrt(np.trace(B @ C[:8, :8] @ B.T)) / FT
        # the same algebra: B(t25) Phi(t25, t2) (I + J B(t2)) for the row's correction before 25 nm
        t2 = r["corr"][-2][0]
        B2 = np.hstack([g.cstar(t2), -np.eye(3)])
        IJB = np.eye(6)
        IJB[3:6, :] += B2
        Bf = np.hstack([g.cstar(t), -np.eye(3)])
        Pt = g.phi0(t) @ np.linalg.inv(g.phi0(t2))
        null = np.abs(Bf @ Pt @ IJB).max() / np.abs(Bf @ Pt).max()
        print(f"     {k} {_label(sch):9s} [{_r446_row(k, sch)[-1]}] rms {r['corr'][-1][1]:4.2f}; sqrt(DELV) "
              f"{r['corr'][-1][4]:4.2f}; mean |dV| {mean_norm(S):4.2f}; free arrival time (the component "
              f"along d dV / d T_A removed) {np.sqrt(np.trace(Pp @ S @ Pp)):4.2f}; the true required correction "
              f"{true_req:4.2f}; |B25 Phi (I + J B2)| / |B25 Phi| {null:.1e}")
    print("     the first corrections under 'mean |dV|' (R-446 prints rms for them, the study's rms match):")
    for k, sch in LAST_ROWS[:1] + LAST_ROWS[3:4]:
        g = G[k]
        r = run(g, _sched(sch), P[k], P[k], samples=20000)
        print(f"     {k} {_label(sch):9s} R-446 {_r446_row(k, sch)} | rms "
              + ", ".join(f"{np.sqrt(np.mean(np.sum(d**2, axis=0))):.1f}" for d in r["dv"]) + " | mean |dV| "
              + ", ".join(f"{np.mean(np.linalg.norm(d, axis=0)):.1f}" for d in r["dv"]))


def fig722_study(reps=1000, n_runs=100):
    G = geometries()
    g = G["item1"]
    P = to_inertial(fig7_27(), g)
    print("== (F1) Fig. 7.22 row 1 (0.33 %, 1 mr, SVC; item 1 geometry) ==")
    r0 = run(g, "svc", P, P)
    r4 = run(g, "svc", P, P, delay_s=4.0)
    print(f"  covariance study: {fmt(r0)}  (R-446 540 s 13.8, 1380 s 7.7, 2050 s 5.5; sum 27.0)")
    print(f"  each correction flown 4 s after its mark (the LGC's decision in its own job): {fmt(r4)} "
          f"(sum {r4['total']:.2f} against {r0['total']:.2f})")
    r = run(g, "svc", P, P, samples=reps * n_runs, rng=np.random.default_rng(722))
    dv = [d.reshape(3, reps, n_runs) for d in r["dv"]]
    per = np.array([np.sqrt(np.mean(np.sum(d**2, axis=0), axis=1)) for d in dv])  # (n_corr, reps)
    s = per.sum(axis=0)
    q = np.percentile(s, [2.5, 50, 97.5])
    print(f"  linear Monte Carlo, {reps} sets of {n_runs} runs: the sum of the per-correction rms of a set: "
          f"median {q[1]:.2f}, 95 % [{q[0]:.2f}, {q[2]:.2f}] fps; per correction medians "
          + ", ".join(f"{np.median(p):.2f} [{np.percentile(p, 2.5):.2f}, {np.percentile(p, 97.5):.2f}]" for p in per))
    for lab, v in (("R-446's 27.0", 27.0), ("the LGC bench with the shadow decision 28.71", 28.71),
                   ("the LGC bench now 29.22", 29.2155)):
        print(f"    {lab}: {100 * np.mean(s < v):5.1f} % of the sets are below it")
    # the registry's check fails when R-446's 27.0 is below the set's bootstrap interval; the bench's interval
    # reached 2.04 fps below its sum (29.2155 - 27.1750): the sets whose sum exceeds 27.0 + 2.04
    print(f"    sets whose sum exceeds 27.0 + 2.04 (R-446 below a bootstrap interval as wide as the bench's): "
          f"{100 * np.mean(s > 29.04):.1f} %")
    print(f"    the bench's per-correction rms 14.9 / 8.7 / 5.6 fps: at the "
          + ", ".join(f"{100 * np.mean(p < v):.0f}" for p, v in zip(per, (14.9, 8.7, 5.6))) + " % points of the sets")


R446_CASES = {  # Figs. 7.30 / 7.32: n, total Delta V (fps); the bench's median [95 %] and rank (LastTest log)
    1: (3, 27.0, "27.9 [22.9, 36.8]", 0.41), 2: (3, 13.4, "11.3 [3.4, 24.1]", 0.72), 3: (3, 90.4, "118.0 [100.7, 139.3]", None),
    4: (3, 30.6, "29.1 [23.2, 40.2]", 0.64), 5: (3, 78.0, "73.2 [66.8, 80.3]", 0.87), 6: (3, 80.0, "72.5 [65.0, 79.4]", 0.99),
    7: (4, 60.6, "34.4 [23.3, 63.4]", 0.97), 8: (3, 43.7, "42.0 [27.5, 70.9]", 0.55), 9: (3, 28.3, "27.9 [23.0, 37.0]", 0.51),
    10: (3, 32.0, "30.2 [25.0, 37.9]", 0.67), 11: (3, 51.3, "48.6 [42.9, 63.4]", 0.64), 12: (3, 54.8, "50.0 [44.5, 64.0]", 0.82),
    13: (3, 53.4, "37.3 [30.0, 53.8]", 0.97), 14: (3, 96.1, "54.2 [34.5, 101.8]", 0.96),
}


def case_setup(geo, case):
    """Fig. 7.27's standard run and the case's change (readings as in docs/lgc-rendezvous.md, 'Readings of the
    case text': errors on the LEM's local axes at injection, all positive; actual bias 5 mr on both angles).
    Z is the sign the bench reads from case 1's uncorrected miss (8.44 nm, R-446 8.4; the other sign gives
    9.00, section (c) of the default output), here and on the CSM's axes (cases 11-12: 15.72 / 16.07 nm,
    the bench's, R-446 16.1 / 16.4)."""
    T = geo.local_axes()
    T[:, 2] *= -1.0
    x0 = np.concatenate([T @ (np.array([2580.0, 1810.0, 2730.0]) * FT), T @ (np.array([3.5, 6.5, 6.6]) * FT)])
    P = to_inertial(fig7_27(), geo)
    kw = dict(E0=P, x0=x0, bias=np.array([5.0, 5.0]) * MR, st=dict(bias_true_mr=0.0), angle_true=None, forcing=None)
    if case == 2:
        kw["x0"] = 0 * x0
    if case == 3:
        kw["bias"] = np.array([15.0, 15.0]) * MR
        kw["st"]["bias_prior_mr"] = 1e-6
    if case in (4, 6):
        kw["bias"] = np.array([30.0, 30.0]) * MR
    if case in (5, 6):
        kw["x0"] = 3 * x0
    if case == 7:
        kw["E0"] = 10 * P
    if case == 8:
        kw["angle_true"] = 3.0
    if case == 9:
        kw["st"]["point_mr"] = 0.0
    if case in (13, 14):
        kw["st"].update(range_rate=False, bias_prior_mr=1.0)
        kw["bias"] = np.array([1.0, 1.0]) * MR
    if case == 14:
        kw["angle_true"] = 3.0
    if case in (10, 11, 12):
        rc0, vc0 = geo.csm(0.0)
        up = rc0 / np.linalg.norm(rc0)
        z = np.cross(rc0, vc0)
        z /= np.linalg.norm(z)
        Tc = np.column_stack([np.cross(z, up), up, -z])
        dc = np.zeros(6)
        if case in (11, 12):  # the actual CSM minus the LGC's ephemeris at injection, CSM local axes
            dc = np.concatenate([Tc @ (np.array([-8700.0, -790.0, -1750.0]) * FT), Tc @ (np.array([-0.7, -7.6, -2.9]) * FT)])
        mu_t = MU * (0.999 if case in (10, 12) else 1.0)
        cache = {}

        def g_eff(t):
            key = round(t, 6)
            if key not in cache:
                rl, vl = kepler(geo.r0, geo.v0, t, mu_t)
                rl0, vl0 = kepler(geo.r0, geo.v0, t)
                rcm, vcm = kepler(rc0 + dc[:3], vc0 + dc[3:], t, mu_t)
                rcn, vcn = kepler(rc0, vc0, t)
                # the LEM's deviation minus the CSM's: what the relative measurements see
                cache[key] = np.concatenate([(rl - rl0) - (rcm - rcn), (vl - vl0) - (vcm - vcn)])
            return cache[key]
        kw["forcing"] = g_eff
        kw["x0"] = x0 + g_eff(0.0)  # d(0) = x0 - dc(0)
    return kw


def cases_study(samples=4000):
    G = geometries()
    g = G["item1"]
    print("== (C) Figs. 7.30/7.32 single runs: fixed injection errors and biases, drawn mark noise and pointing ==")
    print("   a linear Monte Carlo of the study (the last correction at the nominal 25 nm time); total = sum |dV|")
    print("   (every case draws sample i's mark noise and pointing from the same keyed streams: common random numbers)")
    ranks, ranks_bench, tots = [], [], []
    for case in range(1, 15):
        kw = case_setup(g, case)
        st = Setting(**kw["st"])
        r = run(g, "svc", np.zeros((6, 6)), kw["E0"], st, samples=samples, rng=np.random.default_rng(730 + case),
                x0_mean=kw["x0"], bias_mean=kw["bias"], angle_true_mr=kw["angle_true"], forcing=kw["forcing"],
                noise_key=730)
        tot = sum(np.linalg.norm(d, axis=0) for d in r["dv"])
        n, r446, bench, rb = R446_CASES[case]
        rank = np.mean(tot < r446)
        q = np.percentile(tot, [2.5, 50, 97.5])
        times = "/".join(f"{c[0]:.0f}" for c in r["corr"])
        tag = "" if case != 3 else "  (not in the mean rank)"
        print(f"  case {case:2d}: {len(r['corr'])} corrections ({times} s), total median {q[1]:5.1f} [{q[0]:5.1f}, "
              f"{q[2]:5.1f}], mean {tot.mean():5.1f} | R-446 {n}, {r446:5.1f}: rank {rank:4.2f} | bench {bench}"
              + (f", rank {rb:.2f}" if rb is not None else "") + tag)
        if case != 3:
            ranks.append(rank)
            ranks_bench.append(rb)
            tots.append(tot)
    m = np.mean(ranks)
    print(f"  mean rank of R-446's total over cases 1-2, 4-14: study {m:.3f}, bench {np.mean(ranks_bench):.3f} "
          f"(0.5 +/- {1.96 / np.sqrt(12) / np.sqrt(len(ranks)):.3f} if R-446's runs were draws of these "
          f"distributions); above the study's median in {sum(x > 0.5 for x in ranks)} of {len(ranks)}")
    # the caveat: if R-446 flew every case with one noise draw, sample i of every case is that draw
    tots = np.array(tots)
    own = np.array([[np.mean(tc < tc[i]) for i in range(tots.shape[1])] for tc in tots])  # (case, sample)
    mr = own.mean(axis=0)
    q = np.percentile(mr, [2.5, 97.5])
    print(f"  mean rank if R-446's 13 runs shared one noise draw (sample i of every case): 95 % [{q[0]:.3f}, {q[1]:.3f}]; "
          f"{100 * np.mean(mr >= m):.1f} % of the draws reach the study's {m:.3f}, {100 * np.mean(mr >= 0.748):.1f} % the bench's 0.748")
    sel = [i for i, c in enumerate([c for c in range(1, 15) if c != 3]) if c not in (7, 13, 14)]
    ms = np.mean([ranks[i] for i in sel])
    print(f"  without cases 7, 13, 14 (ranks {ranks[5]:.2f}, {ranks[11]:.2f}, {ranks[12]:.2f}): mean rank {ms:.3f} "
          f"(0.5 +/- {1.96 / np.sqrt(12) / np.sqrt(len(sel)):.3f} for {len(sel)} cases)")
    # linearity at 3 x the errors: the correction at 540 s with perfect knowledge, Newton shooting on conics
    def shoot(r, v, t):
        vv = v.copy()
        for _ in range(30):
            e = kepler(r, vv, g.TA - t)[0] - g.rA
            if np.linalg.norm(e) < 1e-4:
                break
            vv = vv - np.linalg.solve(stm(r, vv, g.TA - t)[:3, 3:], e)
        return vv
    x1 = case_setup(g, 1)["x0"]
    cells = []
    for s_ in (1.0, 3.0):
        rt, vt = kepler(g.r0 + s_ * x1[:3], g.v0 + s_ * x1[3:], 540.0)
        lin = np.hstack([g.cstar(540.0), -np.eye(3)]) @ (g.phi0(540.0) @ (s_ * x1))
        cells.append(f"x{s_:.0f}: nonlinear {np.linalg.norm(shoot(rt, vt, 540.0) - vt) / FT:.2f}, linear {np.linalg.norm(lin) / FT:.2f} fps")
    print("  the 540 s correction with perfect knowledge of the case-1 errors: " + "; ".join(cells))
    kw = case_setup(g, 7)
    r = run(g, "svc", np.zeros((6, 6)), 10 * kw["E0"], Setting(**kw["st"]), samples=samples,
            x0_mean=kw["x0"], bias_mean=kw["bias"], noise_key=730)
    tot = sum(np.linalg.norm(d, axis=0) for d in r["dv"])
    print(f"  case 7 read as sigmas x 10 ((E_LEM)_0 x 100): {len(r['corr'])} corrections "
          f"({'/'.join(f'{c[0]:.0f}' for c in r['corr'])} s), total median {np.median(tot):.1f} "
          f"[{np.percentile(tot, 2.5):.1f}, {np.percentile(tot, 97.5):.1f}], R-446 4 corrections, 60.6: rank {np.mean(tot < 60.6):.2f}")
    print("  Fig. 7.24's statistical row for case 13's tracking (angles only, 1 mr; R-446 840, 1440, 2052 s: "
          "17.7, 9.9, 6.7, sum 34.3):")
    P = to_inertial(fig7_27(), g)
    r = run(g, "svc", P, P, Setting(range_rate=False))
    print(f"    study, Fig. 7.27's bias prior 10 mr: {fmt(r)}")
    r = run(g, "svc", P, P, Setting(range_rate=False, bias_prior_mr=1.0))
    print(f"    study, case 13's bias prior 1 mr: {fmt(r)}")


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


def check():
    """The claims the registry's causes rest on (ctest fig7_40_lincov): prints 'fig7_40 lincov: ok' or fails."""
    G = geometries()
    bad = []
    # (1) The method: with Fig. 7.27's covariance (truth = filter) every correction of items 1-2 and of
    # D-8's and D-2's SVC rows comes within 1.2 fps of the bench's 200-draw rms, an independent
    # implementation (two-body conics, textbook Kalman filter) of the same R-446 statement. 1.2 fps is
    # the sampling of a 200-draw rms of a 14-20 fps correction (its 95 % half-width, ~1.96 / sqrt(400),
    # is 10 %: 1.4-2 fps); the largest difference found is 0.5 fps.
    for k in ("item1", "item2", "D8", "D2"):
        P = to_inertial(fig7_27(), G[k])
        for sch, bench in BENCH[k].items():
            if k in ("D8", "D2") and sch != "svc":
                continue
            study = row(run(G[k], _sched(sch), P, P))
            if len(study) != len(bench) or max(abs(a - b) for a, b in zip(study, bench)) > 1.2:
                bad.append(f"{k} {_label(sch)}: study {[round(x, 1) for x in study]} bench {bench}")
    # (2) Items 1-2's last corrections: R-446's value outside the study's 95 % range of a 200-run rms, ours inside.
    for k, sch in LAST_ROWS:
        if BENCH_LAST[(k, sch)][1] == "reproduced":
            continue
        P = to_inertial(fig7_27(), G[k])
        r = run(G[k], _sched(sch), P, P)
        lo, _, hi = rms_sampling(r["final_cov_fps2"], 200)
        b, r446 = BENCH_LAST[(k, sch)][0], _r446_row(k, sch)[-1]
        if not (lo <= b <= hi) or lo <= r446 <= hi:
            bad.append(f"{k} {_label(sch)} last: range [{lo:.2f}, {hi:.2f}] bench {b:.2f} R-446 {r446}")
    # (3) D-2's tracking floor: with almost no injection error (0.05 x Fig. 7.27's sigmas) the 60-min
    # and 25 nm corrections of TC 10/25/40/60 stay above R-446's 0.6 and 1.2 fps.
    g = G["D2"]
    P = to_inertial(fig7_27(0.05), g)
    floor = row(run(g, [10, 25, 40, 60], P, P, Setting(bias_prior_mr=10.0)))
    if not (floor[3] > 0.6 and floor[4] > 1.2):
        bad.append(f"D-2 floor: {[round(x, 2) for x in floor]} against R-446's 0.6 and 1.2 fps")
    for b in bad:
        print("  FAILS:", b)
    print("fig7_40 lincov: " + ("ok" if not bad else f"{len(bad)} claims do not hold"))
    return not bad


if __name__ == "__main__":
    import sys
    flags = [a for a in sys.argv[1:] if a.startswith("--")]
    np.set_printoptions(precision=3, suppress=True, linewidth=140)
    if not flags:
        main()
    for f in flags:
        if f == "--check":
            sys.exit(0 if check() else 1)
        {"--last": last_study, "--fig722": fig722_study, "--cases": cases_study}[f]()
