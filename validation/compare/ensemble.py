"""What the comparison scripts of validation/compare share: where the project and its build are,
and the ensemble statistics they report (mean and standard error over feed seeds)."""
import math
import os
import re

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.abspath(os.path.join(HERE, "..", ".."))
CLOGLB = os.path.join(ROOT, "build", "release", "cloglb")


def stats(values):
    """Mean and standard error of the finite values (nan where there are too few)."""
    v = np.array([x for x in values if not math.isnan(x)], dtype=float)
    if len(v) == 0:
        return float("nan"), float("nan")
    se = v.std(ddof=1) / math.sqrt(len(v)) if len(v) > 1 else float("nan")
    return float(v.mean()), se


def fmt(x, digits=3):
    if isinstance(x, float) and math.isnan(x):
        return "-"
    return f"{x:.{digits}g}"


def threads_of(log):
    """The cores a run's log says it ran on: its threads, times its ranks on several."""
    text = open(log).read()
    m = re.search(r"running on (\d+) ranks x (\d+) thread", text)
    if m:
        return int(m.group(1)) * int(m.group(2))
    m = re.search(r"running on (\d+) thread", text)
    return int(m.group(1)) if m else 1
