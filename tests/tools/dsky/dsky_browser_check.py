"""The browser DSKY end to end, in Debian's chromium (headless, driven by its DevTools protocol):
a live run on udpm, lgc-dsky between it and the page, and a person's keys on the page.

  dsky_browser_check.py --build BUILD --src SRC --out ARTIFACTS --against fake

It keys V37 E 12 E (the keyboard for V37 E, the mouse for 12 E), answers P12's flashing display
with PRO, watches the ascent fly on the page, selects P20 when the computer is back in P00, and
reads N54 from the page's lit segments, judged against the truth: the fake's unrounded values
(against the real bench: dsky_bench_check.py, which reuses this check's pieces). The page's own
decoding of the relay words must agree with the bench's strings on every message, and with the
DSKY's documented encoding on words built here. Bad frames and a foreign page are refused and
counted, never forwarded; the replayed log is read-only. Screenshots go to ARTIFACTS.
Fails (exit 1) with the reason when anything, chromium included, cannot run: it never skips.
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import time
import urllib.request

from websockets.exceptions import InvalidStatus
from websockets.sync.client import connect

import cdp

SEGMENTS = {"": " ", "abcdef": "0", "bc": "1", "abdeg": "2", "abcdg": "3", "bcfg": "4", "acdfg": "5",
            "acdefg": "6", "abc": "7", "abcdefg": "8", "abcdfg": "9", "adg": "?", "hv": "+", "h": "-"}

# What the page shows, read off its lit segments and lamps (not off its decoder's variables).
READ_JS = """(() => {
  const f = (id) => [...document.getElementById(id).children].map(
      (svg) => [...svg.children].filter((p) => p.classList.contains('on')).map((p) => p.dataset.seg).sort().join(''));
  const out = {};
  for (const id of ['prog', 'verb', 'noun', 'r1', 'r2', 'r3']) out[id] = f(id);
  out.flash = document.getElementById('verb').classList.contains('flashing');
  out.lamps = [...document.querySelectorAll('.lamp.on')].map((l) => l.id.slice(2));
  out.t_s = window.dsky ? window.dsky.t_s : null;
  return out;
})()"""


class Failed(Exception):
    pass


class Display:
    def __init__(self, raw):
        self.raw = raw
        for k in ("prog", "verb", "noun", "r1", "r2", "r3"):
            try:
                setattr(self, k, "".join(SEGMENTS[s] for s in raw[k]))
            except KeyError as e:
                raise Failed(f"{k}: segments {e} are no character: {raw[k]}") from None
        self.flash = raw["flash"]
        self.lamps = raw["lamps"]
        self.t_s = raw["t_s"]

    def reg(self, k, scale):
        s = getattr(self, k)
        if not s[1:].strip().isdigit() or s[0] not in "+-":
            raise Failed(f"{k} shows {s!r}, no signed number")
        return int(s[1:]) / scale * (-1 if s[0] == "-" else 1)

    def __str__(self):
        return (f"t={self.t_s} PROG {self.prog} VERB {self.verb} NOUN {self.noun}{' (flashing)' if self.flash else ''}"
                f" R1 {self.r1} R2 {self.r2} R3 {self.r3} lamps {self.lamps}")


class Check:
    def __init__(self, args):
        self.args = args
        self.procs = []
        self.out = args.out
        os.makedirs(self.out, exist_ok=True)
        self.work = os.path.join(self.out, "work")
        os.makedirs(self.work, exist_ok=True)
        self.env = dict(os.environ, LGCB_PY_TYPES=os.path.join(args.build, "lcmtypes", "python"), PYTHONPATH=os.pathsep.join([os.path.join(args.build, "lcmtypes", "python"),
                                                                os.path.join(args.src, "tools", "lgc-dsky")]))
        self.py = os.path.join(args.src, ".venv", "bin", "python")
        self.port = random.Random(os.getpid()).randrange(7950, 8000)  # clear of the bench default (7667), Monte Carlo (7668..) and test_udpm (77xx, 78xx)
        self.url = f"udpm://239.255.76.67:{self.port}?ttl=0"
        self.keys_pressed = 0
        self.browser = None

    def start(self, name, cmd):
        log = open(os.path.join(self.work, name + ".log"), "w")
        p = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=self.env)
        p.name, p.log_path = name, log.name
        self.procs.append(p)
        return p

    def log_of(self, p):
        return open(p.log_path).read()

    def stop(self, p, timeout_s=20):
        if p.poll() is None:
            p.terminate()
            try:
                p.wait(timeout_s)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()

    def server(self, *source):
        port_file = os.path.join(self.work, "dsky.port")
        if os.path.exists(port_file):
            os.remove(port_file)
        p = self.start("lgc-dsky" + ("-replay" if "--log" in source else ""),
                       [os.path.join(self.args.src, "tools", "lgc-dsky", "lgc-dsky"), *source, "--port", "0",
                        "--port-file", port_file])
        for _ in range(200):
            if os.path.exists(port_file):
                return p, int(open(port_file).read())
            if p.poll() is not None:
                raise Failed(f"lgc-dsky exited {p.returncode}: {self.log_of(p)}")
            time.sleep(0.05)
        raise Failed(f"lgc-dsky did not start: {self.log_of(p)}")

    def read(self):
        return Display(self.page.eval(READ_JS))

    def wait(self, what, pred, timeout_s):
        t_end = time.monotonic() + timeout_s
        d = None
        while time.monotonic() < t_end:
            for p in self.procs:
                if p.poll() not in (None, 0) and p.name != "chromium":
                    raise Failed(f"{p.name} exited {p.returncode} while waiting for {what}: {self.log_of(p)[-3000:]}")
            d = self.read()
            if pred(d):
                print(f"dsky: {what}: {d}", flush=True)
                return d
            time.sleep(0.1)
        raise Failed(f"{what}: not seen in {timeout_s} s; the page shows {d}")

    def type(self, keys, by="keyboard"):
        names = {"v": "VERB", "n": "NOUN", "Enter": "ENTR"}
        for k in keys:
            if by == "keyboard":
                self.page.key(k)
            else:
                self.page.click(f'#keys button[data-key="{names.get(k, k)}"]')
            self.keys_pressed += 1
            time.sleep(0.15)

    # --- the publisher ----------------------------------------------------------------------------
    def start_publisher(self):
        if self.args.against == "fake":
            self.truth_path = os.path.join(self.work, "fake_truth.jsonl")
            self.log_path = os.path.join(self.work, "fake_display.lcmlog")
            self.pub = self.start("fake_lgc", [self.py, os.path.join(self.args.src, "tools", "lgc-dsky", "fake_lgc.py"),
                                               "--url", self.url, "--rate", "4", "--truth", self.truth_path,
                                               "--log", self.log_path, "--duration", "900"])
        else:
            raise Failed("--against bench is dsky_bench_check.py's (live bench runs, N54 against the truth)")

    # --- the steps ----------------------------------------------------------------------------------
    def run(self):
        self.start_publisher()
        srv, http_port = self.server("--url", self.url)
        self.browser = cdp.Browser(os.path.join(self.work, "chromium.log"))
        self.page = self.browser.page()
        base = f"http://127.0.0.1:{http_port}/"
        self.page.open(base)
        self.wait("the computer's display on the page", lambda d: d.prog == "00", 30)

        self.type(["v", "3", "7", "Enter"], by="keyboard")
        self.type(["1", "2", "Enter"], by="mouse")
        d = self.wait("P12 started, asking (V06 N76 flashing)", lambda d: d.prog == "12" and d.flash, 20)
        self.page.screenshot(os.path.join(self.out, "dsky_p12_asks.png"))
        self.page.key("p", hold_s=0.3)  # PRO, held 0.3 s
        self.ascent()
        self.page.screenshot(os.path.join(self.out, "dsky_ascent.png"))
        self.wait("P12 over (P00)", lambda d: d.prog == "00", 120)
        self.type(["v", "3", "7", "Enter", "2", "0", "Enter"], by="keyboard")
        self.n54()
        self.page.screenshot(os.path.join(self.out, "dsky_p20_n54.png"))
        self.decoding_agrees()
        self.encoding_table()
        self.bad_input(http_port)
        counts = self.publisher_counts(srv)
        self.replay()
        if self.page.console:
            raise Failed(f"the page threw: {self.page.console}")
        print(f"dsky: the computer received {counts['keys']} key strokes in {counts['messages']} messages "
              f"(pressed {self.keys_pressed}), no gap, no repeat")

    def ascent(self):
        d = self.wait("the ascent's monitor (V16 N62)", lambda d: d.prog == "12" and d.noun == "62" and not d.flash, 20)
        alts = [(d.t_s, d.reg("r3", 1))]
        while len(alts) < 4:
            time.sleep(1.0)
            d = self.read()
            if d.noun != "62":
                break
            alts.append((d.t_s, d.reg("r3", 1)))
        print(f"dsky: the ascent on the page, (t s, altitude ft): {alts}")
        if len(alts) < 3 or any(b[1] <= a[1] or b[0] <= a[0] for a, b in zip(alts, alts[1:])):
            raise Failed(f"the ascent does not climb on the page: {alts}")

    def n54(self):
        self.wait("P20 on N54", lambda d: d.prog == "20" and d.noun == "54" and d.r1.strip(), 30)
        truth = {}
        for _ in range(3):
            d = self.read()
            shown = (d.reg("r1", 100), d.reg("r2", 10), d.reg("r3", 100))
            for line in open(self.truth_path):
                rec = json.loads(line)
                truth[rec["t_s"]] = rec
            rec = truth.get(round(d.t_s, 2))
            if rec is None:
                raise Failed(f"the page's N54 at t = {d.t_s} s is no display the computer made")
            # The display rounds to its last digit: half of it is the most the two may differ.
            for v, name, half in zip(shown, ("range_nm", "range_rate_fps", "theta_deg"), (0.005, 0.05, 0.005)):
                if abs(v - rec[name]) > half + 1e-9:
                    raise Failed(f"N54 {name}: the page shows {v}, the truth at {d.t_s} s is {rec[name]}")
            print(f"dsky: N54 at t = {d.t_s:.2f} s: range {shown[0]} nm, range rate {shown[1]} fps, theta {shown[2]} deg "
                  f"(truth {rec['range_nm']:.4f}, {rec['range_rate_fps']:.3f}, {rec['theta_deg']:.4f})")
            time.sleep(0.7)

    def decoding_agrees(self):
        c = self.page.eval("window.dsky.check")
        print(f"dsky: the page's decoding against the bench's strings: {c}")
        if c["compared"] < 50 or c["mismatches"] or c["bad_codes"]:
            raise Failed(f"the page's decoding disagrees with the bench's strings: {c}")

    def encoding_table(self):
        """decode.js on words built from the DSKY's documented encoding (R-700 / Virtual AGC's
        table: rows by relay-word select, digit codes 0=21 1=3 2=25 3=27 4=15 5=30 6=28 7=19 8=29
        9=31), not from the fake's encoder."""
        code = {"0": 21, "1": 3, "2": 25, "3": 27, "4": 15, "5": 30, "6": 28, "7": 19, "8": 29, "9": 31}
        def w(row, left, right, sign=0):
            return (row << 11) | (sign << 10) | (code.get(left, 0) << 5) | code[right]

        rows = {11: w(11, "2", "0"), 10: w(10, "0", "6"), 9: w(9, "5", "4"), 8: w(8, " ", "1"),
                7: w(7, "2", "3", 0), 6: w(6, "4", "5", 1),  # R1 -12345: the minus relay alone
                5: w(5, "2", "3", 1), 4: w(4, "4", "5", 0), 3: w(3, "6", "1"),  # R2 +23456, R3's first digit
                2: w(2, "7", "8", 0), 1: w(1, "9", "0", 1),  # R3 -17890
                12: (12 << 11) | (1 << 8) | (1 << 4)}  # row 12: PROG (bit 9), ALT (bit 5)
        relay = [rows[k] for k in range(1, 13)]
        got = self.page.eval(f"decodeDisplay({json.dumps(relay)}, {(1 << 1) | (1 << 6)})")
        want = {"prog": "20", "verb": "06", "noun": "54", "r1": "-12345", "r2": "+23456", "r3": "-17890",
                "prog_lamp": True, "alt": True, "vel": False, "comp_acty": True, "opr_err": True, "flash": False}
        bad = {k: (got[k], v) for k, v in want.items() if got[k] != v}
        if bad:
            raise Failed(f"decode.js against the documented encoding (got, want): {bad}")
        print("dsky: decode.js reads the documented encoding (V06 N54 in P20, -12345 +23456 -17890, PROG and ALT lamps)")

    def bad_input(self, http_port):
        js = """new Promise((done) => {
          const ws = new WebSocket(`ws://${location.host}/ws`);
          const got = [];
          ws.onmessage = (e) => { const m = JSON.parse(e.data); if (m.type === 'refused') got.push(m.kind);
                                  if (got.length === 6) { ws.close(); done(got); } };
          ws.onopen = () => { for (const f of ['{"type": "key", "key": "ABORT"}', 'not json', '[1, 2]',
              '{"type": "key", "key": "PRO"}', '{"type": "pro", "down": "yes"}']) ws.send(f);
              ws.send(new Uint8Array([1, 2, 3])); };
          setTimeout(() => done(got), 5000);
        })"""
        kinds = self.page.eval(js)
        want = ["unknown_key", "junk", "junk", "unknown_key", "junk", "binary"]
        if kinds != want:
            raise Failed(f"bad frames from the page: refused {kinds}, want {want}")
        try:
            with connect(f"ws://127.0.0.1:{http_port}/ws", origin="http://elsewhere.example", open_timeout=5):
                raise Failed("a WebSocket from another origin was accepted")
        except InvalidStatus as e:
            if e.response.status_code != 403:
                raise Failed(f"another origin: HTTP {e.response.status_code}, want 403") from None
        with urllib.request.urlopen(f"http://127.0.0.1:{http_port}/status", timeout=5) as r:
            st = json.load(r)
        refused = st["refused"]
        if refused.get("unknown_key") != 2 or refused.get("junk") != 3 or refused.get("binary") != 1 or refused.get("origin") != 1:
            raise Failed(f"the server's refusal counts: {refused}")
        print(f"dsky: bad input refused and counted: {refused}")

    def publisher_counts(self, srv):
        self.stop(self.pub)
        self.stop(srv)
        line = [l for l in self.log_of(self.pub).splitlines() if l.startswith("fake_lgc: {")]
        if not line:
            raise Failed(f"the fake computer printed no counts: {self.log_of(self.pub)[-2000:]}")
        counts = json.loads(line[-1].split(": ", 1)[1])
        # Every key pressed reached the computer once; nothing refused did; PRO as its two edges.
        if counts["keys"] != self.keys_pressed or counts["messages"] != self.keys_pressed + 2 \
                or counts["seq_gaps"] or counts["seq_repeats"] or counts["undecodable"]:
            raise Failed(f"the computer's key counts {counts}, pressed {self.keys_pressed} keys and PRO once")
        return counts

    def replay(self):
        import lcm
        n_log = sum(1 for ev in lcm.EventLog(self.log_path, "r") if ev.channel == "LEM_DSKY_DISPLAY")
        srv, http_port = self.server("--log", self.log_path, "--speed", "200")
        self.page.open(f"http://127.0.0.1:{http_port}/")
        t_end = time.monotonic() + 60
        while time.monotonic() < t_end:
            st = self.page.eval("window.dsky.status")
            if st and st.get("done"):
                break
            time.sleep(0.2)
        else:
            raise Failed("the replay did not end in 60 s")
        c = self.page.eval("window.dsky.check")
        if c["compared"] != n_log or c["mismatches"] or c["bad_codes"]:
            raise Failed(f"replay: the page decoded {c} of the log's {n_log} display messages")
        self.page.key("v")
        time.sleep(0.5)
        refused = self.page.eval("window.dsky.refused.map((r) => r.reason)")
        if not refused or "read-only" not in refused[-1]:
            raise Failed(f"replay: a key was not refused: {refused}")
        print(f"dsky: replay: all {n_log} display messages of the log decoded as the bench decoded them; "
              f"a key refused: {refused[-1]}")
        self.stop(srv)

    def close(self):
        if self.browser:
            self.browser.close()
        for p in self.procs:
            self.stop(p, 5)


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--build", required=True)
    p.add_argument("--src", required=True)
    p.add_argument("--out", required=True, help="artifacts: screenshots and the processes' logs")
    p.add_argument("--against", choices=("fake",), default="fake")
    args = p.parse_args()
    check = Check(args)
    try:
        check.run()
    except (Failed, cdp.BrowserError, OSError) as e:
        print(f"FAIL: {e}", file=sys.stderr)
        print(f"(logs in {check.work})", file=sys.stderr)
        return 1
    finally:
        check.close()
    print(f"dsky_browser: ok (screenshots in {args.out})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
