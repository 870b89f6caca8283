#!/usr/bin/python3
"""Plots `cloglb dlvo` profiles like Figure 3 of the reference study, barrier and secondary minimum
marked. Usage: plot_dlvo.py CSV PNG pp_barrier_gap pp_barrier pp_min_gap pp_min pw_barrier_gap
pw_barrier pw_min_gap pw_min (gaps in m, energies in kT)."""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

rows = list(csv.DictReader(open(sys.argv[1])))
gap = [1e9 * float(r["gap_m"]) for r in rows]
m = [float(v) for v in sys.argv[3:11]]
fig, ax = plt.subplots(figsize=(6.4, 4.2))
for key, label, color, (bg, b, mg, mn) in (("energy_pp_kT", "particle / particle", "C0", m[:4]),
                                           ("energy_pw_kT", "particle / wall", "C1", m[4:])):
    ax.plot(gap, [float(r[key]) for r in rows], color=color, label=label)
    ax.plot([1e9 * bg], [b], "^", color=color)
    ax.annotate(f"barrier {b:.0f} kT", (1e9 * bg, b), textcoords="offset points", xytext=(8, 4), color=color)
    ax.plot([1e9 * mg], [mn], "v", color=color)
    ax.annotate(f"secondary minimum {mn:.0f} kT at {1e9 * mg:.2f} nm", (1e9 * mg, mn), textcoords="offset points",
                xytext=(8, -12), color=color)
ax.axhline(0, color="grey", lw=0.5)
ax.set_xlim(0, 12)
ax.set_ylim(-600, 900)
ax.set_xlabel("separation D (nm)")
ax.set_ylabel("interaction energy (kT)")
ax.legend(loc="upper right")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=120)
