"""lgc-mc: a Monte Carlo campaign of the bench on a Dask cluster (docs/montecarlo.md).

    tools/lgc-mc SCENARIO --runs N [--scheduler tcp://HOST:8786 | --workers W] [--out DIR]
                 [--set key.path=value]... [--shared-dir] [--quiet]

Run k is `lgc-bench run SCENARIO --seed SEED_k --out .../run_NNNN --set ...` on a Dask worker, with
the seeds of `lgc-bench montecarlo` (asked of `lgc-bench montecarlo --seeds`, not recomputed
here). A run that fails (non-zero exit, timeout, lost worker) is submitted once more; if it fails
again it is reported and counted failed in montecarlo.json, never left out. The run directories
are gathered under DIR/run_NNNN (sent back to the client, or written by the workers themselves
with --shared-dir), and DIR/montecarlo.json is built by `lgc-bench montecarlo --aggregate`, the
aggregation the local pool runs: the same seeds give the same bytes.

Without --scheduler a LocalCluster of --workers processes (one run each at a time) is started on
this machine: the same path as a real cluster, for testing.
"""

import argparse
import json
import math
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import uuid

HERE = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RUN_FILES = ("summary.json", "run.lcmlog", "scenario.resolved.yaml")  # what `lgc-bench run` writes


def run_dir_name(k):
    return "run_%04d" % k


def run_on_worker(k, seed, attempt, bench, scenario, sets, out_dir, timeout_s):
    """One run on a worker: returns what the client needs (and the files, unless out_dir is set).

    out_dir None: the run goes to a temporary directory and its files come back as bytes.
    out_dir set (--shared-dir): the run writes DIR/run_NNNN itself, on the shared file system.
    """
    t0 = time.time()
    tmp = None
    if out_dir is None:
        tmp = tempfile.mkdtemp(prefix="lgc-mc-%04d-" % k)
        run_dir = os.path.join(tmp, run_dir_name(k))
    else:
        run_dir = os.path.join(out_dir, run_dir_name(k))
    cmd = [bench, "run", scenario, "--seed", str(seed), "--out", run_dir, "--quiet"]
    for s in sets:
        cmd += ["--set", s]
    res = {"run": k, "seed": seed, "attempt": attempt, "host": socket.gethostname(), "files": None}
    try:
        p = subprocess.run(cmd, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           timeout=timeout_s)
        res["rc"] = p.returncode
        res["error"] = (p.stderr or b"").decode("utf-8", "replace")[-2000:]
    except subprocess.TimeoutExpired:
        res["rc"] = -1
        res["error"] = "timed out after %g s" % timeout_s
    except OSError as e:
        res["rc"] = -1
        res["error"] = "cannot start %s: %s" % (bench, e)
    if res["rc"] == 0 and not os.path.exists(os.path.join(run_dir, "summary.json")):
        res["rc"] = -1
        res["error"] = "exit 0 but no %s/summary.json" % run_dir
    if tmp is not None:
        if res["rc"] == 0:
            res["files"] = {}
            for name in RUN_FILES:
                path = os.path.join(run_dir, name)
                if os.path.exists(path):
                    with open(path, "rb") as f:
                        res["files"][name] = f.read()
        shutil.rmtree(tmp, ignore_errors=True)
    res["wall_s"] = time.time() - t0
    return res


class Progress:
    """The same two forms as tools/lgc-bench/campaign_progress.cpp: a bar on a terminal, plain
    lines (at most one every 10 s, and the last) elsewhere."""

    def __init__(self, total, mode):
        self.total, self.mode = total, mode  # mode: "off", "bar", "lines"
        self.start = time.monotonic()
        self.last = None

    @staticmethod
    def _duration(s):
        if not math.isfinite(s) or s < 0:
            return "--"
        t = int(math.floor(s + 0.5))
        if t >= 3600:
            return "%dh%02dm" % (t // 3600, t // 60 % 60)
        if t >= 60:
            return "%dm%02ds" % (t // 60, t % 60)
        return "%ds" % t

    def line(self, done, failed, elapsed):
        rate = done / elapsed if elapsed > 0 else 0.0
        rate_s = "%.2f runs/s" % rate if done > 0 and rate > 0 else "-- runs/s"
        left = "0s" if done >= self.total else (self._duration((self.total - done) / rate) if done > 0 and rate > 0 else "--")
        if self.mode == "bar":
            width = 24
            fill = done * width // self.total if self.total > 0 else width
            bar = ("#" * fill).ljust(width, "-")
            return "  montecarlo [%s] %d/%d runs, %d failed, %s, %s left" % (bar, done, self.total, failed, rate_s, left)
        return "montecarlo: %d/%d runs, %d failed, %s, %s left, %s elapsed" % (
            done, self.total, failed, rate_s, left, self._duration(elapsed))

    def update(self, done, failed, force=False):
        if self.mode == "off":
            return
        now = time.monotonic()
        gap = 0.2 if self.mode == "bar" else 10.0
        if not force and self.last is not None and now - self.last < gap:
            return
        self.last = now
        s = self.line(done, failed, now - self.start)
        sys.stderr.write("\r%s\033[K" % s if self.mode == "bar" else s + "\n")
        sys.stderr.flush()

    def message(self, text):
        """A line of its own (a retry, a failure), the bar redrawn under it."""
        if self.mode == "bar":
            sys.stderr.write("\r\033[K")
        sys.stderr.write("lgc-mc: %s\n" % text)
        sys.stderr.flush()
        self.last = None

    def finish(self, done, failed):
        if self.mode == "off":
            return
        self.update(done, failed, force=True)
        if self.mode == "bar":
            sys.stderr.write("\n")
        sys.stderr.flush()


def write_run(out_dir, k, files):
    """The gathered files into DIR/run_NNNN, summary.json last (its presence means a finished run)."""
    d = os.path.join(out_dir, run_dir_name(k))
    os.makedirs(d, exist_ok=True)
    names = [n for n in files if n != "summary.json"] + (["summary.json"] if "summary.json" in files else [])
    for name in names:
        part = os.path.join(d, name + ".partial")
        with open(part, "wb") as f:
            f.write(files[name])
        os.replace(part, os.path.join(d, name))


def clear_run(out_dir, k):
    """A run directory left from an earlier campaign must not look like this campaign's result."""
    d = os.path.join(out_dir, run_dir_name(k))
    for name in RUN_FILES + ("lgc-mc-error.txt",):
        try:
            os.remove(os.path.join(d, name))
        except FileNotFoundError:
            pass


def main(argv):
    ap = argparse.ArgumentParser(prog="lgc-mc", description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario", help="scenario YAML file (the path must hold on the workers too, or give --worker-scenario)")
    ap.add_argument("--runs", type=int, required=True, help="number of runs")
    ap.add_argument("--out", default="out/montecarlo", help="output directory (on the client; shared with --shared-dir)")
    ap.add_argument("--set", dest="sets", action="append", default=[], help="override a scenario field: key.path=value")
    ap.add_argument("--scheduler", help="address of a running Dask scheduler, e.g. tcp://HOST:8786 (default: a LocalCluster)")
    ap.add_argument("--connect-timeout", default="30s", help="how long to wait for the scheduler (default 30s)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster only: worker processes (default 2)")
    ap.add_argument("--shared-dir", action="store_true",
                    help="workers write DIR/run_NNNN themselves (DIR must be the same path on every machine); "
                         "default: the files are sent back to the client")
    ap.add_argument("--lgc-bench", dest="bench", default=os.environ.get("LGCB_BENCH", os.path.join(HERE, "build/bin/lgc-bench")),
                    help="lgc-bench on the client (seeds, aggregation)")
    ap.add_argument("--worker-lgc-bench", dest="worker_bench", help="lgc-bench on the workers (default: the client's path)")
    ap.add_argument("--worker-scenario", help="the scenario's path on the workers (default: its absolute path here)")
    ap.add_argument("--run-timeout", type=float, default=None, help="seconds before a run counts as failed (default: none)")
    ap.add_argument("--quiet", action="store_true", help="no progress on stderr")
    a = ap.parse_args(argv)
    if a.runs < 1:
        ap.error("--runs must be positive")
    if a.workers < 1:
        ap.error("--workers must be positive")

    # The seeds, from the C++ (and the scenario checked once, here: bad input stops before any run).
    cmd = [a.bench, "montecarlo", a.scenario, "--runs", str(a.runs), "--seeds"]
    for s in a.sets:
        cmd += ["--set", s]
    p = subprocess.run(cmd, stdout=subprocess.PIPE)
    if p.returncode != 0:
        return p.returncode
    plan = json.loads(p.stdout)
    seeds, run_sets = plan["seeds"], plan["run_sets"]  # run_sets[k]: run k's own --sets (its udpm port)

    worker_bench = a.worker_bench or os.path.abspath(a.bench)
    worker_scenario = a.worker_scenario or os.path.abspath(a.scenario)
    out_abs = os.path.abspath(a.out)
    os.makedirs(a.out, exist_ok=True)
    try:
        os.remove(os.path.join(a.out, "montecarlo.json"))
    except FileNotFoundError:
        pass
    for k in range(a.runs):
        clear_run(a.out, k)

    from dask.distributed import Client, LocalCluster, as_completed  # here: --help needs no Dask

    cluster = None
    if a.scheduler:
        try:
            client = Client(a.scheduler, timeout=a.connect_timeout)
        except OSError as e:
            sys.stderr.write("lgc-mc: cannot reach the Dask scheduler at %s: %s\n" % (a.scheduler, e))
            return 1
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    mode = "off" if a.quiet else ("bar" if sys.stderr.isatty() else "lines")
    progress = Progress(a.runs, mode)
    t0 = time.monotonic()
    done, failed, errors = 0, {}, {}

    campaign = uuid.uuid4().hex[:12]  # two campaigns on one scheduler must not share task keys

    def submit(k, attempt):
        # pure=False and a key per campaign, run and attempt: a retry is a new task, not the cached failure.
        return client.submit(run_on_worker, k, seeds[k], attempt, worker_bench, worker_scenario, a.sets + run_sets[k],
                             out_abs if a.shared_dir else None, a.run_timeout,
                             key="lgc-mc-%s-run-%04d-attempt-%d" % (campaign, k, attempt), pure=False)

    try:
        futures, first = {}, []
        for k in range(a.runs):
            f = submit(k, 1)
            futures[f.key] = (k, 1)
            first.append(f)
        progress.update(0, 0, force=True)
        ac = as_completed(first)
        del first
        for fut in ac:
            k, attempt = futures.pop(fut.key)
            try:
                res = fut.result()
            except Exception as e:  # the worker died, or the task could not run
                res = {"run": k, "rc": -1, "error": "%s: %s" % (type(e).__name__, e), "host": "?", "files": None}
            fut.release()
            if res["rc"] == 0:
                if not a.shared_dir:
                    write_run(a.out, k, res["files"])
                done += 1
            else:
                reason = res["error"].strip().splitlines()[-1] if res["error"].strip() else "exit %d" % res["rc"]
                errors.setdefault(k, []).append("attempt %d on %s: exit %d\n%s" % (attempt, res["host"], res["rc"], res["error"]))
                if attempt == 1:
                    progress.message("run %d (seed %d) failed on %s (%s); retrying" % (k, seeds[k], res["host"], reason))
                    f = submit(k, 2)
                    futures[f.key] = (k, 2)
                    ac.add(f)
                    continue
                progress.message("run %d (seed %d) failed twice, last on %s (%s): reported failed" % (k, seeds[k], res["host"], reason))
                failed[k] = reason
                done += 1
                clear_run(a.out, k)
                d = os.path.join(a.out, run_dir_name(k))
                os.makedirs(d, exist_ok=True)
                with open(os.path.join(d, "lgc-mc-error.txt"), "w") as f:
                    f.write("\n".join(errors[k]))
            progress.update(done, len(failed))
        progress.finish(done, len(failed))
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    wall = time.monotonic() - t0

    # The statistics: the local pool's own aggregation, over the gathered run directories.
    cmd = [a.bench, "montecarlo", a.scenario, "--runs", str(a.runs), "--out", a.out, "--aggregate", "--quiet"]
    for s in a.sets:
        cmd += ["--set", s]
    if failed:
        cmd += ["--failed", ",".join(str(k) for k in sorted(failed))]
    p = subprocess.run(cmd)
    if not a.quiet:
        sys.stderr.write("lgc-mc: %d runs on %s in %.1f s; %d retried, %d failed%s\n" % (
            a.runs, a.scheduler or "a LocalCluster of %d workers" % a.workers, wall,
            len(errors), len(failed), (": runs " + ", ".join(str(k) for k in sorted(failed))) if failed else ""))
    if p.returncode not in (0, 1):
        return p.returncode
    return 0 if not failed else 1


if __name__ == "__main__":
    try:
        sys.exit(main(sys.argv[1:]))
    except KeyboardInterrupt:
        sys.stderr.write("\nlgc-mc: interrupted; no montecarlo.json written\n")
        sys.exit(130)
