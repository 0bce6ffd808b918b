# Shared by the shell tests (sourced): one line per check, and series.h5 attributes.
# check NAME EXPR: evaluates EXPR, prints "ok: NAME" or "FAIL: NAME" and then sets fail=1.
check() { if eval "$2"; then echo "ok: $1"; else echo "FAIL: $1"; fail=1; fi; }
# attr RUN_DIR NAME: the attribute NAME of RUN_DIR/series.h5, unquoted (empty if absent).
attr() { h5dump -a "$2" "$1/series.h5" 2> /dev/null | sed -n 's/^ *(0): //p' | tr -d '"'; }
# The shared test scenes (tests/scenes/README.md).
scenes="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)/scenes"
