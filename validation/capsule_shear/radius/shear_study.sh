#!/usr/bin/env bash
# Capsule-shear runs behind the effective radius (issue 15, items 1 and 3): the
# linear regime (neo-Hookean, Ca = 0.003, kappa_b = 0, Re_p = 0.05, box 10a, FP64,
# 3-point kernel) at a = 6, 8, 12, and the scene option
# numerics.hydrodynamic_radius_correction. One scene run per case
# (data/scenes/capsule_shear_reduced.toml + --set) under
# data/results/capsule_shear/radius/shear/<case>/ (series.h5 etc. stay
# uncommitted), then shear/summary.json: D averaged over the plateau window
# gamma_dot t in [0.5, 1.3] (linear cases, see README.md) or over the last 20 %
# of the strain (Ca = 0.05, as the rung), with provenance from each series.h5.
# usage: validation/capsule_shear/radius/shear_study.sh [SOFTPAIR] [CASE...]
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
softpair=${1:-$root/build/softpair}
shift || true
scene=$root/data/scenes/capsule_shear_reduced.toml
out=$root/data/results/capsule_shear/radius/shear
lin="--set capsule.0.Ca=0.003 --set run.strain=1.3"
corr="--set numerics.hydrodynamic_radius_correction=0.45"
declare -A cases=(
  [nh_ca0.003_a6_1280]="$lin --set numerics.a=6"
  [nh_ca0.003_a8_5120]="$lin --set numerics.a=8 --set capsule.0.faces=5120"
  [nh_ca0.003_a12_5120]="$lin --set numerics.a=12 --set capsule.0.faces=5120"
  [nh_ca0.003_a6_1280_corr0.45]="$lin --set numerics.a=6 $corr"
  [nh_ca0.003_a8_5120_corr0.45]="$lin --set numerics.a=8 --set capsule.0.faces=5120 $corr"
  [nh_ca0.05_a6_1280_corr0.45]="--set numerics.a=6 $corr"
)
order=(nh_ca0.003_a6_1280 nh_ca0.003_a8_5120 nh_ca0.003_a6_1280_corr0.45 nh_ca0.003_a8_5120_corr0.45
       nh_ca0.05_a6_1280_corr0.45 nh_ca0.003_a12_5120)
[ $# -gt 0 ] && order=("$@")
mkdir -p "$out"
for c in "${order[@]}"; do
  [ -n "${cases[$c]+x}" ] || { echo "unknown case $c" >&2; exit 2; }
  if [ -f "$out/$c/done" ]; then echo "have $c"; continue; fi
  if [ -f "$out/$c/checkpoint.bin" ]; then
    echo "resume $c"; "$softpair" run --resume "$out/$c" >> "$out/$c.log" 2>&1 || { tail -3 "$out/$c.log"; exit 1; }
  else
    rm -rf "$out/$c"; echo "run $c"
    # shellcheck disable=SC2086
    "$softpair" run "$scene" --out "$out/$c" --no-csv ${cases[$c]} > "$out/$c.log" 2>&1 || { tail -3 "$out/$c.log"; exit 1; }
  fi
  mv "$out/$c.log" "$out/$c/log.txt"; rm -f "$out/$c/checkpoint.bin"; touch "$out/$c/done"
done
/usr/bin/python3 - "$out" <<'PY'
import glob, json, os, sys
import h5py
out = sys.argv[1]
rows = {}
def text(v):  # HDF5 string attributes read back as bytes or str
    return v.decode() if isinstance(v, bytes) else str(v)
for d in sorted(glob.glob(os.path.join(out, "*/done"))):
    d = os.path.dirname(d)
    with h5py.File(os.path.join(d, "series.h5")) as f:
        a = f.attrs
        s = f["/series/capsule0"]
        t, D, inc = s["time"][:], s["D"][:], s["inclination_deg"][:]
        import tomllib
        sc = tomllib.loads(text(a["scene"]))
        over = open(os.path.join(d, "overrides.txt")).read().split()
        val = {o.split("=", 1)[0]: o.split("=", 1)[1] for o in over if "=" in o}
        ca = float(val.get("capsule.0.Ca", sc["capsule"][0]["Ca"]))
        lo, hi = (0.5, 1.3) if t[-1] < 2 else (0.8 * t[-1], t[-1])
        w = (t >= lo - 1e-9) & (t <= hi + 1e-9)
        mean = float(D[w].mean())
        half = (t >= lo - 1e-9) & (t < 0.5 * (lo + hi))
        drift = float(D[w & ~half].mean() / D[half].mean() - 1)  # second half of the window against the first
        rows[os.path.basename(d)] = {
            "Ca": ca, "a": float(a["a"]), "overrides": over, "window": [lo, hi], "D": mean,
            "D_over_25_4_Ca": mean / (6.25 * ca), "window_drift": drift, "inclination_deg": float(inc[w].mean()),
            "min_volume_rel": float(s["volume_rel"][:].min()), "steps": int(a["steps_done"]),
            "nodes": [int(a["nodes_x"]), int(a["nodes_y"]), int(a["nodes_z"])],
            "git_commit": text(a["git_commit"]), "threads": int(a["threads"]),
            "wall_seconds": float(a["wall_seconds_total"]), "scene": "data/scenes/capsule_shear_reduced.toml"}
json.dump({"what": "capsule in shear, steady D (validation/capsule_shear/radius/README.md)", "cases": rows},
          open(os.path.join(out, "summary.json"), "w"), indent=1)
print("| case | a | Ca | window | D | D/(25/4 Ca) | window drift | inclination | wall (s) |")
print("|---|---|---|---|---|---|---|---|---|")
for c, r in rows.items():
    print("| %s | %g | %g | %.2f-%.2f | %.5f | %.4f | %+.2e | %.1f | %.0f |" % (
        c, r["a"], r["Ca"], r["window"][0], r["window"][1], r["D"], r["D_over_25_4_Ca"], r["window_drift"],
        r["inclination_deg"], r["wall_seconds"]))
PY
