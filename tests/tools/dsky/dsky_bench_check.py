"""The browser DSKY against the real bench: Debian's chromium (headless, its DevTools protocol)
on lgc-dsky's page, following live paced udpm runs of lgc-bench with PINBALL in the LGC.

  dsky_bench_check.py --build BUILD --src SRC --out ARTIFACTS

Two runs, each short enough for a ctest at --realtime 2:
 1. the ascent (scenarios/r446/fig6_8.yaml with PINBALL, P12 waiting for V37 and asking its go):
    V37 E on the keyboard, 12 E with the mouse, PROG 12; the go (V99 N33 flashing) answered with
    PRO on the page; V16 N62 E, the altitude in R3 read off the page's lit segments rises at each
    of 4 readings two sim seconds apart;
 2. the rendezvous (scenarios/r446/p20_standard_ascent.yaml with PINBALL, P20 waiting for V37):
    V37 E 20 E, V16 N54 E, N54 read off the lit segments three times and judged against the two
    vehicles' truth in the run's log at the time the LGC's state was valid (tolerances in
    N54_TOL); the page's decoding agreed with the bench's strings on every message, the run's log
    holds exactly the keys pressed, and the run's own log replays through the page read-only.
Screenshots go to ARTIFACTS (dsky_p12_asks.png, dsky_ascent.png, dsky_p20_n54.png). Fails with
the reason when anything, chromium included, cannot run: it never skips.
"""
import argparse
import json
import os
import random
import sys
import time

import cdp
from dsky_browser_check import Check, Failed
from n54_truth import RunLog

# The LGC's load for the rendezvous run (scenarios/r446/p20_standard_ascent.yaml lem.lgc.load).
# The run's truth LEM is put there too (the scenario's truth carries Fig. 7.27's injection errors,
# 4170 ft and 10 fps, which P20's marks would remove only from 60 s on): the LGC then knows both
# states exactly at t = 0, and what it shows later differs from the truth only by its own
# navigation (SERVICER's coasting integration, the CSM's Kepler in fixed point) and the display.
LEM_LOAD_R = [-1187219.239973, -1293480.038290, -67448.258880]
LEM_LOAD_V = [1251.684043, -1156.223008, -60.291018]

# N54 against the truth, per component: the display's last digit (DSPDECVN truncates toward zero:
# up to one digit) plus one conversion count (the SF constant's LSB), plus what the LGC's
# navigation may have drifted in the run's 50 s: at most 30 m (100 ft) in the relative position,
# well above SERVICER's average-G error over 25 steps and the fixed-point Kepler's (metres) and
# the word quantization (1/16 m in RN, 0.5 m in RCSM); and 0.03 m/s (0.1 fps) in the relative
# velocity. 30 m is 0.016 nm of range; of range rate it is 0.03 m/s plus the line of sight turned
# by 30 m / 300 km = 1e-4 rad times the 276 m/s relative speed (0.03 m/s): 0.2 fps; of theta
# 1e-4 rad = 0.006 deg, plus ARCSIN's 0.01 deg (tests/lgc/test_pinball_keys.cpp N54).
N54_TOL = {"range_nm": 0.01 + 0.001 + 0.016, "range_rate_fps": 0.1 + 0.01 + 0.2, "theta_deg": 0.01 + 0.001 + 0.016}
# The display at page time T shows values MONDO formed at most 1 s (V16's period) and 0.3 s (its
# job and DSPOUT's 11 rows) before T, from SERVICER's state valid at PIPTIME, at most one
# SERVICER period (2 s) before that: PIPTIME is in [T - 3.5 s, T]. The candidates are the
# PIPTIMEs the LGC downlinked from T - 3.5 s to T + 1.5 s (the downlink goes once a second: a
# PIPTIME that became valid after the last list before T is first in the next one). They are
# 2 s apart, 0.19 nm apart in range at 580 fps: at most one can fit the tolerance, and one must.
STALE_S = 3.5
DOWNLINK_LAG_S = 1.5


def number(d, reg):
    """A register as a signed number in its last digit's units, None if it shows none yet."""
    try:
        return d.reg(reg, 1)
    except Failed:
        return None


class BenchCheck(Check):
    def __init__(self, args):
        super().__init__(args)
        # Clear of dsky_browser_against_fake (7950..7999) and dsky_crew_and_outside_keys_in_one_run (7900..7924).
        self.port = random.Random(os.getpid()).randrange(7925, 7950)
        self.url = f"udpm://239.255.76.67:{self.port}?ttl=0"
        self.bench = os.path.join(args.build, "bin", "lgc-bench")

    def start_bench(self, name, scenario, duration_s, sets):
        out = os.path.join(self.work, name)
        cmd = [self.bench, "run", os.path.join(self.args.src, "scenarios", "r446", scenario), "--transport", "udpm",
               "--realtime", "2", "--out", out, "--quiet", "--set", f"bus.udpm_url={self.url}",
               "--set", f"duration_s={duration_s}", "--set", "lem.lgc.bus.dsky=true"]
        for s in sets:
            cmd += ["--set", s]
        p = self.start(name, cmd)
        p.out_dir = out
        return p

    def follow(self, name, scenario, duration_s, sets):
        """lgc-dsky on the URL, the page on it, then the run (the page sees it from its start)."""
        srv, http_port = self.server("--url", self.url)
        self.page.open(f"http://127.0.0.1:{http_port}/")
        run = self.start_bench(name, scenario, duration_s, sets)
        self.wait(f"{name}: the computer's display on the page", lambda d: d.prog == "00" and d.t_s is not None, 40)
        return srv, run

    def finish(self, run, srv, timeout_s=90):
        try:
            rc = run.wait(timeout_s)
        except Exception:
            raise Failed(f"{run.name}: the run did not end in {timeout_s} s") from None
        if rc != 0:
            raise Failed(f"{run.name}: lgc-bench exited {rc}: {self.log_of(run)[-3000:]}")
        self.stop(srv)
        self.procs = [p for p in self.procs if p not in (run, srv)]  # ended as they should

    def stable(self):
        """The page's display once two readings 0.25 s apart (0.5 s of sim) agree: a V16 refresh
        writes its 11 rows over 0.22 s of sim, so a reading in between could mix two."""
        a = self.read()
        while True:
            time.sleep(0.25)
            b = self.read()
            if (a.r1, a.r2, a.r3, a.noun) == (b.r1, b.r2, b.r3, b.noun):
                return b
            a = b

    # --- 1. the ascent ------------------------------------------------------------------------------
    def ascent(self):
        srv, run = self.follow("ascent", "fig6_8.yaml", 45.0,
                               ["lem.lgc.programs=[servicer, pinball, p12]", "lem.lgc.dsky.v37=[p12]",
                                "lem.lgc.dsky.p12_go_no_go=true"])
        self.type(["v", "3", "7", "Enter"], by="keyboard")
        self.type(["1", "2", "Enter"], by="mouse")
        self.wait("P12 started by the page's keys (PROG 12)", lambda d: d.prog == "12", 10)
        self.wait("P12 asks the go (V99 N33 flashing)", lambda d: d.prog == "12" and d.verb == "99" and d.noun == "33"
                  and d.flash, 20)
        self.page.screenshot(os.path.join(self.out, "dsky_p12_asks.png"))
        self.page.key("p", hold_s=0.3)  # PRO on the page, held 0.3 s
        self.wait("the go taken (no flashing request)", lambda d: not d.flash, 10)
        self.type(["v", "1", "6", "n", "6", "2", "Enter"], by="keyboard")
        self.wait("V16 N62 monitoring", lambda d: d.verb == "16" and d.noun == "62" and not d.flash, 10)
        # Lift-off at the ignition time (20 s): wait until the page shows the LEM off the pad.
        self.wait("the ascent under way (altitude above 50 ft)", lambda d: d.noun == "62" and (number(d, "r3") or 0) > 50, 30)
        alts = []
        while len(alts) < 4:
            d = self.stable()
            if d.noun != "62" or d.prog != "12":
                raise Failed(f"the ascent's monitor went away: {d}")
            alts.append((d.t_s, d.reg("r1", 10), d.reg("r2", 10), d.reg("r3", 1)))
            time.sleep(1.0)  # 2 s of sim: two V16 refreshes
        print(f"dsky: the ascent on the page, (t s, speed fps, altitude rate fps, altitude ft): {alts}")
        if any(b[3] <= a[3] or b[0] <= a[0] for a, b in zip(alts, alts[1:])):
            raise Failed(f"the ascent does not climb on the page: {alts}")
        if any(a[2] <= 0 for a in alts):
            raise Failed(f"the altitude rate on the page is not positive while climbing: {alts}")
        self.page.screenshot(os.path.join(self.out, "dsky_ascent.png"))
        self.finish(run, srv)
        self.keys_match(run, "V37E12EV16N62E", pro_presses=1)

    # --- 2. the rendezvous --------------------------------------------------------------------------
    def rendezvous(self):
        srv, run = self.follow("p20", "p20_standard_ascent.yaml", 50.0,
                               ["lem.lgc.programs=[servicer, pinball, p20]", "lem.lgc.dsky.v37=[p20]",
                                f"sim.lem.state.r_mci_m={LEM_LOAD_R}", f"sim.lem.state.v_mci_mps={LEM_LOAD_V}",
                                "log.periodic_every_n_frames=10"])
        self.type(["v", "3", "7", "Enter", "2", "0", "Enter"], by="keyboard")
        self.wait("P20 started by the page's keys (PROG 20)", lambda d: d.prog == "20", 10)
        self.type(["v", "1", "6", "n", "5", "4", "Enter"], by="mouse")
        self.wait("V16 N54 monitoring in P20", lambda d: d.prog == "20" and d.verb == "16" and d.noun == "54"
                  and d.r1.strip() and d.r3.strip(), 10)
        readings = []
        for i in range(3):
            time.sleep(1.5)
            d = self.stable()
            readings.append((d.t_s, d.reg("r1", 100), d.reg("r2", 10), d.reg("r3", 100), str(d)))
            if i == 1:
                self.page.screenshot(os.path.join(self.out, "dsky_p20_n54.png"))
        self.decoding_agrees()
        self.finish(run, srv)
        self.keys_match(run, "V37E20EV16N54E", pro_presses=0)
        self.judge_n54(run, readings)
        self.log_path = os.path.join(run.out_dir, "run.lcmlog")
        self.replay()

    def judge_n54(self, run, readings):
        log = RunLog(os.path.join(run.out_dir, "run.lcmlog"), os.path.join(self.args.build, "lcmtypes", "python"))
        worst = {k: 0.0 for k in N54_TOL}
        for t_s, rng, rdot, theta, shown in readings:
            cands = [tp for tp in log.piptimes_between(t_s - STALE_S, t_s + DOWNLINK_LAG_S) if t_s - STALE_S <= tp <= t_s]
            if not cands:
                raise Failed(f"no PIPTIME in [{t_s - STALE_S:.2f}, {t_s:.2f}] s downlinked by {t_s + DOWNLINK_LAG_S:.2f} s")
            page = {"range_nm": rng, "range_rate_fps": rdot, "theta_deg": theta}
            fits = []
            for tp in cands:
                truth = log.n54(tp)
                diff = {k: page[k] - truth[k] for k in page}
                if all(abs(diff[k]) <= N54_TOL[k] for k in page):
                    fits.append((tp, truth, diff))
            if len(fits) != 1:
                raise Failed(f"N54 on the page ({shown}) fits {len(fits)} of the truth at the LGC's PIPTIMEs {cands}: "
                             + "; ".join(f"t={tp:.2f} {log.n54(tp)}" for tp in cands))
            tp, truth, diff = fits[0]
            for k in worst:
                worst[k] = max(worst[k], abs(diff[k]))
            print(f"dsky: N54 on the page at t = {t_s:.2f} s: {rng:.2f} nm, {rdot:.1f} fps, {theta:.2f} deg; "
                  f"truth at PIPTIME {tp:.2f} s: {truth['range_nm']:.4f} nm, {truth['range_rate_fps']:.3f} fps, "
                  f"{truth['theta_deg']:.4f} deg (page - truth: {diff['range_nm']:+.4f} nm, "
                  f"{diff['range_rate_fps']:+.3f} fps, {diff['theta_deg']:+.4f} deg)")
        print(f"dsky: N54 page - truth, worst of 3: {worst}, within {N54_TOL}")

    def keys_match(self, run, keys, pro_presses):
        """The run's log holds the keys pressed on the page, in order, in one seq numbering from 1."""
        sys.path.insert(0, os.path.join(self.args.build, "lcmtypes", "python"))
        import lcm
        from lgcb import dsky_keys_t
        code = {"V": 17, "N": 31, "E": 28, "0": 16, **{str(i): i for i in range(1, 10)}}
        msgs = [dsky_keys_t.decode(ev.data) for ev in lcm.EventLog(os.path.join(run.out_dir, "run.lcmlog"), "r")
                if ev.channel == "LEM_DSKY_KEYS"]
        got = [k for m in msgs for k in list(m.key)[:m.n_keys]]
        want = [code[c] for c in keys]
        edges = sum(1 for a, b in zip([False] + [m.pro for m in msgs], [m.pro for m in msgs]) if b and not a)
        if got != want or [m.seq for m in msgs] != list(range(1, len(msgs) + 1)) or edges != pro_presses:
            raise Failed(f"{run.name}: LEM_DSKY_KEYS in the log: keys {got}, seq {[m.seq for m in msgs]}, "
                         f"PRO presses {edges}; pressed {want} and PRO {pro_presses} times")
        print(f"dsky: {run.name}: the run's log holds the {len(want)} keys pressed, seq 1-{len(msgs)}, "
              f"PRO pressed {edges} times")

    def run(self):
        self.browser = cdp.Browser(os.path.join(self.work, "chromium.log"))
        self.page = self.browser.page()
        self.ascent()
        self.rendezvous()
        if self.page.console:
            raise Failed(f"the page threw: {self.page.console}")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build", required=True)
    p.add_argument("--src", required=True)
    p.add_argument("--out", required=True, help="artifacts: screenshots and the processes' logs")
    args = p.parse_args()
    args.against = "bench"
    check = BenchCheck(args)
    t0 = time.monotonic()
    try:
        check.run()
    except (Failed, cdp.BrowserError, OSError, ValueError) as e:
        print(f"FAIL: {e}", file=sys.stderr)
        print(f"(logs in {check.work})", file=sys.stderr)
        return 1
    finally:
        check.close()
    print(f"dsky_bench: ok in {time.monotonic() - t0:.0f} s (screenshots in {args.out})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
