#!/usr/bin/env bash
# numerics.hydrodynamic_radius_correction = d builds the capsule mesh at radius
# a - d in a run (not only in `softpair check`): the first snapshot's vertices
# lie at a - d from their centroid, and without the key at a.
# usage: radius_correction.sh softpair
set -u
sp="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/s.toml" <<'TOML'
[scene]
kind = "shear"
[flow]
Re_p = 0.05
[box]
size = [4.0, 4.0, 4.0]
[numerics]
a = 6
[[capsule]]
law = "neo-hookean"
Ca = 0.05
faces = 320
[run]
steps = 2
output_every = 0.0002
snapshot_every = 0.0002
TOML
fail=0
"$sp" run "$work/s.toml" --out "$work/plain" --no-csv >/dev/null 2>&1 || { echo "FAIL: plain run"; exit 1; }
"$sp" run "$work/s.toml" --out "$work/corr" --no-csv --set numerics.hydrodynamic_radius_correction=0.45 >/dev/null 2>&1 \
  || { echo "FAIL: corrected run"; exit 1; }
for c in "plain 6" "corr 5.55"; do
  set -- $c
  /usr/bin/python3 - "$work/$1/fields.h5" "$2" <<'PY' || fail=1
import sys, h5py, numpy as np
with h5py.File(sys.argv[1]) as f:
    steps = sorted(f["/snapshots"], key=lambda k: int(k.split("_")[1]))
    x = f["/snapshots/" + steps[0] + "/capsule0/vertices"][:]
r = np.linalg.norm(x - x.mean(axis=0), axis=1)
want = float(sys.argv[2])
# An icosphere's vertices lie on the sphere; two steps of shear move them by < 1e-3 dx.
ok = abs(r.mean() - want) < 2e-3 and r.std() < 2e-3
print(("ok" if ok else "FAIL") + ": mesh radius %.5f (spread %.1e), want %g" % (r.mean(), r.std(), want))
sys.exit(0 if ok else 1)
PY
done
exit $fail
