#!/usr/bin/env bash
# Checkpoint/restart of `softpair run` (issue 4): a run killed with SIGKILL
# and resumed, and a run stopped with SIGTERM and resumed, give time series
# bit-identical to the uninterrupted run; a corrupt checkpoint is refused and
# leaves the run directory untouched. usage: resume.sh path/to/softpair
set -u
sp="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
cat > "$work/scene.toml" <<'TOML'
[scene]
kind = "shear"
[flow]
Re_p = 0.1
[box]
size = [6.0, 6.0, 6.0]
[numerics]
a = 4
[[capsule]]
law = "neo-hookean"
Ca = 0.1
faces = 320
[run]
strain = 3.0
output_every = 0.05
snapshot_every = 1.0
TOML
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
same_series() { h5diff -q "$1/series.h5" "$2/series.h5" /series && h5diff -q "$1/fields.h5" "$2/fields.h5" && cmp -s "$1/capsule0.csv" "$2/capsule0.csv" && cmp -s "$1/fields.xmf" "$2/fields.xmf"; }
wait_rows() { for _ in $(seq 1 600); do [ -f "$1/capsule0.csv" ] && [ "$(wc -l < "$1/capsule0.csv")" -ge "$2" ] && return 0; sleep 0.05; done; return 1; }

"$sp" run "$work/scene.toml" --out "$work/A" > /dev/null 2>&1
check "uninterrupted run completes" '[ $? -eq 0 ] && [ -f "$work/A/series.h5" ]'

# SIGKILL mid-way, then resume from the last checkpoint.
"$sp" run "$work/scene.toml" --out "$work/B" > /dev/null 2>&1 &
pid=$!
wait_rows "$work/B" 25
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
check "killed run left rows behind" '[ "$(wc -l < "$work/B/capsule0.csv")" -lt "$(wc -l < "$work/A/capsule0.csv")" ]'
"$sp" run --resume "$work/B" > /dev/null 2>&1
check "SIGKILL + resume is bit-identical" 'same_series "$work/A" "$work/B"'

# SIGTERM: final checkpoint, exit status 4, then resume.
"$sp" run "$work/scene.toml" --out "$work/C" > /dev/null 2>&1 &
pid=$!
wait_rows "$work/C" 15
kill -TERM $pid; wait $pid; rc=$?
check "SIGTERM exits with status 4 (resumable)" '[ $rc -eq 4 ]'
"$sp" run --resume "$work/C" > /dev/null 2>&1
check "SIGTERM + resume is bit-identical" 'same_series "$work/A" "$work/C"'

# A corrupt checkpoint is refused and nothing in the directory changes.
cp -r "$work/B" "$work/D"
printf '\x55' | dd of="$work/D/checkpoint.bin" bs=1 seek=200 conv=notrunc status=none
before=$(md5sum "$work/D/series.h5" "$work/D/capsule0.csv")
msg=$("$sp" run --resume "$work/D" 2>&1 >/dev/null); rc=$?
check "corrupt checkpoint refused with a clear message" '[ $rc -eq 2 ] && grep -q "corrupt (checksum mismatch)" <<<"$msg"'
check "corrupt checkpoint leaves outputs untouched" '[ "$before" = "$(md5sum "$work/D/series.h5" "$work/D/capsule0.csv")" ]'

# A checkpoint of another scene is refused.
echo "flow.Re_p=0.2" > "$work/D/overrides.txt"
cp "$work/B/checkpoint.bin" "$work/D/checkpoint.bin"
msg=$("$sp" run --resume "$work/D" 2>&1 >/dev/null); rc=$?
check "mismatched checkpoint refused" '[ $rc -eq 2 ] && grep -q "different scene" <<<"$msg"'

# An existing run is never overwritten.
msg=$("$sp" run "$work/scene.toml" --out "$work/A" 2>&1 >/dev/null); rc=$?
check "existing output refused" '[ $rc -eq 2 ] && grep -q "refusing to overwrite" <<<"$msg"'
exit $fail
