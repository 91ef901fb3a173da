"""Keys from outside a live udpm run reach its lockstep: lgc-dsky follows a paced bench run by its
frame clock, a WebSocket client presses V 3 7 E and PRO, and the run's log holds them on
LEM_DSKY_KEYS as the run's own messages (the gateway's: seq 1.., its frames, t_ns its frame's),
in the order pressed, with no bus fault on the channel. Nothing refused reaches the log.

  dsky_gateway_check.py BUILD_DIR SOURCE_DIR WORK_DIR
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
from lgcb import dsky_keys_t  # noqa: E402

env = dict(os.environ, LGCB_PY_TYPES=types)
port = random.Random(os.getpid() + 1).randrange(7900, 7950)  # clear of the bench tests (77xx, 78xx) and dsky_browser (7950..)
url = f"udpm://239.255.76.67:{port}?ttl=0"
procs = []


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
bench = start("bench", [os.path.join(build, "bin", "lgc-bench"), "run", os.path.join(src, "scenarios", "default.yaml"),
                        "--set", "duration_s=40", "--transport", "udpm", "--realtime", "4", "--set",
                        f"bus.udpm_url={url}", "--out", os.path.join(work, "run"), "--quiet"])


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
print(f"dsky_gateway: lgc-dsky follows run {run}")

pressed = [("key", "VERB"), ("key", "3"), ("key", "7"), ("key", "ENTR"), ("pro", True), ("pro", False)]
with connect(f"ws://{http}/ws") as ws:
    ws.send('{"type": "key", "key": "ABORT"}')  # refused: must not reach the log
    for kind, v in pressed:
        ws.send(json.dumps({"type": "key", "key": v} if kind == "key" else {"type": "pro", "down": v}))
        time.sleep(0.3)
if bench.wait(120) != 0:
    fail(f"the bench run exited {bench.returncode}")
srv.terminate()
srv.wait(10)

codes = {"VERB": 17, "3": 3, "7": 7, "ENTR": 28}
want = [([codes[v]], False) if k == "key" else ([], v) for k, v in pressed]
got, msgs = [], []
for ev in lcm.EventLog(os.path.join(work, "run", "run.lcmlog"), "r"):
    if ev.channel == "LEM_DSKY_KEYS":
        m = dsky_keys_t.decode(ev.data)
        msgs.append(m)
        got.append((list(m.key), m.pro))
if got != want:
    fail(f"LEM_DSKY_KEYS in the log: {got}, pressed {want}")
if [m.seq for m in msgs] != list(range(1, len(want) + 1)):
    fail(f"the gateway's seq: {[m.seq for m in msgs]}")
if any(m.t_ns != m.frame * 10_000_000 for m in msgs) or any(b.frame < a.frame for a, b in zip(msgs, msgs[1:])):
    fail(f"the gateway's frames and times: {[(m.frame, m.t_ns) for m in msgs]}")
summary = json.load(open(os.path.join(work, "run", "summary.json")))
faults = summary.get("bus", {}).get("faults", {})
if "LEM_DSKY_KEYS" in faults:
    fail(f"bus faults on LEM_DSKY_KEYS: {faults['LEM_DSKY_KEYS']}")
print(f"dsky_gateway: {len(msgs)} messages in the run's log at frames {[m.frame for m in msgs]}, as pressed; "
      f"no bus fault on LEM_DSKY_KEYS")
print("dsky_gateway: ok")
