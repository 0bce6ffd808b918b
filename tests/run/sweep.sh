#!/usr/bin/env bash
# `softpair sweep` (issue 14): a tiny three-run sweep run twice (the second
# reuses everything), a changed tier override re-runs only the runs it
# changes, a sweep stopped with SIGTERM (forwarded to its runs) and a run
# killed with SIGKILL are resumed and end bit-identical to uninterrupted runs,
# a failing run is reported with its reason and not run again, the status file
# lists the states, generated tables with exclusions, and bad sweep files are
# one-line errors naming the key. usage: sweep.sh path/to/softpair
set -u
sp="$1"
work=$(mktemp -d)
trap '[ -n "$KEEP" ] || rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/../common.sh"  # check, attr, scenes
state() { /usr/bin/python3 -c 'import json, sys; print(" ".join(r["name"] + "=" + r["state"] for r in json.load(open(sys.argv[1]))["runs"]))' "$1/sweep_status.json"; }
md5s() { (cd "$1" && md5sum */series.h5); }

mkdir -p "$work/fig"
{ cat "$scenes/shear_capsule.toml"; printf '[run]\nstrain = 0.5\noutput_every = 0.05\n'; } > "$work/fig/scene.toml"
# Listed table: name<TAB>overrides; r1 sets Ca itself, so the tier's Ca does not reach it.
printf 'r1\tflow.Re_p=0.1\tcapsule.0.Ca=0.2\n# a comment\nr2\tflow.Re_p=0.2\nr3\tflow.Re_p=0.3\n' > "$work/fig/runs.tsv"
cat > "$work/fig/sweep.toml" <<'TOML'
scene = "scene.toml"
table = "runs.tsv"
default_tier = "t"
[tiers]
t = ["capsule.0.Ca=0.1"]
long = ["run.strain=3.0"]
[post]
plot = ["sh", "-c", "echo {tier} > plotted.txt"]
TOML

"$sp" sweep "$work/fig/sweep.toml" --out "$work/out" -j 2 > "$work/log1" 2>&1; rc=$?
check "first sweep runs all three (exit 0)" '[ $rc -eq 0 ] && [ "$(state "$work/out")" = "r1=finished r2=finished r3=finished" ]'
check "finished runs keep series.h5, scene.toml, overrides.txt, log.txt; no checkpoint, no CSV" \
  '[ -f "$work/out/r2/series.h5" ] && [ -f "$work/out/r2/log.txt" ] && [ -f "$work/out/r2/overrides.txt" ] && ! ls "$work/out"/r*/checkpoint.bin "$work/out"/r*/*.csv > /dev/null 2>&1'
check "each run used one thread (-j 2) and recorded its commit" '[ "$(attr "$work/out/r1" threads)" = 1 ] && [ -n "$(attr "$work/out/r1" git_commits)" ]'
check "the plot command ran in the output folder with the tier" '[ "$(cat "$work/out/plotted.txt")" = t ]'
before=$(md5s "$work/out")
"$sp" sweep "$work/fig/sweep.toml" --out "$work/out" -j 2 > "$work/log2" 2>&1; rc=$?
check "second sweep reuses all, runs nothing" '[ $rc -eq 0 ] && ! grep -q "starting\|resuming" "$work/log2" && [ "$before" = "$(md5s "$work/out")" ] && grep -q "3 done, 0 failed, 0 running, 0 pending of 3" "$work/log2"'

# A changed tier override: r2 and r3 re-run (the old ones moved aside), r1 is reused.
sed -i 's/^t = \["capsule.0.Ca=0.1"\]/t = ["capsule.0.Ca=0.15"]/' "$work/fig/sweep.toml"
r1=$(md5sum < "$work/out/r1/series.h5")
"$sp" sweep "$work/fig/sweep.toml" --out "$work/out" -j 2 > "$work/log3" 2>&1; rc=$?
check "changed tier override re-runs only the runs it changes" \
  '[ $rc -eq 0 ] && [ "$(grep -c "^sweep: starting" "$work/log3")" = 2 ] && grep -q "starting r2" "$work/log3" && grep -q "starting r3" "$work/log3" && [ "$r1" = "$(md5sum < "$work/out/r1/series.h5")" ]'
check "the changed runs' old directories are kept in .stale" '[ -f "$work/out/.stale/r2/series.h5" ] && grep -q "capsule.0.Ca=0.15" "$work/out/r2/overrides.txt"'

# Interruptions: the reference is an uninterrupted sweep of the longer tier.
"$sp" sweep "$work/fig/sweep.toml" --tier long --out "$work/ref" -j 2 > /dev/null 2>&1
# SIGTERM to the sweep: forwarded, the runs checkpoint, the sweep exits non-zero.
"$sp" sweep "$work/fig/sweep.toml" --tier long --out "$work/int" -j 2 --checkpoint-seconds 0 > "$work/log4" 2>&1 &
pid=$!
for _ in $(seq 1 400); do grep -q "starting r2" "$work/log4" 2>/dev/null && break; sleep 0.05; done
msg=$("$sp" sweep "$work/fig/sweep.toml" --tier long --out "$work/int" 2>&1); rc=$?
check "a second sweep in the same folder is refused" '[ $rc -eq 2 ] && grep -q "another sweep is running in" <<<"$msg"'
sleep 0.1
kill -TERM $pid; wait $pid; rc=$?
check "SIGTERM: the sweep exits non-zero, its runs read as interrupted" \
  '[ $rc -ne 0 ] && grep -q "interrupted" "$work/int/sweep_status.json" && [ -f "$work/int/r1/checkpoint.bin" ]'
# SIGKILL one run of a second sweep: that sweep ends non-zero, the run stays resumable.
"$sp" sweep "$work/fig/sweep.toml" --tier long --out "$work/kill" -j 1 > "$work/log5" 2>&1 &
pid=$!
for _ in $(seq 1 400); do child=$(pgrep -P $pid | head -1); [ -n "$child" ] && [ -f "$work/kill/r1/checkpoint.bin" ] && break; sleep 0.05; done
sleep 0.3
kill -9 "$child"; wait $pid; rc=$?
check "SIGKILL of a run: the sweep ends non-zero and reports it" '[ $rc -ne 0 ] && grep -q "r[123] stopped with exit status 137" "$work/log5"'
for d in int kill; do
  "$sp" sweep "$work/fig/sweep.toml" --tier long --out "$work/$d" -j 2 > "$work/log6$d" 2>&1; rc=$?
  check "rerun after $d: resumed, every run finished" '[ $rc -eq 0 ] && grep -q "resuming r[123]" "$work/log6$d" && [ "$(state "$work/$d")" = "r1=finished r2=finished r3=finished" ]'
  check "rerun after $d: bit-identical to the uninterrupted sweep" \
    'for r in r1 r2 r3; do h5diff -q "$work/ref/$r/series.h5" "$work/$d/$r/series.h5" /series || exit 1; done'
done

# A run that blows up (tests/scenes/unstable_duct.toml, as tests/run/failure.sh): failed, reported, not re-run.
mkdir -p "$work/bad"
cp "$scenes/unstable_duct.toml" "$work/bad/unstable.toml"
cat > "$work/bad/sweep.toml" <<'TOML'
scene = "unstable.toml"
rows = [["blowup"], ["short", "run.advection_times=0.5"]]
[tiers]
t = []
TOML
"$sp" sweep "$work/bad/sweep.toml" --tier t --out "$work/badout" -j 2 > "$work/log7" 2>&1; rc=$?
check "a failing run: exit 3, reported with its reason" '[ $rc -eq 3 ] && grep -q "blowup FAILED: .*\(inverted\|unstable\)" "$work/log7"'
check "the status file lists the states and the reason" \
  '[ "$(state "$work/badout")" = "blowup=failed short=finished" ] && grep -q "\"failure\": \".*\(inverted\|unstable\)" "$work/badout/sweep_status.json"'
log=$(md5sum < "$work/badout/blowup/log.txt")
"$sp" sweep "$work/bad/sweep.toml" --tier t --out "$work/badout" > "$work/log8" 2>&1; rc=$?
check "a failed run is not run again" '[ $rc -eq 3 ] && grep -q "blowup failed earlier (not run again)" "$work/log8" && ! grep -q "starting" "$work/log8" && [ "$log" = "$(md5sum < "$work/badout/blowup/log.txt")" ]'

# [post] with_failed: the post-processing runs over the failed run too (a
# stability map); exit 0 once it has. --only starts the selected rows only.
sed 's/^\[tiers\]$/[post]\nwith_failed = true\nplot = ["sh", "-c", "ls > ran_post.txt"]\n[tiers]/' "$work/bad/sweep.toml" > "$work/bad/with_failed.toml"
"$sp" sweep "$work/bad/with_failed.toml" --tier t --out "$work/badout" > "$work/log9" 2>&1; rc=$?
check "[post] with_failed: post-processing over a failed run, exit 0" \
  '[ $rc -eq 0 ] && grep -q "blowup failed earlier" "$work/log9" && grep -q "^blowup$" "$work/badout/ran_post.txt"'
"$sp" sweep "$work/fig/sweep.toml" --tier t --out "$work/only" --only 'r[13]' > "$work/log10" 2>&1; rc=$?
check "--only: the selected rows run, the others are left missing, exit 0, no post-processing" \
  '[ $rc -eq 0 ] && [ "$(state "$work/only")" = "r1=finished r2=missing r3=finished" ] && grep -q "post-processing skipped" "$work/log10"'
# A changed tier: a sweep whose --only leaves a stale row out does not touch it.
sed 's/^t = \["capsule.0.Ca=0.1[0-9]*"\]/t = ["capsule.0.Ca=0.12"]/' "$work/fig/sweep.toml" > "$work/fig/changed.toml"
r3=$(md5sum < "$work/only/r3/series.h5")
"$sp" sweep "$work/fig/changed.toml" --tier t --out "$work/only" --only 'r2' > "$work/log10b" 2>&1; rc=$?
check "--only: a stale row left out stays in place, unmoved, reported stale" \
  '[ $rc -eq 0 ] && [ "$r3" = "$(md5sum < "$work/only/r3/series.h5")" ] && [ ! -e "$work/only/.stale/r3" ] && grep -q "starting r2" "$work/log10b" && ! grep -q "r3" <(grep "starting\|moved" "$work/log10b") && grep -q "\"name\": \"r3\", \"state\": \"stale" "$work/only/sweep_status.json"'
msg=$("$sp" sweep "$work/fig/sweep.toml" --tier t --out "$work/only" --only 'r1,' 2>&1); rc=$?
check "--only with an empty pattern: exit 2, named" '[ $rc -eq 2 ] && grep -q -- "--only: an empty pattern" <<<"$msg"'

# A run locked by someone else (a scheduler's task, another sweep) is left
# alone, and --task runs exactly one row, with its own exit status.
mkdir -p "$work/lock/.locks"
flock -o "$work/lock/.locks/r2.lock" sleep 60 & holder=$!  # -o: only flock holds the lock
sleep 0.3
"$sp" sweep "$work/fig/sweep.toml" --tier t --out "$work/lock" > "$work/log_lock" 2>&1; rc=$?
kill $holder 2> /dev/null; wait $holder 2> /dev/null
check "a run locked elsewhere is left alone; the others run; no post-processing" \
  '[ $rc -ne 0 ] && [ "$(state "$work/lock")" = "r1=finished r2=running elsewhere r3=finished" ] && [ ! -e "$work/lock/r2" ] && grep -q "1 running elsewhere" "$work/log_lock" && [ ! -e "$work/lock/plotted.txt" ]'
"$sp" sweep "$work/fig/sweep.toml" --tier t --out "$work/lock" --task r2 > "$work/log_task" 2>&1; rc=$?
check "--task NAME runs that row only, no status file rewrite, no post-processing" \
  '[ $rc -eq 0 ] && [ "$(attr "$work/lock/r2" status)" = finished ] && [ "$(state "$work/lock")" = "r1=finished r2=running elsewhere r3=finished" ] && grep -q "starting r2" "$work/log_task" && ! grep -q "starting r[13]" "$work/log_task" && [ ! -e "$work/lock/plotted.txt" ]'
msg=$("$sp" sweep "$work/fig/sweep.toml" --tier t --out "$work/lock" --task nope 2>&1); rc=$?
check "--task with an unknown row: exit 2, named" '[ $rc -eq 2 ] && grep -q "task .nope.: no such run" <<<"$msg"'
msg=$("$sp" sweep "$work/fig/sweep.toml" --tier t --out "$work/lock" --slurm-time 10 2>&1); rc=$?
check "Slurm settings without --submit slurm: exit 2, named" '[ $rc -eq 2 ] && grep -q "need --submit slurm" <<<"$msg"'
msg=$("$sp" sweep "$work/fig/sweep.toml" --tier t --out "$work/lock" --submit slurm --slurm-time 5 --slurm-signal 300 2>&1); rc=$?
check "a warning longer than the time limit: exit 2, named" '[ $rc -eq 2 ] && grep -q "shorter than the time limit" <<<"$msg"'

# Generated table: cartesian product, first axis outermost, with an exclusion.
cat > "$work/fig/product.toml" <<'TOML'
scene = "scene.toml"
[tiers]
t = []
[product]
name = "re{re}_{law}"
exclude = ["re0.2_skalak"]
[[product.axis]]
name = "re"
values = [0.1, 0.2]
set = ["flow.Re_p={re}"]
[[product.axis]]
name = "law"
values = ["nh", "skalak"]
sets = [[], ['capsule.0.law="skalak"']]
TOML
out=$("$sp" sweep "$work/fig/product.toml" --tier t --out "$work/p" --list 2>&1); rc=$?
check "product: rows in order, exclusion applied, overrides substituted" \
  '[ $rc -eq 0 ] && [ "$(awk "{print \$1}" <<<"$out" | tr "\n" " ")" = "re0.1_nh re0.1_skalak re0.2_nh " ] && grep -q "re0.1_skalak .*flow.Re_p=0.1.*capsule.0.law=\"skalak\"" <<<"$out" && [ ! -e "$work/p" ]'

# Two scenes in one sweep ([scenes], a row's scene=NAME): pairs and single
# capsules of one figure. Each run records its own scene; a rerun reuses both.
sed 's/Re_p = 0.1/Re_p = 0.15/' "$work/fig/scene.toml" > "$work/fig/other.toml"
cat > "$work/fig/two.toml" <<'TOML'
scene = "scene.toml"
rows = [["a"], ["b", "scene=other", "capsule.0.Ca=0.2"]]
[scenes]
other = "other.toml"
[tiers]
t = []
TOML
"$sp" sweep "$work/fig/two.toml" --tier t --out "$work/two" -j 2 > "$work/log_two" 2>&1; rc=$?
check "[scenes]: each row runs from its scene, recorded in its directory" \
  '[ $rc -eq 0 ] && cmp -s "$work/two/a/scene.toml" "$work/fig/scene.toml" && cmp -s "$work/two/b/scene.toml" "$work/fig/other.toml" && ! grep -q "scene=" "$work/two/b/overrides.txt" && grep -q "capsule.0.Ca=0.2" "$work/two/b/overrides.txt"'
"$sp" sweep "$work/fig/two.toml" --tier t --out "$work/two" -j 2 > "$work/log_two2" 2>&1; rc=$?
check "[scenes]: a rerun reuses both runs" '[ $rc -eq 0 ] && ! grep -q "starting\|resuming\|moved to" "$work/log_two2"'

# Bad sweep files: one line, exit 2, the key named, nothing run.
expect() {  # expect "message part" sweep-file-text [args]
  local want="$1" text="$2"; shift 2
  printf '%s\n' "$text" > "$work/fig/bad.toml"
  local msg rc
  msg=$("$sp" sweep "$work/fig/bad.toml" --out "$work/never" "$@" 2>&1 >/dev/null); rc=$?
  if [ $rc -eq 2 ] && grep -q -- "$want" <<<"$msg" && [ "$(wc -l <<<"$msg")" -eq 1 ] && [ ! -e "$work/never" ]; then echo "ok: bad sweep file -> $msg"
  else echo "FAIL: wanted '$want', rc=$rc: $msg"; fail=1; fi
}
expect "key 'bogus': unknown key" $'scene = "scene.toml"\nbogus = 1\n[tiers]\nt = []\nrows = [["a"]]' --tier t
expect "key 'scene': missing" $'[tiers]\nt = []' --tier t
expect "key 'scene': no scene file" $'scene = "nope.toml"\n[tiers]\nt = []' --tier t
expect "key 'tiers.t': must be an array of strings" $'scene = "scene.toml"\nrows = [["a"]]\n[tiers]\nt = 3' --tier t
expect "run name 'a' appears twice" $'scene = "scene.toml"\nrows = [["a"], ["a"]]\n[tiers]\nt = []' --tier t
expect "run name '../x' must be" $'scene = "scene.toml"\nrows = [["../x"]]\n[tiers]\nt = []' --tier t
expect "no tier 'u' (tiers: t)" $'scene = "scene.toml"\nrows = [["a"]]\n[tiers]\nt = []' --tier u
expect "key 'product.exclude': 'zz' is not a generated run name" $'scene = "scene.toml"\n[tiers]\nt = []\n[product]\nname = "r{x}"\nexclude = ["zz"]\n[[product.axis]]\nname = "x"\nvalues = [1]\nset = []' --tier t
expect "key 'rows': run 'a' names scene 'x', not one of" $'scene = "scene.toml"\nrows = [["a", "scene=x"]]\n[tiers]\nt = []' --tier t
expect "key 'scenes.s': no scene file" $'scene = "scene.toml"\nrows = [["a"]]\n[scenes]\ns = "nope.toml"\n[tiers]\nt = []' --tier t
expect "key 'tier_rows.q': 'q' is not one of the tiers" $'scene = "scene.toml"\nrows = [["a"]]\n[tiers]\nt = []\n[tier_rows]\nq = [["a", "flow.Re_p=1"]]' --tier t
expect "key 'tier_rows.t': pattern 'zz' matches no run" $'scene = "scene.toml"\nrows = [["a"]]\n[tiers]\nt = []\n[tier_rows]\nt = [["zz", "flow.Re_p=1"]]' --tier t
expect "key 'tier_rows.t': an entry needs a row pattern and at least one override" $'scene = "scene.toml"\nrows = [["a"]]\n[tiers]\nt = []\n[tier_rows]\nt = [["a"]]' --tier t
# [tier_rows]: the matching rows get the tier's extra overrides after their own, in that tier only.
printf 'scene = "scene.toml"\nrows = [["a1", "flow.Re_p=0.2"], ["b1", "flow.Re_p=0.3"]]\n[tiers]\nt = ["capsule.0.Ca=0.1"]\nu = []\n[tier_rows]\nt = [["a*", "flow.Re_p=0.25", "capsule.0.Ca=0.12"]]\n' > "$work/fig/tier_rows.toml"
listed=$("$sp" sweep "$work/fig/tier_rows.toml" --tier t --out "$work/tr" --list 2>&1)
listed_u=$("$sp" sweep "$work/fig/tier_rows.toml" --tier u --out "$work/tru" --list 2>&1)
check "[tier_rows]: the matching row gets the overrides after its own, the others and other tiers not" \
  'grep -q "^a1 .*--set .capsule.0.Ca=0.1. --set .flow.Re_p=0.2. --set .flow.Re_p=0.25. --set .capsule.0.Ca=0.12.$" <<<"$listed" && grep -q "^b1 .*--set .flow.Re_p=0.3.$" <<<"$listed" && ! grep -q "0.25" <<<"$listed_u"'
expect "run 'a' (tier t): scene key 'flow.Re_q': unknown key" $'scene = "scene.toml"\nrows = [["a", "flow.Re_q=1"]]\n[tiers]\nt = []' --tier t
exit $fail
