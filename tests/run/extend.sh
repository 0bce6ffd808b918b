#!/usr/bin/env bash
# Lengthening an interrupted run (run --resume DIR --extend T, and a sweep
# whose tier's bound grows): a capsule in a square duct run to 12 t_ad
# straight, against the same run begun with a bound of 8, stopped with SIGTERM
# part-way, lengthened to 12 and resumed: the series are bit for bit the same.
# Refused, naming the reason, with nothing changed: --extend without
# --resume, a new end not beyond the old one, a finished run. A sweep whose
# tier goes from 8 to 12 t_ad lengthens its interrupted run (no new start) and
# ends with the same series. usage: extend.sh path/to/softpair
set -u
sp="$1"
work=$(mktemp -d)
trap '[ -n "${KEEP:-}" ] || rm -rf "$work"' EXIT; echo "work: $work" >&2
fail=0
. "$(dirname "$0")/../common.sh"  # check, attr, scenes
{ cat "$scenes/square_duct_capsule.toml"; printf '[run]\nadvection_times = 12\noutput_every = 0.25\n'; } > "$work/duct.toml"
rows() { [ -f "$1/capsule0.csv" ] && wc -l < "$1/capsule0.csv" || echo 0; }
# the series datasets, and the CSV below its header (which names the scene file)
same_series() { h5diff -q "$1/series.h5" "$2/series.h5" /series && cmp -s <(tail -n +2 "$1/capsule0.csv") <(tail -n +2 "$2/capsule0.csv"); }
# start "$dir" [args...]: a run with bound 8 in the background, SIGTERM once it
# has 12 rows (t = 2.75 of 8); its exit status in $dir.rc
start_and_stop() {
  local dir=$1; shift
  "$@" > /dev/null 2>&1 &
  local pid=$!
  for _ in $(seq 1 1200); do [ "$(rows "$dir")" -ge 14 ] && break; sleep 0.02; done
  kill -TERM $pid 2>/dev/null; wait $pid; echo $? > "$dir.rc"
}

"$sp" run "$work/duct.toml" --out "$work/A" > /dev/null 2>&1
check "the run to 12 t_ad completes" '[ $? -eq 0 ] && [ "$(attr "$work/A" status)" = finished ]'

start_and_stop "$work/B" "$sp" run "$work/duct.toml" --out "$work/B" --checkpoint-seconds 0 --set run.advection_times=8
check "the run to 8 t_ad, stopped part-way, is interrupted" '[ "$(cat "$work/B.rc")" = 4 ] && [ "$(attr "$work/B" status)" = interrupted ]'
sumB=$(cat "$work/B/overrides.txt" "$work/B/checkpoint.bin" | md5sum)
msg=$("$sp" run "$work/duct.toml" --out "$work/X" --extend 12 2>&1); rc=$?
check "--extend without --resume is refused" '[ $rc -eq 2 ] && grep -q "give --resume DIR" <<<"$msg" && [ ! -e "$work/X" ]'
msg=$("$sp" run --resume "$work/B" --extend 8 2>&1); rc=$?
check "a new end not beyond the old one is refused, nothing changed" \
  '[ $rc -eq 2 ] && grep -q "not beyond run.advection_times" <<<"$msg" && [ "$(cat "$work/B/overrides.txt" "$work/B/checkpoint.bin" | md5sum)" = "$sumB" ]'
msg=$("$sp" run --resume "$work/B" --extend 12 2>&1); rc=$?
check "lengthened to 12 and resumed: finished" '[ $rc -eq 0 ] && [ "$(attr "$work/B" status)" = finished ] && [ "$(tail -1 "$work/B/overrides.txt")" = "run.advection_times=12" ]'
check "its series is bit for bit the run to 12 straight" 'same_series "$work/A" "$work/B"'
sumA=$(md5sum < "$work/A/series.h5")
msg=$("$sp" run --resume "$work/A" --extend 20 2>&1); rc=$?
check "a finished run is refused (it keeps no checkpoint), nothing changed" \
  '[ $rc -eq 2 ] && grep -q "has finished" <<<"$msg" && [ "$(md5sum < "$work/A/series.h5")" = "$sumA" ]'

# The sweep: a tier at 8 t_ad, interrupted; the tier lengthened to 12.
mkdir -p "$work/fig"
cp "$work/duct.toml" "$work/fig/duct.toml"
printf 'one\n' > "$work/fig/runs.tsv"
sweep_toml() {
  cat > "$work/fig/sweep.toml" <<TOML
scene = "duct.toml"
results = "res"
default_tier = "t"
table = "runs.tsv"
[tiers]
t = ["run.advection_times=$1"]
TOML
}
sweep_toml 8
# the run the tier at 8 starts (its overrides, as the sweep passes them), stopped part-way
mkdir -p "$work/fig/res/t"
start_and_stop "$work/fig/res/t/one" "$sp" run "$work/fig/duct.toml" --out "$work/fig/res/t/one" --checkpoint-seconds 0 \
  --set run.advection_times=8
check "the tier's run is interrupted, and the sweep would resume it" \
  '[ "$(attr "$work/fig/res/t/one" status)" = interrupted ] && "$sp" sweep "$work/fig/sweep.toml" --list 2>&1 | grep -q "^one  *interrupted"'
sweep_toml 12
msg=$("$sp" sweep "$work/fig/sweep.toml" 2>&1); rc=$?
check "the lengthened tier lengthens and resumes the run (no new start)" \
  '[ $rc -eq 0 ] && grep -q "lengthened, resuming" <<<"$msg" && ! grep -q "starting again" <<<"$msg" && [ ! -e "$work/fig/res/t/.stale/one" ]'
check "the sweep's series is bit for bit the run to 12 straight" 'same_series "$work/A" "$work/fig/res/t/one"'
exit $fail
