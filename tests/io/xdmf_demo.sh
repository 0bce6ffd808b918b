#!/usr/bin/env bash
# Runs a short capsule scene with snapshots and checks its XDMF against the HDF5 file.
set -eu
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
"$1" run "$2" --out "$work/r" --set run.strain=1.0 > /dev/null 2>&1
/usr/bin/python3 "$(dirname "$0")/xdmf_check.py" "$work/r"
