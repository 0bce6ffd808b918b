#!/usr/bin/env python3
"""Writes the run tables of Fig. 7 (runs.tsv) and of its convergence check
(convergence.tsv). Run once from this folder; the tables are committed.

Fig. 7 (paper §4.2): La in {1, 10, 100} x dx0 in {3a, 5a, 7a} x six leading
starts z0_lead in {0, 0.1, ..., 0.5}h x eleven lagging starts z0_lag in
{-0.5, ..., 0.5}h = 594, less the 45 mirror duplicates (leading capsule on
the centreline, lagging one below it: the mirror image of the start above)
= 549 runs. The leading capsule starts at x = +dx0/2, the lagging one at
-dx0/2, both on y = 0; z in units of a is (z/h) * h/a with h = 2.5a.
"""
H_OVER_A = 2.5
LA = [1, 10, 100]
DX0 = [3, 5, 7]
Z_LEAD = [0.0, 0.1, 0.2, 0.3, 0.4, 0.5]
Z_LAG = [-0.5, -0.4, -0.3, -0.2, -0.1, 0.0, 0.1, 0.2, 0.3, 0.4, 0.5]


def num(v):
    s = f"{v:.6g}"
    return "0" if s == "-0" else s


def row(la, dx0, zl, zg):
    name = f"la{la}_dx{dx0}_lead{num(zl)}_lag{num(zg)}"
    sets = [f"capsule.{k}.La={la}" for k in (0, 1)]
    # the volume penalty kV = 1000 rho nu^2 / a^2 for every La (Fig. 4 README)
    sets += [f"capsule.{k}.kappa_v={num(1000 / la)}" for k in (0, 1)]
    sets.append(f"capsule.0.position=[{num(dx0 / 2)}, 0.0, {num(zl * H_OVER_A)}]")
    sets.append(f"capsule.1.position=[{num(-dx0 / 2)}, 0.0, {num(zg * H_OVER_A)}]")
    return name, sets


def write(path, rows, header):
    with open(path, "w") as f:
        f.write(header)
        for name, sets in rows:
            f.write("\t".join([name] + sets) + "\n")


def main():
    runs = [row(la, dx0, zl, zg) for la in LA for dx0 in DX0 for zl in Z_LEAD for zg in Z_LAG
            if not (zl == 0 and zg < 0)]
    assert len(runs) == 549, len(runs)
    write("runs.tsv", runs, "# Fig. 7: name, overrides (written by make_tables.py; 549 runs)\n")

    # Convergence: 20 starts spanning the types the paper reports (the two
    # Fig. 8 lines, La = 10 and 100 at dx0 = 3a, z0_lead = 0.2h, and starts
    # from the other panels), each at the tier's resolution and finer.
    starts = [(la, 3, 0.2, zg) for la in (10, 100) for zg in (-0.5, -0.3, -0.1, 0.1, 0.3, 0.5)]
    starts += [(1, 3, 0.1, -0.3), (1, 3, 0.0, 0.5), (1, 7, 0.2, -0.2), (1, 7, 0.4, 0.0),
               (10, 5, 0.2, -0.2), (10, 5, 0.0, 0.3), (100, 5, 0.2, -0.2), (100, 5, 0.3, 0.1)]
    assert len(starts) == 20
    # Session 17: 13 more La = 100, dx0 = 3a starts at a = 8 and a = 12, so
    # that the check spans every type with a finer run, the two pass types
    # included (the map's La = 100, dx0 = 3a panel has them from leaders at
    # 0.3-0.5h; the a = 8 runs are the map's own, same scene and overrides).
    more = [(100, 3, zl, zg) for zl, zg in (
        (0.5, 0.2), (0.5, 0.3), (0.5, 0.1), (0.4, 0.2),   # pass & scatter
        (0.3, 0.1),                                       # pass & capture
        (0.0, 0.0), (0.3, -0.3),                          # capture
        (0.0, 0.3), (0.1, -0.4), (0.1, 0.3),              # scatter
        (0.3, 0.2), (0.4, 0.3),                           # swap & scatter
        (0.0, 0.1))]                                      # swap & capture
    starts += more
    # Resolutions (the tier is a = 8 with 1280 faces at the paper's tau = 1,
    # Ma = 0.144): a = 8 for all 20; a = 8 at Ma = 0.1 (tau 0.79) and
    # a = 12 with 5120 faces (tau = 1, Ma = 0.096) for the eight Fig. 8 starts
    # marked `fine`; a = 6 (1280 faces, Ma = 0.19) for four, to chart where
    # the mesh buckles (README). The radius correction keeps the
    # hydrodynamic radius at the paper's own (delta(a) - (a/16) delta(16),
    # validation/capsule_shear/radius/README.md).
    res = {
        "a8": ["numerics.a=8", "numerics.max_mach=0.2", "numerics.hydrodynamic_radius_correction=0.21"],
        "a6": ["numerics.a=6", "numerics.max_mach=0.2", "numerics.hydrodynamic_radius_correction=0.315"],
        "a8ma0.1": ["numerics.a=8", "numerics.hydrodynamic_radius_correction=0.21"],
        "a12": ["numerics.a=12", "numerics.hydrodynamic_radius_correction=0.136"],
        # La = 10's own tier since session 16 (a = 10, the tight settle
        # criterion; ../sweep.toml's [tier_rows]: these are the map's own runs)
        # and a = 12 at the same criterion, for the four La = 10 Fig. 8 starts.
        "a10": ["numerics.a=10", "numerics.max_mach=0.2", "numerics.hydrodynamic_radius_correction=0.15",
                "run.stop_speed=1e-4", "run.stop_window=200"],
        "a12t": ["numerics.a=12", "numerics.hydrodynamic_radius_correction=0.136",
                 "run.stop_speed=1e-4", "run.stop_window=200"],
        # La = 1 (session 23): the map's La = 1 rows count inverted elements
        # instead of failing (../sweep.toml's [tier_rows]); their a = 8 runs
        # here are the map's own, and a = 12 (5120 faces) is the finer one.
        "a12c": ["numerics.a=12", "numerics.hydrodynamic_radius_correction=0.136"],
    }
    faces = {"a8": 1280, "a8ma0.1": 1280, "a12": 5120, "a6": 1280, "a10": 1280, "a12t": 5120, "a12c": 5120}
    la1 = ["numerics.inverted_elements=\"count\"", "run.stop_speed=1e-4", "run.stop_window=200"]
    tight = {(10, 3, 0.2, zg) for zg in (-0.5, -0.1, 0.1, 0.5)}
    fine = {(la, 3, 0.2, zg) for la in (10, 100) for zg in (-0.5, -0.1, 0.1, 0.5)}
    coarse = {(10, 3, 0.2, -0.3), (100, 3, 0.2, -0.3), (10, 3, 0.2, 0.3), (100, 3, 0.2, 0.3)}
    # Ordered by resolution, the tier's first: its 20 types are known before
    # the expensive a = 12 runs start.
    conv = []
    for tag, r in res.items():
        for st in starts:
            name, sets = row(*st)
            if tag == "a12" and st not in fine and st not in more:
                continue
            if tag == "a8ma0.1" and st not in fine:
                continue
            if tag == "a6" and st not in coarse:
                continue
            if tag in ("a10", "a12t") and st not in tight:
                continue
            if tag == "a12c" and st[0] != 1:
                continue
            extra = la1 if st[0] == 1 and tag in ("a8", "a12c") else []
            conv.append((f"{name}_{tag}", r + [f"capsule.{k}.faces={faces[tag]}" for k in (0, 1)] + sets + extra))
    write("convergence.tsv", conv, "# Fig. 7 convergence check: name, overrides (written by make_tables.py)\n")


if __name__ == "__main__":
    main()
