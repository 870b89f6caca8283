#!/usr/bin/python3
"""The cost model's compiled-in constants (src/sim/cost_model_constants.hpp) against the fit that
validation/speed_accuracy/report.py makes from results.json: fails when they disagree (a rerun of
the study without regenerating the header, or a hand edit). Tolerance: the header's rounding, four
significant digits for the costs (relative 1e-3) and four decimals for the drag errors (absolute
5e-5).

    /usr/bin/python3 tests/sim/check_cost_constants.py CLOGLB_BINARY
"""
import json
import os
import re
import sys

root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(root, "validation", "speed_accuracy"))
import report  # noqa: E402

if len(sys.argv) > 1:
    report.CLOGLB = sys.argv[1]
results = json.load(open(os.path.join(root, "validation", "speed_accuracy", "results.json")))
fit = report.fit_cost(results)
expected = {"kPerCell": fit["a"], "kPerMarkerIteration": fit["b"], "kPerSubstep": fit["c"],
            "kPerMapEntry": fit.get("d", 0.0)}
if "solved_iterations" in fit:
    expected["kSolvedForcingIterations"] = fit["solved_iterations"]
header = open(os.path.join(root, "src", "sim", "cost_model_constants.hpp")).read()
failed = 0


def compare(name, have, want, absolute=0.0):
    global failed
    ok = abs(have - want) <= max(1e-3 * abs(want), absolute)
    print("%-28s header %.6g  fit %.6g  %s" % (name, have, want, "ok" if ok else "DIFFERS"))
    failed += not ok


for name, want in expected.items():
    m = re.search(r"%s = ([0-9.e+-]+)" % name, header)
    if not m:
        print("%s: not in the header" % name)
        failed += 1
        continue
    compare(name, float(m.group(1)), want)
rows = re.findall(r"\{([0-9.]+), ([0-9.e+-]+), ([0-9.e+-]+)\}", header)
drags = report.drag_errors(results)
if len(rows) != len(drags):
    print("drag errors: %d rows in the header, %d in the results" % (len(rows), len(drags)))
    failed += 1
for row, (cpd, dilute, dense) in zip(rows, drags):
    compare("drag error %g cells/D" % cpd, float(row[1]), dilute, 5.01e-5)
    compare("  (dense)", float(row[2]), dense, 5.01e-5)
print("cost constants: %s" % ("all agree with the fit" if not failed else "%d differ" % failed))
sys.exit(1 if failed else 0)
