#!/usr/bin/env bash
# Studies behind the capsule-shear rung's error budget (issue 3): what moves the
# steady Taylor deformation of a neo-Hookean capsule at Ca = 0.05 away from
# Ramanujan & Pozrikidis (1998), and the Skalak small-Ca check (D = 6 Ca).
# Each case is one scene run (data/scenes/capsule_shear_reduced.toml + --set),
# kept with its provenance under data/results/capsule_shear/study/<case>/.
# usage: validation/capsule_shear/study.sh [SOFTPAIR] [CASE...]   (default: all cases, in order)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
softpair=${1:-$root/build/softpair}
shift || true
scene=$root/data/scenes/capsule_shear_reduced.toml
out=$root/data/results/capsule_shear/study
declare -A cases=(
  [nh_ca0.05_a6_1280_re0.05]="--set numerics.a=6"
  [nh_ca0.05_a6_1280_re0.01]="--set numerics.a=6 --set flow.Re_p=0.01"
  [nh_ca0.05_a6_5120_re0.05]="--set numerics.a=6 --set capsule.0.faces=5120"
  [sk_ca0.0125_a6_1280_re0.05]="--set numerics.a=6 --set 'capsule.0.law=\"skalak\"' --set capsule.0.kappa_alpha=2.0 --set capsule.0.Ca=0.0125 --set run.strain=6.0"
  [sk_ca0.0125_a8_5120_re0.05]="--set numerics.a=8 --set capsule.0.faces=5120 --set 'capsule.0.law=\"skalak\"' --set capsule.0.kappa_alpha=2.0 --set capsule.0.Ca=0.0125 --set run.strain=6.0"
  [nh_ca0.05_a10_5120_re0.05]="--set numerics.a=10 --set capsule.0.faces=5120"
  [nh_ca0.05_a12_5120_re0.05]="--set numerics.a=12 --set capsule.0.faces=5120"
  [nh_ca0.05_a8_20480_re0.05]="--set numerics.a=8 --set capsule.0.faces=20480"
  [nh_ca0.05_a6_1280_re0.05_k2pt]="--set numerics.a=6 --set 'numerics.kernel=\"2pt\"'"
  [nh_ca0.05_a6_1280_re0.05_k4pt]="--set numerics.a=6 --set 'numerics.kernel=\"4pt\"'"
)
order=(nh_ca0.05_a6_1280_re0.05 nh_ca0.05_a6_1280_re0.01 nh_ca0.05_a6_5120_re0.05 sk_ca0.0125_a6_1280_re0.05
       sk_ca0.0125_a8_5120_re0.05 nh_ca0.05_a10_5120_re0.05
       nh_ca0.05_a12_5120_re0.05 nh_ca0.05_a8_20480_re0.05 nh_ca0.05_a6_1280_re0.05_k2pt
       nh_ca0.05_a6_1280_re0.05_k4pt)
[ $# -gt 0 ] && order=("$@")
mkdir -p "$out"
for c in "${order[@]}"; do
  [ -n "${cases[$c]+x}" ] || { echo "unknown case $c" >&2; exit 2; }
  if [ -f "$out/$c/done" ]; then echo "have $c"; continue; fi
  rm -rf "$out/$c"
  echo "run $c"
  eval "\"$softpair\" run \"$scene\" --out \"$out/$c\" ${cases[$c]}" > "$out/$c.log" 2>&1 || { tail -3 "$out/$c.log"; exit 1; }
  mv "$out/$c.log" "$out/$c/log.txt"; rm -f "$out/$c/checkpoint.bin"; touch "$out/$c/done"
done
