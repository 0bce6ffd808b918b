#!/usr/bin/env python3
"""Writes the run tables of the pair-dynamics sets (paper §4.3-4.5); run
once from this folder, the tables are committed.

runs.tsv, set A (Figs. 9, 10, 12, 17a, 18a, 19a): z0_lead = 0.2h,
z0_lag = -0.2h, dx0 = 3a, La in {5, 10, 15, 17, 18, 20, 36, 50, 60, 90, 125};
each with the single capsule released at 0.2h (scene "single"). Set D
(Fig. 16: ../fig16/runs.tsv): La = 90, dx0 = 3a, z0_lag = -z0_lead,
z0_lead in {0.1, 0.15, ..., 0.45}h, each with its single capsule. Set B
(Fig. 11: ../fig11/runs.tsv): chi = 0.2 (the duct twice as large in a),
La = 15, dx0 in {3a, 6a}, and the single capsule.
"""
import os


def num(v):
    s = f"{v:.6g}"
    return "0" if s == "-0" else s


def pair(name, la, dx0, zl, zg, h_over_a=2.5, extra=()):
    sets = [f"capsule.{k}.La={num(la)}" for k in (0, 1)]
    sets += [f"capsule.{k}.kappa_v={num(1000 / la)}" for k in (0, 1)]  # kV = 1000 rho nu^2 / a^2 (Fig. 4 README)
    sets.append(f"capsule.0.position=[{num(dx0 / 2)}, 0.0, {num(zl * h_over_a)}]")
    sets.append(f"capsule.1.position=[{num(-dx0 / 2)}, 0.0, {num(zg * h_over_a)}]")
    return [name] + list(extra) + sets


def single(name, la, z0, h_over_a=2.5, extra=()):
    return [name, "scene=single"] + list(extra) + [f"capsule.0.La={num(la)}", f"capsule.0.kappa_v={num(1000 / la)}",
                                                   f"capsule.0.position=[0.0, 0.0, {num(z0 * h_over_a)}]"]


def write(path, rows, header):
    with open(path, "w") as f:
        f.write(header)
        for r in rows:
            f.write("\t".join(r) + "\n")


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    las = [5, 10, 15, 17, 18, 20, 36, 50, 60, 90, 125]
    rows = []
    for la in las:
        rows.append(pair(f"pair_la{la}", la, 3, 0.2, -0.2))
        rows.append(single(f"single_la{la}", la, 0.2))
    write(os.path.join(here, "runs.tsv"), rows, "# Set A (Figs. 9, 10, 12): name, [scene=single], overrides (make_tables.py)\n")

    rows = []
    for z in [0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45]:
        rows.append(pair(f"pair_z{num(z)}", 90, 3, z, -z))
        rows.append(single(f"single_z{num(z)}", 90, z))
    write(os.path.join(here, "..", "fig16", "runs.tsv"), rows, "# Set D (Fig. 16): name, [scene=single], overrides (../fig09/make_tables.py)\n")

    # chi = 0.2: capsules half as large in the same duct, i.e. in units of a
    # the duct doubles: 2h = 10a, 2w = 20a, L = 70a (h/a = 5).
    big = ["box.size=[70.0, 20.0, 10.0]"]
    # The pair thresholds scale with h: scattered at 4h = 20a (10a = 4h at
    # chi = 0.4), beyond the interaction range 2h = 10a (fig07 README).
    rows = [pair(f"pair_dx{dx0}", 15, dx0, 0.2, -0.2, 5.0, big + ["run.stop_scatter_distance=20"]) for dx0 in (3, 6)]
    rows.append(single("single", 15, 0.2, 5.0, big))
    write(os.path.join(here, "..", "fig11", "runs.tsv"), rows, "# Set B (Fig. 11): name, [scene=single], overrides (../fig09/make_tables.py)\n")


if __name__ == "__main__":
    main()
