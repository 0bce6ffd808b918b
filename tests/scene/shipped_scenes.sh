#!/usr/bin/env bash
# Every scene shipped under data/scenes parses and passes the method's checks.
# usage: shipped_scenes.sh path/to/softpair path/to/data/scenes
set -u
fail=0
for f in "$2"/*.toml; do
  if out=$("$1" check "$f" 2>&1); then echo "ok: $(basename "$f"): $(grep -m1 lattice <<<"$out" | sed 's/^ *//')"
  else echo "FAIL: $f: $out"; fail=1; fi
done
exit $fail
