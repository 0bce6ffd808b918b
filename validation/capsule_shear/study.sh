#!/usr/bin/env bash
# Studies behind the capsule-shear rung's error budget (issue 3): what moves the
# steady Taylor deformation of a neo-Hookean capsule at Ca = 0.05 away from
# Ramanujan & Pozrikidis (1998), and the Skalak small-Ca check (D = 6 Ca).
# Each case is one scene run (data/scenes/capsule_shear_reduced.toml + --set),
# kept with its provenance under data/results/capsule_shear/study/<case>/.
# usage: validation/capsule_shear/study.sh [SOFTPAIR] [CASE...]   (default: all cases, in order)
#        validation/capsule_shear/study.sh --table   (markdown table of the finished cases)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
if [ "${1:-}" = "--table" ]; then
  # Steady values: means over the last 20 % of the strain (as the rung); D from the inertia
  # ellipsoid (column D), D_profile from the trace in the shear plane; smallest volume ratio.
  echo "| case | strain | D | D_profile | inclination (deg) | min V/V0 | wall (s) | threads |"
  echo "|---|---|---|---|---|---|---|---|"
  for d in "$root"/data/results/capsule_shear/study/*/; do
    [ -f "$d/done" ] || continue
    c=$(basename "$d")
    wall=$(/usr/bin/python3 -c "import h5py,sys; a=h5py.File(sys.argv[1]).attrs; print('%.0f %d' % (a['wall_seconds_total'] if 'wall_seconds_total' in a else a['wall_seconds'], a['threads']))" "$d/series.h5" 2>/dev/null || echo "- -")
    awk -F, -v c="$c" -v w="$wall" '!/^#/ { n++; t[n]=$2; D[n]=$9; P[n]=$15; I[n]=$10; V[n]=$12; if ($2 > tmax) tmax = $2 }
      END { vmin = 1; for (i = 1; i <= n; i++) { if (t[i] >= 0.8 * tmax) { s += D[i]; p += P[i]; a += I[i]; k++ } if (V[i] < vmin) vmin = V[i] }
            split(w, ww, " "); printf "| %s | %.1f | %.4f | %.4f | %.1f | %.5f | %s | %s |\n", c, tmax, s / k, p / k, a / k, vmin, ww[1], ww[2] }' "$d/capsule0.csv"
  done
  exit 0
fi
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
  [nh_ca0.05_a8_5120_re0.05]="--set numerics.a=8 --set capsule.0.faces=5120"
  [nh_ca0.05_a8_5120_re0.05_fp32]="--set numerics.a=8 --set capsule.0.faces=5120 --set 'numerics.precision=\"fp32\"'"
  [nh_ca0.1_a12_5120_re0.05]="--set numerics.a=12 --set capsule.0.faces=5120 --set capsule.0.Ca=0.1"
  [nh_ca0.05_a16_5120_re0.05_fp32]="--set numerics.a=16 --set capsule.0.faces=5120 --set 'numerics.precision=\"fp32\"'"
  # Box-size study (x flow, y vorticity, z walls): the walls and the periodic images at 10 a confine
  # the capsule; vort20 / vort10: only y at 20 a, or all but y;
  # Ramanujan & Pozrikidis is unbounded. FP32 (its a = 8 D equals FP64's to 0.07 %).
  [nh_ca0.05_a6_1280_re0.05_fp32_box10]="--set 'numerics.precision=\"fp32\"'"
  [nh_ca0.05_a6_1280_re0.05_fp32_box16]="--set 'numerics.precision=\"fp32\"' --set 'box.size=[16.0,16.0,16.0]'"
  [nh_ca0.05_a6_1280_re0.05_fp32_box20]="--set 'numerics.precision=\"fp32\"' --set 'box.size=[20.0,20.0,20.0]'"
  [nh_ca0.05_a6_1280_re0.05_fp32_box10_vort20]="--set 'numerics.precision=\"fp32\"' --set 'box.size=[10.0,20.0,10.0]'"
  [nh_ca0.05_a6_1280_re0.05_fp32_box20_vort10]="--set 'numerics.precision=\"fp32\"' --set 'box.size=[20.0,10.0,20.0]'"
  # The best run without the 10 a box's confinement: 15 a along the flow and the walls (where the
  # box study finds all of it; 15 a and 16 a give the same D at a = 6), 10 a along the vorticity
  # (which changes D by < 1e-4). Strain 6: D is steady from 4 on (the box-10 a = 16 run's mean over
  # 4.8-6 is 0.013 % below its mean over 6.4-8).
  [nh_ca0.05_a16_5120_re0.05_fp32_box15_vort10]="--set numerics.a=16 --set capsule.0.faces=5120 --set 'numerics.precision=\"fp32\"' --set 'box.size=[15.0,10.0,15.0]' --set run.strain=6.0"
)
order=(nh_ca0.05_a6_1280_re0.05 nh_ca0.05_a6_1280_re0.01 nh_ca0.05_a6_5120_re0.05 sk_ca0.0125_a6_1280_re0.05
       sk_ca0.0125_a8_5120_re0.05 nh_ca0.05_a10_5120_re0.05
       nh_ca0.05_a12_5120_re0.05 nh_ca0.05_a8_20480_re0.05 nh_ca0.05_a6_1280_re0.05_k2pt
       nh_ca0.05_a6_1280_re0.05_k4pt nh_ca0.05_a8_5120_re0.05 nh_ca0.05_a8_5120_re0.05_fp32
       nh_ca0.05_a16_5120_re0.05_fp32 nh_ca0.1_a12_5120_re0.05
       nh_ca0.05_a6_1280_re0.05_fp32_box10 nh_ca0.05_a6_1280_re0.05_fp32_box16 nh_ca0.05_a6_1280_re0.05_fp32_box20
       nh_ca0.05_a6_1280_re0.05_fp32_box10_vort20 nh_ca0.05_a6_1280_re0.05_fp32_box20_vort10
       nh_ca0.05_a16_5120_re0.05_fp32_box15_vort10)
[ $# -gt 0 ] && order=("$@")
mkdir -p "$out"
for c in "${order[@]}"; do
  [ -n "${cases[$c]+x}" ] || { echo "unknown case $c" >&2; exit 2; }
  if [ -f "$out/$c/done" ]; then echo "have $c"; continue; fi
  if [ -f "$out/$c/checkpoint.bin" ]; then
    # An interrupted run (SIGTERM writes a checkpoint): continue it, same bits as uninterrupted.
    echo "resume $c"
    "$softpair" run --resume "$out/$c" >> "$out/$c.log" 2>&1 || { tail -3 "$out/$c.log"; exit 1; }
  else
    rm -rf "$out/$c"
    echo "run $c"
    eval "\"$softpair\" run \"$scene\" --out \"$out/$c\" ${cases[$c]}" > "$out/$c.log" 2>&1 || { tail -3 "$out/$c.log"; exit 1; }
  fi
  mv "$out/$c.log" "$out/$c/log.txt"; rm -f "$out/$c/checkpoint.bin"; touch "$out/$c/done"
done
