#!/usr/bin/env python3
"""Writes set C's run table (paper §4.4, Figs. 14, 15 and the dx0 panels of
Figs. 17-19): La = 36, both capsules released at the single capsule's own
lateral equilibrium z_eq (on opposite sides: +z_eq leading, -z_eq lagging),
dx0 from 3a to 11a in steps of a. z_eq comes from set A's La = 36 single
capsule (data/results/fig09/<tier>/summary.json, `make fig9` first), so the
table is written once that run is in: python3 make_tables.py [tier]."""
import json
import os
import sys

here = os.path.dirname(os.path.abspath(__file__))
tier = sys.argv[1] if len(sys.argv) > 1 else "default"
summary = os.path.join(here, "..", "..", "data", "results", "fig09", tier, "summary.json")
if not os.path.exists(summary):
    sys.exit(f"make_tables.py: {summary} is missing: run `make fig9 RES={tier}` first (set A's La = 36 single capsule)")
singles = [s for s in json.load(open(summary))["singles"] if s["La"] == 36]
if not singles or not singles[0]["settled"]:
    sys.exit("make_tables.py: set A's La = 36 single capsule has not settled laterally; its z_eq is not known")
z = abs(singles[0]["z_eq_h"])
h_over_a = 2.5
with open(os.path.join(here, "runs.tsv"), "w") as f:
    f.write(f"# Set C (Figs. 14, 15): La = 36, z0 = +-{z:.4f}h (set A's single z_eq, tier {tier}), dx0 = 3a..11a (make_tables.py)\n")
    for dx0 in range(3, 12):
        sets = ["capsule.0.La=36", "capsule.1.La=36", "capsule.0.kappa_v=27.7778", "capsule.1.kappa_v=27.7778",
                f"capsule.0.position=[{dx0 / 2:g}, 0.0, {z * h_over_a:.6g}]", f"capsule.1.position=[{-dx0 / 2:g}, 0.0, {-z * h_over_a:.6g}]"]
        # The pair scene calls a pair scattered at a nearest-image distance of
        # 10a; dx0 = 11a starts beyond it, so its row moves the line to 15a
        # (inside the box's half length, 17.5a).
        if dx0 > 10:
            sets.append("run.stop_scatter_distance=15")
        f.write("\t".join([f"pair_dx{dx0}"] + sets) + "\n")
