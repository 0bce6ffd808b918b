#!/usr/bin/env bash
# Fluid-kernel benchmark table for the closing notes: periodic boxes 64^3,
# 128^3, 200^3, FP64 and FP32, 1 and 2 threads, uniform body force, BGK,
# median of 7 repetitions. Writes one JSON object per line.
# usage: data/bench/run_fluid_bench.sh build/softpair > data/bench/fluid_<date>.jsonl
set -euo pipefail
sp="${1:-build/softpair}"
for n in 64 128 200; do
  for p in fp64 fp32; do
    for t in 1 2; do
      "$sp" bench --size "$n" --precision "$p" --threads "$t" --repetitions 7 --json
    done
  done
done
