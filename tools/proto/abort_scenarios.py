"""Writes scenarios/r446/abort_<kind>_*.yaml: R-446 Figs. 8.4-8.6's aborts from the Hohmann landing
(kind hohmann: scenarios/r446/landing_hohmann.yaml, TIG 40 s, burnout at 50,000 ft, R-446 8.3.1)
and Fig. 8.12's from the equal-period landing (kind equal_period: landing_equal_period.yaml,
burnout at 60,000 ft, R-446 8.4.1), flown by the LGC's P70/P71.

  abort_hohmann_<t>.yaml           staged at the abort (Fig. 8.4 rows; Fig. 8.5/8.6's starred rows):
                                   the crew presses ABORT STAGE at TIG + t
  abort_hohmann_<t>_unstaged.yaml  the descent stage used to its capacity (Fig. 8.5/8.6's other rows):
                                   ABORT at TIG + t, ABORT STAGE at a weight of 11,001 lb (R-446 8.3.2:
                                   staged "when the LEM weight reaches 11,000 pounds"; with these masses
                                   the descent tank runs dry at 11,000 lb, the extra pound presses
                                   before the engine stops by depletion)
The abort at 0 s ("at perilune") is pressed 1 s before TIG: the descent engine is not lit, and
the abort turns the LEM from the landing's retrograde ignition attitude before lighting the ascent
engine (abort_program.hpp). The pad's time-of-arrival polynomial is tools/proto/abort_polynomial.py's for landing_hohmann.

    .venv/bin/python tools/proto/abort_scenarios.py hohmann 5711.384 586.687 1990.222 -3079.590 460
    .venv/bin/python tools/proto/abort_scenarios.py equal_period 5635.827 691.095 552.941 -1514.181 380
(the coefficients: tools/proto/abort_polynomial.py LANDING [--burnout-ft 60000] --span-s SPAN)
"""
import sys

TIG = 40.0
kind = sys.argv[1]
STAGED = {"hohmann": [0, 100, 150, 300, 354, 459, 519], "equal_period": [150, 300, 447, 507]}[kind]
UNSTAGED = {"hohmann": [150, 250, 354, 459], "equal_period": []}[kind]
burnout_ft = {"hohmann": 50000.0, "equal_period": 60000.0}[kind]
fig = {"hohmann": "Figs. 8.4-8.6", "equal_period": "Fig. 8.12"}[kind]
c = [float(x) for x in sys.argv[2:6]]
span = float(sys.argv[6])
base = open("scenarios/r446/landing_%s.yaml" % kind).read()
head, body = base.split("name: r446_landing_%s\n" % kind, 1)
body = body.split("\n", 2)[2]  # drop description and seed lines; rewritten below
for t, staged in [(t, True) for t in STAGED] + [(t, False) for t in UNSTAGED]:
    name = "abort_%s_%d%s" % (kind, t, "" if staged else "_unstaged")
    s = body.replace("duration_s: 640.0", "duration_s: %.1f" % (TIG + max(t + 420.0, 100.0)))
    s = s.replace("programs: [servicer, p63]", "programs: [servicer, p63, abort]")
    s = s.rstrip("\n") + "\n"
    s += "    abort:\n      toa_poly_s: [%s]\n      toa_span_s: %.1f\n      r_burnout_m: %.4f\ncrew:\n" % (
        ", ".join("%.3f" % x for x in c), span, 1741.6e3 + burnout_ft * 0.3048)
    if staged:
        s += "  - {button: abort_stage, at_s: %.1f}\n" % (TIG + t - (1.0 if t == 0 else 0.0))
    else:
        s += "  - {button: abort, at_s: %.1f}\n  - {button: abort_stage, cue: weight_below, weight_lb: 11001.0}\n" % (TIG + t)
    what = "staged at the abort" if staged else "the descent stage used until 11,000 lb"
    out = ("# R-446 %s: abort at %d s of the %s landing, %s, flown by P70/P71.\n"
           "# Written by tools/proto/abort_scenarios.py (its docstring); the landing is landing_%s.yaml's.\n"
           "name: r446_%s\ndescription: \"R-446 %s: abort at TIG + %d s, %s\"\nseed: 1\n%s") % (
        fig, t, kind.replace("_", "-"), what, kind, name, fig, t, what, s)
    open("scenarios/r446/%s.yaml" % name, "w").write(out)
    print(name)
