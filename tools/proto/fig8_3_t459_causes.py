"""R-446 Figs. 8.3-8.6, the abort at the hover point (459 s): why the bench's optimum transfer (Fig.
8.3: phi 165.3 deg, perilune 7.12 nm against R-446's 157 deg, 5.8 nm) and its unstaged hover abort's
perilune (Fig. 8.6: 49,081 ft against 36,650 ft) differ from R-446's.

Independent of the bench's code: numpy and tools/proto/fig9_3_backup_abort.py's universal-variable
Kepler/Lambert, two-body on the r446 Moon (R 1741.6 km, mu 4.904e12 m^3/s^2), coplanar (R-446
8.3.1: "these abort trajectories were coplanar with the CSM orbit"). The inputs are R-446's printed
numbers; the bench's flown injections (its summary.json lem_abort, recorded below) only where a row
says "ours".

Geometry (R-446 8.3.1, Figs. 8.3/8.4): burnout at h_co = 50,000 ft; the CSM circular at 80 nm, 9.4 deg
behind the ignition point at TIG (t = 0; 9.41 deg for the Hohmann descent 80 nm x 50,000 ft);
theta_T the central angle from the ignition point to the injection at t_T; theta_f the CSM's lead
over the LEM at injection ("a negative sign indicating that the CSM is behind the LEM").

Part 1, Fig. 8.3. The search (R-446 8.2, the bench's reading: Delta V1 = |V1| = V_co) minimises
V_co + Delta V2 over the rendezvous point on the CSM orbit, phi (the free-fall central angle) from
100 to 350 deg outside 175-185, with the conic's perilune >= 30,000 ft. It needs only the burnout
radius and theta_f: R-446's rows are recomputed from R-446's own Fig. 8.4 theta_f.
Part 2. At 459 s the minimum is an apolune-tangent transfer (the conic's apolune on the CSM's
circle); that family is closed-form: each perilune fixes phi, V_co, Delta V2 and the theta_f whose
CSM arrives at the apolune with the LEM.
Part 3, Fig. 8.6. The Lambert conic from R-446's printed free-fall angle phi and time t (two readings
of the same rendezvous: from (phi, t), and from (theta_T, t_T) to the CSM's position at t_A),
against its printed V1, Delta V2, h_per; then the 459 s unstaged row's perilune decomposed.

    /work/main/.venv/bin/python tools/proto/fig8_3_t459_causes.py [--check]

--check: exit 1 unless the findings printed at the end still stand.
"""
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from fig9_3_backup_abort import MU, R_MOON, NM, FT, lambert, apsides, golden_min  # noqa: E402
from i0_reading import solve  # noqa: E402

Z = np.array([0.0, 0.0, 1.0])
R_CSM = R_MOON + 80 * NM
W = math.sqrt(MU / R_CSM**3)           # CSM rate [rad/s]
W_DEG = math.degrees(W)
V_CSM = math.sqrt(MU / R_CSM)
R_CO = R_MOON + 50000 * FT            # R-446 8.3.1: burnout at 50,000 ft
H_MIN_FT = 30000.0                    # R-446 Fig. 8.3: MIN. h_per = 30,000 ft
LAG_TIG = 9.41                        # CSM behind the ignition point at TIG (R-446 8.3.1's 9.4)

# Fig. 8.3 (abort time: phi, V_co, Delta V2, h_per nm) and Fig. 8.4's theta_f for the same abort
FIG83 = {0: (245, 5664, 374, 5.2), 100: (250, 5670, 382, 5.9), 300: (233, 5630, 294, 5.8),
         459: (157, 5577, 101, 5.8), 519: (191, 5580, 98, 7.7)}
FIG84_THETA_F = {0: -9.5, 300: -2.43, 459: 8.04, 519: 10.76}   # no 100 s row in Fig. 8.4
# Fig. 8.5 (theta_T, t_T) and Fig. 8.6 (t_A, phi, t, V1, Delta V2, h_per ft); '*' staged at the abort
FIG85 = {"150*": (15.1, 304), "150": (14.6, 292), "250*": (20.7, 494), "250": (18.8, 444),
         "354*": (22.4, 678), "354": (21.1, 600), "459*": (22.2, 810), "459": (22.9, 762)}
FIG86 = {"150*": (5917, 265, 5613, 5676, 384, 49650), "150": (5917, 265.5, 5625, 5677, 384, 49750),
         "250*": (5906, 258.5, 5412, 5660, 348, 49300), "250": (5906, 260.4, 5462, 5663, 355, 49600),
         "354*": (5480, 236.8, 4802, 5618, 246, 48670), "354": (5480, 238.0, 4880, 5628, 275, 45350),
         "459*": (4897, 206.9, 4088, 5589, 145, 48920), "459": (4897, 206.2, 4136, 5596, 187, 36650)}
# The bench's flown 459 s injections (summary.json lem_abort of scenarios/r446/abort_hohmann_459*.yaml
# at main 8baf86e): theta_T, t_T, theta_f, altitude ft, flight-path angle, t_A; its results.
OURS = {"459*": dict(theta_t=22.2833, t_t=808.17, theta_f=7.7783, h_ft=50018.8, gamma=-0.200, t_a=5213.77),
        "459": dict(theta_t=23.6350, t_t=785.02, theta_f=5.2960, h_ft=50018.9, gamma=+0.211, t_a=5213.77)}
BENCH_FIG83_459 = (165.2976, 7.1193)   # the bench's Fig. 8.3 459 s optimum: phi deg, perilune nm
BENCH_FIG86_459_HP_FT = 49080.6        # the bench's unstaged 459 s perilune


def unit(deg):
    u = math.radians(deg)
    return np.array([math.cos(u), math.sin(u), 0.0])


def csm_velocity(deg):
    u = math.radians(deg)
    return V_CSM * np.array([-math.sin(u), math.cos(u), 0.0])


def gamma_deg(r, v):
    return math.degrees(math.asin(np.dot(r, v) / (np.linalg.norm(r) * np.linalg.norm(v))))


# ---------------------------------------------------------------- Part 1: the Fig. 8.3 search
def fig83_trial(theta_f, phi, r_co=R_CO):
    """The LEM at burnout on +x, the CSM theta_f ahead; the rendezvous phi beyond the burnout point,
    where the CSM is after travelling phi - theta_f (first pass). (V_co, Delta V2, perilune nm, gamma)."""
    t_a = math.radians((phi - theta_f) % 360.0) / W
    r1, r2 = np.array([r_co, 0.0, 0.0]), R_CSM * unit(phi)
    sol = lambert(r1, r2, t_a, Z)
    if sol is None:
        return None
    v1, v2 = sol
    hp, _ = apsides(r1, v1)
    return dict(phi=phi, v_co=np.linalg.norm(v1) / FT, dv2=np.linalg.norm(v2 - csm_velocity(phi)) / FT,
                hp=hp, gamma=gamma_deg(r1, v1))


def fig83_min(theta_f, r_co=R_CO, h_min_ft=H_MIN_FT):
    """Least V_co + Delta V2 over phi (100-350 deg outside 175-185, 1 deg scan then golden section),
    perilune >= h_min_ft. Returns the trial with 'sum' and 'on_limit'."""
    h_min_nm = h_min_ft * FT / NM

    def f(phi):
        tr = fig83_trial(theta_f, phi, r_co)
        if tr is None or tr["hp"] < h_min_nm or abs(phi - 180.0) < 5.0:
            return 1e9, tr
        return tr["v_co"] + tr["dv2"], tr

    grid = [p for p in np.arange(100.0, 350.01, 1.0) if abs(p - 180.0) >= 5.0]
    vals = [f(p)[0] for p in grid]
    i = int(np.argmin(vals))
    lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    v, tr = golden_min(f, lo, hi)
    if v > vals[i]:
        v, tr = vals[i], f(grid[i])[1]
    # on the limit: a trial 0.2 deg either side is infeasible
    edge = any(f(tr["phi"] + d)[0] >= 1e9 for d in (-0.2, 0.2))
    return dict(tr, sum=v, on_limit=edge)


# ---------------------------------------------------------------- Part 2: the apolune-tangent family
def tangent(hp_nm):
    """The conic from the 50,000 ft burnout (ascending) with apolune on the CSM's circle and perilune
    hp_nm: phi (burnout to apolune), V_co, Delta V2 (circularisation), the time to apolune and the
    theta_f with which the CSM arrives there with the LEM."""
    rp = R_MOON + hp_nm * NM
    a, e = 0.5 * (rp + R_CSM), (R_CSM - rp) / (R_CSM + rp)
    p = a * (1 - e * e)
    nu1 = math.acos(max(-1.0, min(1.0, (p / R_CO - 1) / e)))
    e_anom = 2 * math.atan(math.sqrt((1 - e) / (1 + e)) * math.tan(nu1 / 2))
    tof = (math.pi - (e_anom - e * math.sin(e_anom))) * math.sqrt(a**3 / MU)
    phi = 180.0 - math.degrees(nu1)
    v_co = math.sqrt(MU * (2 / R_CO - 1 / a)) / FT
    dv2 = (V_CSM - math.sqrt(MU * p) / R_CSM) / FT
    return dict(hp=hp_nm, phi=phi, v_co=v_co, dv2=dv2, sum=v_co + dv2, tof=tof, theta_f=phi - W_DEG * tof)


def tangent_solve(key, value):
    """The tangent-family member whose `key` equals value (bisection on hp over 3..8.22 nm)."""
    return tangent(solve(lambda h: tangent(h)[key], 3.0, 8.22, value, it=80))


# ---------------------------------------------------------------- Part 3: Fig. 8.6's conics
def lambert_phi_t(phi, t, r_co=R_CO):
    r1, r2 = np.array([r_co, 0.0, 0.0]), R_CSM * unit(phi)
    v1, v2 = lambert(r1, r2, t, Z)
    hp, _ = apsides(r1, v1)
    return dict(v1=np.linalg.norm(v1) / FT, dv2=np.linalg.norm(v2 - csm_velocity(phi)) / FT,
                hp_ft=hp * NM / FT, gamma=gamma_deg(r1, v1), phi=phi, t=t)


def lambert_inj(theta_t, t_t, t_a, h_ft=50000.0):
    """From the injection (theta_T from the ignition point, at t_T) to the CSM at t_A."""
    phi = (-LAG_TIG + W_DEG * t_a - theta_t) % 360.0
    return lambert_phi_t(phi, t_a - t_t, R_MOON + h_ft * FT)


def conic_from_v_hp(v_fps, hp_ft):
    """The ascending conic through the 50,000 ft burnout at v_fps with perilune hp_ft: its flight-path
    angle, and the central angle and time from the burnout to its descending crossing of 80 nm."""
    v = v_fps * FT
    a = 1 / (2 / R_CO - v * v / MU)
    rp = R_MOON + hp_ft * FT
    e = 1 - rp / a
    p = a * (1 - e * e)
    nu1 = math.acos((p / R_CO - 1) / e)
    nu2 = 2 * math.pi - math.acos((p / R_CSM - 1) / e)

    def t_of(nu):
        ea = 2 * math.atan(math.sqrt((1 - e) / (1 + e)) * math.tan(nu / 2))
        if ea < 0:
            ea += 2 * math.pi
        return (ea - e * math.sin(ea)) * math.sqrt(a**3 / MU)

    gam = math.degrees(math.atan2(e * math.sin(nu1), 1 + e * math.cos(nu1)))
    return dict(gamma=gam, phi=math.degrees(nu2 - nu1), t=t_of(nu2) - t_of(nu1))


def main(check=False):
    found = {}
    print("r446 Moon R %.1f km, mu %.4e; CSM 80 nm circular (%.6f deg/s, %.1f fps); burnout 50,000 ft; "
          "CSM %.2f deg behind the ignition point at TIG" % (R_MOON / 1e3, MU, W_DEG, V_CSM / FT, LAG_TIG))

    print("\nPart 1. Fig. 8.3's search (least V_co + Delta V2, perilune >= 30,000 ft) from R-446's own Fig. 8.4 theta_f")
    print("  abort  theta_f | R-446 Fig. 8.3: phi  V_co  dV2  h_per | from its theta_f: phi    V_co    dV2  h_per nm  on limit")
    res = {}
    for t, thf in FIG84_THETA_F.items():
        m = fig83_min(thf)
        res[t] = m
        phi, vco, dv2, hp = FIG83[t]
        print("  %4d s  %+6.2f  | %17d %6d %4d %5.1f | %17.1f %7.1f %6.1f %7.2f   %s"
              % (t, thf, phi, vco, dv2, hp, m["phi"], m["v_co"], m["dv2"], m["hp"], "yes" if m["on_limit"] else "no"))
    ours = fig83_min(OURS["459*"]["theta_f"], R_MOON + OURS["459*"]["h_ft"] * FT)
    print("  459 s ours %+6.2f (the bench's flown burnout, %.1f ft): phi %.1f V_co %.1f dV2 %.1f h_per %.2f nm "
          "(the bench's search: %.1f deg, %.2f nm)" % (OURS["459*"]["theta_f"], OURS["459*"]["h_ft"], ours["phi"],
                                                       ours["v_co"], ours["dv2"], ours["hp"], *BENCH_FIG83_459))
    at157 = fig83_trial(8.04, 157.0)
    print("  R-446's phi 157 deg from its theta_f +8.04: V_co %.1f, dV2 %.1f, h_per %.2f nm (R-446 5577, 101, 5.8); "
          "V_co + dV2 %.1f, %.1f fps above that theta_f's minimum"
          % (at157["v_co"], at157["dv2"], at157["hp"], at157["v_co"] + at157["dv2"], at157["v_co"] + at157["dv2"] - res[459]["sum"]))
    scan = [fig83_trial(8.04, p)["hp"] for p in np.arange(100.0, 175.0, 0.5)]
    print("  h_per of every trial from +8.04 over phi 100-175 deg: %.2f .. %.2f nm (R-446's 5.8 is on none)" % (min(scan), max(scan)))
    alt = {h: fig83_min(8.04, R_MOON + h * FT) for h in (40000.0, 60000.0)}
    print("  the burnout altitude does not do it: from +8.04 at 40,000 ft %.1f deg, %.2f nm; at 60,000 ft %.1f deg, %.2f nm"
          % (alt[40000.0]["phi"], alt[40000.0]["hp"], alt[60000.0]["phi"], alt[60000.0]["hp"]))
    found["altitude_not_it"] = min(a["phi"] for a in alt.values()) > 165.0
    found["rows_0_300_519_reproduced"] = all(abs(res[t]["phi"] - FIG83[t][0]) <= 5 and abs(res[t]["v_co"] - FIG83[t][1]) <= 15
                                             and abs(res[t]["dv2"] - FIG83[t][2]) <= 15 and abs(res[t]["hp"] - FIG83[t][3]) <= 1
                                             for t in (0, 300, 519))
    found["459_from_r446_theta_f_not_r446"] = res[459]["phi"] - 157 > 8 and res[459]["hp"] - 5.8 > 1.3
    found["459_ours_matches_bench"] = abs(ours["phi"] - BENCH_FIG83_459[0]) < 1.0 and abs(ours["hp"] - BENCH_FIG83_459[1]) < 0.05
    found["459_free_minimum"] = not res[459]["on_limit"] and not ours["on_limit"]
    found["no_trial_at_5_8"] = min(scan) > 6.5

    print("\nPart 2. The apolune-tangent transfers from the 50,000 ft burnout (the 459 s minimum is one: apolune on the 80 nm circle)")
    print("  h_per nm    phi   V_co    dV2  V_co+dV2  t to apolune  theta_f for a rendezvous there")
    for hp in (4.94, 5.5, 5.8, 6.5, 7.0, 7.13, 7.47, 8.0, 8.23):
        x = tangent(hp)
        print("  %7.2f %7.1f %7.1f %6.1f %8.1f %9.0f s %+10.2f deg" % (hp, x["phi"], x["v_co"], x["dv2"], x["sum"], x["tof"], x["theta_f"]))
    by_phi, by_hp = tangent_solve("phi", 157.0), tangent_solve("hp", 5.8)
    by_v, by_dv2 = tangent_solve("v_co", 5577.0), tangent_solve("dv2", 101.0)
    by_thf = tangent_solve("theta_f", 8.04)
    print("  R-446's cells on it: phi 157 -> h_per %.2f nm, theta_f %+.2f; h_per 5.8 -> phi %.1f, theta_f %+.2f; "
          "V_co 5577 -> h_per %.2f; dV2 101 -> h_per %.2f" % (by_phi["hp"], by_phi["theta_f"], by_hp["phi"], by_hp["theta_f"], by_v["hp"], by_dv2["hp"]))
    print("  R-446's theta_f +8.04 -> h_per %.2f nm, phi %.1f deg, V_co %.1f, dV2 %.1f (Part 1's minimum: %.1f deg, %.2f nm)"
          % (by_thf["hp"], by_thf["phi"], by_thf["v_co"], by_thf["dv2"], res[459]["phi"], res[459]["hp"]))
    slope = (tangent_solve("theta_f", 8.04)["phi"] - tangent_solve("theta_f", 7.04)["phi"])
    print("  d phi / d theta_f near +7.5 deg: %.1f deg per deg; V_co + dV2 along the family varies by %.2f fps (4.94-8.23 nm)"
          % (slope, tangent(8.23)["sum"] - tangent(4.94)["sum"]))
    found["r446_row_on_tangent_family"] = all(5.0 <= x["hp"] <= 6.2 for x in (by_phi, by_v, by_dv2))
    found["r446_row_needs_theta_f_7"] = 6.8 <= by_phi["theta_f"] <= 7.2 and 6.8 <= by_hp["theta_f"] <= 7.2

    print("\nPart 3. Fig. 8.6: the Lambert conic through R-446's own rendezvous, against its printed V1, Delta V2, h_per")
    print("  row   | printed: phi     t    V1  dV2   h_per | from (phi, t):   V1    dV2   h_per  gamma | "
          "from (theta_T, t_T, t_A): phi     V1   h_per  gamma")
    f86 = {}
    for k, (t_a, phi, t, v1, dv2, hp) in FIG86.items():
        a = lambert_phi_t(phi, t)
        b = lambert_inj(*FIG85[k], t_a)
        f86[k] = (a, b)
        print("  %-5s | %13.1f %5d %5d %4d %7d | %18.1f %6.1f %7.0f %6.2f | %24.1f %7.1f %7.0f %6.2f"
              % (k, phi, t, v1, dv2, hp, a["v1"], a["dv2"], a["hp_ft"], a["gamma"], b["phi"], b["v1"], b["hp_ft"], b["gamma"]))
    found["fig86_v1_from_phi_t"] = all(abs(f86[k][0]["v1"] - FIG86[k][3]) <= 3 and abs(f86[k][0]["dv2"] - FIG86[k][4]) <= 5 for k in FIG86)
    lo, hi = lambert_phi_t(206.15, 4136.5), lambert_phi_t(206.25, 4135.5)
    c = conic_from_v_hp(5596, 36650)
    hz = conic_from_v_hp(5596, 50000 - 1e-3)
    print("  459 unstaged: over the printed rounding (phi 206.2 +-0.05, t 4136 +-0.5) h_per %.0f .. %.0f ft" % (lo["hp_ft"], hi["hp_ft"]))
    print("  R-446's V1 5596 fps with h_per 36,650 ft: flight-path angle %+.2f deg; the 80 nm circle (descending) %.1f deg "
          "and %.0f s later (R-446 phi 206.2, t 4136)" % (c["gamma"], c["phi"], c["t"]))
    print("  a horizontal injection at 5596 fps: perilune 50,000 ft (the burnout itself), 80 nm reached at %.1f deg, %.0f s" % (hz["phi"], hz["t"]))
    found["r446_36650_not_horizontal"] = c["gamma"] > 0.6 and abs(c["phi"] - 206.2) < 1.0 and abs(c["t"] - 4136) < 60

    print("\n  The 459 s unstaged perilune, from the bench's to R-446's (each a Lambert conic as above):")
    o = OURS["459"]
    steps = [("bench: our injection -> our t_A (the polynomial's 5213.8 s)", lambert_inj(o["theta_t"], o["t_t"], o["t_a"], o["h_ft"])),
             ("our injection -> R-446's t_A 4897 s", lambert_inj(o["theta_t"], o["t_t"], 4897, o["h_ft"])),
             ("R-446's injection (theta_T 22.9, t_T 762) -> its t_A", f86["459"][1]),
             ("R-446's printed phi 206.2, t 4136", f86["459"][0])]
    prev = None
    for lab, s in steps:
        print("    %-58s h_per %7.0f ft  gamma %+5.2f  V1 %7.1f%s" % (lab, s["hp_ft"], s["gamma"], s["v1"],
                                                                    "" if prev is None else "   (%+6.0f ft)" % (s["hp_ft"] - prev)))
        prev = s["hp_ft"]
    print("    %-58s h_per %7d ft%s(%+6.0f ft, not traced; the rounding spans %.0f ft)"
          % ("R-446's printed h_per", 36650, " " * 30, 36650 - prev, hi["hp_ft"] - lo["hp_ft"]))
    print("    (the bench flew %.0f ft; the staged row from R-446's injection to its t_A: %.0f ft, printed 48,920)"
          % (BENCH_FIG86_459_HP_FT, f86["459*"][1]["hp_ft"]))
    print("  R-446's phi against the aim point its t_A sets (-%.2f + %.6f t_A - theta_T): " % (LAG_TIG, W_DEG)
          + ", ".join("%s %+.1f" % (k, FIG86[k][1] - f86[k][1]["phi"]) for k in FIG86) + " deg")
    d_aim = steps[1][1]["hp_ft"] - steps[0][1]["hp_ft"]
    found["aim_point_accounts_5k"] = -6500 < d_aim < -5000 and abs(steps[0][1]["hp_ft"] - BENCH_FIG86_459_HP_FT) < 200

    print("\nFindings: " + ", ".join("%s %s" % (k, "yes" if v else "NO") for k, v in found.items()))
    if check:
        ok = all(found.values())
        print("fig8_3 t459 causes: " + ("ok" if ok else "finding moved"))
        return 0 if ok else 1
    return 0


if __name__ == "__main__":
    sys.exit(main(check="--check" in sys.argv[1:]))
