"""A stand-in for the LGC's side of the DSKY contract (lcmtypes/dsky_keys_t.lcm, dsky_display_t.lcm),
for testing lgc-dsky before and beside the bench: a test fixture, not a computer.

It reads LEM_DSKY_KEYS on a udpm URL and publishes LEM_DSKY_DISPLAY as the bus adapter does (every
frame in which something changed, once a second otherwise), with relay words in the DSKY's encoding,
channel 11 and the decoded strings, stamped as a bench run's datagrams are (a run id of its own).
It knows a few verbs the way PINBALL answers them: V37 E nn E changes program, V06/V16 with
N54/N62, V35 the lamp test; any other verb or noun, or a third digit, lights OPR ERR until RSET.
Its programs are canned: P12 asks V06 N76 (flashing) until PRO, then flies a made-up ascent on
V16 N62 (velocity, altitude rate, altitude) and ends in P00; P20 shows V06 N54 flashing (range,
range rate, theta) from a made-up closing. Each N54 it shows goes to --truth as JSON lines, the
values before rounding, so a test can judge what a page displayed.

  fake_lgc.py --url udpm://239.255.76.67:PORT?ttl=0 [--rate X] [--truth FILE] [--log FILE] [--duration S]
"""
import argparse
import json
import math
import random
import signal
import sys
import time

import lcm

import stamp
from lgcb import dsky_display_t, dsky_keys_t

FRAME_NS = 10_000_000
CODE = {" ": 0, "0": 21, "1": 3, "2": 25, "3": 27, "4": 15, "5": 30, "6": 28, "7": 19, "8": 29, "9": 31}
KEY = {16: "0", **{i: str(i) for i in range(1, 10)}, 17: "VERB", 18: "RSET", 25: "KEY REL", 26: "+", 27: "-",
       28: "ENTR", 30: "CLR", 31: "NOUN"}
ASCENT_S = 60.0  # the canned ascent's length [s of sim time]


def relay_words(prog, verb, noun, r1, r2, r3, lamps12):
    """The channel-10 rows (relay[k] = row k+1) that show these strings; signs '+', '-' or ' '."""
    def word(row, left=" ", right=" ", sign=False):
        return (row << 11) | (int(sign) << 10) | (CODE[left] << 5) | CODE[right]

    rows = {11: word(11, prog[0], prog[1]), 10: word(10, verb[0], verb[1]), 9: word(9, noun[0], noun[1]),
            8: word(8, " ", r1[1]), 7: word(7, r1[2], r1[3], r1[0] == "+"), 6: word(6, r1[4], r1[5], r1[0] == "-"),
            5: word(5, r2[1], r2[2], r2[0] == "+"), 4: word(4, r2[3], r2[4], r2[0] == "-"),
            3: word(3, r2[5], r3[1]), 2: word(2, r3[2], r3[3], r3[0] == "+"), 1: word(1, r3[4], r3[5], r3[0] == "-"),
            12: (12 << 11) | lamps12}
    return [rows[k] for k in range(1, 13)]


def reg(value, scale):
    """A register: sign and 5 digits of round(value * scale), saturated at 99999."""
    n = min(99999, int(round(abs(value) * scale)))
    return ("-" if value < 0 else "+") + f"{n:05d}"


class FakeLgc:
    def __init__(self, args):
        self.lc = lcm.LCM(args.url)
        self.lc.subscribe("LEM_DSKY_KEYS", self.on_keys)
        self.rate = args.rate
        self.truth = open(args.truth, "w") if args.truth else None
        # Its display as a bench log holds it: event stamps in sim time, payloads unstamped.
        self.log = lcm.EventLog(args.log, "w", overwrite=True) if args.log else None
        self.run_id = random.getrandbits(64)
        self.prog, self.verb, self.noun = "00", "  ", "  "
        self.regs = ["      "] * 3
        self.flash = self.opr_err = self.key_rel = False
        self.entry = None          # the field digits go to: "verb", "noun", or None
        self.want_program = False  # V37 E seen: the noun field takes the program number
        self.pro = False
        self.p12_step = None       # "n76" (asks), "ascent" from its start time
        self.t_ascent0 = self.t_p20 = 0.0
        self.comp_acty_until = 0.0
        self.seq_seen = 0
        self.counts = {"messages": 0, "keys": 0, "seq_gaps": 0, "seq_repeats": 0, "undecodable": 0}
        self.t_s = 0.0
        self.last_pub = None
        self.last_pub_t = -1.0

    # --- keys -----------------------------------------------------------------------------------
    def on_keys(self, _channel, data):
        try:
            payload, _ = stamp.split(data)
            m = dsky_keys_t.decode(payload)
        except Exception as e:  # a fixture counts what it cannot read and goes on
            self.counts["undecodable"] += 1
            print(f"fake_lgc: undecodable LEM_DSKY_KEYS: {e}", file=sys.stderr)
            return
        self.counts["messages"] += 1
        if m.seq <= self.seq_seen:
            self.counts["seq_repeats"] += 1
        elif m.seq != self.seq_seen + 1:
            self.counts["seq_gaps"] += 1
        self.seq_seen = max(self.seq_seen, m.seq)
        for code in m.key:
            self.counts["keys"] += 1
            self.key(KEY.get(code))
        if m.pro and not self.pro:
            self.proceed()
        self.pro = m.pro

    def key(self, name):
        self.comp_acty_until = self.t_s + 0.2
        if name is None:
            self.opr_err = True
        elif name == "VERB":
            self.entry, self.verb = "verb", "  "
        elif name == "NOUN":
            self.entry, self.noun = "noun", "  "
        elif name.isdigit():
            if self.entry is None:
                self.opr_err = True
                return
            field = getattr(self, self.entry).strip()
            if len(field) >= 2:
                self.opr_err = True
                return
            setattr(self, self.entry, (field + name).ljust(2))
        elif name == "ENTR":
            self.enter()
        elif name == "CLR":
            if self.entry:
                setattr(self, self.entry, "  ")
        elif name == "RSET":
            self.opr_err = False
        elif name == "KEY REL":
            self.key_rel = False

    def enter(self):
        self.entry = None
        if self.want_program:
            self.want_program = False
            if self.noun.strip().isdigit() and len(self.noun.strip()) == 2:
                self.start(self.noun)
            else:
                self.opr_err = True
            return
        v = self.verb.strip()
        if v == "37":
            self.want_program, self.noun, self.entry = True, "  ", "noun"
        elif v == "35":
            self.regs = ["+88888"] * 3
        elif v in ("06", "16") and self.noun in ("54", "62"):
            pass
        else:
            self.opr_err = True

    def start(self, prog):
        if prog not in ("00", "12", "20"):
            self.opr_err = True
            return
        self.prog, self.flash = prog, False
        self.regs = ["      "] * 3
        if prog == "00":
            self.verb = self.noun = "  "
            self.p12_step = None
        elif prog == "12":
            self.verb, self.noun, self.flash, self.p12_step = "06", "76", True, "n76"
        else:
            self.verb, self.noun, self.flash, self.t_p20 = "06", "54", True, self.t_s

    def proceed(self):
        if self.prog == "12" and self.p12_step == "n76":
            self.p12_step, self.t_ascent0 = "ascent", self.t_s
            self.verb, self.noun, self.flash = "16", "62", False

    # --- the canned programs ----------------------------------------------------------------------
    def programs(self):
        t = self.t_s
        if self.prog == "12" and self.p12_step == "n76":
            self.regs = [reg(0, 1), reg(32.1, 1), reg(5.84, 100)]  # cross range, apolune alt, Rdot (made up)
        elif self.prog == "12" and self.p12_step == "ascent":
            s = t - self.t_ascent0
            if s >= ASCENT_S:
                self.start("00")
                return
            v = 5530.0 * s / ASCENT_S
            hdot = 110.0 * math.sin(math.pi * s / ASCENT_S)
            h = 60000.0 * (s / ASCENT_S) ** 1.5
            self.regs = [reg(v, 1), reg(hdot, 10), reg(h, 1)]
        elif self.prog == "20":
            s = t - self.t_p20
            range_nm = max(0.0, 150.0 - 0.9 * s)
            rdot_fps = -0.9 * 6076.115 * (1.0 + 0.05 * math.sin(s / 7.0))
            theta_deg = (200.0 + 0.4 * s) % 360.0
            self.regs = [reg(range_nm, 100), reg(rdot_fps, 10), reg(theta_deg, 100)]
            if self.truth and self.regs != getattr(self, "_last_truth_regs", None):
                self._last_truth_regs = self.regs
                self.truth.write(json.dumps({"t_s": round(t, 2), "range_nm": range_nm, "range_rate_fps": rdot_fps,
                                             "theta_deg": theta_deg}) + "\n")
                self.truth.flush()

    # --- the display --------------------------------------------------------------------------------
    def publish(self, frame):
        comp_acty = self.t_s < self.comp_acty_until or (self.p12_step == "ascent" and frame % 50 < 25)
        lamps12 = 0
        ch11 = (comp_acty << 1) | (self.key_rel << 4) | (self.flash << 5) | (self.opr_err << 6)
        state = (self.prog, self.verb, self.noun, tuple(self.regs), lamps12, ch11)
        if state == self.last_pub and self.t_s - self.last_pub_t < 1.0:
            return
        self.last_pub, self.last_pub_t = state, self.t_s
        m = dsky_display_t()
        m.t_ns, m.frame = frame * FRAME_NS, frame
        r1, r2, r3 = self.regs
        m.relay = relay_words(self.prog, self.verb, self.noun, r1, r2, r3, lamps12)
        m.ch11 = ch11
        m.prog, m.verb, m.noun, m.r1, m.r2, m.r3 = self.prog, self.verb, self.noun, r1, r2, r3
        m.flash, m.comp_acty, m.uplink_acty, m.temp = self.flash, comp_acty, False, False
        m.key_rel, m.opr_err, m.prog_lamp, m.restart, m.stby = self.key_rel, self.opr_err, False, False, False
        m.gimbal_lock = m.no_att = m.tracker = m.alt = m.vel = False
        data = m.encode()
        if self.log:
            self.log.write_event(m.t_ns // 1000, "LEM_DSKY_DISPLAY", data)
        self.lc.publish("LEM_DSKY_DISPLAY", stamp.append(data, stamp.Stamp(run_id=self.run_id, frame=frame, node=1,
                                                                            publisher=7, seq=0)))

    def run(self, duration_s):
        stop = []
        signal.signal(signal.SIGTERM, lambda *_: stop.append(1))
        signal.signal(signal.SIGINT, lambda *_: stop.append(1))
        wall0 = time.monotonic()
        frame = 0
        print(f"fake_lgc: run {self.run_id:016x}, {self.rate}x real time", flush=True)
        while not stop and self.t_s < duration_s:
            try:
                self.lc.handle_timeout(5)
            except OSError:  # a signal interrupted the wait
                continue
            target = int((time.monotonic() - wall0) * self.rate * 100)
            while frame < target:
                frame += 1
                self.t_s = frame * FRAME_NS / 1e9
                self.programs()
                self.publish(frame)
        if self.log:
            self.log.close()
        print(f"fake_lgc: {json.dumps(self.counts)}", flush=True)


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--url", required=True)
    p.add_argument("--rate", type=float, default=1.0, help="sim seconds per wall second")
    p.add_argument("--truth", help="write each N54 shown, unrounded, to this file (JSON lines)")
    p.add_argument("--log", help="log the display messages published to this LCM log (sim-time stamps)")
    p.add_argument("--duration", type=float, default=3600.0, help="stop after this much sim time [s]")
    args = p.parse_args()
    FakeLgc(args).run(args.duration)


if __name__ == "__main__":
    main()
