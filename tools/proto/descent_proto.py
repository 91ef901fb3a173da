#!/usr/bin/env python3
"""Double-precision prototype of the LGC bench's powered descent (issue 14).

The "second method" the C++ landing guidance will be tested against. A point mass around a
spherical Moon, flown by the explicit landing guidance of Luminary 099 / Klumpp (quadratic-in-time
acceleration toward a target position, velocity and acceleration, with the time to go solved from
the jerk equation), through the phases

    BRAKE (P63-like)  ->  APPROACH (P64-like)  ->  VERTICAL (P65-like velocity nulling: the hover)
    ->  HOVER (hold for hover_hold_s)  ->  DESCENT (P66-like rate of descent)  ->  touchdown,

with the DPS's throttle limits, mass flow, a first-order throttle lag and a rate-limited thrust
direction. docs/descent-guidance.md gives every equation, its source and the target sets.

What it assumes (stated so the C++ comparison knows what is and is not modelled):
  * Truth = navigation: the guidance reads the exact state (no IMU, no SERVICER, no landing radar).
  * Two-body spherical Moon of the bench's `r446` profile (sim/truth/moon.cpp): R = 1741.6 km,
    mu = 4.904e12 m^3/s^2. Moon rotation off by default (R-446's figures are two-body); --rotate
    turns on the sidereal rate with the orbit in the equatorial plane.
  * Coplanar: ignition point, site and orbit in one plane (the guidance itself is 3-D).
  * The thrust acts through the centre of mass along the commanded direction, turned toward it
    at no more than rate_limit_dps (R-446 8.3.1: 10 deg/s); the thrust magnitude follows the
    command with a first-order lag; Isp is constant over the throttle range.
  * The guidance runs every 2 s on the state at the start of the pass (no computation delay);
    its command is held (inertially fixed direction, fixed thrust) until the next pass.
  * RK4 with a 0.1 s step (--dt); the hover time is where the speed relative to the surface falls
    below 1 fps, interpolated between the 1 s samples.
  * Altitude is above the reference sphere (the site is on it); range is the arc along the
    reference sphere from the ignition point, R * central angle (R-446 Fig. 8.5's theta_1 times R
    gives Fig. 8.4's R_1 to within rounding).

Usage (numpy only; the bench's venv has it):
    .venv/bin/python tools/proto/descent_proto.py            # both cases, timeline vs R-446
    .venv/bin/python tools/proto/descent_proto.py hohmann --trace 10
    .venv/bin/python tools/proto/descent_proto.py --json      # machine-readable results
    .venv/bin/python tools/proto/descent_proto.py hohmann --fit --robust-wide   # the target search
    .venv/bin/python tools/proto/descent_proto.py --selftest  # the guidance algebra
    .venv/bin/python tools/proto/descent_proto.py --orbits    # the descent-orbit injections
"""
from __future__ import annotations

import argparse
import copy
import json
import math
import sys
from dataclasses import dataclass, field

import numpy as np

# ----------------------------------------------------------------------------- units and Moon
FT = 0.3048                 # m
NM = 1852.0                 # m
LBF = 4.4482216152605       # N
LBM = 0.45359237            # kg
G0 = 9.80665                # m/s^2, for Isp and lb weights

MU_R446 = 4.904e12          # m^3/s^2   sim/truth/moon.cpp profile "r446"
R_R446 = 1741.6e3           # m
OMEGA_MOON = 2.0 * math.pi / (27.321661 * 86400.0)   # rad/s, sidereal (moon.hpp)


def _norm(v) -> float:
    """|v| of a 3-vector (np.linalg.norm is slow on tiny arrays)."""
    return math.sqrt(float(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]))


def _cross(a, b) -> np.ndarray:
    return np.array([a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]])


@dataclass
class Moon:
    mu: float = MU_R446
    radius: float = R_R446
    omega: float = 0.0      # rad/s about +z (the orbit normal); 0 = R-446's two-body Moon

    def gravity(self, r: np.ndarray) -> np.ndarray:
        rn = _norm(r)
        return -self.mu * r / rn**3

    def omega_vec(self) -> np.ndarray:
        return np.array([0.0, 0.0, self.omega])


# ----------------------------------------------------------------------------- vehicle
@dataclass
class Dps:
    """Descent engine. R-446 Ch. 8: 10,500 lb at Isp 301 s; 10:1 throttle (issue 14 / brief)."""
    f_max_lbf: float = 10500.0      # R-446 8.3.2 (abort with the descent engine at 10,500 lb)
    f_min_lbf: float = 1050.0       # 10 % (Luminary THROTTLE comments: region 10 % - 94 %)
    isp_s: float = 301.0            # R-446 8.3.2
    lag_s: float = 0.2              # first-order response of thrust to command (our choice;
                                    # Luminary's THROTLAG compensates such a lag)
    mode: str = "continuous"        # "continuous": any thrust in [f_min, f_max] (R-446's DPS)
                                    # "apollo": Luminary THROTTLE hysteresis, full thrust above
    lowcrit: float = 0.55           #   the throttleable region; fractions of f_max
    highcrit: float = 0.60          #   (pad-loaded LOWCRIT/HIGHCRIT; our values)

    @property
    def f_max(self) -> float:
        return self.f_max_lbf * LBF

    @property
    def f_min(self) -> float:
        return self.f_min_lbf * LBF

    @property
    def ve(self) -> float:
        return self.isp_s * G0

    def command(self, f_c: float, f_old: float) -> float:
        """Thrust the throttle is set to for a guidance demand f_c (N), given the last setting."""
        if self.mode == "apollo":
            hi, lo = self.highcrit * self.f_max, self.lowcrit * self.f_max
            if f_old > hi:                       # at full thrust: leave only when demand <= LOWCRIT
                return self.f_max if f_c > lo else max(f_c, self.f_min)
            return self.f_max if f_c > hi else max(f_c, self.f_min)
        return min(max(f_c, self.f_min), self.f_max)


# ----------------------------------------------------------------------------- targets
@dataclass
class PhaseTargets:
    """One quadratic-guidance phase's targets in the guidance frame (guidance_frame: x up at the
    site, z downrange toward the site, y cross-range; coplanar, so only (x, z) are given), SI.
    Luminary's names: RBRFG/VBRFG/ABRFG/JBRFG* (braking) and RAPFG/VAPFG/AAPFG/JAPFG* (approach)."""
    r: tuple[float, float]          # target position relative to the site [m] (x up, z downrange)
    v: tuple[float, float]          # target velocity [m/s]
    a: tuple[float, float]          # target acceleration (total, incl. gravity) [m/s^2]
    j_z: float                      # downrange target jerk [m/s^3]: fixes T_go
    t_end: float                    # leave the phase when T_go <= t_end [s] (TENDBRAK/TENDAPPR)
    t_cgf: float = 0.0              # freeze the guidance frame when T_go < t_cgf (TCGFBRAK/APPR)
    dt_go_next: float = 0.0         # added to T_go at entry of the next phase (-DELTTFAP)

    def vec(self, pair) -> np.ndarray:
        return np.array([pair[0], 0.0, pair[1]])


@dataclass
class Case:
    """Everything one landing needs: the orbit, the vehicle at ignition, the site, the targets."""
    name: str
    r_apo_m: float                  # descent-orbit apolune radius
    r_peri_m: float                 # descent-orbit perilune radius = ignition radius
    mass0_lb: float                 # LEM weight at ignition
    site_range_nm: float            # site: arc from the ignition point
    brake: PhaseTargets
    approach: PhaseTargets
    tau_vert_s: float = 5.0         # P65 velocity-nulling time constant (TAUVERT)
    hover_hold_s: float = 60.0      # R-446 Fig. 8.4 case 5: "after 60 sec hover"
    rod_fps: tuple = ((30.0, -5.0), (0.0, -3.0))   # P66 rate of descent: (above h_ft, rate)
    tau_rod_s: float = 1.5          # P66 rate-of-descent time constant (TAUROD)
    zoom_s: float = 0.0             # ignition at f_min for zoom_s before guidance (Apollo ZOOMTIME)
    rate_limit_dps: float = 10.0    # R-446 8.3.1
    leadtime_s: float = 0.0         # Luminary LEADTIME (lag compensation), 0 = published law
    dps: Dps = field(default_factory=Dps)



def hohmann_case() -> Case:
    """Targets found by --fit --robust-wide (docs/descent-guidance.md section 7)."""
    return Case(
        name="hohmann",
        r_apo_m=R_R446 + 80.0 * NM, r_peri_m=R_R446 + 50000.0 * FT,
        mass0_lb=HOHMANN["mass0_lb"], site_range_nm=HOHMANN["site_range_nm"],
        brake=PhaseTargets(**HOHMANN["brake"]), approach=PhaseTargets(**HOHMANN["approach"]),
        zoom_s=HOHMANN.get("zoom_s", 0.0))


def equal_period_case() -> Case:
    """Targets found by --fit --robust."""
    r_apo = 2.0 * (R_R446 + 80.0 * NM) - (R_R446 + 50000.0 * FT)   # same period as 80 nm circular
    return Case(
        name="equal_period",
        r_apo_m=r_apo, r_peri_m=R_R446 + 50000.0 * FT,
        mass0_lb=EQUAL["mass0_lb"], site_range_nm=EQUAL["site_range_nm"],
        brake=PhaseTargets(**EQUAL["brake"]), approach=PhaseTargets(**EQUAL["approach"]),
        zoom_s=EQUAL.get("zoom_s", 0.0))


# Target sets (SI; the --fit results, docs/descent-guidance.md section 7).
HOHMANN = dict(       # --fit --robust-wide (docs/descent-guidance.md section 7)
    mass0_lb=26290.3, site_range_nm=226.952, zoom_s=64.66,
    brake=dict(r=(5605.4 * FT, -497.5 * FT), v=(-161.79 * FT, 507.25 * FT), a=(-0.26602, -4.59376),
               j_z=-0.00978096, t_end=36.18, t_cgf=20.0, dt_go_next=0.0),
    approach=dict(r=(200.0 * FT, 0.0 * FT), v=(0.0, 0.0), a=(0.0, 0.0), j_z=0.000844046,
                  t_end=12.02, t_cgf=20.0, dt_go_next=0.0),
)
EQUAL = dict(         # --fit --robust
    mass0_lb=27303.0, site_range_nm=193.230, zoom_s=4.32,
    brake=dict(r=(4863.1 * FT, -4236.0 * FT), v=(-189.71 * FT, 503.90 * FT), a=(0.10938, -4.49488),
               j_z=0.00287772, t_end=35.95, t_cgf=20.0, dt_go_next=0.0),
    approach=dict(r=(200.0 * FT, 0.0 * FT), v=(0.0, 0.0), a=(0.0, 0.0), j_z=0.00109189,
                  t_end=11.86, t_cgf=20.0, dt_go_next=0.0),
)

# ----------------------------------------------------------------------------- descent orbits
def descent_orbit(kind: str, moon: Moon | None = None, h_csm_nm: float = 80.0,
                  h_peri_ft: float = 50000.0) -> dict:
    """Descent-orbit injection from the CSM's circular orbit to a 50,000 ft perilune (R-446 Ch. 3
    as Ch. 8 states it). "hohmann": injection 180 deg before perilune, impulsive retrograde dV.
    "equal_period": an orbit of the CSM's period (a = r_csm) through the same perilune, entered
    where r = a (the velocity turned down by the flight-path angle, |v| unchanged)."""
    moon = moon or Moon()
    rc = moon.radius + h_csm_nm * NM
    rp = moon.radius + h_peri_ft * FT
    vc = math.sqrt(moon.mu / rc)
    n_c = math.sqrt(moon.mu / rc**3)
    if kind == "hohmann":
        a = 0.5 * (rc + rp)
        e = (rc - rp) / (rc + rp)
        v_inj = math.sqrt(moon.mu * (2 / rc - 1 / a))
        dv = vc - v_inj
        gamma = 0.0
        t_coast = math.pi * math.sqrt(a**3 / moon.mu)
        angle = math.pi
        # perilune sensitivity to an in-track dV error at injection: d r_p / d v_a
        da_dv = 2 * a**2 * v_inj / moon.mu
        drp_dv = 2 * da_dv                    # r_p = 2a - r_a, r_a fixed
        rdot_t, vth_t = 0.0, v_inj
    elif kind == "equal_period":
        a = rc
        ra = 2 * a - rp
        e = (ra - rp) / (ra + rp)
        v_inj = vc                                          # vis-viva at r = a
        sin_g = e                                           # at E = -90 deg: sin(gamma) = e
        gamma = -math.asin(sin_g)
        dv = 2 * vc * math.sin(abs(gamma) / 2)
        E = -math.pi / 2
        M = E - e * math.sin(E)
        t_coast = -M / n_c
        nu = -math.acos((math.cos(E) - e) / (1 - e * math.cos(E)))
        angle = -nu
        drp_dv = float("nan")
        rdot_t, vth_t = v_inj * math.sin(gamma), v_inj * math.cos(gamma)
    else:
        raise ValueError(kind)
    vp = math.sqrt(moon.mu * (2 / rp - 1 / a))
    csm_behind = math.degrees(angle - n_c * t_coast)
    return dict(kind=kind, r_csm_m=rc, r_peri_m=rp, r_apo_m=2 * a - rp, a_m=a, e=e,
                v_csm_fps=vc / FT, v_inj_fps=v_inj / FT, gamma_inj_deg=math.degrees(gamma),
                dv_fps=dv / FT, rdot_target_fps=rdot_t / FT, vtheta_target_fps=vth_t / FT,
                coast_s=t_coast, coast_angle_deg=math.degrees(angle),
                v_peri_fps=vp / FT, csm_behind_at_peri_deg=csm_behind,
                drp_per_fps_ft=drp_dv * FT / FT if drp_dv == drp_dv else float("nan"),
                apo_alt_nm=(2 * a - rp - moon.radius) / NM)


# ----------------------------------------------------------------------------- guidance
def guidance_frame(land: np.ndarray, r: np.ndarray, angterm: np.ndarray, lead: float) -> np.ndarray:
    """Luminary CGCALC: rows x = unit(LAND); y = unit(unit(LAND - R + lead*V) x LAND);
    z = x cross y (downrange). lead = GAIN * TTF (TTF negative) -- no effect in planar flight."""
    x = land / _norm(land)
    w = land - r + lead * angterm
    y = _cross(w / _norm(w), land)
    y /= _norm(y)
    z = _cross(x, y)
    return np.vstack((x, y, z))


def tgo_solve(rg_z, vg_z, rd_z, vd_z, ad_z, jd_z, guess):
    """Positive time to go from the jerk equation (Luminary TTF/8CL, ROOTPSRS; Klumpp):
        J t^3 - 6 A t^2 + (6 VG + 18 VD) t + 24 (RG - RD) = 0,
    Newton from the last pass's value, at most 8 iterations (ROOTPSRS gives up after 8).
    Returns (t, ok)."""
    t = guess
    for _ in range(8):
        f = ((jd_z * t - 6.0 * ad_z) * t + 6.0 * vg_z + 18.0 * vd_z) * t + 24.0 * (rg_z - rd_z)
        d = (3.0 * jd_z * t - 12.0 * ad_z) * t + 6.0 * vg_z + 18.0 * vd_z
        if d == 0.0:
            return t, False
        step = f / d
        t -= step
        if abs(step) < 1e-3 * max(abs(guess), 1.0):      # PRECROOT: fraction of the first guess
            return t, t > 0.0
    return t, False


def quad_accel(rg, vg, rd, vd, ad, tgo, lead_s=0.0):
    """Commanded total acceleration (Luminary QUADGUID; Klumpp's quadratic guidance), positive T_go:
        ACG = AD - 6 (VD + VG)/T + 12 (RD - RG)/T^2
    With LEADTIME (< 0 in Luminary) the profile is evaluated lead_s ahead (Luminary's ratio form)."""
    if lead_s == 0.0:
        return ad - 6.0 * (vd + vg) / tgo + 12.0 * (rd - rg) / tgo**2
    q = max(tgo + lead_s, 0.0) / tgo        # lag-diminished ratio (lead_s negative)
    c_v = 2 * q * q - q
    c_r = 3 * q * q - 2 * q
    c_vd = 4 * q * q - 3 * q
    c_a = 6 * q * q - 6 * q + 1
    return c_a * ad - 6.0 * (c_vd * vd + c_v * vg) / tgo + 12.0 * c_r * (rd - rg) / tgo**2


def limit_afc(afc: np.ndarray, a_max: float) -> np.ndarray:
    """Luminary AFCCALC: keep the vertical (x) and out-of-plane (y) demand, cut the braking (-z)
    component so that |AFC| <= a_max (AMAXHORIZ)."""
    room = a_max**2 - afc[0] ** 2 - afc[1] ** 2
    h = math.sqrt(room) if room > 0.0 else 0.0
    out = afc.copy()
    if out[2] < -h:
        out[2] = -h
    return out


# ----------------------------------------------------------------------------- simulation
PHASES = ("ZOOM", "BRAKE", "APPROACH", "VERTICAL", "HOVER", "DESCENT", "LANDED")


@dataclass
class Sample:
    t: float
    phase: str
    h_ft: float
    range_nm: float
    vh_fps: float
    hdot_fps: float
    thrust_lbf: float
    weight_lb: float
    tgo_s: float
    pitch_deg: float        # thrust angle above the local horizontal, toward -velocity
    r: list
    v: list


@dataclass
class Result:
    case: str
    samples: list
    events: dict            # phase entry times, hover, touchdown
    touchdown: dict
    error: str | None = None
    hover_s: float = float("nan")


def unit(v):
    return v / _norm(v)


def rotate_toward(u: np.ndarray, target: np.ndarray, max_angle: float) -> np.ndarray:
    c = float(np.clip(np.dot(u, target), -1.0, 1.0))
    ang = math.acos(c)
    if ang <= max_angle or ang < 1e-12:
        return target.copy()
    axis = _cross(u, target)
    n = _norm(axis)
    if n < 1e-12:                       # opposite: any perpendicular axis
        axis = _cross(u, np.array([0.0, 0.0, 1.0]))
        n = _norm(axis)
    axis /= n
    # Rodrigues
    return (u * math.cos(max_angle) + _cross(axis, u) * math.sin(max_angle)
            + axis * np.dot(axis, u) * (1 - math.cos(max_angle)))


def simulate(case: Case, moon: Moon | None = None, dt: float = 0.25, t_max: float = 1200.0,
             record_every: float = 1.0) -> Result:
    moon = moon or Moon()
    dps = case.dps
    a_orb = 0.5 * (case.r_apo_m + case.r_peri_m)
    vp = math.sqrt(moon.mu * (2.0 / case.r_peri_m - 1.0 / a_orb))
    r = np.array([case.r_peri_m, 0.0, 0.0])
    v = np.array([0.0, vp, 0.0])
    m = case.mass0_lb * LBM
    th_site = case.site_range_nm * NM / moon.radius
    w = moon.omega_vec()

    def land_at(t):
        a = th_site + moon.omega * t
        return moon.radius * np.array([math.cos(a), math.sin(a), 0.0])

    r0u = unit(r)
    phase = "ZOOM" if case.zoom_s > 0.5 else "BRAKE"
    events = {phase: 0.0}
    tgt = {"BRAKE": case.brake, "APPROACH": case.approach}
    tgo = None
    t = 0.0
    thrust = dps.f_min if phase == "ZOOM" else dps.f_max    # thrust now
    f_set = thrust                                           # throttle setting
    u = -unit(v)                                             # thrust direction (retrograde)
    u_cmd = u.copy()
    cg = None
    next_guid = 0.0
    hover_start = None
    samples = []
    next_rec = 0.0
    touchdown = {}
    error = None

    def deriv(r_, v_, m_, f_, u_):
        acc = moon.gravity(r_) + (f_ / m_) * u_
        return v_, acc, -f_ / dps.ve

    while t < t_max:
        land = land_at(t)
        vrel = v - _cross(w, r)
        h = _norm(r) - moon.radius
        up = unit(r)
        # ------------------------------------------------------------- guidance pass (2 s)
        if t >= next_guid - 1e-9:
            next_guid += 2.0
            g = moon.gravity(r)
            afc = None
            if phase == "ZOOM":
                if t >= case.zoom_s - 1e-9:
                    phase = "BRAKE"
                    events["BRAKE"] = t
                else:
                    u_cmd = -unit(v)
                    f_set = dps.f_min
            if phase in ("BRAKE", "APPROACH"):
                pt = tgt[phase]
                if cg is None:
                    cg = guidance_frame(land, r, vrel, 0.0)
                rg = cg @ (r - land)
                vg = cg @ vrel
                rd, vd, ad = pt.vec(pt.r), pt.vec(pt.v), pt.vec(pt.a)
                guess = tgo if tgo is not None else max(-4.0 * (rg[2] - rd[2]) / max(vg[2], 1.0), 10.0)
                tgo_new, ok = tgo_solve(rg[2], vg[2], rd[2], vd[2], ad[2], pt.j_z, guess)
                if not ok or tgo_new <= 0.0:
                    error = (f"T_go failed at t={t:.1f} s in {phase} "
                             f"(guess {guess:.1f}, got {tgo_new:.1f})")
                    break
                tgo = tgo_new
                acg = quad_accel(rg, vg, rd, vd, ad, tgo, case.leadtime_s)
                afc = acg - cg @ g
                afc = limit_afc(afc, dps.f_max / m)
                # guidance frame for the next pass (frozen near the end of the phase)
                if tgo >= pt.t_cgf:
                    cg = guidance_frame(land, r, vrel, 0.0)
                afc_sm = cg.T @ afc
                if tgo <= pt.t_end:                     # EXTLOGIC: next phase
                    if phase == "BRAKE":
                        phase = "APPROACH"
                        tgo = tgo + pt.dt_go_next
                        cg = guidance_frame(land, r, vrel, 0.0)
                    else:
                        phase = "VERTICAL"
                    events[phase] = t
            else:
                afc_sm = None
            if phase in ("VERTICAL", "HOVER", "DESCENT"):
                # P65: null the velocity relative to the surface (V2FG = 0) -> hover.
                # P66: same horizontally; vertically track the rate of descent.
                if phase == "VERTICAL":
                    speed = _norm(vrel)
                    if speed < 1.0 * FT and hover_start is None:
                        hover_start = t
                        phase = "HOVER"
                        events["HOVER"] = t
                if phase == "HOVER" and t - hover_start >= case.hover_hold_s - 1e-9:
                    phase = "DESCENT"
                    events["DESCENT"] = t
                acg = -vrel / case.tau_vert_s
                if phase == "DESCENT":
                    h_ft = h / FT
                    rate = next((rt for hh, rt in case.rod_fps if h_ft > hh), case.rod_fps[-1][1]) * FT
                    hdot = float(np.dot(vrel, up))
                    acg = acg - np.dot(acg, up) * up + (rate - hdot) / case.tau_rod_s * up
                afc_sm = acg - g
            if afc_sm is not None:
                f_c = m * _norm(afc_sm)
                f_set = dps.command(f_c, f_set)
                u_cmd = unit(afc_sm)
        # ------------------------------------------------------------- record
        if t >= next_rec - 1e-9:
            next_rec += record_every
            cth = float(np.clip(np.dot(r0u, up), -1, 1))
            vh = vrel - np.dot(vrel, up) * up
            horiz = unit(vh) if _norm(vh) > 1e-6 else np.array([0.0, 1.0, 0.0])
            if _norm(vh) > 1.0 * FT:       # thrust angle above the horizontal, rearward
                pitch = math.degrees(math.atan2(np.dot(u, up), -np.dot(u, horiz)))
            else:
                pitch = math.degrees(math.asin(float(np.clip(np.dot(u, up), -1, 1))))
            samples.append(Sample(t, phase, h / FT, moon.radius * math.acos(cth) / NM,
                                  _norm(vh) / FT, float(np.dot(vrel, up)) / FT,
                                  thrust / LBF, m / LBM, tgo if tgo is not None else float("nan"),
                                  pitch, r.tolist(), v.tolist()))
        # ------------------------------------------------------------- propagate dt (RK4)
        if h <= 0.0 and phase == "DESCENT":
            vh = vrel - np.dot(vrel, up) * up
            land_now = land_at(t)
            dr = r - land_now
            touchdown = dict(t_s=t, vz_fps=float(np.dot(vrel, up)) / FT,
                             vh_fps=float(_norm(vh)) / FT,
                             miss_ft=float(_norm(dr - np.dot(dr, up) * up)) / FT,
                             weight_lb=m / LBM)
            events["LANDED"] = t
            break
        u = rotate_toward(u, u_cmd, math.radians(case.rate_limit_dps) * dt)
        k = math.exp(-dt / dps.lag_s) if dps.lag_s > 0 else 0.0
        thrust_next = f_set + (thrust - f_set) * k
        f_mid = 0.5 * (thrust + thrust_next)
        y0 = (r, v, m)
        k1 = deriv(r, v, m, f_mid, u)
        k2 = deriv(r + 0.5 * dt * k1[0], v + 0.5 * dt * k1[1], m + 0.5 * dt * k1[2], f_mid, u)
        k3 = deriv(r + 0.5 * dt * k2[0], v + 0.5 * dt * k2[1], m + 0.5 * dt * k2[2], f_mid, u)
        k4 = deriv(r + dt * k3[0], v + dt * k3[1], m + dt * k3[2], f_mid, u)
        r = y0[0] + dt / 6.0 * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0])
        v = y0[1] + dt / 6.0 * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1])
        m = y0[2] + dt / 6.0 * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2])
        thrust = thrust_next
        t += dt
        if _norm(r) - moon.radius < -100.0:
            error = f"crashed at t={t:.1f} s in {phase}"
            break
    else:
        error = f"no touchdown by t={t_max:.0f} s"
    res = Result(case.name, samples, events, touchdown, error)
    res.hover_s = hover_time(res)
    return res


def hover_time(res: "Result", speed_fps: float = 1.0) -> float:
    """First time after the approach began that the speed relative to the surface falls below
    speed_fps, interpolated between the 1-s samples (the 'hover reached' of the timeline)."""
    t_app = res.events.get("APPROACH")
    if t_app is None:
        return float("nan")
    prev = None
    for s_ in res.samples:
        if s_.t < t_app:
            continue
        sp = math.hypot(s_.vh_fps, s_.hdot_fps)
        if sp < speed_fps:
            if prev is None:
                return s_.t
            t0, sp0 = prev
            return t0 + (sp0 - speed_fps) / (sp0 - sp) * (s_.t - t0)
        prev = (s_.t, sp)
    return float("nan")


# ----------------------------------------------------------------------------- R-446 timelines
R446 = {
    # R-446 Fig. 8.4 (Hohmann) and Fig. 8.12 (equal period): t [s] -> (h [ft], range [nm])
    "hohmann": dict(points={150.0: (43200.0, 132.0), 300.0: (19880.0, 205.0),
                            459.0: (200.0, 226.0)}, hover_s=459.0, hover_end_s=519.0,
                    theta_deg={150.0: 8.1, 250.0: 11.6, 354.0: 13.4, 459.0: 13.8}),
    "equal_period": dict(points={150.0: (42174.0, 116.0), 300.0: (17537.0, 180.0),
                                 447.0: (200.0, 193.0)}, hover_s=447.0, hover_end_s=507.0,
                         theta_deg={}),
}
TOL = dict(hover_s=10.0, h_ft=2000.0, range_nm=5.0)      # issue 14, "Done when"


def at(samples, t):
    """Linear interpolation of the recorded samples at time t."""
    for a, b in zip(samples, samples[1:]):
        if a.t <= t <= b.t:
            f = (t - a.t) / (b.t - a.t) if b.t > a.t else 0.0
            return dict(h_ft=a.h_ft + f * (b.h_ft - a.h_ft),
                        range_nm=a.range_nm + f * (b.range_nm - a.range_nm),
                        phase=a.phase, weight_lb=a.weight_lb + f * (b.weight_lb - a.weight_lb),
                        vh_fps=a.vh_fps + f * (b.vh_fps - a.vh_fps),
                        hdot_fps=a.hdot_fps + f * (b.hdot_fps - a.hdot_fps),
                        thrust_lbf=b.thrust_lbf)
    s = samples[-1]
    return dict(h_ft=s.h_ft, range_nm=s.range_nm, phase=s.phase, weight_lb=s.weight_lb,
                vh_fps=s.vh_fps, hdot_fps=s.hdot_fps, thrust_lbf=s.thrust_lbf)


def compare(res: Result, moon: Moon | None = None):
    """Rows (quantity, ours, R-446, diff, tol, pass)."""
    moon = moon or Moon()
    ref = R446[res.case]
    rows = []
    hov = res.hover_s
    rows.append(("hover reached [s]", hov, ref["hover_s"], hov - ref["hover_s"], TOL["hover_s"]))
    for t, (h, rng) in ref["points"].items():
        tt = hov if t == ref["hover_s"] else t       # the hover point: compare at our hover
        p = at(res.samples, tt)
        rows.append((f"h at {t:.0f} s [ft]", p["h_ft"], h, p["h_ft"] - h,
                     TOL["h_ft"] if t != ref["hover_s"] else 50.0))
        rows.append((f"range at {t:.0f} s [nm]", p["range_nm"], rng, p["range_nm"] - rng,
                     TOL["range_nm"]))
    for t, th in ref["theta_deg"].items():
        tt = hov if t == ref["hover_s"] else t
        p = at(res.samples, tt)
        ours = math.degrees(p["range_nm"] * NM / moon.radius)
        rows.append((f"theta at {t:.0f} s [deg] (Fig 8.5)", ours, th, ours - th, None))
    return [(q, o, r_, d, tol, (abs(d) <= tol) if tol is not None else None)
            for q, o, r_, d, tol in rows]


def score(res: Result, moon: Moon | None = None) -> float:
    """Fit objective: the timeline errors in units of their tolerances (squared)."""
    s = 0.0
    for q, o, r_, d, tol, ok in compare(res, moon):
        if tol is None:
            continue
        if "h at" in q and tol == 50.0:        # the hover altitude: 200 ft, held to 25 ft
            tol = 25.0
        s += (d / tol) ** 2
    return s


# ----------------------------------------------------------------------------- target search
FIT_PARAMS = [  # (name, scale): the search works on value/scale
    ("mass0_lb", 1000.0), ("zoom_s", 10.0), ("site_range_nm", 10.0),
    ("brake.r_x", 1000.0 * FT), ("brake.r_z", 10000.0 * FT), ("brake.v_x", 100.0 * FT),
    ("brake.v_z", 100.0 * FT), ("brake.a_x", 1.0), ("brake.a_z", 1.0), ("brake.j_z", 1e-2),
    ("brake.t_end", 10.0), ("approach.j_z", 1e-3), ("approach.v_x", 10.0 * FT),
    ("approach.t_end", 10.0),
]


def case_get(c: Case, name: str) -> float:
    if name.startswith(("brake.", "approach.")):
        ph, key = name.split(".")
        pt = getattr(c, ph)
        if key in ("r_x", "r_z", "v_x", "v_z", "a_x", "a_z"):
            pair = getattr(pt, key[0])
            return pair[0] if key.endswith("x") else pair[1]
        return getattr(pt, key)
    return getattr(c, name)


def case_set(c: Case, name: str, val: float):
    if name.startswith(("brake.", "approach.")):
        ph, key = name.split(".")
        pt = getattr(c, ph)
        if key in ("r_x", "r_z", "v_x", "v_z", "a_x", "a_z"):
            pair = list(getattr(pt, key[0]))
            pair[0 if key.endswith("x") else 1] = val
            setattr(pt, key[0], tuple(pair))
        else:
            setattr(pt, key, val)
    else:
        setattr(c, name, val)


FIT_DT = 0.25               # integration step of the search (0.5 with --robust, for speed)
ROBUST = False              # --robust: also fly perturbed cases and penalise the hover's spread
PERTURB = (("mass0_lb", 1.01), ("mass0_lb", 0.99), ("rotate", 1.0))
PERTURB_WIDE = (("mass0_lb", 1.02), ("mass0_lb", 0.98), ("mass0_lb", 1.01), ("rotate", 1.0))


def perturbed_hover(c: Case, what: str, k: float, dt: float) -> float:
    c2 = copy.deepcopy(c)
    moon = Moon()
    if what == "rotate":
        moon = Moon(omega=k * OMEGA_MOON)
    else:
        setattr(c2, what, getattr(c2, what) * k)
    try:
        r2 = simulate(c2, moon, dt=dt)
    except Exception:           # noqa: BLE001
        return float("nan")
    return r2.hover_s if (not r2.error and r2.touchdown) else float("nan")


def fit_objective(c: Case, extra_weight=True, dt=0.25) -> float:
    try:
        res = simulate(c, dt=dt)
    except Exception as e:          # noqa: BLE001 -- a bad point of the search, not a bug
        return 1e6
    if res.error or "HOVER" not in res.events:
        # progress measure: how far the run got
        return 1e4 - (res.samples[-1].t if res.samples else 0.0)
    sc = score(res)
    for q, o, r_, d, tol, ok in compare(res):       # push every point inside its tolerance
        if tol is not None and not ("h at" in q and tol == 50.0):
            sc += 10.0 * max(0.0, abs(d) / tol - 0.8) ** 2
    if extra_weight:
        ref = R446[res.case]
        for t, th in ref["theta_deg"].items():       # Fig. 8.5's angles, weakly (0.5 deg)
            tt = res.events["HOVER"] if t == ref["hover_s"] else t
            ours = math.degrees(at(res.samples, tt)["range_nm"] * NM / R_R446)
            sc += 0.25 * ((ours - th) / 0.5) ** 2
    if not res.touchdown:
        sc += 100.0
    # R-446 Fig. 8.5 calls the abort at 250 s "descent phase 1" and at 354 s "phase 2" (Hohmann)
    # keep 1/T^2 tame for the fixed-point port: phases end at T >= 8 s
    sc += 10.0 * (max(0.0, 8.0 - c.approach.t_end) ** 2 + max(0.0, 8.0 - c.brake.t_end) ** 2)
    if ROBUST:
        h0 = res.hover_s if dt == 0.5 else perturbed_hover(c, "mass0_lb", 1.0, 0.5)
        for what, k in (PERTURB_WIDE if ROBUST == "wide" else PERTURB):
            h1 = perturbed_hover(c, what, k, 0.5)
            sc += 50.0 if (h1 != h1 or h0 != h0) else ((h1 - h0) / 5.0) ** 2
    if FIT_WEIGHTS:
        for t, w in FIG85_WEIGHTS.get(res.case, {}).items():
            sc += ((at(res.samples, t)["weight_lb"] - w) / 300.0) ** 2
    t_app = res.events.get("APPROACH", 1e3)
    win = PHASE2_WINDOW.get(res.case)
    if win:
        sc += (max(0.0, win[0] - t_app) / 10.0) ** 2 + (max(0.0, t_app - win[1]) / 10.0) ** 2
    return sc


PHASE2_WINDOW = {"hohmann": (255.0, 350.0)}

# LEM weights R-446 Fig. 8.5 implies (Hohmann): the unstaged aborts at 354 s and 459 s burn the
# DPS at 10,500 lb, Isp 301 s, until the weight is 11,000 lb, at 548 s and 603 s:
# W(354) = 11,000 + 194 * 34.88 = 17,767 lb; W(459) = 11,000 + 144 * 34.88 = 16,023 lb.
FIG85_WEIGHTS = {"hohmann": {354.0: 17767.0, 459.0: 16023.0}}
FIT_WEIGHTS = False         # --fit-weights: hold the fit to them (300 lb)


def nelder_mead(f, x0, step, iters=400, tol=1e-4):
    n = len(x0)
    pts = [np.array(x0, float)]
    for i in range(n):
        x = np.array(x0, float)
        x[i] += step[i]
        pts.append(x)
    vals = [f(x) for x in pts]
    for it in range(iters):
        order = np.argsort(vals)
        pts = [pts[i] for i in order]
        vals = [vals[i] for i in order]
        if abs(vals[-1] - vals[0]) < tol * (abs(vals[0]) + tol):
            break
        cen = np.mean(pts[:-1], axis=0)
        xr = cen + (cen - pts[-1])
        fr = f(xr)
        if fr < vals[0]:
            xe = cen + 2.0 * (cen - pts[-1])
            fe = f(xe)
            pts[-1], vals[-1] = (xe, fe) if fe < fr else (xr, fr)
        elif fr < vals[-2]:
            pts[-1], vals[-1] = xr, fr
        else:
            xc = cen + 0.5 * (pts[-1] - cen)
            fc = f(xc)
            if fc < vals[-1]:
                pts[-1], vals[-1] = xc, fc
            else:
                for i in range(1, n + 1):
                    pts[i] = pts[0] + 0.5 * (pts[i] - pts[0])
                    vals[i] = f(pts[i])
        if it % 20 == 0:
            print(f"  iter {it:4d}  best {vals[0]:.4f}", file=sys.stderr, flush=True)
    i = int(np.argmin(vals))
    return pts[i], vals[i]


def fit(case: Case, names: list[str], iters: int = 300) -> Case:
    scales = dict(FIT_PARAMS)
    x0 = [case_get(case, n) / scales[n] for n in names]

    def f(x):
        c = copy.deepcopy(case)
        for n, xi in zip(names, x):
            case_set(c, n, xi * scales[n])
        return fit_objective(c, dt=FIT_DT)

    print(f"fit {case.name}: start objective {f(x0):.4f}", file=sys.stderr)
    xb, fb = nelder_mead(f, x0, [0.5] * len(x0), iters=iters)
    best = copy.deepcopy(case)
    for n, xi in zip(names, xb):
        case_set(best, n, xi * scales[n])
    print(f"fit {case.name}: objective {fb:.4f}", file=sys.stderr)
    return best


def case_as_text(c: Case) -> str:
    def pt(p: PhaseTargets):
        return (f"dict(r=({p.r[0] / FT:.1f} * FT, {p.r[1] / FT:.1f} * FT), "
                f"v=({p.v[0] / FT:.2f} * FT, {p.v[1] / FT:.2f} * FT), "
                f"a=({p.a[0]:.5f}, {p.a[1]:.5f}), j_z={p.j_z:.6g}, t_end={p.t_end:.2f}, "
                f"t_cgf={p.t_cgf:.1f}, dt_go_next={p.dt_go_next:.1f})")
    return (f"dict(mass0_lb={c.mass0_lb:.1f}, site_range_nm={c.site_range_nm:.3f}, "
            f"zoom_s={c.zoom_s:.2f},\n     brake={pt(c.brake)},\n     approach={pt(c.approach)})")


# ----------------------------------------------------------------------------- checks and abort states
def selftest() -> None:
    """Checks of the guidance algebra against its definitions (run with --selftest)."""
    rng = np.random.default_rng(446)
    worst = 0.0
    n_far = 0
    for _ in range(200):
        tau = rng.uniform(20.0, 600.0)
        rg, vg = rng.normal(0, 1e4, 3), rng.normal(0, 300, 3)
        rd, vd, ad = rng.normal(0, 3e3, 3), rng.normal(0, 100, 3), rng.normal(0, 2, 3)
        # the quartic position profile r(u) = RD + VD u + AD u^2/2 + J u^3/6 + S u^4/24, u in [-tau, 0]
        Q = vg - vd + ad * tau
        P = rg - rd + vd * tau - ad * tau**2 / 2
        J = -6.0 * (Q + 4.0 * P / tau) / tau**2
        S = 3.0 * J / tau - 6.0 * Q / tau**3
        u = -tau
        r_u = rd + vd * u + ad * u**2 / 2 + J * u**3 / 6 + S * u**4 / 24
        v_u = vd + ad * u + J * u**2 / 2 + S * u**3 / 6
        worst = max(worst, float(np.max(np.abs(r_u - rg))), float(np.max(np.abs(v_u - vg))))
        a_now = ad + J * u + S * u**2 / 2
        assert np.allclose(quad_accel(rg, vg, rd, vd, ad, tau), a_now, rtol=1e-9, atol=1e-9)
        # LEADTIME form = the same profile evaluated -lead seconds ahead
        lead = -2.2
        ul = -(tau + lead)
        a_lead = ad + J * ul + S * ul**2 / 2
        assert np.allclose(quad_accel(rg, vg, rd, vd, ad, tau, lead), a_lead, rtol=1e-9, atol=1e-9)
        # T_go: the downrange jerk at the target equals JD when T solves the cubic
        jd = J[2]
        cub = ((jd * tau - 6 * ad[2]) * tau + 6 * vg[2] + 18 * vd[2]) * tau + 24 * (rg[2] - rd[2])
        scale_c = 24 * (abs(rg[2]) + abs(rd[2])) + 6 * tau * (abs(vg[2]) + 3 * abs(vd[2]))
        assert abs(cub) < 1e-9 * scale_c, cub
        t, ok = tgo_solve(rg[2], vg[2], rd[2], vd[2], ad[2], jd, tau * 1.01)
        n_far += not (ok and abs(t - tau) < 1e-3 * tau)
    print(f"selftest: quadratic guidance meets its boundary conditions (worst {worst:.2e} m, m/s); "
          "the LEADTIME form is the profile evaluated ahead; T is a root of the jerk cubic; "
          f"Newton from 1.01 T found another root in {n_far} of 200 random (unphysical) cases: ok")


def abort_states(res: Result, times, moon: Moon | None = None, csm_behind_deg: float = 9.41,
                 h_csm_nm: float = 80.0):
    """LEM state at the abort times and the CSM's phase (deg, + = CSM ahead of the LEM)."""
    moon = moon or Moon()
    n_c = math.sqrt(moon.mu / (moon.radius + h_csm_nm * NM) ** 3)
    rows = []
    for t in times:
        tt = min(t, res.samples[-1].t)
        p = at(res.samples, tt)
        th = math.degrees(p["range_nm"] * NM / moon.radius)
        th_csm = -csm_behind_deg + math.degrees(n_c * tt)
        rows.append(dict(t_s=t, phase=p["phase"], h_ft=p["h_ft"], hdot_fps=p["hdot_fps"],
                         vh_fps=p["vh_fps"], range_nm=p["range_nm"], theta_deg=th,
                         weight_lb=p["weight_lb"], thrust_lbf=p["thrust_lbf"],
                         csm_minus_lem_deg=th_csm - th))
    return rows


def print_abort_states(res: Result, times, moon=None, csm_behind_deg=9.41, out=sys.stdout):
    print(f"\n== {res.case}: LEM state at the abort times (CSM {csm_behind_deg:.2f} deg behind at t = 0)",
          file=out)
    print(f"{'t s':>6s} {'phase':>9s} {'h ft':>8s} {'hdot fps':>9s} {'vh fps':>8s} {'range nm':>9s}"
          f" {'theta deg':>9s} {'W lb':>7s} {'F lbf':>7s} {'CSM-LEM deg':>11s}", file=out)
    for r_ in abort_states(res, times, moon, csm_behind_deg):
        print(f"{r_['t_s']:6.0f} {r_['phase']:>9s} {r_['h_ft']:8.0f} {r_['hdot_fps']:9.1f}"
              f" {r_['vh_fps']:8.1f} {r_['range_nm']:9.2f} {r_['theta_deg']:9.2f}"
              f" {r_['weight_lb']:7.0f} {r_['thrust_lbf']:7.0f} {r_['csm_minus_lem_deg']:11.2f}",
              file=out)


# ----------------------------------------------------------------------------- output
def print_timeline(res: Result, moon: Moon | None = None, out=sys.stdout):
    moon = moon or Moon()
    print(f"\n== {res.case}: timeline against R-446 "
          f"({'Fig. 8.4' if res.case == 'hohmann' else 'Fig. 8.12'})", file=out)
    print(f"{'quantity':34s} {'ours':>10s} {'R-446':>10s} {'diff':>9s} {'tol':>7s}  ok", file=out)
    for q, o, r_, d, tol, ok in compare(res, moon):
        print(f"{q:34s} {o:10.1f} {r_:10.1f} {d:+9.1f} {('' if tol is None else f'{tol:7.0f}'):>7s}"
              f"  {'' if ok is None else ('yes' if ok else 'NO')}", file=out)
    if res.error:
        print(f"ERROR: {res.error}", file=out)
    ev = ", ".join(f"{k} {v:.0f} s" for k, v in res.events.items())
    print(f"phases: {ev}", file=out)
    if res.touchdown:
        td = res.touchdown
        print(f"touchdown: t {td['t_s']:.1f} s, vertical {td['vz_fps']:+.2f} fps, horizontal "
              f"{td['vh_fps']:.2f} fps, miss {td['miss_ft']:.1f} ft, weight {td['weight_lb']:.0f} lb",
              file=out)


def print_trace(res: Result, every: float, out=sys.stdout):
    print(f"\n{'t':>6s} {'phase':>9s} {'h ft':>9s} {'range nm':>9s} {'vh fps':>8s} {'hdot fps':>9s}"
          f" {'F lbf':>7s} {'W lb':>7s} {'T_go s':>7s} {'pitch':>6s}", file=out)
    nxt = 0.0
    for s in res.samples:
        if s.t >= nxt - 1e-9 or s is res.samples[-1]:
            nxt += every
            print(f"{s.t:6.0f} {s.phase:>9s} {s.h_ft:9.0f} {s.range_nm:9.2f} {s.vh_fps:8.1f}"
                  f" {s.hdot_fps:9.1f} {s.thrust_lbf:7.0f} {s.weight_lb:7.0f} {s.tgo_s:7.1f}"
                  f" {s.pitch_deg:6.1f}", file=out)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("cases", nargs="*", default=["hohmann", "equal_period"])
    ap.add_argument("--trace", type=float, default=0.0, help="print a sample every N s")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--rotate", action="store_true", help="Moon rotation on (equatorial orbit)")
    ap.add_argument("--dt", type=float, default=0.1)
    ap.add_argument("--fit", action="store_true", help="search the targets from the current set")
    ap.add_argument("--fit-params", default="mass0_lb,zoom_s,site_range_nm,brake.r_x,brake.r_z,"
                    "brake.v_x,brake.v_z,brake.a_z,brake.j_z,approach.j_z")
    ap.add_argument("--iters", type=int, default=300)
    ap.add_argument("--orbits", action="store_true", help="print the descent-orbit injections")
    ap.add_argument("--selftest", action="store_true", help="check the guidance algebra")
    ap.add_argument("--aborts", action="store_true", help="print the LEM state at the abort times")
    ap.add_argument("--dps-mode", choices=("continuous", "apollo"), default="continuous")
    ap.add_argument("--robust", action="store_true",
                    help="fit: also fly W0 +/-1 %% and the rotating Moon; penalise the hover spread")
    ap.add_argument("--robust-wide", action="store_true", help="fit: as --robust with W0 +/-2 %%")
    ap.add_argument("--fit-weights", action="store_true",
                    help="also hold the fit to the LEM weights Fig. 8.5 implies")
    ap.add_argument("--set", action="append", default=[], help="NAME=VALUE (SI) before running")
    args = ap.parse_args(argv)
    moon = Moon(omega=OMEGA_MOON if args.rotate else 0.0)
    makers = {"hohmann": hohmann_case, "equal_period": equal_period_case}
    global FIT_WEIGHTS, ROBUST
    FIT_WEIGHTS = args.fit_weights
    ROBUST = "wide" if args.robust_wide else args.robust
    global FIT_DT
    FIT_DT = 0.5 if ROBUST else 0.25
    if args.selftest:
        selftest()
        return
    if args.orbits:
        for k in ("hohmann", "equal_period"):
            o = descent_orbit(k, moon)
            print(f"\n== descent orbit: {k}")
            for key, val in o.items():
                print(f"  {key:24s} {val}")
        return
    out = {}
    for name in args.cases:
        c = makers[name]()
        for kv in args.set:
            k, val = kv.split("=")
            case_set(c, k, float(val))
        c.dps.mode = args.dps_mode
        if args.fit:
            c = fit(c, args.fit_params.split(","), args.iters)
            print(case_as_text(c))
        res = simulate(c, moon, dt=args.dt)
        if args.json:
            out[name] = dict(events=res.events, touchdown=res.touchdown,
                             compare=[dict(q=q, ours=o, r446=r_, diff=d, tol=tol, ok=ok)
                                      for q, o, r_, d, tol, ok in compare(res, moon)])
        else:
            print_timeline(res, moon)
            if args.aborts:
                if name == "hohmann":
                    print_abort_states(res, (0, 100, 150, 250, 300, 354, 459, 519), moon, 9.41)
                else:
                    print_abort_states(res, (0, 150, 300, 447, 507), moon, 8.06)
            if args.trace:
                print_trace(res, args.trace)
    if args.json:
        json.dump(out, sys.stdout, indent=1)
        print()


if __name__ == "__main__":
    main()
