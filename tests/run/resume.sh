#!/usr/bin/env bash
# Checkpoint/restart of `softpair run` (issues 4, 14): a run killed with
# SIGKILL and resumed (from the start checkpoint, and with --checkpoint-seconds
# 0 from a checkpoint at every output, also after series.h5 was left
# unreadable, and with a damaged fields.h5 moved aside), and a run stopped with SIGTERM and resumed, give time series
# bit-identical to the uninterrupted run; status, timing (summed over resumes) and commit attributes; the mesh series (run.mesh_every) likewise; --no-csv; a corrupt checkpoint is refused and
# leaves the run directory untouched. usage: resume.sh path/to/softpair
set -u
sp="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/../common.sh"  # check, attr, scenes
{ cat "$scenes/shear_capsule.toml"; printf '[run]\nstrain = 3.0\noutput_every = 0.05\nsnapshot_every = 1.0\nmesh_every = 0.25\n'; } > "$work/scene.toml"
same_series() { h5diff -q "$1/series.h5" "$2/series.h5" /series && h5diff -q "$1/series.h5" "$2/series.h5" /meshes && h5diff -q "$1/fields.h5" "$2/fields.h5" && cmp -s "$1/capsule0.csv" "$2/capsule0.csv" && cmp -s "$1/fields.xmf" "$2/fields.xmf"; }
rows_h5() { h5dump -H -d /series/capsule0/step "$1/series.h5" 2>/dev/null | sed -n 's/.*SIMPLE { ( \([0-9]*\) ).*/\1/p'; }
wait_rows() { for _ in $(seq 1 600); do [ -f "$1/capsule0.csv" ] && [ "$(wc -l < "$1/capsule0.csv")" -ge "$2" ] && return 0; sleep 0.05; done; return 1; }

"$sp" run "$work/scene.toml" --out "$work/A" > /dev/null 2> "$work/A.err"
check "uninterrupted run completes" '[ $? -eq 0 ] && [ -f "$work/A/series.h5" ]'
check "status finished, commit recorded" '[ "$(attr "$work/A" status)" = finished ] && [ -n "$(attr "$work/A" git_commits)" ] && [ "$(attr "$work/A" git_commits)" = "$(attr "$work/A" git_commit)" ]'
check "output and checkpoint seconds recorded and printed" \
  'awk "BEGIN{exit !($(attr "$work/A" output_seconds) > 0 && $(attr "$work/A" checkpoint_seconds) > 0)}" && tail -1 "$work/A.err" | grep -q "outputs .* s, checkpoints .* s"'
check "series.h5 holds the capsule surface at every fifth output (mesh_every = 0.25, outputs every 0.05)" \
  '[ "$(h5dump -H -d /meshes/capsule0/time "$work/A/series.h5" | sed -n "s/.*SIMPLE { ( \([0-9]*\) ).*/\1/p")" = "$(( ($(rows_h5 "$work/A") - 1) / 5 + 1 ))" ]'
check "series.h5 holds every output row at the end" '[ "$(rows_h5 "$work/A")" = "$(($(wc -l < "$work/A/capsule0.csv") - 2))" ]'

# SIGKILL mid-way, then resume from the last checkpoint.
"$sp" run "$work/scene.toml" --out "$work/B" > /dev/null 2>&1 &
pid=$!
wait_rows "$work/B" 25
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
check "killed run left rows behind" '[ "$(wc -l < "$work/B/capsule0.csv")" -lt "$(wc -l < "$work/A/capsule0.csv")" ]'
"$sp" run --resume "$work/B" > /dev/null 2>&1
check "SIGKILL + resume is bit-identical" 'same_series "$work/A" "$work/B"'

# With --checkpoint-seconds 0 every output is a checkpoint: a SIGKILL keeps
# the series up to the last output, and the resume is bit-identical again.
"$sp" run "$work/scene.toml" --out "$work/K" --checkpoint-seconds 0 > /dev/null 2>&1 &
pid=$!
wait_rows "$work/K" 25
kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
check "checkpoint at every output: the killed run's series.h5 holds its rows" '[ "$(rows_h5 "$work/K")" -ge 20 ] && [ "$(attr "$work/K" status)" = interrupted ]'
# A kill inside an HDF5 write can leave series.h5 unreadable (about once in
# 30 kills here before the checkpoint carried its copy): cut the file short,
# as such a kill may; the resume restores the checkpoint's copy.
cp -r "$work/K" "$work/K2"
cp -r "$work/K" "$work/K3"
truncate -s 2000 "$work/K2/series.h5"
check "(series.h5 made unreadable)" '! h5dump -H "$work/K2/series.h5" > /dev/null 2>&1'
"$sp" run --resume "$work/K" --checkpoint-seconds 0 > /dev/null 2>&1
check "SIGKILL + resume with checkpoints at every output is bit-identical" 'same_series "$work/A" "$work/K"'
"$sp" run --resume "$work/K2" --checkpoint-seconds 0 > /dev/null 2>&1
check "a series.h5 left unreadable by a kill is restored from the checkpoint: bit-identical" 'same_series "$work/A" "$work/K2"'
# fields.h5 is not copied into checkpoints (too large): damaged, the resume
# stops naming it; moved aside, the run goes on, the series bit-identical.
truncate -s 2000 "$work/K3/fields.h5"
msg=$("$sp" run --resume "$work/K3" 2>&1 >/dev/null); rc=$?
check "a damaged fields.h5 stops the resume with a message naming it" '[ $rc -eq 2 ] && grep -q "fields.h5 cannot be reopened" <<<"$msg"'
mv "$work/K3/fields.h5" "$work/K3/fields.h5.damaged"
"$sp" run --resume "$work/K3" > /dev/null 2>&1
check "moved aside, the run resumes: series bit-identical" 'h5diff -q "$work/A/series.h5" "$work/K3/series.h5" /series && [ "$(attr "$work/K3" status)" = finished ]'

# --no-csv: no text copies, the same series.
"$sp" run "$work/scene.toml" --out "$work/N" --no-csv > /dev/null 2>&1
check "--no-csv writes no capsule CSV and the same series" '[ ! -e "$work/N/capsule0.csv" ] && h5diff -q "$work/A/series.h5" "$work/N/series.h5" /series'

# SIGTERM: final checkpoint, exit status 4, then resume.
"$sp" run "$work/scene.toml" --out "$work/C" > /dev/null 2>&1 &
pid=$!
wait_rows "$work/C" 15
kill -TERM $pid; wait $pid; rc=$?
check "SIGTERM exits with status 4 (resumable)" '[ $rc -eq 4 ] && [ "$(attr "$work/C" status)" = interrupted ]'
wall_first=$(attr "$work/C" wall_seconds_total)
# A failure recorded by an earlier invocation (say, before a fix) is cleared
# by a resume that gets through.
/usr/bin/python3 -c 'import h5py, sys; h5py.File(sys.argv[1], "a").attrs["failure"] = "stale"' "$work/C/series.h5"
check "(a stale failure planted)" 'h5dump -a failure "$work/C/series.h5" > /dev/null 2>&1'
"$sp" run --resume "$work/C" > /dev/null 2>&1
check "SIGTERM + resume is bit-identical" 'same_series "$work/A" "$work/C" && [ "$(attr "$work/C" status)" = finished ]'
check "a resume that gets through clears a stale failure" '! h5dump -a failure "$work/C/series.h5" > /dev/null 2>&1'
# The resume restores the checkpoint's copy of series.h5: the time the first
# invocation spent must come back with it (it was lost so in session 16);
# half of it at least: the seconds after the last checkpoint (writing it,
# the final attributes) are not in the copy.
check "the resumed run's wall time adds the first invocation's (wall_seconds_total)" \
  'awk "BEGIN{exit !($(attr "$work/C" wall_seconds_total) >= $(attr "$work/C" wall_seconds) + 0.5 * $wall_first && $wall_first > 0)}"'

# A corrupt checkpoint is refused and nothing in the directory changes. (B
# has finished, and a finished run is never carried on, checkpoint or not:
# D is B marked as a run killed at its last checkpoint.)
cp -r "$work/B" "$work/D"
/usr/bin/python3 -c "import h5py, sys; h5py.File(sys.argv[1], 'r+').attrs['status'] = 'interrupted'" "$work/D/series.h5"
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
