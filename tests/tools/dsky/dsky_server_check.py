"""lgc-dsky's pieces without a browser: the page's frames as keys.parse judges them, the bench's
stamp as sim/core/bus_stamp.hpp lays it out, and the server's refusals of bad arguments.

  dsky_server_check.py SOURCE_DIR
"""
import json
import os
import struct
import subprocess
import sys

src = sys.argv[1]
sys.path.insert(0, os.path.join(src, "tools", "lgc-dsky"))
import keys  # noqa: E402
import stamp  # noqa: E402

failures = []


def expect(cond, what):
    if not cond:
        failures.append(what)
        print(f"FAIL: {what}")


# Key codes: the contract's table (lcmtypes/dsky_keys_t.lcm), written out again here.
contract = {"0": 16, "VERB": 17, "RSET": 18, "KEY REL": 25, "+": 26, "-": 27, "ENTR": 28, "CLR": 30, "NOUN": 31}
contract.update({str(i): i for i in range(1, 10)})
for name, code in contract.items():
    expect(keys.parse(json.dumps({"type": "key", "key": name})) == ("key", code), f"key {name} -> {code}")
expect(len(keys.NAMES) == 19, "19 keys")
expect(keys.parse('{"type": "pro", "down": true}') == ("pro", True), "PRO down")
bad = {b"\x00": "binary", "x" * 300: "oversized", "{": "junk", "3": "junk", '{"type": "key", "key": "V"}': "unknown_key",
       '{"type": "key", "key": 17}': "unknown_key", '{"type": "key", "key": "PRO"}': "unknown_key",
       '{"type": "pro", "down": 1}': "junk", '{"type": "press"}': "junk", '{"key": "1"}': "junk"}
for frame, kind in bad.items():
    try:
        keys.parse(frame)
        expect(False, f"{frame!r} accepted")
    except keys.Refused as e:
        expect(e.kind == kind and str(e), f"{frame!r}: refused as {e.kind}, want {kind}")

# The stamp, byte by byte as bus_stamp.hpp documents it (big-endian run_id, frame, node,
# publisher, seq, crc, magic "LGCB"), and CRC-32's standard check value.
payload = b"123456789"
st = stamp.Stamp(run_id=0x0102030405060708, frame=0x1112, node=0x2122, publisher=0x3132, seq=0x41424344)
data = stamp.append(payload, st)
want_tail = bytes.fromhex("0102030405060708" "0000000000001112" "2122" "3132" "41424344" "cbf43926") + b"LGCB"
expect(data == payload + want_tail, f"stamp bytes {data[len(payload):].hex()}")
p, s = stamp.split(data)
expect(p == payload and s.run_id == st.run_id and s.frame == st.frame and s.seq == st.seq, "stamp read back")
expect(stamp.split(payload) == (payload, None), "no stamp: a datagram from outside the bench")
try:
    stamp.split(b"023456789" + want_tail)
    expect(False, "a changed payload byte passed the CRC")
except stamp.Corrupt:
    pass

# The server refuses bad arguments with the reason and a non-zero exit.
exe = os.path.join(src, "tools", "lgc-dsky", "lgc-dsky")
for args, words in ((["--log", "/nonexistent/run.lcmlog"], "no such file"), (["--url", "memq://"], "udpm"),
                    (["--log", exe, "--speed", "0"], "must be positive")):
    r = subprocess.run([exe, *args], capture_output=True, text=True, timeout=30)
    expect(r.returncode != 0 and words in r.stderr, f"lgc-dsky {' '.join(args)}: exit {r.returncode}, {r.stderr.strip()}")
r = subprocess.run([exe, "--log", exe, "--port", "0"], capture_output=True, text=True, timeout=30)
expect(r.returncode != 0 and "lgc-dsky" in r.stderr, f"a file that is no log: exit {r.returncode}, {r.stderr.strip()}")

if failures:
    print(f"dsky_server: {len(failures)} failed")
    sys.exit(1)
print("dsky_server: ok")
