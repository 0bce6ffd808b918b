#!/usr/bin/env bash
# Stop when decided (issue 13, item 2): a capsule in a square duct with
# [run] stop_when = "lateral_equilibrium" and a loose criterion (a lateral
# speed below 0.01 a/t_ad for 5 t_ad; at a = 4 and Re_c = 10 it migrates at
# about 0.002 a/t_ad, so it decides at t = 5 of 12) ends early through the normal end: exit 0, status
# finished, the reason and the time in series.h5; its series is bit for bit
# the first rows of the same run without the stop; --resume of the stopped
# run does not carry on (nothing written). usage: stop_when.sh path/to/softpair
set -u
sp="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/../common.sh"  # check, attr, scenes
{ cat "$scenes/square_duct_capsule.toml"; printf '[run]\nadvection_times = 12\noutput_every = 0.5\n'; } > "$work/duct.toml"
"$sp" run "$work/duct.toml" --out "$work/full" > /dev/null 2>&1 || { echo "FAIL: unstopped run"; exit 1; }
msg=$("$sp" run "$work/duct.toml" --out "$work/stop" --set 'run.stop_when="lateral_equilibrium"' \
      --set run.stop_window=5.0 --set run.stop_speed=0.01 2>&1 >/dev/null); rc=$?
check "stopped run exits 0 and says why" '[ $rc -eq 0 ] && grep -q "stopped once decided: lateral equilibrium" <<<"$msg"'
/usr/bin/python3 - "$work/full/series.h5" "$work/stop/series.h5" <<'PY' || fail=1
import sys, h5py, numpy as np
full, stop = h5py.File(sys.argv[1]), h5py.File(sys.argv[2])
a, b = full["series/capsule0"], stop["series/capsule0"]
n, m = len(a["time"]), len(b["time"])
attr = lambda f, k: f.attrs[k].decode() if isinstance(f.attrs[k], bytes) else str(f.attrs[k])
if not (5 <= m < n):
    print(f"FAIL: the stopped run has {m} rows, the full one {n}: it did not stop early"); sys.exit(1)
for col in a.keys():
    if not np.array_equal(a[col][:m], b[col][:]):
        print(f"FAIL: column {col} differs from the unstopped run's first {m} rows"); sys.exit(1)
if attr(stop, "status") != "finished" or "lateral equilibrium" not in attr(stop, "stop_reason"):
    print("FAIL: status/stop_reason not recorded"); sys.exit(1)
if abs(float(stop.attrs["stopped_at_time"]) - float(b["time"][-1])) > 1e-12:
    print("FAIL: stopped_at_time is not the last row's time"); sys.exit(1)
print(f"ok: stopped at t = {float(b['time'][-1])} after {m} of {n} rows; series bit-identical to the unstopped run's; reason: {attr(stop, 'stop_reason')}")
PY
sum0=$(md5sum "$work/stop/series.h5")
msg=$("$sp" run --resume "$work/stop" 2>&1); rc=$?
check "resume of a stopped run does not carry on" '[ $rc -eq 0 ] && grep -q "has finished" <<<"$msg" && [ "$(md5sum "$work/stop/series.h5")" = "$sum0" ]'

# A pair (issue 16): the leading capsule on the centreline, the lagging one
# at 0.4h, dx0 = 3a at a = 4 in the rectangular duct: the leader runs away at
# about 0.1 a/t_ad; with the scatter distance at 4a the run stops as a scatter
# within 30 t_ad, and the analysis classifies its series the same way.
cat > "$work/pair.toml" <<'TOML'
[scene]
kind = "duct"
[flow]
Re_c = 10
reference_length = "h"
[box]
size = [35.0, 10.0, 5.0]
[numerics]
a = 4
symmetry = "y"
precision = "fp32"
[[capsule]]
La = 100
faces = 320
position = [1.5, 0.0, 0.0]
[[capsule]]
La = 100
faces = 320
position = [-1.5, 0.0, 1.0]
[run]
advection_times = 30
output_every = 1.0
stop_when = "pair_decided"
stop_window = 10
stop_scatter_distance = 4.0
interaction_range = 1.0
TOML
msg=$("$sp" run "$work/pair.toml" --out "$work/pair" --no-csv 2>&1 >/dev/null); rc=$?
check "pair run stops once scattered" '[ $rc -eq 0 ] && grep -q "stopped once decided: pair decided: scatter" <<<"$msg"'
msg=$("$sp" analyse duct-pair --out "$work/pair_summary" "$work/pair" 2>&1); rc=$?
check "duct-pair analysis agrees: scatter, decided before 30 t_ad" \
  '[ $rc -eq 0 ] && /usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1]))[\"runs\"][0]; sys.exit(not (r[\"type\"]==\"scatter\" and r[\"decided\"] and r[\"t_decided\"] < 29))" "$work/pair_summary/summary.json"'
# numerics.inverted_elements = "count" (session 23): the same run, whose
# membranes never invert, gives the same trajectory bit for bit, adds the two
# count columns (all zero) and the summary reports them; the default run has
# neither.
msg=$("$sp" run "$work/pair.toml" --out "$work/pair_count" --no-csv --set 'numerics.inverted_elements="count"' 2>&1 >/dev/null); rc=$?
check "counting inverted elements: the run stops alike" '[ $rc -eq 0 ] && grep -q "stopped once decided: pair decided: scatter" <<<"$msg"'
check "counting inverted elements: same x and z bits, zero counts, columns only when asked" \
  'HDF5_USE_FILE_LOCKING=FALSE /usr/bin/python3 -c "
import h5py, numpy as np, sys
a = h5py.File(sys.argv[1], \"r\")[\"series\"]; b = h5py.File(sys.argv[2], \"r\")[\"series\"]
ok = all(np.array_equal(a[\"capsule%d/%s\" % (k, c)][:], b[\"capsule%d/%s\" % (k, c)][:]) for k in (0, 1) for c in (\"x\", \"z\"))
ok = ok and \"inverted_max\" not in a[\"capsule0\"] and all(np.all(b[\"capsule%d/%s\" % (k, c)][:] == 0) for k in (0, 1) for c in (\"inverted_max\", \"inverted_step_fraction\"))
sys.exit(not ok)" "$work/pair/series.h5" "$work/pair_count/series.h5"'
msg=$("$sp" analyse duct-pair --out "$work/pair_count_summary" "$work/pair_count" 2>&1); rc=$?
check "duct-pair analysis reports the counts (zero) only for the counting run" \
  '[ $rc -eq 0 ] && /usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1]))[\"runs\"][0]; q=json.load(open(sys.argv[2]))[\"runs\"][0]; sys.exit(not (r[\"inverted_elements\"]=={\"max\": 0, \"step_fraction\": 0} and \"inverted_elements\" not in q and r[\"type\"]==q[\"type\"]))" "$work/pair_count_summary/summary.json" "$work/pair_summary/summary.json"'
rm -f "$work/pair/pair.dat"  # written again by pair-dynamics alone (Figs. 9, 10, 14, 16 plot it)
msg=$("$sp" analyse pair-dynamics --vary dx0 --out "$work/pair_dyn" "$work/pair" 2>&1); rc=$?
check "pair-dynamics over the same run: one pair, not stable, no oscillation fitted" \
  '[ $rc -eq 0 ] && grep -q "1 pairs (0 stable)" <<<"$msg" && /usr/bin/python3 -c "import json,sys; p=json.load(open(sys.argv[1]))[\"pairs\"][0]; sys.exit(not (p[\"type\"]==\"scatter\" and \"gamma\" not in p))" "$work/pair_dyn/summary.json"'
check "pair-dynamics writes pair.dat, with the type in its header" '[ $(grep -vc "^#" "$work/pair/pair.dat") -ge 5 ] && head -1 "$work/pair/pair.dat" | grep -q "type scatter"'
exit $fail
