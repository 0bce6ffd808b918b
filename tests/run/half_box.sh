#!/usr/bin/env bash
# The half box (issue 14): a capsule pair on the mid-plane y = 0 of a
# rectangular duct, run in the whole box and in its half y >= 0 with a
# symmetry face (numerics.symmetry = "y"), FP64. The capsules' series must
# agree to round-off: centroids, deformation, area and volume to 1e-9
# (in units of a; FP64 round-off grown over 300 steps stays far below). The
# half box computes the capsules by halves, the full box whole.
# usage: half_box.sh path/to/softpair
set -u
sp="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/pair.toml" <<'TOML'
[scene]
kind = "duct"
[flow]
Re_c = 10
reference_length = "h"
[box]
size = [14.0, 10.0, 5.0]
[numerics]
a = 5
precision = "fp64"
[[capsule]]
La = 10
kappa_b = 0.00287
faces = 1280
position = [2.2, 0.0, -0.2]
[[capsule]]
La = 10
kappa_b = 0.00287
faces = 1280
position = [-2.2, 0.0, 0.3]
[run]
steps = 300
output_every = 1.0
TOML
fail=0
"$sp" run "$work/pair.toml" --out "$work/full" >/dev/null 2>"$work/full.err" || { echo "FAIL: full box run"; cat "$work/full.err"; exit 1; }
"$sp" run "$work/pair.toml" --out "$work/half" --set 'numerics.symmetry="y"' >/dev/null 2>"$work/half.err" \
  || { echo "FAIL: half box run"; cat "$work/half.err"; exit 1; }
/usr/bin/python3 - "$work/full/series.h5" "$work/half/series.h5" <<'PY' || fail=1
import sys, h5py, numpy as np
full, half = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
derived = half.attrs["derived"]
derived = derived.decode() if isinstance(derived, bytes) else str(derived)
if "half of y >= 0" not in derived:
    print("FAIL: the half-box run does not say it ran the half box"); sys.exit(1)
# Both capsules sit on the plane as icospheres: they go by halves there, and
# stay whole in the full box (capsule_flow.hpp, mirror_meshes).
if float(half.attrs["capsules_by_halves"]) != 2 or float(full.attrs["capsules_by_halves"]) != 0:
    print("FAIL: capsules by halves: half box", half.attrs["capsules_by_halves"], "full box", full.attrs["capsules_by_halves"]); sys.exit(1)
worst = 0.0
for k in (0, 1):
    a, b = full[f"series/capsule{k}"], half[f"series/capsule{k}"]
    if len(a["step"]) != len(b["step"]) or len(a["step"]) < 5:
        print("FAIL: series lengths differ or are short"); sys.exit(1)
    for col in ("x", "y", "z", "D", "area_rel", "volume_rel"):
        d = float(np.max(np.abs(a[col][:] - b[col][:])))
        worst = max(worst, d)
        if d > 1e-9:
            print(f"FAIL: capsule {k} {col} differs by {d:.3e}"); sys.exit(1)
    moved = float(np.max(np.abs(a["x"][:] - a["x"][0])))
    if moved < 0.1:
        print(f"FAIL: capsule {k} barely moved ({moved:.3g} a): the test would not see an error"); sys.exit(1)
print(f"ok: full and half box agree, largest difference {worst:.2e} (x, y, z, D, area, volume)")
PY
exit $fail
