#!/usr/bin/env bash
# The reproduction report (issue 18): `make paper`'s generator fills the
# claims table from summaries with numbers and verdicts, stops on a missing
# summary (naming it), on a field nobody fills and on a stale pending mark;
# and the committed paper/README.md is what the committed summaries give.
# usage: report.sh SOURCE_DIR
set -u
src=$(cd "$1" && pwd)
gen="$src/paper/make_report.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/../common.sh"  # check, attr

mkdir -p "$work/r/data/results/figX/t/run1" "$work/r/reproductions/figX" "$work/r/paper"
echo "# figX" > "$work/r/reproductions/figX/README.md"
cat > "$work/r/data/results/figX/t/summary.json" <<'JSON'
{"runs": [{"name": "a", "La": 10, "r": 0.25, "ok": true}, {"name": "b", "La": 100, "r": 0.5, "ok": true}],
 "paper_statements": [{"claim": "judged by the analysis", "paper": "yes", "ours": "3 of 3", "agrees": false, "rule": "all three"}]}
JSON
cat > "$work/r/paper/report.md.in" <<'MD'
# test
{{claims_tally}}
{{claims_table}}
{{section:figX}}
{{section:figY}}
MD
cat > "$work/r/paper/report.toml" <<'TOML'
[[figure]]
id = "figX"
title = "Fig. X"
readme = "reproductions/figX/README.md"
summaries = { t = "data/results/figX/t/summary.json" }
tier = "a = 4"
statements_from = ["t"]
[[figure.claim]]
claim = "r grows with La"
paper = "grows"
value = "t:runs[*].r"
ours = "r = {{t:runs[*].r|.2f}} at La = {{t:runs[*].La}}"
agrees = "value[0] < value[1]"
[[figure.claim]]
claim = "r at La = 100 is 0.45"
paper = "0.45"
value = "t:runs[name=b].r"
agrees = "abs(value - 0.45) < 0.01"
within = "abs(value - 0.45) < 0.1"
[[figure.claim]]
claim = "count of ok runs is 3"
paper = "3"
value = "count(t:runs[ok=true])"
agrees = "value == 3"
[[figure]]
id = "figY"
title = "Fig. Y"
readme = "reproductions/figX/README.md"
summaries = { t = "data/results/figY/t/summary.json" }
pending = "its runs wait"
[[figure.claim]]
claim = "something later"
paper = "yes"
TOML
run() { /usr/bin/python3 "$gen" --spec "$work/r/paper/report.toml" --root "$work/r" --out "$work/r/paper/README.md" "$@"; }
msg=$(run 2>&1); rc=$?
out="$work/r/paper/README.md"
check "report written from the summaries" '[ $rc -eq 0 ] && [ -f "$out" ]'
check "a rule that holds: agrees, with the numbers" 'grep -q "| r grows with La | grows | r = \[0.25, 0.50\] at La = \[10, 100\] | a = 4 | \*\*agrees\*\* |" "$out"'
check "within the resolution error" 'grep -q "r at La = 100 is 0.45 .*0.5 .*\*\*agrees within the resolution error\*\*" "$out"'
check "a rule that fails: disagrees" 'grep -q "count of ok runs is 3 .*| 2 |.*\*\*disagrees\*\*" "$out"'
check "a summary's own statements come in with their rule and verdict" 'grep -q "judged by the analysis | yes | 3 of 3 (all three) .*\*\*disagrees\*\*" "$out"'
check "a pending figure: its claims not run, its reason in its section" 'grep -q "something later .*\*\*not run\*\*" "$out" && grep -q "Not run yet\*\*: its runs wait" "$out"'
check "the tally counts every verdict" 'grep -q "1 agrees, 1 agrees within the resolution error, 2 disagrees, 1 not run" "$out"'
run --check > /dev/null 2>&1
check "--check passes on a fresh report" '[ $? -eq 0 ]'
sed -i 's/"r": 0.5,/"r": 0.46,/' "$work/r/data/results/figX/t/summary.json"
msg=$(run --check 2>&1); rc=$?
check "--check fails once a summary changed" '[ $rc -eq 1 ] && grep -q "differs from what the summaries give" <<<"$msg"'
mv "$work/r/data/results/figX/t/summary.json" "$work/r/s.json"
before=$(md5sum < "$out")
msg=$(run 2>&1); rc=$?
check "a missing summary stops it, named; the old report is kept" \
  '[ $rc -eq 1 ] && grep -q "figure figX: summary .t. missing: data/results/figX/t/summary.json" <<<"$msg" && [ "$before" = "$(md5sum < "$out")" ]'
mv "$work/r/s.json" "$work/r/data/results/figX/t/summary.json"
mkdir -p "$work/r/data/results/figY/t" && echo '{}' > "$work/r/data/results/figY/t/summary.json"
msg=$(run 2>&1); rc=$?
check "a pending figure whose summaries exist stops it" '[ $rc -eq 1 ] && grep -q "marked pending, but every summary it names exists" <<<"$msg"'
rm -r "$work/r/data/results/figY"
echo '{{nobody}}' >> "$work/r/paper/report.md.in"
msg=$(run 2>&1); rc=$?
check "a field nobody fills stops it" '[ $rc -eq 1 ] && grep -q "fields nobody fills: {{nobody}}" <<<"$msg"'
sed -i '$d' "$work/r/paper/report.md.in"
sed -i 's/value = "t:runs\[name=b\].r"/value = "t:runs[name=b].nope"/' "$work/r/paper/report.toml"
msg=$(run 2>&1); rc=$?
check "a path into a summary that is not there stops it, named" '[ $rc -eq 1 ] && grep -q "no .nope." <<<"$msg"'

/usr/bin/python3 "$gen" --check > "$work/committed.log" 2>&1
check "the committed paper/README.md is what the committed summaries give (make paper)" '[ $? -eq 0 ]'
[ $fail -ne 0 ] && cat "$work/committed.log"
exit $fail
