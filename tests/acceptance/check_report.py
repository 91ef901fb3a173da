"""ctest: the R-446 report on a subset of the acceptance tests (tests/acceptance/CMakeLists.txt).

  check_report.py SOURCE_DIR BUILD_DIR OUT_DIR N_REPRODUCED N_DISAGREEMENTS

Runs tools/lgc-report r446 on a few quick acceptance binaries and one bench run and one launch-window
map, then checks that the pages exist and link only plots that exist, that the report's registry
counts are those of the ctest test "R-446 checks: N reproduced, M disagreements (guarded)" (CMake
passes the N and M of that test's name), that every check of the subset held as the registry says
(reproduced or a guarded disagreement), and that reproduced + disagreements + not yet run covers
the registry exactly.
"""
import json
import os
import re
import subprocess
import sys

SUBSET_TESTS = r"^test_(ascent_fig6_14|aimpoint_fig5_8|rndz_term_fig7_45)$"
SUBSET_RUNS = r"^(fig6_8|fig5_8)$"


def main():
    src, build, out, n_rep, n_dis = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4]), int(sys.argv[5])
    cmd = [os.path.join(src, "tools", "lgc-report"), "r446", "--build", build, "--out", out, "--tests", SUBSET_TESTS,
           "--runs", SUBSET_RUNS]
    print("running:", " ".join(cmd), flush=True)
    r = subprocess.run(cmd, text=True, capture_output=True)
    sys.stdout.write(r.stdout)
    sys.stdout.write(r.stderr[-4000:])
    bad = []
    if r.returncode != 0:
        bad.append(f"lgc-report exited {r.returncode}")
    try:
        with open(os.path.join(out, "report.json")) as f:
            rep = json.load(f)
    except (OSError, ValueError) as e:
        print(f"FAIL: {out}/report.json: {e}")
        return 1
    pages = rep.get("pages", [])
    for p in ("index.md", "ch5.md", "ch6.md", "ch7.md"):
        path = os.path.join(out, p)
        if p not in pages or not os.path.isfile(path) or os.path.getsize(path) == 0:
            bad.append(f"page {p} missing or empty")
            continue
        with open(path) as f:
            text = f.read()
        for link in re.findall(r"\]\((plots/[^)]+)\)", text):
            if not os.path.isfile(os.path.join(out, link)):
                bad.append(f"{p} links {link}, which does not exist")
    name = f"R-446 checks: {n_rep} reproduced, {n_dis} disagreements (guarded)"
    with open(os.path.join(out, "index.md")) as f:
        index = f.read()
    if name not in index:
        bad.append(f"index.md does not say '{name}' (the ctest test's name)")
    reg = rep["registry"]
    if (reg["reproduced"], reg["disagreements"]) != (n_rep, n_dis):
        bad.append(f"report's registry: {reg['reproduced']} reproduced, {reg['disagreements']} disagreements; "
                   f"ctest's test: {n_rep}, {n_dis}")
    c = rep["counts"]
    if c["FAILS"] or c["unlisted"]:
        bad.append(f"{c['FAILS']} checks failing, {c['unlisted']} unlisted")
    if c["reproduced"] + c["disagrees"] + c["not yet run"] != n_rep + n_dis:
        bad.append(f"reproduced {c['reproduced']} + disagreements {c['disagrees']} + not yet run {c['not yet run']} "
                   f"is not the registry's {n_rep + n_dis}")
    listed = {"reproduced": 0, "disagreement": 0}
    measured = {"reproduced": 0, "disagreement": 0}
    for ch in rep["checks"]:
        if ch["listed"] in listed:
            listed[ch["listed"]] += 1
            measured[ch["listed"]] += ch["status"] != "not yet run"
    if (listed["reproduced"], listed["disagreement"]) != (n_rep, n_dis):
        bad.append(f"report lists {listed} checks, ctest's name says {n_rep}, {n_dis}")
    if (measured["reproduced"], measured["disagreement"]) != (c["reproduced"], c["disagrees"]):
        bad.append(f"measured {measured} is not the counts {c['reproduced']}, {c['disagrees']}")
    if c["reproduced"] + c["disagrees"] == 0:
        bad.append("the subset measured no check at all")
    if rep["tests"]["run"] == 0 or rep["tests"]["failed"]:
        bad.append(f"tests: {rep['tests']}")
    if not any(r["ok"] and r["plots"] for r in rep["runs"]) or any(not r["ok"] for r in rep["runs"]):
        bad.append(f"bench runs: {[(r['name'], r['ok'], r.get('error', '')) for r in rep['runs']]}")
    print(f"subset: {c['reproduced']} reproduced, {c['disagrees']} disagreements measured; "
          f"{c['not yet run']} not yet run; registry {n_rep} + {n_dis}")
    for b in bad:
        print("FAIL:", b)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
