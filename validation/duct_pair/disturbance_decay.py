#!/usr/bin/env python3
"""The disturbance one capsule makes along the duct, where its partner would be.

Reads the last velocity snapshot of a single-capsule run in the rectangular
duct (fields.h5 of `softpair run ... --set run.snapshot_every=...`), subtracts
the flow of the cross-section half a box away (the undisturbed duct flow, up
to the images' share), and prints the axial (u_x) and lateral (u_z)
disturbance on the line y = 0, z = -z_capsule (the partner's place in set C),
every 2a up- and downstream, with the local decay rate
kappa = ln(|u(d)| / |u(d + 2a)|) / 2a between neighbours (per a).
Usage: disturbance_decay.py FIELDS.h5 A   (A: capsule radius in lattice units)
README.md, "The disturbance along the duct".
"""
import os
import sys

os.environ.setdefault("HDF5_USE_FILE_LOCKING", "FALSE")
import h5py
import numpy as np


def main(path, a):
    with h5py.File(path, "r") as f:
        steps = sorted(f["snapshots"].keys(), key=lambda s: int(s.split("_")[1]))
        g = f["snapshots"][steps[-1]]
        u = g["velocity"][()]  # (z, y, x, 3), lattice units, y >= 0 (half box)
        verts = g["capsule0/vertices"][()]
        t = float(g["time"][0])
    nz, ny, nx, _ = u.shape
    xc = verts[:, 0].mean() % nx
    zc = verts[:, 2].mean()
    du = u - u[:, :, int(round(xc + nx / 2)) % nx, :][:, :, None, :]
    k = int(round(nz - zc - 0.5))  # the node row mirrored about the mid-plane z = nz/2
    u_max = u[:, :, :, 0].max()
    print(f"{path}: t = {t:g} t_ad, capsule at z = {(zc - nz / 2) / a:+.3f} a, U_max = {u_max:.5g}")
    print("  side  d/a   u_x/U_max   u_z/U_max   kappa_x  kappa_z  (per a, to d + 2a)")
    for side, sgn in (("up", -1), ("down", 1)):
        ds = list(range(2, 15, 2))
        vals = [du[k, 0, int(round(xc + sgn * d * a)) % nx, :] / u_max for d in ds]
        for i, d in enumerate(ds):
            kx = kz = float("nan")
            if i + 1 < len(ds):
                kx = np.log(abs(vals[i][0]) / abs(vals[i + 1][0])) / 2
                kz = np.log(abs(vals[i][2]) / abs(vals[i + 1][2])) / 2
            print(f"  {side:4s} {d:4d}  {vals[i][0]:+.3e}  {vals[i][2]:+.3e}  {kx:7.3f}  {kz:7.3f}")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]))
