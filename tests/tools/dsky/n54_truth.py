"""The truth behind a DSKY's N54 and N62, from a bench run's log: the two vehicles' truth states
(LEM_TRUTH, CSM_TRUTH: the simulation's, which the LGC never reads) at any sim time, and the
times the LGC's SERVICER state was valid (PIPTIME, on its downlink LEM_DOWNLINK).

N54 as docs/lgc-dsky.md defines it: range |r_C - r_L|, range rate (v_C - v_L) . u, theta the line
of sight u's elevation above the LEM's local horizontal, shown 0..360 deg.
"""
import bisect
import math
import sys

import lcm

NM_M = 1852.0
FT_M = 0.3048


class RunLog:
    def __init__(self, path, types_dir):
        sys.path.insert(0, types_dir)
        from lgcb import lgc_downlink_t, truth_state_t
        self.truth = {"LEM_TRUTH": [], "CSM_TRUTH": []}
        self.piptimes = []  # (downlink sim time s, PIPTIME s)
        for ev in lcm.EventLog(path, "r"):
            if ev.channel in self.truth:
                m = truth_state_t.decode(ev.data)
                self.truth[ev.channel].append((m.t_ns / 1e9, list(m.r_mci_m), list(m.v_mci_mps)))
            elif ev.channel == "LEM_DOWNLINK":
                m = lgc_downlink_t.decode(ev.data)
                for name, value in zip(m.names, m.values):
                    if name == "PIPTIME":
                        self.piptimes.append((m.t_ns / 1e9, value))
        for ch, states in self.truth.items():
            if len(states) < 2:
                raise ValueError(f"{path}: {len(states)} {ch} messages: no truth to judge against")
            states.sort()
        if not self.piptimes:
            raise ValueError(f"{path}: no PIPTIME on LEM_DOWNLINK (is SERVICER's downlink on?)")

    def state(self, channel, t_s):
        """Position and velocity at t_s: cubic Hermite between the two logged states around it
        (positions and velocities both logged, so the error over 0.1 s of orbit is far below a mm)."""
        s = self.truth[channel]
        times = [x[0] for x in s]
        i = bisect.bisect_right(times, t_s)
        if i == 0 or i == len(s):
            if i > 0 and abs(times[-1] - t_s) < 1e-9:
                return s[-1][1], s[-1][2]
            raise ValueError(f"{channel}: t = {t_s} s is outside the log ({times[0]}..{times[-1]} s)")
        (t0, r0, v0), (t1, r1, v1) = s[i - 1], s[i]
        h = t1 - t0
        x = (t_s - t0) / h
        h00, h10, h01, h11 = 2 * x**3 - 3 * x**2 + 1, x**3 - 2 * x**2 + x, -2 * x**3 + 3 * x**2, x**3 - x**2
        d00, d10, d01, d11 = 6 * x**2 - 6 * x, 3 * x**2 - 4 * x + 1, -6 * x**2 + 6 * x, 3 * x**2 - 2 * x
        r = [h00 * r0[k] + h10 * h * v0[k] + h01 * r1[k] + h11 * h * v1[k] for k in range(3)]
        v = [(d00 * r0[k] + d10 * h * v0[k] + d01 * r1[k] + d11 * h * v1[k]) / h for k in range(3)]
        return r, v

    def n54(self, t_s):
        rl, vl = self.state("LEM_TRUTH", t_s)
        rc, vc = self.state("CSM_TRUTH", t_s)
        d = [rc[k] - rl[k] for k in range(3)]
        dv = [vc[k] - vl[k] for k in range(3)]
        rng = math.sqrt(sum(x * x for x in d))
        u = [x / rng for x in d]
        up = [x / math.sqrt(sum(y * y for y in rl)) for x in rl]
        theta = math.degrees(math.asin(sum(a * b for a, b in zip(u, up))))
        return {"range_nm": rng / NM_M, "range_rate_fps": sum(a * b for a, b in zip(dv, u)) / FT_M,
                "theta_deg": theta % 360.0}

    def piptimes_between(self, t0_s, t1_s):
        """The PIPTIMEs the LGC downlinked at sim times t0_s..t1_s (distinct, ascending)."""
        return sorted({p for t, p in self.piptimes if t0_s - 1e-9 <= t <= t1_s + 1e-9})
