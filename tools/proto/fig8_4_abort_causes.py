"""R-446 Figs. 8.4 and 8.5 (Sec. 8.3): why our aborts from the Hohmann landing burn ~30 s less
from 150 s (t_T), lose different altitude (Delta h) and stage earlier (t_stage) than R-446's.

Independent of the bench's code: numpy, R-446's printed numbers, the rocket equation and a
planar point-mass two-body integration of the abort burn written here (R-446 Eq. 6.1 for the
radial motion; the E guidance of Sec. 6.2.2, Eqs. 6.19-6.26, for the radius control; T_go from
the rocket equation). The r446 Moon of the bench's profile (R 1741.6 km, mu 4.904e12 m^3/s^2;
R-446 prints neither). The bench's flown states at the abort (its truth log, 1 s samples) are
typed in below as inputs, to show that this calculation reproduces the bench's own abort.

Sections of the output:
  A  rocket equation on R-446's abort rows (8.3.1 items 3-4, 8.3.2 items 1-2): the Delta V each
     printed t_T and t_stage means, staged against unstaged;
  B  what R-446's landing rows (R_1, theta_1, Fig. 8.4/8.5) allow the LEM's speed to be at 150 s
     and how hard they make it brake between 150 and 300 s, against the weights its staging
     times imply;
  C  the abort burn from 150 s: from the bench's state (calibration), from the slowest state
     R-446's landing rows allow, and the state that R-446's t_T = 304 s needs;
  D  the altitude loss Delta h against the reorientation profile and the sink rate at the abort.

    /work/main/.venv/bin/python tools/proto/fig8_4_abort_causes.py [--check]
"""
import math
import sys

import numpy as np

R = 1741.6e3
MU = 4.904e12
FT = 0.3048
NM = 1852.0
LB = 0.45359237
LBF = 4.448222
G0 = 9.80665

F_APS, ISP_APS, M_ASC = 3500 * LBF, 306.0, 8835 * LB   # 8.3.1 items 3, 4
F_DPS, ISP_DPS, M_STAGE = 10500 * LBF, 301.0, 11000 * LB  # 8.3.2 items 1, 2
VE_APS, VE_DPS = ISP_APS * G0, ISP_DPS * G0
MDOT_APS_LB, MDOT_DPS_LB = 3500 / ISP_APS, 10500 / ISP_DPS   # lb/s

R_P = R + 50000 * FT                      # Hohmann perilune (8.3.1: the landing's ignition)
R_CSM = R + 80 * NM
V_P = math.sqrt(MU * 2 * R_CSM / (R_P * (R_P + R_CSM)))   # vis-viva at perilune

CHECKS = []


def check(name, ok):
    CHECKS.append((name, bool(ok)))


def dv_fps(m0_lb, m1_lb, ve):
    return ve * math.log(m0_lb / m1_lb) / FT


# ---------------------------------------------------------------------------------------------
def part_a():
    print("A. Rocket equation on R-446's abort rows (APS 3,500 lbf Isp 306 s from 8,835 lb;")
    print("   DPS 10,500 lbf Isp 301 s until 11,000 lb; Fig. 8.4 t_T, Fig. 8.5 t_stage)")
    print("   row        burn                                   Delta V fps")
    rows = {}
    # staged at the abort: the APS burns t_T - t_1 s from 8,835 lb
    for t1, tt in [(150, 304), (250, 494), (300, 585), (354, 678), (459, 810)]:
        m1 = 8835 - MDOT_APS_LB * (tt - t1)
        rows[t1] = dv_fps(8835, m1, VE_APS)
        print("   %3d*       APS %3d s                               %6.0f" % (t1, tt - t1, rows[t1]))
    # unstaged (Fig. 8.5): the DPS at 10,500 lbf from the abort to t_stage, reaching 11,000 lb
    # there, so the weight at the abort is 11,000 + 34.88 (t_stage - t_1); then the APS to t_T
    w_abort = {}
    for t1, ts, tt in [(354, 548, 600), (459, 603, 762)]:
        w = 11000 + MDOT_DPS_LB * (ts - t1)
        w_abort[t1] = w
        dvd = dv_fps(w, 11000, VE_DPS)
        dva = dv_fps(8835, 8835 - MDOT_APS_LB * (tt - ts), VE_APS)
        print("   %3d        DPS %3d s from %6.0f lb + APS %3d s     %6.0f (%0.0f + %0.0f); staged %0.0f"
              % (t1, ts - t1, w, tt - ts, dvd + dva, dvd, dva, rows[t1]))
        check("A: %d s unstaged Delta V within 1.5 %% of the staged one" % t1,
              abs(dvd + dva - rows[t1]) < 0.015 * rows[t1])
    # the unstaged 150 s abort (t_T 292, DPS all the way, R-446: "the descent stage can completely
    # control the powered abort maneuver"): the weight at 150 s that gives it the staged row's
    # Delta V, and the weight a LEM at full thrust from 150 s to 354 s would have
    dv150 = rows[150] * FT
    burn = MDOT_DPS_LB * (292 - 150)
    w150 = burn / (1 - math.exp(-dv150 / VE_DPS))
    w150_full = w_abort[354] + MDOT_DPS_LB * (354 - 150)
    print("   150        DPS 142 s: the staged row's %0.0f fps needs %0.0f lb at 150 s;" % (rows[150], w150))
    print("              full thrust 150-354 s onto Fig. 8.5's %0.0f lb at 354 s gives %0.0f lb"
          % (w_abort[354], w150_full))
    print("   -> R-446's weights at the abort (its staging times): %0.0f lb at 354 s, %0.0f lb at 459 s;"
          % (w_abort[354], w_abort[459]))
    print("      its staged/unstaged pairs then agree in Delta V, and its 150 s pair fits a LEM braking")
    print("      at full thrust from 150 s to 354 s.")
    check("A: the 150 s pair's weight within 3 % of full thrust 150-354 s", abs(w150 / w150_full - 1) < 0.03)
    bench = dv_fps(8835, 7433.06, VE_APS)   # the bench's 150 s abort: 7,433 lb at injection
    print("   bench 150*: APS 121.6 s, %0.0f fps (R-446 %0.0f)" % (bench, rows[150]))
    print()
    return rows, w_abort


# ---------------------------------------------------------------------------------------------
def part_b(w_abort):
    print("B. R-446's landing rows: range at 150 s and braking between 150 and 300 s")
    w354 = w_abort[354]
    a_max = F_DPS / (w354 * LB)     # the most any LEM of at least its 354 s weight gets from 10,500 lbf
    print("   the LEM weighs >= %0.0f lb before 354 s (Fig. 8.5), so 10,500 lbf gives it <= %0.3f m/s^2"
          % (w354, a_max))
    # 1) Fig. 8.4 R_1 = 132 nm (theta_1 = 8.1 deg, Fig. 8.5) at 150 s. The surface arc is at most
    #    the distance flown over the ground (r >= R), so int_0^150 v_h dt >= R_1. The speed lost by
    #    150 s is largest when all the braking is as late as possible at a_max (and d v_h/dt >=
    #    -a_T while descending: angular momentum r v_h changes only by r a_T,h).
    out = {}
    for label, r1 in [("R_1 131.5 nm (132 rounded down)", 131.5 * NM),
                      ("theta_1 8.05 deg (8.1 rounded down)", R * math.radians(8.05))]:
        slack = V_P * 150 - r1
        tau = math.sqrt(2 * slack / a_max)
        v150 = V_P - a_max * tau
        out[label] = v150
        print("   %-38s v_h(150 s) >= %5.0f fps (perilune %0.1f fps, braking %4.1f s at a_max)"
              % (label, v150 / FT, V_P / FT, tau))
    v150_min = min(out.values())
    # 2) theta_1(150) 8.1, theta_1(250) 11.6 (Fig. 8.5) and R_1(300) = 205 nm (Fig. 8.4): the
    #    mean angular rates over 150-250 and 250-300 s. Their difference is int K(t) (-d omega/dt)
    #    with K a triangle of area (100 + 50)/2 = 75 s, so somewhere a_T >= R (w1 - w2) / 75 s
    #    (-d omega/dt <= a_T / r while descending). Worst rounding of each printed figure.
    def need(th150, th250, th300, r):
        w1 = math.radians(th250 - th150) / 100
        w2 = math.radians(th300 - th250) / 50
        return r * (w1 - w2) / 75.0
    nominal = need(8.1, 11.6, math.degrees(205 * NM / R), R)
    worst = need(8.15, 11.55, math.degrees(205.5 * NM / R), R)
    worst_r = need(8.15, 11.55, math.degrees(205.5 * NM / 1738.0e3), 1738.0e3)
    # the bound with the mass: a_T(t) <= F / m(t), m(t) = m(300) + propellant burnt from t to 300 s
    # (>= Fig. 8.5's 354 s weight at 300 s). The largest int K a_T dt over burn programs, by a
    # bang-bang search over the burn's start and end (thrust full or off).
    t = np.linspace(150, 300, 1501)
    dt = t[1] - t[0]
    K = np.where(t <= 250, (t - 150) / 100, (300 - t) / 50)
    best = 0.0
    for t_on in np.arange(150, 300, 2.0):
        for t_off in np.arange(t_on + 2, 300.1, 2.0):
            on = (t >= t_on) & (t <= t_off)
            burnt = MDOT_DPS_LB * np.clip(t_off - np.maximum(t, t_on), 0, None)
            m = (w354 + burnt) * LB
            val = np.sum(K * np.where(on, F_DPS / m, 0.0)) * dt / 75.0
            best = max(best, val)
    print("   mean braking 150-300 s implied by theta_1(150), theta_1(250), R_1(300): %0.2f m/s^2"
          % nominal)
    print("     worst rounding: %0.2f m/s^2 (R 1741.6 km), %0.2f m/s^2 (R 1738.0 km)" % (worst, worst_r))
    print("     most a LEM >= %0.0f lb at 300 s gets (K-weighted, best burn program): %0.2f m/s^2"
          % (w354, best))
    print("     10,500 lbf gives %0.2f m/s^2 only to a LEM under %0.0f lb"
          % (min(worst, worst_r), F_DPS / min(worst, worst_r) / LB))
    check("B: the 150-300 s braking (worst rounding) exceeds what R-446's weights allow",
          min(worst, worst_r) > best)
    print()
    return v150_min, a_max


# ---------------------------------------------------------------------------------------------
def fly_abort(h0_ft, hdot0, vh0, psi0_deg, v_d, m0=M_ASC, F=F_APS, ve=VE_APS, delay=2.5,
              hold_end=22.0, rate=10.0, psi_hold=45.0, dt=0.2, turn=True):
    """The staged abort's burn. psi = the thrust's angle from the local horizontal forward
    (retrograde braking 4 deg up: psi 176). Engine at full thrust from t = 0 (the abort);
    the thrust holds the braking attitude for `delay` s, turns at `rate` deg/s to psi_hold
    (through the vertical), holds it to `hold_end` s, then R-446's E guidance (Eqs. 6.21-6.26)
    to r = R + 50,000 ft, rdot = 0, v_h = v_d. Returns burn time, Delta h (ft, from the abort
    altitude to the lowest), central angle covered (deg), Delta V (fps)."""
    r, rd, vh, th, m = R + h0_ft * FT, hdot0 * FT, vh0 * FT, 0.0, m0
    psi = math.radians(psi0_deg)
    r_d = R + 50000 * FT
    t, h_min, dv = 0.0, r, 0.0
    c1 = c2 = None
    t_cyc, tgo_cyc = 0.0, 0.0

    def deriv(s, psi_):
        r_, rd_, vh_, th_, m_ = s
        aT = F / m_
        return np.array([rd_, -MU / r_**2 + vh_**2 / r_ + aT * math.sin(psi_),
                         aT * math.cos(psi_) - vh_ * rd_ / r_, vh_ / r_, -F / ve])

    s = np.array([r, rd, vh, th, m])
    next_cyc = hold_end
    while True:
        r, rd, vh, th, m = s
        aT = F / m
        if t < hold_end:
            if not turn:
                psi = math.radians(psi_hold)
            psi_cmd = psi if (t < delay and turn) else math.radians(psi_hold)
        elif t >= hold_end:
            if t >= next_cyc - 1e-9:
                # T_go (R-446 6.2.3): the T for which the radius-control program of Eqs.
                # 6.21-6.26 also brings the angular momentum r v_h to r_D v_D (dH/dt = r a_T cos
                # psi, exact under gravity), by bisection on a 60-point quadrature of the program
                def coeffs(tgo):
                    e1, e2 = 0.0 - rd, r_d - r - rd * tgo          # Eq. 6.23
                    return (4 / tgo * e1 - 6 / tgo**2 * e2, -6 / tgo**2 * e1 + 12 / tgo**3 * e2)

                def dH(tgo):
                    k1, k2 = coeffs(tgo)
                    tau = (np.arange(60) + 0.5) * tgo / 60
                    rr = r + rd * tau + k1 * tau**2 / 2 + k2 * (tgo * tau**2 / 2 - tau**3 / 6)
                    vv = vh + (v_d * FT - vh) * tau / tgo
                    aa = F / (m - F / ve * tau)
                    sa = np.clip((MU / rr**2 - vv**2 / rr + k1 + k2 * (tgo - tau)) / aa, -1, 1)
                    return np.sum(rr * aa * np.sqrt(1 - sa**2)) * tgo / 60 - (r_d * v_d * FT - r * vh)

                lo, hi = 1.0, 0.95 * m / (F / ve)
                if tgo_cyc > 8.0:     # warm start: T_go moves ~2 s a cycle
                    lo, hi = max(1.0, tgo_cyc - 12.0), min(hi, tgo_cyc + 8.0)
                for _ in range(22):
                    mid = (lo + hi) / 2
                    lo, hi = (mid, hi) if dH(mid) < 0 else (lo, mid)
                tgo = (lo + hi) / 2
                tgo_cyc = tgo
                if tgo > 4.0:
                    c1, c2 = coeffs(tgo)
                    t_cyc = t
                next_cyc = t + 2.0
            tg = max(tgo_cyc - (t - t_cyc), 0.0)     # T - t of Eq. 6.20
            rdd = c1 + c2 * tg if c1 is not None else 0.0
            sa = (MU / r**2 - vh**2 / r + rdd) / aT                 # Eq. 6.26
            psi_cmd = math.asin(max(-1.0, min(1.0, sa)))
        # the attitude rate limit
        step = math.radians(rate) * dt
        psi += max(-step, min(step, psi_cmd - psi))
        if t >= hold_end and r * vh >= r_d * v_d * FT:
            break
        k1 = deriv(s, psi)
        k2 = deriv(s + dt / 2 * k1, psi)
        k3 = deriv(s + dt / 2 * k2, psi)
        k4 = deriv(s + dt * k3, psi)
        s = s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        dv += F / m * dt
        t += dt
        h_min = min(h_min, s[0])
        if t > 900:
            break
    return t, (R + h0_ft * FT - h_min) / FT, math.degrees(s[3]), dv / FT, (s[0] - R) / FT, s[1] / FT


def find_vh(target_burn, h0, hdot0, psi0, v_d, **kw):
    """v_h at the abort that makes the burn last target_burn s (bisection)."""
    lo, hi = 3000.0, 4800.0
    for _ in range(12):
        mid = (lo + hi) / 2
        tb = fly_abort(h0, hdot0, mid, psi0, v_d, **kw)[0]
        if tb > target_burn:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def part_c(v150_min):
    print("C. The staged abort's burn from 150 s (this file's point mass + E guidance; bench profile:")
    print("   2.5 s at the braking attitude, 10 deg/s to 45 deg, held to abort + 22 s)")
    print("   start                                        v_h fps  hdot   burn s  theta deg  Delta V")
    # the bench's flown state at its abort (150.5 s: 43,467 ft, -140.7 fps, 4,354 fps, thrust 4.7
    # deg above the horizontal backwards; its burn 121.6 s, theta 7.79 -> 13.69 deg, 1,701 fps)
    b = fly_abort(43467, -140.7, 4354.5, 175.3, 5680.9)
    print("   bench state (flown: 121.6 s, 5.90 deg, 1,701 fps)  4355  -140.7  %6.1f  %6.2f   %6.0f"
          % (b[0], b[2], b[3]))
    check("C: this calculation reproduces the bench's 150 s burn within 5 s", abs(b[0] - 121.6) < 5)
    # the bench's equal-period abort at 150 s (flown: 3,731 fps at the staging, burn 162.2 s)
    e = fly_abort(41831, -111.5, 3744.0, 171.9, 5659.0)
    print("   bench equal period (flown: 162.2 s; R-446 156 s)   3744  -111.5  %6.1f  %6.2f   %6.0f"
          % (e[0], e[2], e[3]))
    # R-446's h_1 = 43,200 ft at 150 s, from the slowest v_h its landing rows allow
    s = fly_abort(43200, -140.0, v150_min / FT, 175.3, 5676.0)
    print("   R-446 h_1, slowest v_h its rows allow              %4.0f  -140.0  %6.1f  %6.2f   %6.0f"
          % (v150_min / FT, s[0], s[2], s[3]))
    v_need = find_vh(154.0, 43200, -140.0, 175.3, 5676.0)
    n = fly_abort(43200, -140.0, v_need, 175.3, 5676.0)
    print("   R-446 h_1, v_h for R-446's 154 s burn (t_T 304)    %4.0f  -140.0  %6.1f  %6.2f   %6.0f"
          % (v_need, n[0], n[2], n[3]))
    v_need0 = find_vh(154.0, 43200, -100.0, 175.3, 5676.0, **r446_profile(175.3))
    n0 = fly_abort(43200, -100.0, v_need0, 175.3, 5676.0, **r446_profile(175.3))
    print("   same, R-446 profile (D), -100 fps                  %4.0f  -100.0  %6.1f  %6.2f   %6.0f"
          % (v_need0, n0[0], n0[2], n0[3]))
    # the unstaged 150 s abort (Fig. 8.5: the DPS at 10,500 lbf to injection, R-446 t_T 292 s)
    kw = {"F": F_DPS, "ve": VE_DPS}
    u = fly_abort(43467, -140.7, 4354.5, 175.3, 5680.0, m0=23150 * LB, **kw)
    print("   unstaged, bench state, 23,150 lb (flown 109.0 s)   4355  -140.7  %6.1f  %6.2f   %6.0f"
          % (u[0], u[2], u[3]))
    u2 = fly_abort(43200, -100.0, v_need0, 175.3, 5677.0, m0=24884 * LB, **kw, **r446_profile(175.3))
    print("   unstaged, R-446 profile, 24,884 lb (A) (R-446 142) %4.0f  -100.0  %6.1f  %6.2f   %6.0f"
          % (v_need0, u2[0], u2[2], u2[3]))
    check("C: the unstaged burn from R-446's implied state within 6 s of its 142 s", abs(u2[0] - 142) < 6)
    print("   R-446: burn 154 s, theta_T - theta_1 = 15.1 - 8.1 = 7.0 deg, Delta V %0.0f fps (A)"
          % dv_fps(8835, 8835 - MDOT_APS_LB * 154, VE_APS))
    print("   -> R-446's t_T and theta_T at 150 s need v_h(150) ~ %0.0f-%0.0f fps; its R_1 and theta_1 need"
          % (min(v_need, v_need0), max(v_need, v_need0)))
    print("      >= %0.0f fps. The bench flies %0.0f fps (its range 127.5 nm, 4.5 nm short of R-446's)."
          % (v150_min / FT, 4354.5))
    check("C: R-446's t_T needs v_h(150) >= 300 fps below what its R_1 allows",
          max(v_need, v_need0) < v150_min / FT - 300)
    check("C: the burn from the slowest allowed v_h is >= 15 s shorter than R-446's 154 s", s[0] < 139)
    print()
    return b


def r446_profile(psi0):
    """R-446 8.3.2 read literally: the turn starts at the abort, and "by the time the LEM
    approaches the preselected thrust attitude" the E guidance steers (no hold after it)."""
    return {"delay": 0.0, "hold_end": (psi0 - 45.0) / 10.0}


def solve(f, lo, hi, target, n=16):
    """x in [lo, hi] with f(x) = target, f increasing (bisection)."""
    for _ in range(n):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if f(mid) < target else (lo, mid)
    return (lo + hi) / 2


def part_d():
    print("D. Altitude loss Delta h (ft) after the staged abort, by the reorientation (this file's model;")
    print("   bench profile as in C; R-446 profile: the turn from the abort, E guidance on reaching 45 deg)")
    print("   state at the abort (bench's flown truth)      h ft   hdot  v_h fps  flown  R-446  bench-prof  R-446-prof")
    states = [("Hohmann 150 s (Fig. 8.4 case 2)", (43467, -140.7, 4354.5, 175.3, 5680.9), 1882, 850),
              ("Hohmann 300 s (Fig. 8.4 case 3)", (20401, -143.4, 2017.5, 162.6, 5653.2), 2457, 4000),
              ("equal period 150 s (Fig. 8.12)", (41831, -111.5, 3744.0, 171.9, 5659.0), 1366, 1015),
              ("equal period 300 s (Fig. 8.12)", (18019, -195.5, 1516.0, 163.0, 5622.4), 5062, 4207)]
    res = {}
    for name, st, flown, r446 in states:
        b = fly_abort(*st)[1]
        r = fly_abort(*st, **r446_profile(st[3]))[1]
        res[name] = (b, r)
        print("   %-34s %8.0f %7.1f %7.0f %6.0f %6.0f %8.0f %10.0f" % (name, st[0], st[1], st[2], flown, r446, b, r))
    st = states[0][1]
    d0 = fly_abort(*st, delay=0.0)[1]
    h12 = fly_abort(*st, hold_end=12.5)[1]
    print("   Hohmann 150 s, bench profile without its 2.5 s at the braking attitude: %0.0f ft;" % d0)
    print("     with the 45 deg hold ending at abort + 12.5 s (the configured 12 s) instead of + 22 s: %0.0f ft"
          % h12)
    check("D: the 2.5 s at the braking attitude costs >= 300 ft at 150 s", res[states[0][0]][0] - d0 > 300)
    check("D: the bench profile reproduces the bench's flown 1,882 ft at 150 s within 150 ft",
          abs(res[states[0][0]][0] - 1882) < 150)
    check("D: the R-446 profile reproduces R-446's equal-period 1,015 ft at 150 s within 100 ft",
          abs(res[states[2][0]][1] - 1015) < 100)
    # R-446's Hohmann rows with the R-446 profile: the (v_h, hdot) at the abort that give both
    # its burn time and its Delta h (h_1 of Fig. 8.4; thrust at the bench's braking attitude)
    print("   R-446 Hohmann rows, R-446 profile: the state at the abort giving both its burn and its Delta h")
    out = {}
    for t1, h1, burn, dh, psi0, v_d, vlo, vhi in [(150, 43200, 154.0, 850, 175.3, 5676.0, 3000, 4600),
                                                  (300, 19880, 285.0, 4000, 162.6, 5653.0, 1000, 2600)]:
        prof = r446_profile(psi0)
        hd = -140.0
        for _ in range(2):     # Delta h hardly moves with v_h, the burn hardly with hdot
            vh = solve(lambda v: -fly_abort(h1, hd, v, psi0, v_d, **prof)[0], vlo, vhi, -burn, n=10)
            hd = solve(lambda x: -fly_abort(h1, x, vh, psi0, v_d, **prof)[1], -260.0, -40.0, -dh, n=10)
        r = fly_abort(h1, hd, vh, psi0, v_d, **prof)
        out[t1] = (vh, hd)
        print("     %3d s: v_h %5.0f fps, hdot %6.1f fps (burn %5.1f s, Delta h %5.0f ft, theta %4.2f deg)"
              % (t1, vh, hd, r[0], r[1], r[2]))
    print("     bench: 150 s 4,355 fps, -140.7 fps; 300 s 2,018 fps, -143.4 fps")
    print("     R-446 mean sink 150-300 s: (43,200 - 19,880) / 150 = 155.5 fps; the two above average %0.1f"
          % (-(out[150][1] + out[300][1]) / 2))
    check("D: R-446's 850 ft needs a sink rate >= 25 fps below the bench's at 150 s", out[150][1] > -115.7)
    check("D: R-446's 4,000 ft needs a sink rate >= 25 fps above the bench's at 300 s", out[300][1] < -168.4)
    print()
    return out


def main():
    rows, w_abort = part_a()
    v150_min, a_max = part_b(w_abort)
    part_c(v150_min)
    part_d()
    if "--check" in sys.argv:
        bad = [n for n, ok in CHECKS if not ok]
        for n, ok in CHECKS:
            print(("ok   " if ok else "FAIL ") + n)
        if bad:
            sys.exit(1)
        print("fig8_4 abort causes: ok")


if __name__ == "__main__":
    main()
