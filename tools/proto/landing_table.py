#!/usr/bin/env python3
"""Prints the C++ test table of tests/lgc/test_landing_guidance.cpp from the prototype.

Flies both target sets of descent_proto.py (hohmann, equal_period) and records, for a few
guidance passes of each phase, the prototype's own calls: tgo_solve's inputs and root (D3),
quad_accel's commanded acceleration (D4), limit_afc's limited thrust acceleration (D6), and a few
guidance_frame calls (D1). The numbers are the prototype's, in SI.

    .venv/bin/python tools/proto/landing_table.py
"""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import descent_proto as dp  # noqa: E402

calls = []


def wrap(name):
    f = getattr(dp, name)

    def g(*a, **k):
        r = f(*a, **k)
        calls.append((name, a, r))
        return r
    setattr(dp, name, g)


for n in ("tgo_solve", "quad_accel", "limit_afc", "guidance_frame"):
    wrap(n)


def fmt(xs):
    return ", ".join(f"{float(x):.17g}" for x in xs)


rows, frames = [], []
for case in (dp.hohmann_case(), dp.equal_period_case()):
    calls.clear()
    dp.simulate(case, dt=0.1)
    passes = []
    for i, (n, a, r) in enumerate(calls):
        if n == "tgo_solve" and i + 2 < len(calls) and calls[i + 1][0] == "quad_accel" and calls[i + 2][0] == "limit_afc":
            passes.append((a, r, calls[i + 1], calls[i + 2]))
    pick = sorted(set([0, 1, 5, len(passes) // 4, len(passes) // 2, 3 * len(passes) // 4,
                       len(passes) - 8, len(passes) - 3, len(passes) - 1]))
    for k in pick:
        (rg_z, vg_z, rd_z, vd_z, ad_z, jd_z, guess), (t, ok), q, lim = passes[k]
        _, (rg, vg, rd, vd, ad, tgo, *_), acg = q
        _, (afc, a_max), afc_lim = lim
        rows.append(f"    {{\"{case.name} pass {k}\", {{{fmt(rg)}}}, {{{fmt(vg)}}}, {{{fmt(rd)}}}, {{{fmt(vd)}}}, "
                    f"{{{fmt(ad)}}}, {jd_z:.17g}, {guess:.17g}, {t:.17g}, {{{fmt(acg)}}}, "
                    f"{{{fmt(afc)}}}, {a_max:.17g}, {{{fmt(afc_lim)}}}}},")
    fr = [c for c in calls if c[0] == "guidance_frame"]
    for k in (0, len(fr) // 2, len(fr) - 1):
        _, (land, r, angterm, lead), cg = fr[k]
        frames.append(f"    {{{{{fmt(land)}}}, {{{fmt(r)}}}, {{{fmt(angterm)}}}, {{{fmt(cg.ravel())}}}}},")
print("\n".join(rows))
print("// frames")
print("\n".join(frames))
