#!/usr/bin/env bash
# Fig. 7's run tables (issue 16): make_tables.py regenerates the committed
# runs.tsv and convergence.tsv byte for byte; the sweep reads 549 distinct
# runs, none the mirror duplicate of another (leading capsule on the
# centreline and the lagging one below it), with every La x dx0 panel at 61
# starts; the convergence table holds 33 starts at a = 8 (20 + the 13 of
# session 17), 21 at a = 12 (the eight Fig. 8 starts and those 13), the four
# La = 10 Fig. 8 starts at a = 10 and a = 12 by the tight criterion, and every
# finer run has its coarse partner (same start); the
# pair-dynamics sets A, B, D regenerate and list their pairs and single capsules;
# the four La = 1 starts also at a = 12 (a12c), counting inverted elements as their a = 8 runs.
# usage: fig07_tables.sh softpair repository-root
set -u
sp="$1"; root="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/../common.sh"  # check, attr
(cd "$work" && /usr/bin/python3 "$root/reproductions/fig07/make_tables.py") || fail=1
check "runs.tsv regenerates byte for byte" 'cmp "$work/runs.tsv" "$root/reproductions/fig07/runs.tsv"'
check "convergence.tsv regenerates byte for byte" 'cmp "$work/convergence.tsv" "$root/reproductions/fig07/convergence.tsv"'
list=$("$sp" sweep "$root/reproductions/fig07/sweep.toml" --list --out "$work/none" 2>&1)
names=$(awk '{print $1}' <<<"$list")
check "549 runs, names distinct" '[ "$(wc -l <<<"$names")" = 549 ] && [ "$(sort -u <<<"$names" | wc -l)" = 549 ]'
check "no mirror duplicate (lead0 with a negative lag)" '! grep -q "_lead0_lag-" <<<"$names"'
check "61 starts in each of the 9 panels" \
  '[ "$(sed "s/_lead.*//" <<<"$names" | sort | uniq -c | awk "\$1 == 61" | wc -l)" = 9 ]'
conv=$("$sp" sweep "$root/reproductions/fig07/convergence.toml" --list --out "$work/none" 2>&1 | awk '{print $1}')
check "convergence: 33 starts at a = 8, 21 at a = 12, four a = 10 / a = 12 tight pairs" \
  '[ "$(grep -c "_a8$" <<<"$conv")" = 33 ] && [ "$(grep -c "_a12$" <<<"$conv")" = 21 ] &&
   [ "$(grep -c "_a10$" <<<"$conv")" = 4 ] && [ "$(grep -c "_a12t$" <<<"$conv")" = 4 ]'
partner() { local miss=0 n; for n in $(grep "$1\$" <<<"$conv"); do
  grep -qx "${n%$1}$2" <<<"$conv" || { echo "  no partner for $n"; miss=1; }; done; return $miss; }
check "every a = 12 run has its a = 8 partner, every tight a = 12 its a = 10" \
  'partner _a12 _a8 && partner _a12t _a10'
# Session 23: the four La = 1 starts at a = 12 (inverted elements counted, as
# their a = 8 runs, which are the map rows' overrides).
check "four La = 1 a = 12 runs, each with its a = 8 partner, both counting inverted elements" \
  '[ "$(grep -c "_a12c$" <<<"$conv")" = 4 ] && partner _a12c _a8 &&
   [ "$(grep "^la1_.*_a\(8\|12c\)	" "$root/reproductions/fig07/convergence.tsv" | grep -c "inverted_elements=\"count\"")" = 8 ]'
# The pair-dynamics sets (issue 17): ../fig09/make_tables.py writes sets A, B, D.
mkdir -p "$work/sets/fig09" "$work/sets/fig16" "$work/sets/fig11"
cp "$root/reproductions/fig09/make_tables.py" "$work/sets/fig09/"
(cd "$work/sets/fig09" && /usr/bin/python3 make_tables.py) || fail=1
for f in fig09 fig16 fig11; do
  check "$f/runs.tsv regenerates byte for byte" 'cmp "$work/sets/$f/runs.tsv" "$root/reproductions/$f/runs.tsv"'
done
count() { "$sp" sweep "$root/reproductions/$1/sweep.toml" --list --out "$work/none" 2>&1 | awk '{print $1}' | grep -c "$2"; }
check "set A: 11 pairs and 11 single capsules" '[ "$(count fig09 ^pair_)" = 11 ] && [ "$(count fig09 ^single_)" = 11 ]'
check "set D: 8 pairs and 8 single capsules" '[ "$(count fig16 ^pair_)" = 8 ] && [ "$(count fig16 ^single_)" = 8 ]'
check "set B: 2 pairs and the single capsule" '[ "$(count fig11 ^pair_)" = 2 ] && [ "$(count fig11 ^single)" = 1 ]'
exit $fail
