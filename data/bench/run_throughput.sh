#!/usr/bin/env bash
# Pair-run throughput at the sweep tier (issue 14's closing number): the
# reduced pair scene (data/scenes/pair_rect_duct_reduced.toml: a = 8, 1280
# faces) in FP32 for 50 t_ad, with the binary from before issue 14 (whole box)
# and a later one (half box, capsules by halves), interleaved round by round
# so that the host's drifting bandwidth hits all modes alike:
#   before: whole box, 1 run x 2 threads
#   after:  half box,  1 run x 2 threads
#   par:    half box,  2 runs x 1 thread side by side (a sweep's -j 2)
# One JSON line per run (wall, output and checkpoint seconds from its series.h5).
# usage: run_throughput.sh BEFORE_SOFTPAIR AFTER_SOFTPAIR ROUNDS OUT.jsonl
set -eu
before=$1 after=$2 rounds=$3 out=$4
src=$(cd "$(dirname "$0")/../.." && pwd)
scene="$src/data/scenes/pair_rect_duct_reduced.toml"
work=$(mktemp -d /tmp/sp-throughput.XXXXXX)
trap 'rm -rf "$work"' EXIT
common=(--set numerics.precision=\"fp32\" --set run.advection_times=50)
half=(--set numerics.symmetry=\"y\" --no-csv)
record() {  # name round binary-label mode threads dir
  /usr/bin/python3 - "$@" >> "$out" <<'PY'
import sys, json, h5py
name, rnd, label, mode, threads, d = sys.argv[1:7]
f = h5py.File(d + "/series.h5", "r")
def attr(k):
    v = f.attrs.get(k)
    if v is None: return None
    v = v.decode() if isinstance(v, bytes) else v
    try: return float(v)
    except (TypeError, ValueError): return str(v)
print(json.dumps({"run": name, "round": int(rnd), "binary": label, "mode": mode, "a": 8, "faces": 1280,
                  "precision": "fp32", "advection_times": 50, "wall_seconds": attr("wall_seconds"),
                  "output_seconds": attr("output_seconds"), "checkpoint_seconds": attr("checkpoint_seconds"),
                  "capsules_by_halves": attr("capsules_by_halves"), "git_commit": attr("git_commit"),
                  "threads": float(threads)}))
PY
}
for r in $(seq 1 "$rounds"); do
  OMP_NUM_THREADS=2 "$before" run "$scene" "${common[@]}" --out "$work/before$r" > /dev/null
  record "before$r" "$r" "before issue 14" "whole box, 1 run x 2 threads" 2 "$work/before$r"
  OMP_NUM_THREADS=2 "$after" run "$scene" "${common[@]}" "${half[@]}" --out "$work/after$r" > /dev/null
  record "after$r" "$r" "after" "half box, 1 run x 2 threads" 2 "$work/after$r"
  OMP_NUM_THREADS=1 "$after" run "$scene" "${common[@]}" "${half[@]}" --out "$work/par${r}a" > /dev/null &
  OMP_NUM_THREADS=1 "$after" run "$scene" "${common[@]}" "${half[@]}" --out "$work/par${r}b" > /dev/null
  wait
  record "par${r}a" "$r" "after" "half box, 2 runs x 1 thread side by side" 1 "$work/par${r}a"
  record "par${r}b" "$r" "after" "half box, 2 runs x 1 thread side by side" 1 "$work/par${r}b"
done
