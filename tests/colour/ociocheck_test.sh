#!/usr/bin/env bash
# The shipped OCIO config passes OpenColorIO's own checker: ociocheck exits 0 AND reports its
# validation passed (matching the text alone passed whatever the exit status).
#   tests/colour/ociocheck_test.sh CONFIG
set -uo pipefail
out=$(ociocheck --iconfig "$1" 2>&1)
status=$?
printf '%s\n' "$out"
[ "$status" -eq 0 ] || { echo "FAIL: ociocheck exited $status" >&2; exit 1; }
grep -A1 '^\*\* Validation' <<<"$out" | grep -q '^ *passed' \
  || { echo "FAIL: ociocheck did not report its validation passed" >&2; exit 1; }
echo PASS
