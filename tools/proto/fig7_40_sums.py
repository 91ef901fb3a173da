"""R-446 Fig. 7.40's own arithmetic: is each printed TOTAL RMS Delta-V the sum of its row's printed
rms corrections? (Independent of the bench: the numbers are the figure's, typed from the report.)

Every row whose total is printed is its sum to the printed digit (the report's "total rms" is the
sum of the corrections' rms values, not their rss), except item 4's TC 5/20/40 row: 1.5 + 14.6 +
6 + 0.2 = 22.3 against its printed 35.8, which is the sum with 15.0 in the first place: the first
correction's "1.5" is a misprint of 15.0 (a lost digit), so the registry's r446_value 1.5 for
fig7_40.item4_TC_5_20_40.rms1 is not R-446's result.

    .venv/bin/python tools/proto/fig7_40_sums.py
"""

# item, logic, the rms corrections (fps) in the order printed, the printed total (None: not printed)
ROWS = [
    ("1 ascent 132 deg, I 2.2", "SVC", [13.8, 7.7, 5.5], 27.0),
    ("1 ascent 132 deg, I 2.2", "TC 5/20", [10.3, 12.1, 6.6], 29.0),
    ("1 ascent 132 deg, I 2.2", "TC 10/25", [14.6, 8.0, 3.8], None),
    ("2 ascent 153.5 deg, I 0.5", "SVC", [13.2, 7.2, 2.5], 22.9),
    ("2 ascent 153.5 deg, I 0.5", "TC 5/20", [9.6, 9.6, 4.7], 23.9),
    ("2 ascent 153.5 deg, I 0.5", "TC 10/25", [13.2, 6.7, 2.4], None),
    ("3 ascent 213 deg, I 0.5", "SVC", [18.4, 4.6, 1.3, 1.7], 26.0),
    ("3 ascent 213 deg, I 0.5", "TC 5/20/40", [10.0, 7.6, 6.3, 1.2], 25.1),
    ("3 ascent 213 deg, I 0.5", "TC 10/25/40", [13.5, 5.4, 3.1, 1.1], None),
    ("4 abort D-8 206 deg", "SVC", [27.1, 5.8, 2.4], 35.3),
    ("4 abort D-8 206 deg", "TC 5/20/40", [1.5, 14.6, 6.0, 0.2], 35.8),
    ("4 abort D-8 206 deg", "TC 10/25/40", [21.5, 6.9, 4.2, 0.2], None),
    ("5 abort D-2 237 deg", "SVC", [10.2, 1.7, 1.4, 0.3], 13.6),
    ("5 abort D-2 237 deg", "TC 5/20/40/60", [2.5, 9.5, 2.8, 0.5, 1.2], 16.5),
    ("5 abort D-2 237 deg", "TC 10/25/40/60", [5.7, 5.7, 1.5, 0.6, 1.2], None),
]


def main():
    bad = []
    for item, logic, rms, total in ROWS:
        s = sum(rms)
        # the printed digits: each term to 0.05 fps, the total to 0.05
        slack = 0.05 * (len(rms) + 1)
        if total is None:
            print(f"item {item:28s} {logic:15s} sum {s:5.1f}  (total not printed)")
            continue
        ok = abs(s - total) <= slack
        print(f"item {item:28s} {logic:15s} sum {s:5.1f}  printed {total:5.1f}  {'agrees' if ok else 'DISAGREES'}")
        if not ok:
            bad.append((item, logic, rms, total))
    for item, logic, rms, total in bad:
        for i, x in enumerate(rms):
            missing = total - (sum(rms) - x)
            print(f"  {logic} of item {item}: term {i + 1} printed {x}, the total needs {missing:.1f}")


if __name__ == "__main__":
    main()
