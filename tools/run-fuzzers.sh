#!/usr/bin/env bash
# Runs each libFuzzer target for SECONDS (default 60), seeded from samples/ and the bad-input
# corpus. A finding (crash, sanitizer report, an exception other than InputError, a timeout)
# stops with status 1 and leaves the input in ARTIFACTS (default build-sanitize/fuzz-artifacts):
# make it a tests/bad-input entry (make_corpus.py) with its fix.
#   tools/run-fuzzers.sh BIN_DIR [SECONDS] [ARTIFACTS]
# FUZZ_ONLY="text cache" runs only those targets (default: all five), FUZZ_SEED and FUZZ_JOBS below.
set -euo pipefail
bin=$(realpath "$1") seconds=${2:-60}
src=$(cd "$(dirname "$0")/.." && pwd)
artifacts=$(realpath -m "${3:-$src/build-sanitize/fuzz-artifacts}")
mkdir -p "$artifacts"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Seeds carry the fuzzer's first byte, which picks the format (see tests/fuzz/*.cpp).
seed() {  # fuzzer, first byte (or ""), files...
  local name=$1 byte=$2; shift 2
  mkdir -p "$work/$name"
  local i=0
  for f in "$@"; do
    [ -f "$f" ] || continue
    # Seeds stay small: libFuzzer's default -max_len is taken from them.
    [ "$(stat -c %s "$f")" -le 65536 ] || continue
    { [ -z "$byte" ] || printf "\\x$byte"; cat "$f"; } > "$work/$name/$(basename "$f").$((i++))"
  done
}
b=$src/tests/bad-input
seed gltf 00 "$b"/terrain/*.gltf "$b"/camera/*.gltf
seed gltf 01 "$b"/terrain/*.glb
seed mesh 00 "$b"/terrain/*.obj
seed mesh 01 "$b"/terrain/*.ply
seed mesh 02 "$b"/terrain/*.off
seed mesh 03 "$b"/terrain/*.stl
seed grid 00 "$b"/terrain/*.asc
seed grid 01 "$b"/terrain/*.png "$b"/scene/dem.png
seed grid 02 "$b"/terrain/*.tif
seed grid 03 "$b"/terrain/*.exr
seed text 00 "$b"/scene/*.yaml "$src"/samples/*/*.yaml
seed text 01 "$b"/strokes/*.yaml "$src"/samples/strokes/*.yaml
seed text 02 "$b"/camera/*.chan
printf '\x031-24x2,5,10-12' > "$work/text/frames"
seed cache "" "$b"/cache/*.tsurf
# And a small sound cache to mutate: the corpus holds only broken ones.
if [ -x "$bin/tsun" ]; then
  python3 -c '
import math, sys
n = 8
with open(sys.argv[1], "w") as f:
    for z in range(n):
        for x in range(n):
            f.write(f"v {x} {3 * math.sin(x / 2) * math.cos(z / 3):.4f} {z}\n")
    for z in range(n - 1):
        for x in range(n - 1):
            a = z * n + x + 1
            f.write(f"f {a} {a + n} {a + 1}\nf {a + 1} {a + n} {a + n + 1}\n")
' "$work/tiny.obj"
  printf 'terrain: {source: tiny.obj}\ncamera: {keys: [{frame: 1, position: [4, 9, -8], look_at: [4, 0, 4], fov: 40}]}\nstyles: [{style: hemp_fiber}]\n' > "$work/tiny.yaml"
  "$bin/tsun" prepare "$work/tiny.yaml" --cache "$work/cache/tiny.tsurf" > /dev/null ||
    echo "tools/run-fuzzers.sh: no sound cache to start from (tsun prepare failed)" >&2
fi
# FUZZ_JOBS fuzzers at a time (default 1). FUZZ_SEED (default 1) fixes libFuzzer's mutations, so
# CI tries the same inputs on every run of a commit and fails only where the code changed; give
# another seed by hand to explore further.
jobs=${FUZZ_JOBS:-1} fuzz_seed=${FUZZ_SEED:-1}
fuzz() {
  local name=$1
  if ! (cd "$work" && "$bin/tsun_fuzz_$name" -max_total_time="$seconds" -timeout=20 -seed="$fuzz_seed" \
          -rss_limit_mb=3072 -print_final_stats=0 -artifact_prefix="$artifacts/$name-" \
          "$work/$name" > "$work/$name.log" 2>&1); then
    tail -40 "$work/$name.log" >&2
    echo "tools/run-fuzzers.sh: tsun_fuzz_$name found something (see $artifacts)" >&2
    return 1
  fi
  echo "tsun_fuzz_$name: $(grep -aE 'Done [0-9]+ runs' "$work/$name.log" | tail -1)"
}
status=0 running=()
for name in ${FUZZ_ONLY:-gltf mesh grid text cache}; do
  echo "fuzzing $name for $seconds s"
  fuzz "$name" & running+=($!)
  if [ ${#running[@]} -ge "$jobs" ]; then
    wait "${running[0]}" || status=1
    running=("${running[@]:1}")
  fi
done
for pid in "${running[@]}"; do wait "$pid" || status=1; done
exit $status
