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


CLOCK = "FRAME_CLOCK"


def _types():
    from lgcb import dsky_display_t, dsky_keys_t, frame_clock_t  # generated into build/lcmtypes/python

    return dsky_display_t, dsky_keys_t, frame_clock_t


class Live:
    """Follows one run on the URL: the first run whose frame clock or display it sees, then only
    that run (another run's display is counted `foreign`) until that run has been silent for
    relock_s. The frame clock gives the run's identity before its computer shows anything, and
    the frame a key press is sent in."""

    def __init__(self, url, on_display, counters, relock_s=3.0):
        self.url = url
        self.on_display = on_display
        self.counters = counters
        self.relock_s = relock_s
        self.display_t, self.keys_t, self.clock_t = _types()
        self.lc = lcm.LCM(url)
        self.lc.subscribe(DISPLAY, self._on_display)
        self.lc.subscribe(CLOCK, self._on_clock)
        self.run = None          # the followed run: its id, or "unstamped" (lcm-logplayer, a fake)
        self.last_seen = 0.0
        self.last = None         # last display message
        self.clock = None        # (t_ns, frame) of the followed run's last frame clock
        self.seq = 0
        self.pro = False

    def describe(self):
        run = self.run if self.run in (None, "unstamped") else f"{self.run:016x}"
        return {"mode": "live", "source": self.url, "run": run, "keys": True}

    def attach(self, loop):
        loop.add_reader(self.lc.fileno(), self.lc.handle)

    def _follow(self, channel, data):
        """The payload if the datagram is the followed run's (or starts following its run), else None."""
        try:
            payload, st = stamp.split(data)
        except stamp.Corrupt as e:
            if channel == DISPLAY:
                self.counters.count("display_corrupt", f"{DISPLAY}: {e}")
            return None
        identity = st.run_id if st else "unstamped"
        now = time.monotonic()
        if identity != self.run:
            if self.run is not None and now - self.last_seen < self.relock_s:
                if channel == DISPLAY:
                    self.counters.count("display_foreign", f"{DISPLAY}: another run's message ({identity})")
                return None
            self.run = identity
            self.seq = 0
            self.pro = False
            self.clock = None
            print(f"lgc-dsky: following run {self.describe()['run']} on {self.url}", file=sys.stderr)
        self.last_seen = now
        return payload

    def _on_clock(self, channel, data):
        payload = self._follow(channel, data)
        if payload is None:
            return
        try:
            m = self.clock_t.decode(payload)
        except (ValueError, struct.error):
            return  # the bench counts its own bus faults; the DSKY needs only a good clock
        self.clock = (m.t_ns, m.frame)

    def _on_display(self, channel, data):
        payload = self._follow(channel, data)
        if payload is None:
            return
        try:
            msg = self.display_t.decode(payload)
        except (ValueError, struct.error) as e:
            self.counters.count("display_undecodable", f"{DISPLAY}: {e}")
            return
        self.last = msg
        self.on_display(msg)

    def send(self, action, value):
        """One message per key press (n_keys 1), and one at each PRO edge (n_keys 0)."""
        if action == "pro":
            self.pro = value
        m = self.keys_t()
        # The frame it was pressed in, as far as the server knows: the bench's gateway puts it in
        # the frame it takes it (docs/lgc-dsky.md, "Joining a live run").
        now = self.clock or ((self.last.t_ns, self.last.frame) if self.last else (0, 0))
        m.t_ns, m.frame = now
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
    display before it is shown at once), starting when the first page connects."""

    def __init__(self, path, on_display, counters, speed=1.0, start_s=0.0):
        self.path = path
        self.on_display = on_display
        self.counters = counters
        self.speed = speed
        self.start_s = start_s
        self.display_t, _, _ = _types()
        self.log = lcm.EventLog(path, "r")  # raises IOError naming a missing or unreadable file
        if self.log.read_next_event() is None:  # what LCM reads of an empty file, or one that is no log
            raise IOError("no LCM event in it: empty, or not an LCM log")
        self.log.seek(0)
        self.done = False
        self.shown = 0

    def describe(self):
        return {"mode": "replay", "source": self.path, "run": None, "keys": False, "done": self.done,
                "speed": self.speed, "shown": self.shown}

    def attach(self, loop):
        self.loop = loop
        self.task = None

    def on_client(self):
        if self.task is None:
            self.task = self.loop.create_task(self._play())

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
