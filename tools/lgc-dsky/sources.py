"""Where the display comes from and where the keys go: a live bench bus, or a replayed log.

Live: LCM on the run's udpm URL (LCM's LC02 datagrams; the bench's 32-byte stamp after the
payload is read for the run id and ignored by the decoder). Replay: a run.lcmlog played in sim
time; keys are refused, a log cannot be told anything."""
import asyncio
import struct
import sys
import time

import lcm

import keys
import stamp

DISPLAY = "LEM_DSKY_DISPLAY"
KEYS = "LEM_DSKY_KEYS"


def _types():
    from lgcb import dsky_display_t, dsky_keys_t  # generated into build/lcmtypes/python

    return dsky_display_t, dsky_keys_t


class Live:
    """Follows one run on the URL: the first run whose display it sees, then only that run (another
    run's messages are counted `foreign`) until that run has been silent for relock_s."""

    def __init__(self, url, on_display, counters, relock_s=3.0):
        self.url = url
        self.on_display = on_display
        self.counters = counters
        self.relock_s = relock_s
        self.display_t, self.keys_t = _types()
        self.lc = lcm.LCM(url)
        self.lc.subscribe(DISPLAY, self._on_display)
        self.run = None          # the followed run: its id, or "unstamped" (lcm-logplayer, a fake)
        self.last_seen = 0.0
        self.last = None         # last display message
        self.seq = 0
        self.pro = False

    def describe(self):
        run = self.run if self.run in (None, "unstamped") else f"{self.run:016x}"
        return {"mode": "live", "source": self.url, "run": run, "keys": True}

    def attach(self, loop):
        loop.add_reader(self.lc.fileno(), self.lc.handle)

    def _on_display(self, _channel, data):
        try:
            payload, st = stamp.split(data)
        except stamp.Corrupt as e:
            self.counters.count("display_corrupt", f"{DISPLAY}: {e}")
            return
        identity = st.run_id if st else "unstamped"
        now = time.monotonic()
        if identity != self.run:
            if self.run is not None and now - self.last_seen < self.relock_s:
                self.counters.count("display_foreign", f"{DISPLAY}: another run's message ({identity})")
                return
            self.run = identity
            self.seq = 0
            print(f"lgc-dsky: following run {self.describe()['run']} on {self.url}", file=sys.stderr)
        try:
            msg = self.display_t.decode(payload)
        except (ValueError, struct.error) as e:
            self.counters.count("display_undecodable", f"{DISPLAY}: {e}")
            return
        self.last_seen = now
        self.last = msg
        self.on_display(msg)

    def send(self, action, value):
        """One message per key press (n_keys 1), and one at each PRO edge (n_keys 0)."""
        if action == "pro":
            self.pro = value
        m = self.keys_t()
        m.t_ns = self.last.t_ns if self.last else 0
        m.frame = self.last.frame if self.last else 0
        self.seq += 1
        m.seq = self.seq
        m.key = [value] if action == "key" else []
        m.n_keys = len(m.key)
        m.pro = self.pro
        data = m.encode()
        if isinstance(self.run, int):
            data = stamp.append(data, stamp.Stamp(run_id=self.run, frame=m.frame, node=stamp.EXTERNAL,
                                                  publisher=stamp.EXTERNAL, seq=self.seq))
        self.lc.publish(KEYS, data)
        return m.seq


class Replay:
    """Plays the log's display messages at `speed` times sim time, from sim time start_s (the last
    display before it is shown at once)."""

    def __init__(self, path, on_display, counters, speed=1.0, start_s=0.0):
        self.path = path
        self.on_display = on_display
        self.counters = counters
        self.speed = speed
        self.start_s = start_s
        self.display_t, _ = _types()
        self.log = lcm.EventLog(path, "r")  # raises IOError naming a missing or unreadable file
        self.done = False
        self.shown = 0

    def describe(self):
        return {"mode": "replay", "source": self.path, "run": None, "keys": False, "done": self.done,
                "speed": self.speed}

    def attach(self, loop):
        loop.create_task(self._play())

    def _decode(self, ev):
        try:
            return self.display_t.decode(ev.data)
        except (ValueError, struct.error) as e:
            self.counters.count("display_undecodable", f"{self.path}: {DISPLAY} at {ev.timestamp / 1e6:.2f} s: {e}")
            return None

    async def _play(self):
        t0_sim = None
        t0_wall = None
        held = None
        n = 0
        for ev in self.log:
            n += 1
            if n % 2000 == 0:
                await asyncio.sleep(0)
            if ev.channel != DISPLAY:
                continue
            t_s = ev.timestamp / 1e6  # a bench log's event stamps are sim time
            if t_s < self.start_s:
                held = ev
                continue
            if held is not None:
                msg = self._decode(held)
                if msg:
                    self.on_display(msg)
                held = None
            if t0_sim is None:
                t0_sim, t0_wall = t_s, time.monotonic()
            wait = t0_wall + (t_s - t0_sim) / self.speed - time.monotonic()
            if wait > 0:
                await asyncio.sleep(wait)
            msg = self._decode(ev)
            if msg:
                self.shown += 1
                self.on_display(msg)
        if held is not None:
            msg = self._decode(held)
            if msg:
                self.on_display(msg)
        self.done = True
        print(f"lgc-dsky: replay of {self.path} ended ({self.shown} display messages)", file=sys.stderr)
        self.on_display(None)

    def send(self, action, value):
        raise keys.Refused("read_only", f"replay of {self.path} is read-only: keys are not sent")
