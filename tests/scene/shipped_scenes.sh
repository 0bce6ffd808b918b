#!/usr/bin/env bash
# Every scene shipped under the given folders (data/scenes, reproductions/*/scenes)
# parses and passes the method's checks.
# usage: shipped_scenes.sh path/to/softpair DIR [DIR...]
set -u
fail=0
sp=$1
shift
for f in $(for d in "$@"; do ls "$d"/*.toml; done); do
  if out=$("$sp" check "$f" 2>&1); then echo "ok: $(basename "$f"): $(grep -m1 lattice <<<"$out" | sed 's/^ *//')"
  else echo "FAIL: $f: $out"; fail=1; fi
done
exit $fail
