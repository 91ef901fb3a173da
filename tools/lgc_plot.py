"""lgc-plot: a bench run's standard plots, in R-446's own forms, as PNG files.

  lgc-plot RUN_DIR [--out DIR]

Reads RUN_DIR/summary.json and RUN_DIR/run.lcmlog (the truth channels, decoded with the generated
Python types through lgc_log.py) and writes into DIR (default RUN_DIR/plots):

  ascent.png       altitude and thrust angle against time during the powered ascent
                   (R-446 Figs. 6.9/6.11), when the run has a lem_ascent block
  terminal_rrdot.png  the terminal phase in the R-Rdot plane with the schedule's thrust points and
                   the thrust periods (R-446 Figs. 7.43-7.46), when lem_rendezvous.terminal started
  relative_motion.png the LEM's motion relative to the CSM in the CSM's local frame (R-446 Figs.
                   7.29/7.34), when the run has a lem_rendezvous block

Everything plotted is the truth simulation's (LEM_TRUTH, CSM_TRUTH), never the LGC's estimate;
the thrust periods and the schedule come from summary.json and scenario.resolved.yaml. Prints one
line per file written. Exit 2 with "RUN_DIR: reason" when the run directory cannot be read.
"""
import argparse
import json
import math
import os
import sys

import lcm
import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lgc_log  # noqa: E402

FT = 0.3048
NM = 1852.0


def read_truth(log_path, channels, step_s):
    """Each channel's truth states, one every step_s of sim time (the log holds one per frame)."""
    types = lgc_log.load_types()
    out = {ch: [] for ch in channels}
    last = {ch: -1e30 for ch in channels}
    for ev in lcm.EventLog(log_path, "r"):
        if ev.channel not in out:
            continue
        t = ev.timestamp / 1e6
        if t - last[ev.channel] < step_s:
            continue
        msg = lgc_log.decode(types, ev.data)
        if msg is None:
            continue
        last[ev.channel] = t
        out[ev.channel].append(msg)
    return out


def as_arrays(msgs):
    t = np.array([m.t_ns / 1e9 for m in msgs])
    r = np.array([m.r_mci_m for m in msgs])
    v = np.array([m.v_mci_mps for m in msgs])
    q = np.array([m.q_body_to_mci for m in msgs])
    thrust = np.array([m.thrust_n for m in msgs])
    return t, r, v, q, thrust


def body_x_in_mci(q):
    """The body +X axis (the ascent engine's thrust axis) in MCI from (w, x, y, z) quaternions."""
    w, x, y, z = q[:, 0], q[:, 1], q[:, 2], q[:, 3]
    return np.stack([1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y)], axis=1)


def reference_radius_m(summary):
    lem = summary["vehicles"]["lem"]["initial"]
    return (lem["radius_ft"] - lem["altitude_ft"]) * FT


def find_key(node, key):
    if isinstance(node, dict):
        if key in node:
            return node[key]
        for v in node.values():
            found = find_key(v, key)
            if found is not None:
                return found
    elif isinstance(node, list):
        for v in node:
            found = find_key(v, key)
            if found is not None:
                return found
    return None


def plot_ascent(summary, lem, out_dir):
    a = summary["lem_ascent"]
    t, r, v, q, thrust = as_arrays(lem)
    t0 = a.get("ignition_t_s", 0.0)
    t1 = a.get("cutoff_t_s", t[-1]) if a.get("cut_off") else t[-1]
    sel = (t >= t0 - 5) & (t <= t1 + 20)
    if sel.sum() < 3:
        return None
    t, r, q, thrust = t[sel], r[sel], q[sel], thrust[sel]
    rn = np.linalg.norm(r, axis=1)
    alt_ft = (rn - reference_radius_m(summary)) / FT
    # Thrust angle above the local horizontal: the thrust axis against the radial direction.
    bx = body_x_in_mci(q)
    up = r / rn[:, None]
    angle = np.degrees(np.arcsin(np.clip(np.sum(bx * up, axis=1), -1, 1)))
    burning = thrust > 0
    fig, (ax1, ax2) = plt.subplots(2, 1, sharex=True, figsize=(8, 7))
    ax1.plot(t - t0, alt_ft / 1000.0, color="k")
    ax1.set_ylabel("altitude [1000 ft]")
    ax1.set_title(f"{summary['scenario']}: powered ascent (R-446 Figs. 6.9/6.11 form; truth)")
    ax1.grid(True, alpha=0.3)
    ax2.plot(t[burning] - t0, angle[burning], color="tab:blue")
    ax2.axhline(0.0, color="gray", lw=0.8)
    ax2.set_ylabel("thrust angle above local horizontal [deg]")
    ax2.set_xlabel("time from ignition [s]")
    ax2.grid(True, alpha=0.3)
    ax1.text(0.02, 0.95, f"burn {a.get('burn_s', float('nan')):.1f} s, V1 {a.get('injection_velocity_fps', float('nan')):.1f} fps, "
             f"gamma {a.get('injection_flight_path_deg', float('nan')):+.2f} deg",
             transform=ax1.transAxes, va="top", fontsize=9)
    path = os.path.join(out_dir, "ascent.png")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"ascent: altitude {alt_ft.min():.0f} .. {alt_ft.max():.0f} ft, thrust angle {angle[burning].max():.1f} .. "
          f"{angle[burning].min():.1f} deg over {burning.sum()} samples")
    return path


def plot_landing(summary, resolved, lem, out_dir):
    """R-446 Figs. 8.4/8.12 form: altitude against the range from the ignition point, and the
    altitude, thrust and horizontal speed against time from TIG (truth; the LGC's phases marked)."""
    l = summary["lem_landing"]
    t, r, v, _, thrust = as_arrays(lem)
    tig = l["t_ignition_s"]
    sel = t >= tig - 1e-6
    if sel.sum() < 3:
        return None
    t, r, v, thrust = t[sel], r[sel], v[sel], thrust[sel]
    w = float(find_key(resolved, "rotation_rate_radps") or 2.6616995e-6)
    # Moon-fixed positions (the fixed frame equals MCI at t = 0), their arc from the first.
    a = -w * t
    fixed = np.stack([np.cos(a) * r[:, 0] - np.sin(a) * r[:, 1], np.sin(a) * r[:, 0] + np.cos(a) * r[:, 1], r[:, 2]], axis=1)
    u = fixed / np.linalg.norm(fixed, axis=1)[:, None]
    rng_nm = reference_radius_m(summary) * np.arccos(np.clip(u @ u[0], -1, 1)) / 1852.0
    alt_ft = (np.linalg.norm(r, axis=1) - reference_radius_m(summary)) / FT
    vrel = v - np.cross(np.array([0.0, 0.0, w]), r)
    up = r / np.linalg.norm(r, axis=1)[:, None]
    vh_fps = np.linalg.norm(vrel - np.sum(vrel * up, axis=1)[:, None] * up, axis=1) / FT
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(8, 8))
    ax1.plot(rng_nm, alt_ft / 1000.0, color="k")
    ax1.set_xlabel("range from the ignition point [nm]")
    ax1.set_ylabel("altitude [1000 ft]")
    ax1.set_title(f"{summary['scenario']}: powered landing (R-446 Figs. 8.4/8.12 form; truth)")
    ax1.grid(True, alpha=0.3)
    te = t - tig
    ax2.plot(te, alt_ft / 1000.0, color="k", label="altitude [1000 ft]")
    ax2.plot(te, thrust / 4448.2216 , color="tab:red", label="thrust [1000 lbf]")
    ax2.plot(te, vh_fps / 1000.0, color="tab:blue", label="horizontal speed [1000 fps]")
    for ph in l.get("lgc_phases", []):
        if ph["phase"] in ("braking", "approach", "vertical", "hover", "descent"):
            ax2.axvline(ph["t_from_ignition_s"], color="gray", lw=0.6, ls="--")
            ax2.text(ph["t_from_ignition_s"], 50.5, ph["phase"], rotation=90, fontsize=7,
                     va="top", color="gray")
    ax2.set_xlabel("time from ignition [s]")
    ax2.legend(fontsize=8, loc="center left")
    ax2.grid(True, alpha=0.3)
    hv = l.get("hover_reached")
    if hv:
        ax1.text(0.02, 0.05, f"hover at {hv['t_from_ignition_s']:.1f} s, {hv['altitude_ft']:.0f} ft, {hv['range_nm']:.2f} nm",
                 transform=ax1.transAxes, fontsize=9)
    path = os.path.join(out_dir, "landing.png")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"landing: {len(t)} samples, range {rng_nm[-1]:.2f} nm, altitude {alt_ft[-1]:.0f} ft at the end")
    return path


def range_and_rate(lem, csm):
    tl, rl, vl, _, _ = as_arrays(lem)
    tc, rc, vc, _, _ = as_arrays(csm)
    n = min(len(tl), len(tc))
    tl, rl, vl, rc, vc = tl[:n], rl[:n], vl[:n], rc[:n], vc[:n]
    d = rc - rl
    rng = np.linalg.norm(d, axis=1)
    rdot = np.sum(d * (vc - vl), axis=1) / rng
    return tl, rng, rdot, rl, vl, rc, vc


def plot_terminal(summary, resolved, lem, csm, out_dir):
    term = summary["lem_rendezvous"]["terminal"]
    t, rng, rdot, *_ = range_and_rate(lem, csm)
    t0, t1 = term.get("t_start_s", t[0]), term.get("t_end_s", t[-1])
    sel = (t >= t0) & (t <= t1)
    if sel.sum() < 3:
        return None
    fig, ax = plt.subplots(figsize=(8, 6))
    ax.plot(rng[sel] / NM, rdot[sel] / FT, color="k", label="truth")
    sr, sd = find_key(resolved, "schedule_range_nm"), find_key(resolved, "schedule_rdot_fps")
    if sr and sd:
        ax.plot(sr, sd, "s", color="tab:red", label="schedule: thrust points and desired Rdot")
    cols = term.get("thrust_periods_columns", [])
    for row in term.get("thrust_periods", []):
        p = dict(zip(cols, row))
        ax.plot([p["truth_range_at_ignition_ft"] * FT / NM, p["truth_range_at_cutoff_ft"] * FT / NM],
                [p["truth_range_rate_at_ignition_fps"], p["truth_range_rate_at_cutoff_fps"]],
                "o-", color="tab:blue", lw=2.5, alpha=0.7)
    ax.plot([], [], "o-", color="tab:blue", lw=2.5, alpha=0.7, label="thrust periods (ignition - cutoff)")
    ax.set_xlabel("range [nm]")
    ax.set_ylabel("range rate [fps]")
    ax.invert_xaxis()
    ax.grid(True, alpha=0.3)
    ax.legend(loc="lower left", fontsize=9)
    ax.set_title(f"{summary['scenario']}: terminal phase, R-Rdot plane (R-446 Figs. 7.43-7.46 form)")
    path = os.path.join(out_dir, "terminal_rrdot.png")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    print(f"terminal: range {rng[sel].max() / NM:.2f} .. {rng[sel].min() / NM:.3f} nm, range rate at the end "
          f"{rdot[sel][-1] / FT:.1f} fps")
    return path


def plot_relative(summary, lem, csm, out_dir):
    t, rng, rdot, rl, vl, rc, vc = range_and_rate(lem, csm)
    # The CSM's local frame: up (radial) and x along track, x = h_hat x up (the CSM's direction of
    # motion for a circular orbit).
    up = rc / np.linalg.norm(rc, axis=1)[:, None]
    h = np.cross(rc, vc)
    x = np.cross(h / np.linalg.norm(h, axis=1)[:, None], up)
    d = rl - rc
    flying = np.array([m.phase == 1 for m in lem[: len(t)]])
    if flying.sum() < 3:
        return None
    # Along-track as the arc at the CSM's radius, the height as the radius difference (curvilinear).
    rcn = np.linalg.norm(rc, axis=1)
    along = rcn * np.arctan2(np.sum(d * x, axis=1), rcn + np.sum(d * up, axis=1))
    height = np.linalg.norm(rl, axis=1) - rcn
    fig, ax = plt.subplots(figsize=(9, 5))
    ax.plot(along[flying] / NM, height[flying] / NM, color="k")
    ax.plot([0], [0], "*", color="tab:red", ms=12, label="CSM")
    ax.set_xlabel("LEM along track of the CSM [nm] (+ ahead)")
    ax.set_ylabel("LEM height above the CSM [nm]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper left")
    ax.set_title(f"{summary['scenario']}: relative motion in the CSM's local frame (R-446 Figs. 7.29/7.34 form)")
    path = os.path.join(out_dir, "relative_motion.png")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def main(argv=None):
    ap = argparse.ArgumentParser(prog="lgc-plot", description="a bench run's standard plots")
    ap.add_argument("run_dir")
    ap.add_argument("--out", help="output directory (default RUN_DIR/plots)")
    ap.add_argument("--step", type=float, default=1.0, help="sim seconds between plotted samples (default 1)")
    args = ap.parse_args(argv)
    summary_path = os.path.join(args.run_dir, "summary.json")
    log_path = os.path.join(args.run_dir, "run.lcmlog")
    for p in (summary_path, log_path):
        if not os.path.isfile(p):
            print(f"{args.run_dir}: no {os.path.basename(p)} (a run directory of lgc-bench run, with the log on)", file=sys.stderr)
            return 2
    try:
        with open(summary_path) as f:
            summary = json.load(f)
    except ValueError as e:
        print(f"{summary_path}: not JSON: {e}", file=sys.stderr)
        return 2
    resolved = {}
    resolved_path = os.path.join(args.run_dir, "scenario.resolved.yaml")
    if os.path.isfile(resolved_path):
        import yaml

        with open(resolved_path) as f:
            resolved = yaml.safe_load(f) or {}
    out_dir = args.out or os.path.join(args.run_dir, "plots")
    os.makedirs(out_dir, exist_ok=True)
    truth = read_truth(log_path, ("LEM_TRUTH", "CSM_TRUTH"), args.step)
    lem, csm = truth["LEM_TRUTH"], truth["CSM_TRUTH"]
    written = []
    if "lem_ascent" in summary and lem:
        written.append(plot_ascent(summary, lem, out_dir))
    if "lem_landing" in summary and lem:
        written.append(plot_landing(summary, resolved, lem, out_dir))
    rv = summary.get("lem_rendezvous", {})
    if rv and lem and csm:
        written.append(plot_relative(summary, lem, csm, out_dir))
        if rv.get("terminal", {}).get("started"):
            written.append(plot_terminal(summary, resolved, lem, csm, out_dir))
    written = [w for w in written if w]
    for w in written:
        print(w)
    if not written:
        print(f"{args.run_dir}: nothing to plot (no powered ascent, landing or rendezvous in this run)", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
