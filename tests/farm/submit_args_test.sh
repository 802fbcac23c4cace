#!/usr/bin/env bash
# pipeline/slurm/tsun-submit without a cluster (--dry-run): the plan for a long shot splits into
# array jobs no larger than Slurm's MaxArraySize, and bad arguments exit 2 with a message.
#   tests/farm/submit_args_test.sh TSUN_BINARY SOURCE_DIR
set -euo pipefail
tsun=$(realpath "$1") src=$(realpath "$2")
submit="$src/pipeline/slurm/tsun-submit"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
scene="$src/samples/li_river/li_river.yaml"
plan=$("$submit" "$scene" -f 1-2500 --chunk 1 --tsun "$tsun" --logs "$work/logs" --dry-run 2>&1)
[ "$(grep -c -- '--array=' <<<"$plan")" = 3 ] || fail "2500 one-frame chunks should be 3 array jobs: $plan"
grep -q -- "--array=0-1000 " <<<"$plan" || fail "the first array job should be 0-1000: $plan"
grep -q "chunks 2002-2499 of 2500" <<<"$plan" || fail "the last should hold chunks 2002-2499: $plan"
grep -q -- "--dependency=afterok:" <<<"$plan" || fail "the frames must wait for the prepare job"
plan=$("$submit" "$scene" -f 1-240x2 --chunk 4 --tsun "$tsun" --logs "$work/logs" --dry-run 2>&1)
grep -q "chunks 0-29 of 30 (4 frames each)" <<<"$plan" || fail "120 frames in fours: $plan"
refused() {  # expected message, then the arguments
  local want=$1; shift
  set +e; out=$("$submit" "$@" --tsun "$tsun" --logs "$work/logs" --dry-run 2>&1); status=$?; set -e
  [ $status = 2 ] || fail "status $status, not 2, for: $* ($out)"
  grep -q -- "$want" <<<"$out" || fail "expected '$want' for: $* (got: $out)"
}
refused "no such scene" "$work/none.yaml" -f 1-3
refused "give the frames" "$scene"
refused "takes FIRST-LAST" "$scene" -f 1,3,5
refused "comes after the last" "$scene" -f 9-3
refused "whole number of frames" "$scene" -f 1-3 --chunk 0
printf 'terrain: {source: nowhere.png}\n' > "$work/bad.yaml"
refused "nowhere.png" "$work/bad.yaml" -f 1-3
echo PASS
