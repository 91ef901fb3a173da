"""Writes scenarios/r446/abort_hohmann_*.yaml: R-446 Figs. 8.4-8.6's aborts from the Hohmann
landing (scenarios/r446/landing_hohmann.yaml, TIG 40 s), flown by the LGC's P70/P71.

  abort_hohmann_<t>.yaml           staged at the abort (Fig. 8.4 rows; Fig. 8.5/8.6's starred rows):
                                   the crew presses ABORT STAGE at TIG + t
  abort_hohmann_<t>_unstaged.yaml  the descent stage used to its capacity (Fig. 8.5/8.6's other rows):
                                   ABORT at TIG + t, ABORT STAGE at a weight of 11,001 lb (R-446 8.3.2:
                                   staged "when the LEM weight reaches 11,000 pounds"; with these masses
                                   the descent tank runs dry at 11,000 lb, the extra pound presses
                                   before the engine stops by depletion)
The abort at 0 s ("at perilune") is pressed 0.5 s before TIG: the descent engine is not lit, and
the abort turns the LEM from the landing's retrograde ignition attitude before lighting the ascent
engine (abort_program.hpp). The pad's time-of-arrival polynomial is tools/proto/abort_polynomial.py's for landing_hohmann.

    .venv/bin/python tools/proto/abort_scenarios.py POLY_C0 C1 C2 C3 SPAN
"""
import sys

TIG = 40.0
STAGED = [0, 150, 300, 354, 459, 519]
UNSTAGED = [150, 250, 354, 459]
c = [float(x) for x in sys.argv[1:5]]
span = float(sys.argv[5])
base = open("scenarios/r446/landing_hohmann.yaml").read()
head, body = base.split("name: r446_landing_hohmann\n", 1)
body = body.split("\n", 2)[2]  # drop description and seed lines; rewritten below
for t, staged in [(t, True) for t in STAGED] + [(t, False) for t in UNSTAGED]:
    name = "abort_hohmann_%d%s" % (t, "" if staged else "_unstaged")
    s = body.replace("duration_s: 640.0", "duration_s: %.1f" % (TIG + max(t + 420.0, 100.0)))
    s = s.replace("programs: [servicer, p63]", "programs: [servicer, p63, abort]")
    s = s.rstrip("\n") + "\n"
    s += "    abort:\n      toa_poly_s: [%s]\n      toa_span_s: %.1f\ncrew:\n" % (", ".join("%.3f" % x for x in c), span)
    if staged:
        s += "  - {button: abort_stage, at_s: %.1f}\n" % (TIG + t - (0.5 if t == 0 else 0.0))
    else:
        s += "  - {button: abort, at_s: %.1f}\n  - {button: abort_stage, cue: weight_below, weight_lb: 11001.0}\n" % (TIG + t)
    what = "staged at the abort" if staged else "the descent stage used until 11,000 lb"
    out = ("# R-446 Figs. 8.4-8.6: abort at %d s of the Hohmann landing, %s, flown by P70/P71.\n"
           "# Written by tools/proto/abort_scenarios.py (its docstring); the landing is landing_hohmann.yaml's.\n"
           "name: r446_%s\ndescription: \"R-446 Fig. 8.4-8.6: abort at TIG + %d s, %s\"\nseed: 1\n%s") % (
        t, what, name, t, what, s)
    open("scenarios/r446/%s.yaml" % name, "w").write(out)
    print(name)
