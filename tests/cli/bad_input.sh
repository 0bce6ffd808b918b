#!/usr/bin/env bash
# Bad input to the softpair CLI: a one-line error naming the problem, exit
# status 2, never a crash or a run. usage: bad_input.sh path/to/softpair
set -u
sp="$1"
fail=0
expect() {  # expect "what the message must contain" softpair-args...
  local want="$1"; shift
  local out rc
  out=$("$sp" "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" -ne 2 ] || ! grep -q -- "$want" <<<"$out" || [ "$(wc -l <<<"$out")" -ne 1 ]; then
    echo "FAIL: softpair $* -> rc=$rc, stderr: $out (wanted '$want')"; fail=1
  else
    echo "ok: softpair $* -> $out"
  fi
}
expect "tau = 0.500000 must be > 1/2" bench --size 8 --tau 0.5
expect "tau = 0.300000 must be > 1/2" bench --size 8 --tau 0.3
expect "box size along y is 0" bench --nx 8 --ny 0 --nz 8
expect "box size along z is -4" bench --nx 8 --ny 8 --nz -4
expect "unknown option --bogus" bench --size 8 --bogus 3
expect "expects an integer, got 'abc'" bench --size abc
expect "expects a finite number" bench --size 8 --tau nan
expect "precision 'fp16'" bench --size 8 --precision fp16
expect "unknown command 'frobnicate'" frobnicate
expect "unknown validation rung 'nope'" validate nope
expect "needs a value" bench --size
expect "tau = 0.400000 must be > 1/2" demo --tau 0.4 --out /nonexistent/never-written
# A scene key's refusal: the key named, exit 2, nothing run.
scene=$(dirname "$0")/../../data/scenes/capsule_shear_reduced.toml
expect "numerics.hydrodynamic_radius_correction" check "$scene" --set numerics.hydrodynamic_radius_correction=-1
# analyse's options, refused before any run is read
expect "--vary 'zz': one of La, z0, dx0" analyse pair-dynamics --vary zz --out /nonexistent/never-written /nonexistent/run
expect "--claims 'all': one of varied, confinement" analyse pair-dynamics --claims all --out /nonexistent/never-written /nonexistent/run
exit $fail
