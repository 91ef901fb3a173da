"""R-446 8.3.2's precomputed abort aim points: the time-of-arrival polynomial of a landing.

"Prior to the initiation of the powered landing maneuver, a series of abort times on a reference
landing trajectory could be chosen and estimated abort trajectories determined from these points,
assuming that the LEM was staged at the abort point. Under this assumption, the powered abort
trajectory would ... cover approximately the same central angle and require the same time as the
landing maneuver to the abort point in question. From these injection conditions, the relative
phasing between the two vehicles could be estimated, and an abort trajectory determined that would
be optimized for the maximum perilune altitude. ... A polynomial could then be generated to
approximate these times of arrival." (R-446 Vol. II 8.3.2.)

So, for each abort time t on the reference landing (the bench's own landing run, from its truth
log: what the ground's reference trajectory is here):
  - the injection is estimated at TIG + 2 t, at the central angle 2 theta(t) from the ignition point
    (theta(t) the landing's central angle to the abort point), at the burnout altitude;
  - the maximum perilune is the burnout altitude itself: a horizontal injection (perilune at the
    injection point); its speed is the one whose conic meets the CSM where it crosses the CSM's
    radius going down (a rendezvous after apolune; R-446 Fig. 8.6's central angles, 207-266 deg,
    are past 180 deg);
  - t_A, from TIG, is the time the CSM is there.
Then a cubic in x = t / span is fitted by least squares. Coplanar, two-body, R-446's Moon (profile
r446). Prints the pad's keys (lem.lgc.abort.toa_poly_s, toa_span_s) and the table it fitted.

    .venv/bin/python tools/proto/abort_polynomial.py scenarios/r446/landing_hohmann.yaml [--burnout-ft 50000]
"""
import argparse, csv, io, math, os, subprocess, sys, tempfile
import numpy as np

MU = 4.904e12
R_MOON = 1741.6e3
FT = 0.3048
OMEGA_MOON = 2 * math.pi / (27.321661 * 86400.0)  # rad/s, sidereal (sim/truth/moon.hpp)


def truth(log, channel):
    here = os.path.dirname(os.path.abspath(__file__))
    out = subprocess.run([os.path.join(here, "..", "lgc-log"), "csv", log, channel, "t_ns", "r_mci_m[0]", "r_mci_m[1]",
                          "r_mci_m[2]", "v_mci_mps[0]", "v_mci_mps[1]", "v_mci_mps[2]"],
                         check=True, capture_output=True, text=True).stdout
    rows = list(csv.reader(io.StringIO(out)))[1:]
    return {int(r[0]) // 1_000_000_000: np.array([float(x) for x in r[1:]]) for r in rows}


def kepler_time(r_p, e, nu):
    """Time from perilune to true anomaly nu (0..2pi) on an ellipse of perilune r_p, eccentricity e."""
    a = r_p / (1 - e)
    E = 2 * math.atan(math.sqrt((1 - e) / (1 + e)) * math.tan(nu / 2))
    if E < 0:
        E += 2 * math.pi
    return (E - e * math.sin(E)) * math.sqrt(a ** 3 / MU)


def aim(r_inj, lead0, r_csm):
    """Horizontal injection at r_inj with the CSM lead0 rad ahead (circular at r_csm): the time from
    injection to the rendezvous where the LEM crosses r_csm going down, and that crossing's angle."""
    n_c = math.sqrt(MU / r_csm ** 3)

    def mismatch(e):
        p = r_inj * (1 + e)
        nu = 2 * math.pi - math.acos((p / r_csm - 1) / e)  # the descending crossing
        t = kepler_time(r_inj, e, nu)
        return (lead0 + n_c * t) - nu, t, nu

    # e from just above the one that reaches r_csm (apolune = r_csm) upward.
    e_lo = (r_csm - r_inj) / (r_csm + r_inj) + 1e-7
    es = np.linspace(e_lo, 0.3, 4000)
    f = [mismatch(e)[0] for e in es]
    for i in range(len(es) - 1):
        if f[i] * f[i + 1] <= 0:
            lo, hi = es[i], es[i + 1]
            for _ in range(80):
                mid = 0.5 * (lo + hi)
                if mismatch(lo)[0] * mismatch(mid)[0] <= 0:
                    hi = mid
                else:
                    lo = mid
            _, t, nu = mismatch(0.5 * (lo + hi))
            v = math.sqrt(MU * (1 + 0.5 * (lo + hi)) / r_inj)
            return t, nu, v
    raise RuntimeError("no rendezvous on the descending crossing")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("landing", help="the reference landing scenario (flown by the bench's P63)")
    ap.add_argument("--burnout-ft", type=float, default=50000.0)
    ap.add_argument("--span-s", type=float, default=520.0, help="the last abort time tried (the polynomial ends earlier where no rendezvous exists)")
    ap.add_argument("--step-s", type=int, default=20)
    ap.add_argument("--bench", default="build/bin/lgc-bench")
    args = ap.parse_args()
    with tempfile.TemporaryDirectory() as d:
        subprocess.run([args.bench, "run", args.landing, "--out", d], check=True, capture_output=True)
        lem, csm = truth(os.path.join(d, "run.lcmlog"), "LEM_TRUTH"), truth(os.path.join(d, "run.lcmlog"), "CSM_TRUTH")
        import yaml  # the scenario's TIG
        tig = int(round(yaml.safe_load(open(os.path.join(d, "scenario.resolved.yaml")))["lem"]["lgc"]["landing"]["t_ignition_s"]))
    r0 = lem[tig][:3]
    rc0, vc0 = csm[tig][:3], csm[tig][3:]
    n = np.cross(rc0, vc0); n /= np.linalg.norm(n)
    r_csm = np.linalg.norm(rc0)
    n_c = math.sqrt(MU / r_csm ** 3)

    def ang(a, b):  # from a to b about n
        return math.atan2(np.dot(n, np.cross(a, b)), np.dot(a, b))

    r_inj = R_MOON + args.burnout_ft * FT
    # The polynomial covers the landing maneuver, to the hover: the first second at which the LEM
    # moves under 2 fps over the turning surface. From the hover an abort is a launch from the hover
    # point (R-446 8.1: aborts "after the lunar landing maneuver has been completed result in
    # guidance operation very similar to ... normal launches"), and the "same time" estimate below
    # would count the hover twice.
    spin = np.array([0.0, 0.0, OMEGA_MOON])
    t_hover = next((t for t in range(0, max(lem) - tig + 1)
                    if np.linalg.norm(lem[tig + t][3:] - np.cross(spin, lem[tig + t][:3])) < 2.0 * FT), None)
    last = args.span_s if t_hover is None else min(args.span_s, t_hover)
    print("# the hover from TIG + %s s; abort times to %d s" % (t_hover, last), file=sys.stderr)
    ts, tas = [], []
    print("# abort_t_s  injection_s  theta_inj_deg  csm_lead_deg  v1_fps  phi_ff_deg  free_fall_s  t_A_s", file=sys.stderr)
    for t in range(0, int(last) + 1, args.step_s):
        theta = ang(r0, lem[tig + t][:3])  # the landing's central angle to the abort point
        t_inj = 2 * t
        theta_inj = 2 * theta
        # The CSM's angle from the ignition point at the injection (circular, inertial).
        csm_theta = ang(r0, rc0) + n_c * t_inj
        lead = csm_theta - theta_inj
        try:
            ff, nu, v1 = aim(r_inj, lead, r_csm)
        except RuntimeError:
            # R-446 8.3.2: "the time of arrival polynomial can only be carried to a point in time
            # at which acceptable injection phasing angles ... exist": the span ends here.
            print("# no rendezvous from %d s on: the polynomial ends at %d s" % (t, ts[-1]), file=sys.stderr)
            break
        t_a = t_inj + ff
        ts.append(t)
        tas.append(t_a)
        print("%6d %8.1f %8.2f %8.2f %8.1f %7.1f %8.1f %8.1f" % (t, t_inj, math.degrees(theta_inj), math.degrees(lead),
                                                                v1 / FT, math.degrees(nu), ff, t_a), file=sys.stderr)
    span = float(ts[-1])
    x = np.array(ts) / span
    c = np.polynomial.polynomial.polyfit(x, np.array(tas), 3)
    fit = np.polynomial.polynomial.polyval(x, c)
    print("# cubic fit: worst residual %.1f s" % np.max(np.abs(fit - np.array(tas))), file=sys.stderr)
    print("toa_poly_s: [%s]" % ", ".join("%.3f" % v for v in c))
    print("toa_span_s: %.1f" % span)


if __name__ == "__main__":
    main()
