"""The crew's scripted DSKY keys and a person's keys from outside, in one live run: a paced udpm
bench run of scenarios/default.yaml with PINBALL, whose crew keys V06 N36 E at 2 s and V06 N20 E
at 40 s, while lgc-dsky follows the run and a WebSocket client presses V 0 6 N 6 5 E in between.
Every key reaches the computer: the run's log holds the crew's and the outside keys on
LEM_DSKY_KEYS in one seq numbering (1, 2, ... with no gap or repeat, each message at its frame's
t_ns), and the display went through N36, N65 and N20 in that order, without OPR ERR (a key the
computer dropped as a repeat would leave a digit without its verb: OPR ERR, and the noun never
shown). Nothing refused (a key no DSKY has) reaches the log; no bus fault on the channel.

  dsky_crew_keys_check.py BUILD_DIR SOURCE_DIR WORK_DIR
"""
import json
import os
import random
import shutil
import subprocess
import sys
import time
import urllib.request

import lcm
from websockets.sync.client import connect

build, src, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
types = os.path.join(build, "lcmtypes", "python")
sys.path.insert(0, types)
from lgcb import dsky_display_t, dsky_keys_t  # noqa: E402

env = dict(os.environ, LGCB_PY_TYPES=types)
# Clear of the bench tests (77xx, 78xx), dsky_browser_against_bench (7925..7949) and _fake (7950..).
port = random.Random(os.getpid() + 1).randrange(7900, 7925)
url = f"udpm://239.255.76.67:{port}?ttl=0"
procs = []
CREW = [(2.0, "V06N36E"), (40.0, "V06N20E")]
OUTSIDE = ["VERB", "0", "6", "NOUN", "6", "5", "ENTR"]


def start(name, cmd):
    p = subprocess.Popen(cmd, stdout=open(os.path.join(work, name + ".log"), "w"), stderr=subprocess.STDOUT, env=env)
    procs.append(p)
    return p


def fail(why):
    for p in procs:
        if p.poll() is None:
            p.terminate()
            p.wait(10)
    for name in ("lgc-dsky", "bench"):
        path = os.path.join(work, name + ".log")
        if os.path.exists(path):
            print(f"--- {name}:\n{open(path).read()[-3000:]}")
    print(f"FAIL: {why}")
    sys.exit(1)


port_file = os.path.join(work, "dsky.port")
srv = start("lgc-dsky", [os.path.join(src, "tools", "lgc-dsky", "lgc-dsky"), "--url", url, "--port", "0",
                         "--port-file", port_file])
for _ in range(200):
    if os.path.exists(port_file):
        break
    time.sleep(0.05)
else:
    fail("lgc-dsky did not start")
http = f"127.0.0.1:{int(open(port_file).read())}"
crew = "[" + ", ".join(f"{{button: keys, cue: time, at_s: {t}, keys: {k}}}" for t, k in CREW) + "]"
bench = start("bench", [os.path.join(build, "bin", "lgc-bench"), "run", os.path.join(src, "scenarios", "default.yaml"),
                        "--set", "duration_s=50", "--transport", "udpm", "--realtime", "4", "--set",
                        f"bus.udpm_url={url}", "--set", "lem.lgc.programs=[servicer, pinball]",
                        "--set", "lem.lgc.bus.dsky=true", "--set", f"crew={crew}",
                        "--out", os.path.join(work, "run"), "--quiet"])


def status():
    with urllib.request.urlopen(f"http://{http}/status", timeout=5) as r:
        return json.load(r)


t_end = time.monotonic() + 30
while time.monotonic() < t_end and status()["run"] in (None, "unstamped"):
    if bench.poll() is not None:
        fail(f"the bench run ended ({bench.returncode}) before lgc-dsky followed it")
    time.sleep(0.1)
run = status()["run"]
if run in (None, "unstamped"):
    fail(f"lgc-dsky did not follow the bench run: {status()}")
print(f"dsky_crew_keys: lgc-dsky follows run {run}")
# After the crew's first keys (2 s of sim, 0.5 s at 4x) and their display, well before the second.
time.sleep(2.5)
with connect(f"ws://{http}/ws") as ws:
    ws.send('{"type": "key", "key": "ABORT"}')  # refused: must not reach the log
    for k in OUTSIDE:
        ws.send(json.dumps({"type": "key", "key": k}))
        time.sleep(0.3)
if bench.wait(120) != 0:
    fail(f"the bench run exited {bench.returncode}")
srv.terminate()
srv.wait(10)

codes = {"VERB": 17, "NOUN": 31, "ENTR": 28, "V": 17, "N": 31, "E": 28, "0": 16, **{str(i): i for i in range(1, 10)}}
msgs, shown = [], []
for ev in lcm.EventLog(os.path.join(work, "run", "run.lcmlog"), "r"):
    if ev.channel == "LEM_DSKY_KEYS":
        msgs.append(dsky_keys_t.decode(ev.data))
    elif ev.channel == "LEM_DSKY_DISPLAY":
        d = dsky_display_t.decode(ev.data)
        shown.append((d.t_ns / 1e9, d.verb, d.noun, d.opr_err))
got = [k for m in msgs for k in list(m.key)[:m.n_keys]]
want = [codes[c] for c in CREW[0][1]] + [codes[c] for c in OUTSIDE] + [codes[c] for c in CREW[1][1]]
if got != want:
    fail(f"LEM_DSKY_KEYS in the log: {got}, want the crew's, the outside's, the crew's: {want}")
if [m.seq for m in msgs] != list(range(1, len(msgs) + 1)):
    fail(f"one seq numbering on LEM_DSKY_KEYS: {[m.seq for m in msgs]}")
if any(m.t_ns != m.frame * 10_000_000 for m in msgs) or any(b.frame < a.frame for a, b in zip(msgs, msgs[1:])):
    fail(f"the messages' frames and times: {[(m.frame, m.t_ns) for m in msgs]}")
if any(opr for _, _, _, opr in shown):
    fail(f"OPR ERR lit at {[t for t, _, _, opr in shown if opr][:5]} s: a key was lost or out of order")
order = []
for _, verb, noun, _ in shown:
    if verb == "06" and noun in ("36", "65", "20") and (not order or order[-1] != noun):
        order.append(noun)
if order != ["36", "65", "20"]:
    fail(f"the display's nouns in order: {order}, want 36 (crew), 65 (outside), 20 (crew)")
summary = json.load(open(os.path.join(work, "run", "summary.json")))
faults = summary.get("bus", {}).get("faults", {})
if "LEM_DSKY_KEYS" in faults:
    fail(f"bus faults on LEM_DSKY_KEYS: {faults['LEM_DSKY_KEYS']}")
print(f"dsky_crew_keys: {len(msgs)} messages, seq 1-{len(msgs)}, at frames {[m.frame for m in msgs]}: the crew's "
      f"{len(CREW[0][1])} keys, the outside's {len(OUTSIDE)}, the crew's {len(CREW[1][1])}; the display showed "
      f"N36, N65, N20 in turn, no OPR ERR; no bus fault on LEM_DSKY_KEYS")
print("dsky_crew_keys: ok")
