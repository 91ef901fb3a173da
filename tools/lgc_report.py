"""lgc-report: the R-446 reproduction report, one Markdown page per R-446 chapter with its plots.

  lgc-report r446 [--out DIR] [--build DIR] [--jobs N] [--tests REGEX] [--no-runs]

What it does, in order (a progress bar on a terminal, plain lines otherwise):

 1. runs the acceptance test binaries (BUILD/tests/acceptance/test_*, or those whose name matches
    --tests) with LGCB_R446_RESULTS set, so that every r446::check / check_inside appends one JSON
    line (tests/acceptance/r446_registry.cpp): ours, R-446's value, the bound, the registry's status
    and whether the registry's expectation held. Each binary also writes its gtest JSON, which gives
    every test's pass/fail;
 2. runs the bench on the R-446 scenarios it plots (BUILD/bin/lgc-bench run, lgc-calc aimpoint for
    the launch-window maps) and draws their plots (tools/lgc_plot.py's, and the launch-window plane
    here); --no-runs leaves this out;
 3. writes DIR/index.md, DIR/ch5.md, DIR/ch6.md, DIR/ch7.md (one table per R-446 figure or table:
    R-446's value, ours, the difference, the bound, the status and the arithmetic; the cause and
    the evidence of each disagreement from tests/acceptance/disagreements.yaml), DIR/plots/*.png,
    and DIR/report.json (the counts and every check, for machines).

Every number in the pages comes from this run's results file or the registry; a registry id with
no result in this run is listed as "not yet run". Exit 0 when every check held as the registry
says, 1 when one did not (a reproduced check that no longer agrees, a guard that moved, an id the
registry lacks) or a test failed; the pages are written either way. Exit 2 on bad usage.
"""
import argparse
import concurrent.futures
import datetime
import json
import os
import re
import shutil
import subprocess
import sys
import threading
import time

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)

CHAPTERS = {
    5: "Surface and prelaunch operations",
    6: "Launch and powered ascent phase",
    7: "Rendezvous phase",
    8: "Primary G&N controlled abort maneuvers (the descent they start from)",
    9: "Back-up guidance (the emergency launch with the CSM not visible, 9.2.2) and the CSM's retrievals (9.3)",
}

# The bench runs the report plots, and the R-446 figures each serves.
RUNS = [
    # (name, scenario, the R-446 figure whose section shows the plots, what they show)
    ("fig6_8", "scenarios/r446/fig6_8.yaml", "Fig. 6.8",
     "Figs. 6.8/6.9 form, the LGC flying P12"),
    ("fig6_10", "scenarios/r446/fig6_10.yaml", "Fig. 6.10",
     "Figs. 6.10/6.11 form, the LGC flying P12"),
    ("chain_fig7_34", "scenarios/r446/chain_fig7_34.yaml", "Fig. 7.34",
     "Fig. 7.34 form, the whole rendezvous flown by the LGC (P12, then P20)"),
    ("terminal_fig7_45", "scenarios/r446/terminal_fig7_45.yaml", "Fig. 7.45",
     "Fig. 7.45 case 1 form, P20's terminal phase flown by the LGC"),
    ("landing_hohmann", "scenarios/r446/landing_hohmann.yaml", "Fig. 8.4",
     "Figs. 8.4 form, the LGC flying P63-P66 from perilune"),
    ("landing_equal_period", "scenarios/r446/landing_equal_period.yaml", "Fig. 8.12",
     "Fig. 8.12 form, the LGC flying P63-P66 from perilune"),
]
# Monte Carlo campaigns drawn as histograms and error ellipses (lgc-bench montecarlo, one core).
MONTECARLO = [
    # (name, scenario, runs, the R-446 figure, what they show)
    ("fig6_18_mc", "scenarios/r446/fig6_18.yaml", 100, "Fig. 6.18",
     "Figs. 6.16/6.18/6.19 form: the LGC's injection errors (navigated minus truth) from the IMU errors of Fig. 6.17"),
]
AIMPOINT_MAPS = [
    # (name, scenario, R-446 figure)
    ("fig5_7", "scenarios/r446/fig5_7.yaml", "Fig. 5.7"),
    ("fig5_8", "scenarios/r446/fig5_8.yaml", "Fig. 5.8"),
]

# matplotlib is not thread-safe: the plots of the bench runs (in worker threads) take turns.
PLOT_LOCK = threading.Lock()

ARITH_LGC = "LGC on the bench (fixed point)"
ARITH_FLIGHT = "fixed-point harness (flight arithmetic, outside the LGC)"
ARITH_DOUBLE = "double harness"


# ---------------------------------------------------------------------------------------------
# Progress: a bar on a terminal, plain lines otherwise.


class Progress:
    def __init__(self, total, stream=sys.stderr, quiet=False):
        self.total = max(total, 1)
        self.done = 0
        self.stream = stream
        self.tty = stream.isatty()
        self.quiet = quiet
        self.t0 = time.monotonic()
        self.lock = threading.Lock()
        self.current = {}
        # A tick keeps the clock moving through long tests: the bar every second on a terminal, a
        # "running" line every minute otherwise.
        self.stop = threading.Event()
        if not quiet:
            threading.Thread(target=self._tick, daemon=True).start()

    def _tick(self):
        period = 1.0 if self.tty else 60.0
        while not self.stop.wait(period):
            with self.lock:
                if self.tty:
                    self.stream.write(self._bar())
                elif self.current:
                    self.stream.write(f"[{self.done}/{self.total} {self._elapsed()}] running: "
                                      f"{', '.join(sorted(self.current.values()))}\n")
                self.stream.flush()

    def _elapsed(self):
        s = int(time.monotonic() - self.t0)
        return f"{s // 60}:{s % 60:02d}"

    def _bar(self):
        width = 30
        filled = int(width * self.done / self.total)
        now = ", ".join(sorted(self.current.values()))[:60]
        return f"\r[{'#' * filled}{'-' * (width - filled)}] {self.done}/{self.total} {self._elapsed()} {now}\x1b[K"

    def set_total(self, total):
        with self.lock:
            self.total = max(total, 1)

    def start(self, key, label):
        with self.lock:
            self.current[key] = label
            if self.tty and not self.quiet:
                self.stream.write(self._bar())
                self.stream.flush()

    def step(self, n=1, key=None, label=None):
        with self.lock:
            self.done += n
            if key is not None and label is not None:
                self.current[key] = label
            if self.tty and not self.quiet:
                self.stream.write(self._bar())
                self.stream.flush()

    def finish(self, key, line):
        """One unit of work ended: on a terminal the bar moves on; otherwise a plain line."""
        with self.lock:
            self.current.pop(key, None)
            if self.quiet:
                return
            if self.tty:
                self.stream.write("\r\x1b[K" + line + "\n" + self._bar())
            else:
                self.stream.write(f"[{self.done}/{self.total} {self._elapsed()}] {line}\n")
            self.stream.flush()

    def message(self, line):
        with self.lock:
            if self.quiet:
                return
            if self.tty:
                self.stream.write("\r\x1b[K" + line + "\n" + self._bar())
            else:
                self.stream.write(line + "\n")
            self.stream.flush()

    def close(self):
        self.stop.set()
        with self.lock:
            if self.tty and not self.quiet:
                self.stream.write("\r\x1b[K")
                self.stream.flush()


# ---------------------------------------------------------------------------------------------
# Phase 1: the acceptance tests.


def discover_tests(build, pattern):
    d = os.path.join(build, "tests", "acceptance")
    if not os.path.isdir(d):
        raise SystemExit(f"lgc-report: {d}: no acceptance tests (build first: tools/build.sh)")
    out = []
    rx = re.compile(pattern) if pattern else None
    for name in sorted(os.listdir(d)):
        p = os.path.join(d, name)
        if not name.startswith("test_") or not os.path.isfile(p) or not os.access(p, os.X_OK):
            continue
        if rx and not rx.search(name):
            continue
        out.append(p)
    return out


def count_tests(binary):
    r = subprocess.run([binary, "--gtest_list_tests"], capture_output=True, text=True, timeout=120)
    if r.returncode != 0:
        raise RuntimeError(f"{binary} --gtest_list_tests: exit {r.returncode}: {r.stderr.strip()[:300]}")
    return sum(1 for line in r.stdout.splitlines() if line.startswith("  ") and not line.strip().startswith("#"))


RUN_LINE = re.compile(r"^\[ RUN      \] (\S+)")
END_LINE = re.compile(r"^\[ +(OK|FAILED|SKIPPED) +\] (\S+)")


def run_test_binary(binary, raw_dir, results_path, progress):
    name = os.path.basename(binary)
    log_path = os.path.join(raw_dir, "logs", name + ".log")
    json_path = os.path.join(raw_dir, "gtest", name + ".json")
    env = dict(os.environ, LGCB_R446_RESULTS=results_path)
    t0 = time.monotonic()
    counts = {"OK": 0, "FAILED": 0, "SKIPPED": 0}
    scratch = os.path.join(raw_dir, "cwd", name)
    os.makedirs(scratch, exist_ok=True)
    with open(log_path, "w") as log:
        p = subprocess.Popen([binary, f"--gtest_output=json:{json_path}", "--gtest_color=no"], stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, env=env, cwd=scratch, bufsize=1)
        for line in p.stdout:
            log.write(line)
            m = RUN_LINE.match(line)
            if m:
                progress.start(name, f"{name} {m.group(1)}")
                continue
            m = END_LINE.match(line)
            if m and "(" in line:  # the per-test line ("... (123 ms)"), not the summary list
                counts[m.group(1)] += 1
                progress.step(1)
        rc = p.wait()
    shutil.rmtree(scratch, ignore_errors=True)
    dt = time.monotonic() - t0
    tests = read_gtest_json(json_path, name)
    if not tests and rc != 0:
        tests = [{"binary": name, "test": "(binary)", "status": "FAILED", "time_s": dt,
                  "failure": f"exit {rc} before any test result; see raw/logs/{name}.log"}]
    return {"binary": name, "rc": rc, "time_s": dt, "tests": tests,
            "summary": f"{name}: {counts['OK']} passed, {counts['FAILED']} failed, {counts['SKIPPED']} skipped, "
                       f"{dt:.0f} s" + ("" if rc == 0 else f" (exit {rc})")}


def read_gtest_json(path, binary):
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError):
        return []
    out = []
    for suite in j.get("testsuites", []):
        for t in suite.get("testsuite", []):
            status = "OK"
            if t.get("result") == "SKIPPED" or t.get("status") == "NOTRUN":
                status = "SKIPPED"
            if t.get("failures"):
                status = "FAILED"
            fail = "; ".join(f.get("failure", "").splitlines()[0] for f in t.get("failures", []) if f.get("failure"))
            tm = t.get("time", "0s")
            out.append({"binary": binary, "test": f"{suite.get('name')}.{t.get('name')}", "status": status,
                        "time_s": float(str(tm).rstrip("s") or 0), "failure": fail})
    return out


# ---------------------------------------------------------------------------------------------
# Phase 2: bench runs and plots.


def run_bench(build, name, scenario, runs_dir, plots_dir):
    """lgc-bench run, then lgc_plot's standard plots; the log is deleted after plotting."""
    out = os.path.join(runs_dir, name)
    shutil.rmtree(out, ignore_errors=True)
    bench = os.path.join(build, "bin", "lgc-bench")
    r = subprocess.run([bench, "run", os.path.join(ROOT, scenario), "--out", out, "--quiet"], capture_output=True,
                       text=True, cwd=ROOT)
    if r.returncode != 0 or not os.path.isfile(os.path.join(out, "summary.json")):
        return {"name": name, "ok": False, "error": f"lgc-bench run {scenario}: exit {r.returncode}: "
                                                   f"{(r.stderr or r.stdout).strip()[-300:]}", "plots": []}
    import lgc_plot

    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    resolved = {}
    rp = os.path.join(out, "scenario.resolved.yaml")
    if os.path.isfile(rp):
        with open(rp) as f:
            resolved = yaml.safe_load(f) or {}
    log_path = os.path.join(out, "run.lcmlog")
    plots = []
    if os.path.isfile(log_path):
        truth = lgc_plot.read_truth(log_path, ("LEM_TRUTH", "CSM_TRUTH"), 1.0)
        lem, csm = truth["LEM_TRUTH"], truth["CSM_TRUTH"]
        tmp = os.path.join(out, "plots")
        os.makedirs(tmp, exist_ok=True)
        import contextlib
        import io

        with PLOT_LOCK, contextlib.redirect_stdout(io.StringIO()):
            if "lem_ascent" in summary and lem:
                plots.append(lgc_plot.plot_ascent(summary, lem, tmp))
            rv = summary.get("lem_rendezvous", {})
            if rv and lem and csm:
                plots.append(lgc_plot.plot_relative(summary, lem, csm, tmp))
                if rv.get("terminal", {}).get("started"):
                    plots.append(lgc_plot.plot_terminal(summary, resolved, lem, csm, tmp))
        moved = []
        for p in plots:
            if not p:
                continue
            dst = os.path.join(plots_dir, f"{name}_{os.path.basename(p)}")
            shutil.move(p, dst)
            moved.append(os.path.basename(dst))
        plots = moved
        shutil.rmtree(tmp, ignore_errors=True)
        os.remove(log_path)  # tens of MB; rerun the scenario to get it back
    return {"name": name, "ok": True, "plots": plots, "summary": summary}


def run_montecarlo(build, name, scenario, runs, figure, runs_dir, plots_dir):
    """lgc-bench montecarlo on one core without logs; the injection errors' histograms and ellipses."""
    out = os.path.join(runs_dir, name)
    shutil.rmtree(out, ignore_errors=True)
    bench = os.path.join(build, "bin", "lgc-bench")
    r = subprocess.run([bench, "montecarlo", os.path.join(ROOT, scenario), "--runs", str(runs), "--jobs", "1",
                        "--out", out, "--set", "log.enabled=false"], capture_output=True, text=True, cwd=ROOT)
    if r.returncode != 0:
        return {"name": name, "ok": False, "plots": [],
                "error": f"lgc-bench montecarlo {scenario}: exit {r.returncode}: {(r.stderr or r.stdout).strip()[-300:]}"}
    keys = ["range_ft", "altitude_ft", "track_ft", "range_rate_fps", "altitude_rate_fps", "track_rate_fps"]
    rows = []
    for d in sorted(os.listdir(out)):
        sp = os.path.join(out, d, "summary.json")
        if not d.startswith("run_") or not os.path.isfile(sp):
            continue
        with open(sp) as f:
            e = json.load(f).get("lem_ascent", {}).get("nav_error_at_injection")
        if e and all(k in e for k in keys):
            rows.append([e[k] for k in keys])
        shutil.rmtree(os.path.join(out, d), ignore_errors=True)  # montecarlo.json keeps the statistics
    if len(rows) < 10:
        return {"name": name, "ok": False, "plots": [], "error": f"{len(rows)} runs with injection errors"}
    with PLOT_LOCK:
        files = plot_injection_errors(rows, keys, figure, scenario, plots_dir, name)
    return {"name": name, "ok": True, "plots": files, "n": len(rows)}


def chi2_quantile(p, n):
    """K with P(chi-square of n degrees of freedom <= K) = p (App. A's K), by bisection on the series
    of the regularized lower incomplete gamma function."""
    import math

    def cdf(x):
        a, t = n / 2.0, x / 2.0
        if t <= 0:
            return 0.0
        term = 1.0 / a
        total = term
        for k in range(1, 500):
            term *= t / (a + k)
            total += term
            if term < 1e-16 * total:
                break
        return total * math.exp(-t + a * math.log(t) - math.lgamma(a))

    lo, hi = 0.0, 200.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if cdf(mid) < p:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def plot_injection_errors(rows, keys, figure, scenario, plots_dir, name):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    x = np.array(rows)
    n = len(x)
    files = []
    # Figs. 6.16/6.18 form: the distribution of each component, with our 1-sigma.
    fig, axes = plt.subplots(2, 3, figsize=(11, 6))
    for ax, k, col in zip(axes.flat, keys, x.T):
        sd = col.std(ddof=1)
        ax.hist(col, bins=20, color="tab:blue", alpha=0.7)
        for s_ in (-sd, sd):
            ax.axvline(col.mean() + s_, color="k", lw=0.8, ls="--")
        ax.set_title(f"{k}: 1-sigma {sd:.4g}, mean {col.mean():+.3g}", fontsize=8)
        ax.tick_params(labelsize=7)
    fig.suptitle(f"{figure} form: injection errors, LGC navigated minus truth, {n} seeded runs "
                 f"({os.path.basename(scenario)}; dashed: mean +/- 1 sigma)", fontsize=9)
    fig.tight_layout()
    path = os.path.join(plots_dir, f"{name}_histograms.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    files.append(os.path.basename(path))
    # Fig. 6.19 form: error ellipses of position and velocity, projected on the plane pairs, with
    # App. A's K for n = 2 at p = 0.6826 (1 sigma) and 0.9974 (3 sigma).
    k1, k3 = chi2_quantile(0.6826, 2), chi2_quantile(0.9974, 2)
    fig, axes = plt.subplots(2, 3, figsize=(11, 7))
    pairs = [(0, 1), (0, 2), (1, 2), (3, 4), (3, 5), (4, 5)]
    t = np.linspace(0, 2 * np.pi, 200)
    for ax, (i, j) in zip(axes.flat, pairs):
        xy = x[:, [i, j]]
        c = np.cov(xy.T)
        w, v = np.linalg.eigh(c)
        m = xy.mean(axis=0)
        ax.plot(xy[:, 0], xy[:, 1], ".", ms=3, color="tab:blue", alpha=0.6)
        for kk, ls, lab in ((k1, "-", "K = %.4f (p 0.6826)" % k1), (k3, "--", "K = %.4f (p 0.9974)" % k3)):
            e = v @ np.vstack([np.sqrt(kk * w[0]) * np.cos(t), np.sqrt(kk * w[1]) * np.sin(t)])
            ax.plot(m[0] + e[0], m[1] + e[1], ls, color="k", lw=1, label=lab)
        d = xy - m
        inside = np.einsum("ni,ij,nj->n", d, np.linalg.inv(c), d) <= k1
        ax.set_xlabel(keys[i], fontsize=8)
        ax.set_ylabel(keys[j], fontsize=8)
        ax.set_title(f"{100 * inside.mean():.0f} % of runs inside the 1-sigma ellipse", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, alpha=0.3)
    axes[0, 0].legend(fontsize=7)
    fig.suptitle(f"Fig. 6.19 form: error ellipses at injection (App. A: x^T C^-1 x = K, K for n = 2 computed as "
                 f"the chi-square quantile; {n} runs)", fontsize=9)
    fig.tight_layout()
    path = os.path.join(plots_dir, f"{name}_ellipses.png")
    fig.savefig(path, dpi=100)
    plt.close(fig)
    files.append(os.path.basename(path))
    return files


def run_aimpoint_map(build, name, scenario, figure, plots_dir):
    """lgc-calc aimpoint over the (phi, theta_0) plane of both families; the launch-window plane."""
    calc = os.path.join(build, "bin", "lgc-calc")
    fams = {}
    for fam in ("above", "below"):
        inp = json.dumps({"scenario": scenario, "map": {"family": fam}})
        r = subprocess.run([calc, "aimpoint", "--arith", "reference"], input=inp, capture_output=True, text=True,
                           cwd=ROOT)
        try:
            fams[fam] = json.loads(r.stdout)["map"]
        except (ValueError, KeyError):
            return {"name": name, "ok": False, "plots": [],
                    "error": f"lgc-calc aimpoint {scenario} ({fam}): exit {r.returncode}: {r.stderr.strip()[-300:]}"}
    with PLOT_LOCK:
        path = plot_launch_window(fams, figure, scenario, os.path.join(plots_dir, f"{name}_launch_window.png"))
    windows = {fam: {k: m[k] for k in ("optimum_dv_window", "maximum_window")} for fam, m in fams.items()}
    return {"name": name, "ok": True, "plots": [os.path.basename(path)], "windows": windows}


def plot_launch_window(fams, figure, scenario, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 6))
    colors = {"above": "tab:blue", "below": "tab:green"}
    for fam, m in fams.items():
        rows = m.get("rows", [])
        ok = [r for r in rows if r.get("any_ok")]
        for i, r in enumerate(ok):
            ax.plot([r["phi_ok_min_deg"], r["phi_ok_max_deg"]], [r["theta0_deg"]] * 2, color=colors[fam], lw=3,
                    alpha=0.35, solid_capstyle="butt", label=f"acceptable aim points ({fam} 180 deg)" if i == 0 else None)
        sol = [r for r in rows if r["optimum"].get("solved")]
        ax.plot([r["optimum"]["phi_deg"] for r in sol], [r["theta0_deg"] for r in sol], "-", color=colors[fam], lw=1,
                label=f"minimum Delta V_T phi for each theta_0 ({fam})")
        w = m.get("optimum_dv_window", {})
        if w.get("exists") and ok:
            x0 = min(r["phi_ok_min_deg"] for r in ok) - 3
            x1 = max(r["phi_ok_max_deg"] for r in ok) + 3
            ax.fill_between([x0, x1], w["theta0_min_deg"], w["theta0_max_deg"], color=colors[fam], alpha=0.1, lw=0)
            ax.text(x0, w["theta0_max_deg"], f"optimum-Delta V window {w['window_s']:.1f} s", color=colors[fam],
                    fontsize=8, ha="left", va="bottom")
    ax.set_xlabel("central angle phi, injection to aim point [deg]")
    ax.set_ylabel("initial separation angle theta_0 [deg]")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="upper center", fontsize=8)
    ax.set_title(f"{figure} form: the launch-window plane (lgc-calc aimpoint, double arithmetic)\n"
                 f"{os.path.basename(scenario)}", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


# ---------------------------------------------------------------------------------------------
# The registry and the results.


def load_registry(path):
    with open(path) as f:
        reg = yaml.safe_load(f)
    dis = {d["id"]: d for d in reg.get("disagreements", [])}
    rep = {r["id"]: r for r in reg.get("reproduced", [])}
    # YAML 1.1 (PyYAML) reads "1e-06" as a string where yaml-cpp reads a number: take the numbers
    # as the C++ registry does, and name the entry whose field is not one.
    for d in dis.values():
        for key in ("r446_value", "measured", "band"):
            try:
                d[key] = float(d[key])
            except (KeyError, TypeError, ValueError):
                raise SystemExit(f"lgc-report: {path}: disagreement {d['id']}: {key} is not a number: {d.get(key)!r}")
    return dis, rep


def load_results(path):
    out = []
    if not os.path.isfile(path):
        return out
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.strip()
            if not line:
                continue
            try:
                out.append(json.loads(line))
            except ValueError as e:
                raise SystemExit(f"lgc-report: {path}:{n}: not JSON: {e}")
    return out


FIG_ID = re.compile(r"^(fig|table)(\d+)_(\d+)(?:_(\d+)_(\d+)(?![0-9a-z]))?")
# A section's id ("sec9_3_3_1_fig9_11.dv1_fps", "sec9_3_2.total_dv_fps"): its figure when it names
# one, else the section (Chapter 9's retrievals: docs/csm-computer.md).
SEC_FIG_ID = re.compile(r"^sec\d+(?:_\d+)*_(fig|table)(\d+)_(\d+)(?![0-9])")
SEC_ID = re.compile(r"^sec(\d+)((?:_\d+)*)(?![0-9a-z])")


def figure_of(check_id):
    """(chapter, sort key, title) of the R-446 figure or table an id names."""
    m = FIG_ID.match(check_id)
    if not m:
        sf = SEC_FIG_ID.match(check_id)
        if sf:
            kind, a, b = sf.group(1), int(sf.group(2)), int(sf.group(3))
            return (a, (a, b, 0), f"{'Table' if kind == 'table' else 'Fig.'} {a}.{b}")
        sm = SEC_ID.match(check_id)
        if sm:
            a = int(sm.group(1))
            return (a, (a, 0, 0), "Sec. " + ".".join([sm.group(1)] + [x for x in sm.group(2).split("_") if x]))
        return (0, (0, 0), "other")
    kind, a, b, c, d = m.groups()
    a, b = int(a), int(b)
    if kind == "table":
        return (a, (a, b, 0), f"Table {a}.{b}")
    if c is not None:
        return (a, (a, b, 1), f"Figs. {a}.{b}/{int(c)}.{int(d)}")
    return (a, (a, b, 0), f"Fig. {a}.{b}")


def figure_from_title(title):
    """(chapter, sort key) of a title such as "Fig. 7.34"."""
    m = re.match(r"Figs?\. (\d+)\.(\d+)", title) or re.match(r"Table (\d+)\.(\d+)", title)
    a, b = int(m.group(1)), int(m.group(2))
    return a, (a, b, 0)


# A test binary with no registry check belongs to the chapter its name says.
BINARY_CHAPTERS = [(r"(fig|table)(\d+)_\d+", None), (r"^test_(aimpoint|lgc_aimpoint|surface)", 5),
                   (r"^test_(ascent|lgc_ascent)", 6), (r"^test_(rndz|lgc_rendezvous|lgc_chain|lgc_rr|lgc_terminal)", 7),
                   (r"^test_lgc_landing", 8), (r"^test_emergency", 9)]


def chapter_of_binary(binary):
    for rx, ch in BINARY_CHAPTERS:
        m = re.search(rx, binary)
        if m:
            return int(m.group(2)) if ch is None else ch
    return None


def family_key(check_id):
    k = re.sub(r"\.(lgc|ref|flight)$", "", check_id)
    return re.sub(r"\d+", "#", k)


def arith_class(text):
    t = (text or "").lower()
    if t.startswith("the lgc on the bench"):
        return ARITH_LGC
    if t.startswith("flight-arithmetic") or "fixed-point harness" in t:
        return ARITH_FLIGHT
    if t.startswith("double harness"):
        return ARITH_DOUBLE
    return text or "?"


def arithmetic_of(check_id, binary, dis, dis_by_binary):
    """Which arithmetic produced the number: the registry's own words for a disagreement; for a
    reproduced check, its id's arithmetic suffix, else the registry's words for a disagreement of
    the same test binary and quantity, else of the same binary."""
    if check_id in dis:
        return arith_class(dis[check_id]["arithmetic"]), dis[check_id]["arithmetic"], "registry"
    if check_id.endswith(".lgc"):
        return ARITH_LGC, "", "id suffix .lgc"
    if check_id.endswith(".flight"):
        return ARITH_FLIGHT, "", "id suffix .flight"
    if check_id.endswith(".ref"):
        return ARITH_DOUBLE, "", "id suffix .ref"
    same = dis_by_binary.get(binary, [])
    fk = family_key(check_id)
    for d in same:
        if family_key(d["id"]) == fk:
            return arith_class(d["arithmetic"]), d["arithmetic"], f"as {d['id']}"
    if same:
        return arith_class(same[0]["arithmetic"]), same[0]["arithmetic"], f"as {same[0]['id']} ({binary})"
    if binary in BINARY_ARITH:
        return BINARY_ARITH[binary], "", f"the binary ({binary})"
    return "?", "", "unknown"


# A binary whose checks are all reproduced has no registry words for its arithmetic: its own here.
BINARY_ARITH = {
    # R-446 9.2.2: no LGC (the primary G&N has failed); the back-up G&N's burn on the truth.
    "test_emergency_launch_table9_1": "truth simulation (double): the back-up G&N's burn, no LGC",
    # R-446 9.3.3.1 Fig. 9.6 case 1a: the CMC's cmc_monitor and cmc_retrieval on its words.
    "test_csm_retrieval_equal_period": "flight (the CMC's cmc_monitor and cmc_retrieval on its words; the truth in "
                                       "double; the test's own two-body RK4)",
}


def units_of(check_id, dis):
    if check_id in dis:
        return dis[check_id].get("units", "")
    fk = family_key(check_id)
    for d in dis.values():
        if family_key(d["id"]) == fk:
            return d.get("units", "")
    # An id ending in its unit (DESIGN.md's summary suffixes): table9_1.aco4.h_p1_nm.
    m = re.search(r"_(nm|deg|s|ft|fps|lb)$", check_id)
    return m.group(1) if m else ""


def status_of(res, listed):
    """reproduced | disagrees | FAILS (the registry's expectation did not hold) | unlisted | not yet run."""
    if res is None:
        return "not yet run"
    if res["status"] == "unlisted":
        return "unlisted"
    if not res["holds"]:
        return "FAILS"
    return "reproduced" if listed == "reproduced" else "disagrees"


def build_checks(dis, rep, results, tests_by_name):
    # The last result for each id (a check runs once per test; a repeated id keeps every result
    # for the record but the table shows the last).
    by_id = {}
    for r in results:
        by_id.setdefault(r["id"], []).append(r)
    dis_by_binary = {}
    for r in results:
        if r["id"] in dis:
            lst = dis_by_binary.setdefault(r.get("binary", ""), [])
            if dis[r["id"]] not in lst:
                lst.append(dis[r["id"]])
    ids = list(dis) + list(rep) + [i for i in by_id if i not in dis and i not in rep]
    checks = []
    for cid in ids:
        listed = "disagreement" if cid in dis else "reproduced" if cid in rep else "unlisted"
        rs = by_id.get(cid, [])
        res = rs[-1] if rs else None
        entry = dis.get(cid) or rep.get(cid) or {}
        chapter, sort_key, title = figure_of(cid)
        binary = res.get("binary", "") if res else ""
        arith, arith_text, arith_how = arithmetic_of(cid, binary, dis, dis_by_binary)
        if arith == "?" and res is None:
            arith, arith_how = "(not run)", "not run"
        st = status_of(res, listed)
        if res is not None and res["status"] == "unlisted":
            st = "unlisted"
        test = res.get("test", "") if res else ""
        test_status = tests_by_name.get((binary, test), {}).get("status", "") if res else ""
        checks.append({
            "id": cid, "listed": listed, "status": st, "chapter": chapter, "figure": title, "sort": sort_key,
            "cell": entry.get("r446", res.get("figure", "") if res else ""), "units": units_of(cid, dis),
            "r446": res["r446"] if res else (entry.get("r446_value")), "ours": res["ours"] if res else None,
            "difference": res["difference"] if res else None, "bound": res.get("bound") if res else None,
            "tolerance": res.get("tolerance") if res else None, "lo": res.get("lo") if res else None,
            "hi": res.get("hi") if res else None, "check": res.get("check", "") if res else "",
            "arithmetic": arith, "arithmetic_text": arith_text, "arithmetic_how": arith_how, "test": test,
            "binary": binary, "test_status": test_status, "results": len(rs),
            "guard": ({"measured": entry.get("measured"), "band": entry.get("band"), "noise": entry.get("noise"),
                       "within": (res is not None and res.get("ours") is not None
                                  and abs(res["ours"] - entry["measured"]) <= entry["band"])}
                      if cid in dis else None),
        })
    return checks


# ---------------------------------------------------------------------------------------------
# Pages.


def g(x, digits=6):
    if x is None:
        return ""
    if isinstance(x, bool):
        return str(x)
    if isinstance(x, int) or (isinstance(x, float) and x.is_integer() and abs(x) < 1e9):
        return str(int(x))
    return f"{x:.{digits}g}"


def natural(s):
    """Sort key: the numbers in a text by value (delay_20s before delay_100s)."""
    return [int(t) if t.isdigit() else t for t in re.split(r"(\d+)", s)]


def md_escape(s):
    return str(s).replace("|", "\\|").replace("\n", " ")


STATUS_MARK = {"reproduced": "reproduced", "disagrees": "**disagrees** (guarded)", "FAILS": "**FAILS**",
               "unlisted": "**unlisted**", "not yet run": "not yet run"}


def bound_text(c):
    if c["bound"] == "interval":
        return f"R-446 in our [{g(c['lo'], 5)}, {g(c['hi'], 5)}]"
    if c["bound"] == "tolerance":
        return f"±{g(c['tolerance'], 4)}"
    return ""


def counts(checks):
    n = {"reproduced": 0, "disagrees": 0, "FAILS": 0, "unlisted": 0, "not yet run": 0}
    for c in checks:
        n[c["status"]] += 1
    return n


def relpath_to_repo(out_dir, path_in_repo):
    return os.path.relpath(os.path.join(ROOT, path_in_repo), out_dir)


def page_chapter(ch, checks, dis, tests, plots, out_dir, meta):
    mine = [c for c in checks if c["chapter"] == ch]
    n = counts(mine)
    lines = [f"# R-446 Chapter {ch}: {CHAPTERS.get(ch, '')}", "",
             f"[index](index.md) · generated {meta['generated']} from `{meta['commit']}` by `{meta['command']}`", "",
             f"Checks against R-446 in this chapter: **{n['reproduced']} reproduced, {n['disagrees']} disagreements "
             f"(guarded)**" + "".join(f", **{n[k]} {k}**" for k in ("FAILS", "unlisted", "not yet run") if n[k]) + ".",
             "",
             "Columns: R-446's value and ours (this run), the difference (ours - R-446), the check's bound (a "
             "tolerance about R-446's value, or our ensemble's interval that must hold R-446's value), the status, "
             "and the arithmetic that produced our number: the LGC on the bench in fixed point, a fixed-point "
             "harness outside the LGC, or the double harness (the same algorithm instantiated on double).", ""]
    figs = {}
    for c in mine:
        figs.setdefault((c["sort"], c["figure"]), []).append(c)
    for title in plots:
        if title.startswith(("Fig", "Table")) and figure_from_title(title)[0] == ch:
            figs.setdefault((figure_from_title(title)[1], title), [])
    for (_, title), cs in sorted(figs.items()):
        nf = counts(cs)
        lines += [f"## {title}", ""]
        token = re.sub(r"^(Figs?|Table)\. ?", "", title).split("/")[0].replace(".", "_")
        kind = "table" if title.startswith("Table") else "fig"
        named = sorted({t["binary"] for t in tests if re.search(rf"{kind}{token}(?!\d)", t["binary"])}
                       | {c["binary"] for c in cs if c["binary"]})
        if named:
            per = []
            for b in named:
                bt = [t for t in tests if t["binary"] == b]
                nfail = sum(t["status"] == "FAILED" for t in bt)
                per.append(f"`{b}` ({len(bt)} tests" + (f", **{nfail} failed**" if nfail else ", all passed") + ")")
            lines += ["Acceptance tests: " + ", ".join(per) + ".", ""]
        if not cs:
            lines += ["No check of this figure goes through the R-446 registry yet; its plots from this run:", ""]
            for p in plots.get(title, []):
                lines += [f"![{p['caption']}](plots/{p['file']})", "", f"*{p['caption']}*", ""]
            continue
        lines += [f"{nf['reproduced']} reproduced, {nf['disagrees']} disagreements"
                  + "".join(f", {nf[k]} {k}" for k in ("FAILS", "unlisted", "not yet run") if nf[k]) + ".", "",
                  "| R-446 cell | units | R-446 | ours | difference | bound | status | arithmetic | check id |",
                  "|---|---|---:|---:|---:|---|---|---|---|"]
        for c in sorted(cs, key=lambda c: natural(c["id"])):
            lines.append("| " + " | ".join(md_escape(x) for x in (
                c["cell"], c["units"], g(c["r446"]), g(c["ours"], 8), g(c["difference"], 5), bound_text(c),
                STATUS_MARK[c["status"]], c["arithmetic"], f"`{c['id']}`")) + " |")
        lines.append("")
        for p in plots.get(title, []):
            lines += [f"![{p['caption']}](plots/{p['file']})", "", f"*{p['caption']}*", ""]
        bad = [c for c in cs if c["status"] in ("FAILS", "unlisted")]
        if bad:
            lines += ["**Checks that did not hold as the registry says:**", ""]
            for c in bad:
                why = ""
                if c["listed"] == "reproduced":
                    why = "listed as reproduced, but the check no longer agrees"
                elif c["listed"] == "disagreement":
                    gd = c["guard"]
                    why = (f"a disagreement, guarded at {g(gd['measured'], 10)} ± {g(gd['band'], 3)}; ours "
                           f"{g(c['ours'], 10)}" + ("" if gd["within"] else " moved outside the guard")
                           + ("; the check now agrees with R-446: move it to reproduced" if c["status"] == "FAILS"
                              and gd["within"] else ""))
                else:
                    why = "not in tests/acceptance/disagreements.yaml"
                lines.append(f"- `{c['id']}` ({c['test']}): {why}.")
            lines.append("")
        dcs = [c for c in cs if c["listed"] == "disagreement"]
        if dcs:
            lines += ["### Disagreements: cause and evidence", ""]
            by_cause = {}
            for c in dcs:
                d = dis[c["id"]]
                by_cause.setdefault((d["cause"], d["docs"]), []).append(c)
            for (cause, docs), group in by_cause.items():
                ids = ", ".join(f"`{c['id']}`" for c in group)
                doc_file, _, anchor = docs.split()[0].partition("#")
                link = relpath_to_repo(out_dir, doc_file) + (f"#{anchor}" if anchor else "")
                group = sorted(group, key=lambda c: natural(c["id"]))
                lines += [f"**{ids}**", "", f"- Cause: {cause}", f"- Evidence: [{docs}]({link})"]
                # What the group shares is said once.
                shared = {}
                for k in ("noise", "band_why", "arithmetic", "run"):
                    vals = {dis[c["id"]][k] for c in group}
                    if len(vals) == 1:
                        shared[k] = vals.pop()
                if "arithmetic" in shared:
                    lines.append(f"- Arithmetic: {shared['arithmetic']}")
                if "noise" in shared and "band_why" in shared:
                    lines.append(f"- Guard band ({shared['noise']}): {shared['band_why']}")
                if "run" in shared:
                    lines.append(f"- Run: {shared['run']}")
                lines += ["", "| check id | R-446 | ours (this run) | guarded at | band | within the guard |",
                          "|---|---:|---:|---:|---:|---|"]
                for c in group:
                    d = dis[c["id"]]
                    gd = c["guard"]
                    ours = "not yet run" if c["ours"] is None else g(c["ours"], 10)
                    within = "not run" if c["ours"] is None else ("yes" if gd["within"] else "**NO: moved**")
                    lines.append(f"| `{c['id']}` | {g(d['r446_value'])} {d['units']} | {ours} | {g(d['measured'], 10)} | "
                                 f"{g(d['band'], 3)} | {within} |")
                lines.append("")
                for c in group:
                    d = dis[c["id"]]
                    more = [f"{k}: {md_escape(d[k])}" for k in ("arithmetic", "run") if k not in shared]
                    if "band_why" not in shared or "noise" not in shared:
                        more.append(f"band ({d['noise']}): {md_escape(d['band_why'])}")
                    if more:
                        lines.append(f"- `{c['id']}`: " + "; ".join(more))
                lines.append("")
    ctests = [t for t in tests if t.get("chapter") == ch]
    if ctests:
        failed = [t for t in ctests if t["status"] == "FAILED"]
        lines += ["## The acceptance tests run for this chapter", "",
                  f"{len(ctests)} tests, {len(failed)} failed. Tests that compare with R-446 outside the registry "
                  "(plain assertions on an R-446 constant) pass or fail here but are not counted above.", "",
                  "| binary | tests | failed | time [s] |", "|---|---:|---:|---:|"]
        per = {}
        for t in ctests:
            p = per.setdefault(t["binary"], [0, 0, 0.0])
            p[0] += 1
            p[1] += t["status"] == "FAILED"
            p[2] += t["time_s"]
        for b, (nt, nfail, tm) in sorted(per.items()):
            lines.append(f"| `{b}` | {nt} | {nfail} | {tm:.1f} |")
        lines.append("")
        for t in failed:
            lines.append(f"- FAILED `{t['binary']} {t['test']}`: {md_escape(t['failure'])[:300]}")
        if failed:
            lines.append("")
    return "\n".join(lines) + "\n"


def page_index(checks, tests, runs, meta, chapters):
    n = counts(checks)
    n_rep_reg = sum(1 for c in checks if c["listed"] == "reproduced")
    n_dis_reg = sum(1 for c in checks if c["listed"] == "disagreement")
    failed = [t for t in tests if t["status"] == "FAILED"]
    lines = ["# The LGC bench against R-446 Vol. II: reproduction report", "",
             f"Generated {meta['generated']} from `{meta['commit']}` by `{meta['command']}` in {meta['elapsed']}.", "",
             f"Registry (tests/acceptance/disagreements.yaml): `R-446 checks: {n_rep_reg} reproduced, {n_dis_reg} "
             f"disagreements (guarded)`", "",
             f"This run: **{n['reproduced']} reproduced, {n['disagrees']} disagreements (guarded)**, "
             f"{n['FAILS']} failing, {n['unlisted']} unlisted, {n['not yet run']} not yet run; "
             f"{len(tests)} acceptance tests run, {len(failed)} failed.", "",
             "| chapter | reproduced | disagreements | failing | not yet run | page |", "|---|---:|---:|---:|---:|---|"]
    for ch in chapters:
        m = counts([c for c in checks if c["chapter"] == ch])
        lines.append(f"| {ch}. {CHAPTERS.get(ch, '')} | {m['reproduced']} | {m['disagrees']} | "
                     f"{m['FAILS'] + m['unlisted']} | {m['not yet run']} | [ch{ch}.md](ch{ch}.md) |")
    lines += ["", "## Figures and tables", "",
              "| R-446 | chapter | checks | reproduced | disagreements | failing / not yet run |", "|---|---|---:|---:|---:|---:|"]
    figs = {}
    for c in checks:
        figs.setdefault((c["sort"], c["figure"], c["chapter"]), []).append(c)
    for (_, title, ch), cs in sorted(figs.items()):
        m = counts(cs)
        anchor = re.sub(r"[^a-z0-9 -]", "", title.lower()).replace(" ", "-")
        lines.append(f"| [{title}](ch{ch}.md#{anchor}) | {ch} | {len(cs)} | {m['reproduced']} | {m['disagrees']} | "
                     f"{m['FAILS'] + m['unlisted']} / {m['not yet run']} |")
    lines += ["", "## What the statuses mean", "",
              "- **reproduced**: the id is listed under `reproduced` and the check held within its tolerance.",
              "- **disagrees** (guarded): a registered disagreement; ours stayed inside the guarded measured value "
              "± its noise band and still disagrees with R-446. Each has its cause and evidence on its chapter's page.",
              "- **FAILS**: the registry's expectation did not hold (a reproduced check no longer agrees, a guarded "
              "value moved, or a disagreement now agrees).",
              "- **not yet run**: the registry lists the id, but no test of this run reached its check.",
              "", "## Arithmetic", "",
              f"- *{ARITH_LGC}*: the emulated LGC flying the program on the bench (SERVICER, P12, P20 in AGC "
              "fixed point, against the IMU, CDU and RR models).",
              f"- *{ARITH_FLIGHT}*: the algorithm instantiated on the AGC types, run outside the LGC.",
              f"- *{ARITH_DOUBLE}*: the same algorithm instantiated on double (the reference), in a test harness.",
              "", "A disagreement's arithmetic is the registry's own entry. A reproduced check's is its id's suffix "
              "(`.lgc`, `.flight`, `.ref`), or that of a disagreement of the same test binary and quantity "
              "(report.json gives the reason for each).", ""]
    if runs:
        lines += ["## Bench runs drawn in this report", "", "| run | scenario | result | plots |", "|---|---|---|---|"]
        for r in runs:
            lines.append(f"| {r['name']} | `{r['scenario']}` | {'ok' if r['ok'] else 'FAILED: ' + md_escape(r.get('error', ''))} | "
                         + ", ".join(f"[{p}](plots/{p})" for p in r.get("plots", [])) + " |")
        lines.append("")
    if failed:
        lines += ["## Failed tests", ""]
        for t in failed:
            lines.append(f"- `{t['binary']} {t['test']}`: {md_escape(t['failure'])[:300]}")
        lines.append("")
    lines += ["## Files", "",
              "- `report.json`: the counts and every check (ours, R-446, bound, status, arithmetic, test).",
              "- `raw/r446_results.jsonl`: what r446::check wrote (LGCB_R446_RESULTS), one line per check.",
              "- `raw/gtest/*.json`, `raw/logs/*.log`: each test binary's results and output.",
              "- `runs/*/summary.json`: the bench runs behind the plots (rerun a scenario for its run.lcmlog).", ""]
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------------------------------
# Check plots: ours against R-446 for a figure's rows.


def plot_checks(title, cs, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cs = [c for c in cs if c["ours"] is not None]
    groups = {}
    for c in cs:
        groups.setdefault(family_key(c["id"]), []).append(c)
    groups = {k: v for k, v in groups.items() if len(v) >= 2}
    if not groups:
        return None
    keys = sorted(groups)
    fig, axes = plt.subplots(len(keys), 1, figsize=(10, 2.8 * len(keys) + 0.6), squeeze=False)
    for ax, k in zip(axes[:, 0], keys):
        g_ = sorted(groups[k], key=lambda c: natural(c["id"]))
        x = list(range(len(g_)))
        # Each point is labelled by what tells it from the others of its group (case 3, 0s lgc).
        toks = [re.split(r"[._]", c["id"]) for c in g_]
        common = set(toks[0]).intersection(*map(set, toks[1:]))
        labels = [" ".join(t for t in tk if t not in common) or c["id"] for tk, c in zip(toks, g_)]
        cells = {c["cell"].rsplit(",", 1)[-1].strip() for c in g_}
        quantity = cells.pop() if len(cells) == 1 else k.split(".", 1)[-1].replace("#", "N")
        for i, c in enumerate(g_):
            col = {"reproduced": "tab:green", "disagrees": "tab:orange"}.get(c["status"], "tab:red")
            if c["bound"] == "interval":
                ax.plot([i, i], [c["lo"], c["hi"]], color="gray", lw=6, alpha=0.35, solid_capstyle="butt")
            elif c["bound"] == "tolerance":
                ax.plot([i, i], [c["r446"] - c["tolerance"], c["r446"] + c["tolerance"]], color="tab:red", lw=6,
                        alpha=0.2, solid_capstyle="butt")
            ax.plot(i, c["r446"], "_", color="tab:red", ms=18, mew=2)
            ax.plot(i, c["ours"], "o", color=col, ms=7)
        ax.set_xticks(x)
        ax.set_xticklabels(labels, rotation=30, ha="right", fontsize=7)
        units = g_[0]["units"]
        ax.set_ylabel(units or "value", fontsize=8)
        ax.set_title(quantity, fontsize=9)
        ax.grid(True, alpha=0.3)
    axes[0, 0].plot([], [], "_", color="tab:red", ms=12, mew=2, label="R-446")
    axes[0, 0].plot([], [], "o", color="tab:green", label="ours: reproduced")
    axes[0, 0].plot([], [], "o", color="tab:orange", label="ours: disagreement (guarded)")
    axes[0, 0].plot([], [], color="tab:red", lw=6, alpha=0.2, label="R-446 +/- tolerance")
    axes[0, 0].plot([], [], color="gray", lw=6, alpha=0.35, label="our ensemble's interval")
    axes[0, 0].legend(fontsize=7, loc="best")
    fig.suptitle(f"{title}: ours against R-446, check by check (this run)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


# ---------------------------------------------------------------------------------------------


def previous_times(out):
    """Each test binary's and bench run's wall time in the last report written to out (report.json)."""
    try:
        with open(os.path.join(out, "report.json")) as f:
            return {k: float(v) for k, v in json.load(f).get("binaries", {}).items()}
    except (OSError, ValueError, AttributeError):
        return {}


def git_commit():
    try:
        r = subprocess.run(["git", "-C", ROOT, "describe", "--always", "--dirty"], capture_output=True, text=True,
                           timeout=10)
        return r.stdout.strip() or "?"
    except OSError:
        return "?"


def main(argv=None):
    ap = argparse.ArgumentParser(prog="lgc-report", description="the R-446 reproduction report")
    ap.add_argument("what", choices=["r446"], help="the report to write (r446: R-446 Vol. II)")
    ap.add_argument("--out", default=os.path.join(ROOT, "report"), help="output directory (default report/)")
    ap.add_argument("--build", default=os.path.join(ROOT, "build"), help="build directory (default build/)")
    ap.add_argument("--jobs", type=int, default=2, help="test binaries run at once (default 2)")
    ap.add_argument("--tests", default="", help="only the acceptance binaries whose name matches this regex")
    ap.add_argument("--runs", default="", help="only the bench runs and launch-window maps whose name matches this "
                    "regex (" + ", ".join(r[0] for r in RUNS + AIMPOINT_MAPS) + ")")
    ap.add_argument("--no-runs", action="store_true", help="no bench runs and run plots (the check tables only)")
    ap.add_argument("--quiet", action="store_true", help="no progress display")
    args = ap.parse_args(argv)
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    t_start = time.monotonic()
    out = os.path.abspath(args.out)
    build = os.path.abspath(args.build)
    # The generated Python LCM types (for reading run.lcmlog) of the build the report runs.
    types = os.path.join(build, "lcmtypes", "python")
    if os.path.isdir(types):
        sys.path.insert(0, types)
    raw = os.path.join(out, "raw")
    plots_dir = os.path.join(out, "plots")
    runs_dir = os.path.join(out, "runs")
    last_times = previous_times(out)
    for d in (raw, plots_dir, runs_dir):
        shutil.rmtree(d, ignore_errors=True)
    for f in ("index.md", "report.json") + tuple(f"ch{c}.md" for c in CHAPTERS):
        if os.path.exists(os.path.join(out, f)):
            os.remove(os.path.join(out, f))
    for d in (os.path.join(raw, "logs"), os.path.join(raw, "gtest"), plots_dir, runs_dir):
        os.makedirs(d, exist_ok=True)
    results_path = os.path.join(raw, "r446_results.jsonl")

    binaries = discover_tests(build, args.tests)
    if not binaries:
        print(f"lgc-report: no acceptance test binary matches {args.tests!r} in {build}", file=sys.stderr)
        return 2
    n_tests = {b: count_tests(b) for b in binaries}
    runs_rx = re.compile(args.runs) if args.runs else None
    runs = [] if args.no_runs else [r for r in RUNS if not runs_rx or runs_rx.search(r[0])]
    maps = [] if args.no_runs else [m for m in AIMPOINT_MAPS if not runs_rx or runs_rx.search(m[0])]
    mcs = [] if args.no_runs else [m for m in MONTECARLO if not runs_rx or runs_rx.search(m[0])]
    n_runs = len(runs) + len(maps) + len(mcs)
    progress = Progress(sum(n_tests.values()) + n_runs, quiet=args.quiet)
    progress.message(f"lgc-report: {len(binaries)} acceptance binaries ({sum(n_tests.values())} tests), "
                     f"{n_runs} bench runs, {args.jobs} at a time")

    last = last_times
    order = binaries
    test_runs = []
    run_results = []
    # One queue, longest first (the last report's times, else a guess), so that the cores end together.
    jobs = []
    for b in order:
        est = last.get(os.path.basename(b), 300.0 if "montecarlo" in b else 2.0 + 0.5 * n_tests[b])
        jobs.append((est, "test", b, (run_test_binary, b, raw, results_path, progress)))
    if n_runs:
        sys.path.insert(0, HERE)
        os.environ.setdefault("MPLBACKEND", "Agg")
    for name, scen, ch, cap in runs:
        jobs.append((last.get(name, 15.0), "run", (name, scen, ch, cap), (run_bench, build, name, scen, runs_dir,
                                                                          plots_dir)))
    for name, scen, fig in maps:
        jobs.append((last.get(name, 3.0), "map", (name, scen, fig), (run_aimpoint_map, build, name, scen, fig,
                                                                     plots_dir)))
    for name, scen, nr, fig, cap in mcs:
        jobs.append((last.get(name, 120.0), "montecarlo", (name, scen, fig, cap),
                     (run_montecarlo, build, name, scen, nr, fig, runs_dir, plots_dir)))
    jobs.sort(key=lambda j: -j[0])
    run_started = {}

    def timed(key, label, fn, *a):
        if label:
            progress.start(key, label)
        t0 = time.monotonic()
        try:
            return fn(*a)
        finally:
            run_started[key] = time.monotonic() - t0

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futs = {}
        for est, kind, what, call in jobs:
            key = what if kind == "test" else what[0]
            futs[pool.submit(timed, key, None if kind == "test" else f"{kind} {what[0]}", *call)] = (kind, what)
        for fut in concurrent.futures.as_completed(futs):
            kind, what = futs[fut]
            if kind == "test":
                try:
                    r = fut.result()
                except Exception as e:  # noqa: BLE001 - reported, and the report goes on
                    r = {"binary": os.path.basename(what), "rc": -1, "time_s": 0, "summary": f"{what}: {e}",
                         "tests": [{"binary": os.path.basename(what), "test": "(binary)", "status": "FAILED",
                                    "time_s": 0, "failure": str(e)}]}
                test_runs.append(r)
                progress.finish(r["binary"], r["summary"])
            else:
                try:
                    r = fut.result()
                except Exception as e:  # noqa: BLE001
                    r = {"name": what[0], "ok": False, "error": str(e), "plots": []}
                r["scenario"] = what[1]
                r["kind"] = kind
                r["target"] = what[2]
                r["caption"] = what[3] if kind in ("run", "montecarlo") else f"{what[2]} form: the launch-window plane"
                run_results.append(r)
                progress.step(1)
                progress.finish(r["name"], f"{kind} {r['name']}: " + ("ok, " + ", ".join(r["plots"]) if r["ok"]
                                                                      else "FAILED: " + r.get("error", "")))

    # Which chapter each test binary belongs to: that of its checks (else its name's figure).
    tests = [t for r in test_runs for t in r["tests"]]
    results = load_results(results_path)
    bin_chapter = {}
    for res in results:
        bin_chapter.setdefault(res.get("binary", ""), figure_of(res["id"])[0])
    for t in tests:
        t["chapter"] = bin_chapter.get(t["binary"], chapter_of_binary(t["binary"]))
    unassigned = sorted({t["binary"] for t in tests if t["chapter"] is None})
    tests_by_name = {(t["binary"], t["test"]): t for t in tests}

    dis, rep = load_registry(os.path.join(ROOT, "tests", "acceptance", "disagreements.yaml"))
    checks = build_checks(dis, rep, results, tests_by_name)

    # Plots: ours against R-446 per figure; the bench runs' plots in their chapter.
    plots = {}
    figs = {}
    for c in checks:
        figs.setdefault((c["figure"], c["chapter"]), []).append(c)
    for (title, ch), cs in figs.items():
        fname = "checks_" + re.sub(r"[^a-z0-9]+", "_", title.lower()).strip("_") + ".png"
        p = plot_checks(title, cs, os.path.join(plots_dir, fname))
        if p:
            plots.setdefault(title, []).append({"file": fname, "caption": f"{title}: ours (this run) against R-446, "
                                                                          "with each check's bound"})
    for r in sorted(run_results, key=lambda r: r["name"]):
        if not r["ok"]:
            continue
        if r["kind"] == "montecarlo":
            for p in r["plots"]:
                what = "histograms" if p.endswith("_histograms.png") else "error ellipses"
                plots.setdefault(r["target"], []).append(
                    {"file": p, "caption": f"{r['caption']}: {what}, {r['n']} seeded runs of `lgc-bench montecarlo "
                                           f"{r['scenario']}`. Their comparison with R-446's 1-sigma values is "
                                           f"test_lgc_ascent_montecarlo's (within a factor 1.5; a plain assertion, "
                                           f"not a registry check)"})
            continue
        if r["kind"] == "map":
            key = r["target"]
            for p in r["plots"]:
                w = r["windows"]
                cap = (f"{r['target']} form: the launch-window plane from lgc-calc aimpoint ({r['scenario']}, double "
                       f"arithmetic, map steps 0.25 deg theta_0 x 1 deg phi): optimum-Delta V window "
                       f"{g(w['above']['optimum_dv_window']['window_s'], 4)} s above 180 deg, "
                       f"{g(w['below']['optimum_dv_window']['window_s'], 4)} s below (the check's value in the "
                       f"table comes from the test's own map)")
                plots.setdefault(key, []).append({"file": p, "caption": cap})
        else:
            for p in r["plots"]:
                kind = p[len(r["name"]) + 1:-4]
                what = {"ascent": "altitude and thrust angle against time", "relative_motion":
                        "relative motion in the CSM's local frame", "terminal_rrdot": "the terminal phase in the "
                        "R-Rdot plane with the schedule"}.get(kind, kind)
                plots.setdefault(r["target"], []).append(
                    {"file": p, "caption": f"{r['caption']}: {what} (`lgc-bench run {r['scenario']}`, the truth "
                                           f"from run.lcmlog)"})

    elapsed = time.monotonic() - t_start
    meta = {"generated": datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"),
            "commit": git_commit(), "elapsed": f"{elapsed / 60:.1f} min",
            "command": "tools/lgc-report " + " ".join(argv if argv is not None else sys.argv[1:])}
    chapters = sorted({c["chapter"] for c in checks if c["chapter"] in CHAPTERS} | set(CHAPTERS))
    for ch in chapters:
        with open(os.path.join(out, f"ch{ch}.md"), "w") as f:
            f.write(page_chapter(ch, checks, dis, tests, plots, out, meta))
    with open(os.path.join(out, "index.md"), "w") as f:
        f.write(page_index(checks, tests, [r for r in run_results], meta, chapters))
    n = counts(checks)
    report = {
        "generated": meta["generated"], "commit": meta["commit"], "elapsed_s": elapsed,
        "registry": {"reproduced": sum(1 for c in checks if c["listed"] == "reproduced"),
                     "disagreements": sum(1 for c in checks if c["listed"] == "disagreement")},
        "counts": n, "tests": {"run": len(tests), "failed": sum(t["status"] == "FAILED" for t in tests)},
        "pages": ["index.md"] + [f"ch{c}.md" for c in chapters],
        "binaries": dict({r["binary"]: round(r["time_s"], 1) for r in test_runs},
                         **{r["name"]: round(run_started.get(r["name"], 0.0), 1) for r in run_results}),
        "checks": [{k: v for k, v in c.items() if k != "sort"} for c in checks],
        "runs": [{k: v for k, v in r.items() if k != "summary"} for r in run_results],
    }
    with open(os.path.join(out, "report.json"), "w") as f:
        json.dump(report, f, indent=1)
    progress.close()
    n_failed = report["tests"]["failed"]
    print(f"R-446 checks: {n['reproduced']} reproduced, {n['disagrees']} disagreements (guarded); "
          f"{n['FAILS']} failing, {n['unlisted']} unlisted, {n['not yet run']} not yet run; "
          f"{len(tests)} acceptance tests, {n_failed} failed; {elapsed / 60:.1f} min")
    print(f"report: {os.path.join(out, 'index.md')}")
    if unassigned:
        print(f"(tests of no R-446 chapter: {', '.join(unassigned)})")
    return 0 if (n["FAILS"] == 0 and n["unlisted"] == 0 and n_failed == 0
                 and not any(not r["ok"] for r in run_results)) else 1


if __name__ == "__main__":
    sys.exit(main())
