#!/usr/bin/env bash
# A scene that goes unstable on purpose (tau close to 1/2 at Ma 0.24) is
# stopped with exit status 3 and the reason recorded in series.h5 and on
# stderr; the last good checkpoint stays loadable. usage: failure.sh softpair
set -u
sp="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail=0
. "$(dirname "$0")/../common.sh"  # scenes
msg=$("$sp" run "$scenes/unstable_duct.toml" --out "$work/u" 2>&1 >/dev/null); rc=$?
if [ $rc -eq 3 ] && grep -q "run stopped: capsule 0: element .* is inverted\|fluid became unstable" <<<"$msg"; then
  echo "ok: unstable run stopped: $(grep 'run stopped' <<<"$msg")"
else echo "FAIL: rc=$rc: $msg"; fail=1; fi
if h5dump -a failure "$work/u/series.h5" 2>/dev/null | grep -q "inverted\|unstable"; then echo "ok: reason recorded in series.h5"
else echo "FAIL: no failure attribute"; fail=1; fi
if h5dump -a status "$work/u/series.h5" 2>/dev/null | grep -q '"failed"'; then echo "ok: status failed"
else echo "FAIL: status is not failed"; fail=1; fi
if [ -s "$work/u/checkpoint.bin" ]; then echo "ok: last good checkpoint kept"; else echo "FAIL: no checkpoint"; fail=1; fi
exit $fail
