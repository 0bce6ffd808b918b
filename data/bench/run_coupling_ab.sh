#!/usr/bin/env bash
# Coupling cost of two builds, alternated call by call so that the host's
# drifting bandwidth hits both alike (issue 14, item 2): `softpair bench
# --capsules 2 --half` (capsules by halves, FP32) at the sweep tier (280 x 80
# x 40, a = 8, 1280 faces) and at the paper's pair box (560 x 160 x 80, a = 16,
# 5120 faces), 1 and 2 threads, in the duct's flow (the bench's default --re-c 10
# since session 22; earlier lines ran at rest). One JSON line per call, with the label of the
# build ("A" or "B") and the round; each line carries its build's commit.
# usage: run_coupling_ab.sh A_SOFTPAIR B_SOFTPAIR ROUNDS OUT.jsonl
set -eu
a=$1 b=$2 rounds=$3 out=$4
sweep=(--nx 280 --ny 80 --nz 40 --a 8 --faces 1280 --steps 1500)
paper=(--nx 560 --ny 160 --nz 80 --a 16 --faces 5120 --steps 300)
for r in $(seq "$rounds"); do
  for box in sweep paper; do
    for t in 1 2; do
      [ "$box" = paper ] && [ "$t" = 1 ] && continue  # the paper's box: 2 threads only (its runs are cluster jobs)
      for label in A B; do
        bin=$a; [ "$label" = B ] && bin=$b
        if [ "$box" = sweep ]; then args=("${sweep[@]}"); else args=("${paper[@]}"); fi
        line=$(OMP_NUM_THREADS=$t "$bin" bench --capsules 2 "${args[@]}" --half --precision fp32 --threads "$t" --json)
        echo "{\"build\": \"$label\", \"round\": $r, \"box\": \"$box\", ${line#\{}" >> "$out"
      done
    done
  done
done
