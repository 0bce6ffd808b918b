#!/usr/bin/env bash
# Hydrodynamic radius of a stiff capsule from its settling speed in a periodic
# cube (issue 15, item 2): one capsule_settle run per case, one JSON object per
# case under data/results/capsule_shear/radius/settle/<case>.json (provenance
# inside: git commit, build, threads, wall time), then summary.json.
# usage: validation/capsule_shear/radius/settle_study.sh [BUILD_DIR] [CASE...]
#        (default: build, all cases; a case whose JSON exists is kept)
# Runs one case at a time; OMP_NUM_THREADS is honoured (the study used 1).
set -euo pipefail
root=$(cd "$(dirname "$0")/../../.." && pwd)
build=${1:-$root/build}
shift || true
out=$root/data/results/capsule_shear/radius/settle
mkdir -p "$out"
# case name -> capsule_settle arguments (box edge in units of a; Re_S = 0.01, Ca_S = 1e-3).
declare -A cases=(
  [k3_a6_box8]="--kernel 3pt --a 6 --box 8"
  [k2_a6_box8]="--kernel 2pt --a 6 --box 8"
  [k4_a6_box8]="--kernel 4pt --a 6 --box 8"
  [k3_a8_box8]="--kernel 3pt --a 8 --box 8"
  [k2_a8_box8]="--kernel 2pt --a 8 --box 8"
  [k4_a8_box8]="--kernel 4pt --a 8 --box 8"
  # Checks of the measurement itself: the periodic-array correction (a larger
  # box must give the same R_eff), the mesh (5120 faces), the Reynolds number.
  [k3_a6_box12]="--kernel 3pt --a 6 --box 12"
  [k3_a6_box8_5120]="--kernel 3pt --a 6 --box 8 --faces 5120"
  [k3_a6_box8_re0.002]="--kernel 3pt --a 6 --box 8 --re 0.002"
  # a = 12 with 5120 faces keeps the mesh edge of a = 6 with 1280 (0.9 dx): the
  # second resolution at the same mesh-to-lattice ratio, for each kernel.
  [k3_a12_box8]="--kernel 3pt --a 12 --box 8 --faces 5120"
  [k2_a12_box8]="--kernel 2pt --a 12 --box 8 --faces 5120"
  [k4_a12_box8]="--kernel 4pt --a 12 --box 8 --faces 5120"
  # The best-resolution shear run's a and mesh (a = 16, 5120 faces, edge 1.2 dx).
  [k3_a16_box8]="--kernel 3pt --a 16 --box 8 --faces 5120"
  # The mesh edge of the shear rung's a = 8 runs (5120 faces, 0.6 dx).
  [k3_a8_box8_5120]="--kernel 3pt --a 8 --box 8 --faces 5120"
  # The scene option numerics.hydrodynamic_radius_correction: the mesh at a - delta.
  [k3_a6_box8_corr0.45]="--kernel 3pt --a 6 --box 8 --mesh-radius-offset 0.45"
  [k3_a8_box8_corr0.45]="--kernel 3pt --a 8 --box 8 --mesh-radius-offset 0.45"
  # delta depends on tau (BGK): the Fig. 11 tier runs at tau = 1.5 (set B's
  # duct in units of a is twice as large, so tau = 1 would halve Ma and double
  # the steps); its correction keeps the paper's radius as the a = 8, tau = 1
  # tier does: delta(8, 1.5) - (8/16) delta(16, 1) (README section 2, 'δ and τ').
  [k3_a8_box8_tau1.5]="--kernel 3pt --a 8 --box 8 --tau 1.5"
  [k3_a8_box8_tau0.8]="--kernel 3pt --a 8 --box 8 --tau 0.8"
  [k3_a8_box8_tau0.75]="--kernel 3pt --a 8 --box 8 --tau 0.75"
  [k3_a8_box8_tau1.5_corr0.042]="--kernel 3pt --a 8 --box 8 --tau 1.5 --mesh-radius-offset 0.042"
)
order=(k3_a6_box8 k2_a6_box8 k4_a6_box8 k3_a8_box8 k2_a8_box8 k4_a8_box8 k3_a6_box12 k3_a6_box8_5120
       k3_a6_box8_re0.002 k3_a6_box8_corr0.45 k3_a8_box8_corr0.45 k3_a12_box8 k3_a8_box8_5120
       k2_a12_box8 k4_a12_box8 k3_a16_box8 k3_a8_box8_tau1.5 k3_a8_box8_tau0.8 k3_a8_box8_tau1.5_corr0.042 k3_a8_box8_tau0.75)
[ $# -gt 0 ] && order=("$@")
for c in "${order[@]}"; do
  [ -n "${cases[$c]+x}" ] || { echo "unknown case $c" >&2; exit 2; }
  [ -s "$out/$c.json" ] && { echo "have $c"; continue; }
  echo "run $c"
  # shellcheck disable=SC2086
  "$build/validation/capsule_settle" ${cases[$c]} > "$out/$c.json.tmp" && mv "$out/$c.json.tmp" "$out/$c.json"
done
/usr/bin/python3 - "$out" <<'PY'
import glob, json, os, sys
out = sys.argv[1]
rows = {}
for f in sorted(glob.glob(os.path.join(out, "*.json"))):
    if f.endswith("summary.json"):
        continue
    d = json.load(open(f))
    d.pop("U_history", None)
    rows[os.path.basename(f)[:-5]] = d
json.dump({"what": "hydrodynamic radius of a stiff capsule settling in a periodic cube "
                   "(validation/capsule_shear/radius/README.md)", "cases": rows},
          open(os.path.join(out, "summary.json"), "w"), indent=1)
print("| case | kernel | a | mesh radius | L | faces | U/U_S | R_eff | delta (dx) | wall (s) |")
print("|---|---|---|---|---|---|---|---|---|---|")
for c, d in rows.items():
    print("| %s | %s | %g | %g | %d | %d | %.4f | %.4f | %.3f | %.0f |" % (
        c, d["kernel"], d["a"], d["mesh_radius"], d["box_nodes"], d["faces"], d["U"] / d["U_stokes_nominal"],
        d["R_eff"], d["delta"], d["wall_s"]))
PY
