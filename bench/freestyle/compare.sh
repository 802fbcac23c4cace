#!/usr/bin/env bash
# The outline benchmark and the four-style painting beside Blender's Freestyle outlines on the
# same mesh (837k triangles), camera and resolution (1920x1080), in one run. Prints the times
# and the ratios.
# Needs Blender (make bench installs it). Run from the project root: bench/freestyle/compare.sh
set -euo pipefail
cd "$(dirname "$0")/../.."
out=bench/out
mkdir -p "$out"
build/bin/tsun_bench_export "$out/li_river.obj" "$out/camera.json"
build/bin/tsun_bench_outline --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/tsun.json" --benchmark_out_format=json | tee "$out/tsun.txt"
build/bin/tsun_bench_painting --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_out="$out/painting.json" --benchmark_out_format=json | tee "$out/painting.txt"
blender -b --factory-startup -P bench/freestyle/render_freestyle.py -- \
  "$PWD/$out/li_river.obj" "$PWD/$out/camera.json" "$PWD/$out" > "$out/blender.log" 2>&1 || {
  tail -20 "$out/blender.log"; exit 1; }
fs=$(grep FREESTYLE_RESULT "$out/blender.log")
echo "$fs"
python3 - "$out/tsun.json" "$fs" "$out/painting.json" <<'PY'
import json, sys
def median_of(path):
    runs = json.load(open(path))["benchmarks"]
    return next(r for r in runs if r.get("aggregate_name") == "median")["real_time"] / 1000.0
median = median_of(sys.argv[1])
painting = median_of(sys.argv[3])
fields = dict(kv.split("=") for kv in sys.argv[2].split()[1:])
fs_only = float(fields["freestyle_only"])
print(f"tsun outline frame (median of 5): {median:.3f} s")
print(f"Freestyle only (render with minus without): {fs_only:.3f} s")
print(f"ratio tsun / Freestyle: {median / fs_only:.4f} (goal: at most 0.1)")
print(f"tsun four-style painting, brush and diffusion (median of 3): {painting:.3f} s")
print(f"ratio painting / Freestyle outlines: {painting / fs_only:.4f} (goal: under 0.5)")
PY
