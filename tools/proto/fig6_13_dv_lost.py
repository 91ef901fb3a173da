"""R-446's Delta V lost from its own Fig. 6.13, against Fig. 6.15's "approximately a 10 ft/sec
difference for positive and negative injection flight path angles over a normal direct ascent
launch window" (Sec. 6.4). Independent of the bench: R-446's printed numbers only.

Fig. 6.13 prints, per launch delay, V1, alpha1, Delta V2, V1 + Delta V2 and Delta V_T, the total
with "the Delta V loss during the powered ascent maneuver"; so Delta V lost = Delta V_T - (V1 +
Delta V2) row by row. The script prints it, its least-squares slope against alpha1, and what that
slope gives between the injection flight-path angles of Fig. 6.8 (+0.26 deg) and Fig. 6.10
(-0.18 deg), the pair the bench's check compares (test_ascent_fig6_8, fig6_15.dv_lost_difference).

    .venv/bin/python tools/proto/fig6_13_dv_lost.py
"""
import numpy as np

# delay s, V1, alpha1 deg, Delta V2, V1 + Delta V2, Delta V_T (Fig. 6.13)
ROWS = [(0, 5576, 0.26, 140, 5716, 6182), (20, 5579, -0.07, 155, 5735, 6202), (40, 5584, -0.40, 176, 5760, 6230),
        (60, 5588, -0.74, 200, 5788, 6260), (80, 5593, -1.08, 227, 5819, 6294), (100, 5598, -1.42, 255, 5853, 6330)]


def main():
    a = np.array([r[2] for r in ROWS])
    lost = np.array([r[5] - r[4] for r in ROWS], dtype=float)
    for r, l in zip(ROWS, lost):
        assert abs(r[1] + r[3] - r[4]) <= 1, r  # the table's own sum column, to its rounding
        print(f"delay {r[0]:3d} s: alpha1 {r[2]:+.2f} deg, Delta V lost {l:.0f} fps"
              f"{'' if r[1] + r[3] == r[4] else f'  (V1 + Delta V2 printed {r[4]}, the sum {r[1] + r[3]}: rounding)'}")
    slope, icpt = np.polyfit(a, lost, 1)
    print(f"least squares: Delta V lost = {icpt:.1f} {slope:+.2f} alpha1 [deg] fps")
    print(f"over the table's window (+0.26 .. -1.42 deg): {lost[-1] - lost[0]:.0f} fps (Fig. 6.15: 'approximately 10')")
    d = slope * (-0.18 - 0.26)
    print(f"between Fig. 6.8's +0.26 and Fig. 6.10's -0.18 deg: {d:.1f} fps "
          f"(the printed digits: +/- {abs(slope) * 0.01 + 1.0:.1f} fps)")


if __name__ == "__main__":
    main()
