#!/usr/bin/env bash
# Regenerates the pictures of README.md and docs/*.md (docs/images/style_*.jpg, li_river_tsun.jpg,
# karakoram.jpg and its layers' contact sheet karakoram_layers.jpg, li_river_0241.jpg,
# paint2d_altai*.jpg) from the built tsun. Run from the project root after a
# change that alters how the styles look: tools/make-previews.sh
# (The brush and paper sheets, fig*.jpg and drops.jpg, come from `make demo`'s out/ folder.)
set -euo pipefail
cd "$(dirname "$0")/.."
tsun=build/bin/tsun
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export TSUN_CACHE_DIR="$work/cache"

# A style's frame 1 at 640x360, whole (the towers fill the frame).
for style in hemp_fiber lotus_leaf axe_cut raindrop mi_dot boneless; do
  "$tsun" render "samples/li_river/styles/$style.yaml" -f 1 --set render.width=640 \
    --set render.height=360 -o "$work/$style.####.exr" --preview "$work/$style.####.png" >/dev/null
  oiiotool "$work/$style.0001.png" -o "docs/images/style_$style.jpg"
done
# The four styles together at 960x540.
"$tsun" render samples/li_river/li_river_tsun.yaml -f 1 -o "$work/tsun.####.exr" \
  --preview "$work/tsun.####.png" >/dev/null
oiiotool "$work/tsun.0001.png" -o docs/images/li_river_tsun.jpg
# The Karakoram sample, frame 1: the painting, and a contact sheet of its layers.
"$tsun" render samples/karakoram/karakoram.yaml -f 1 -o "$work/k2.####.exr" \
  --preview "$work/k2.####.png" >/dev/null
oiiotool "$work/k2.0001.png" -o docs/images/karakoram.jpg
tools/contact-sheet.sh "$work/k2.0001.exr" "$work/k2_sheet.png" 320 "$work/k2.0001.png" >/dev/null
oiiotool "$work/k2_sheet.png" -o docs/images/karakoram_layers.jpg
# The outline sample halfway through the shot, whole.
"$tsun" render samples/li_river/li_river.yaml -f 241 -o "$work/outline.####.exr" \
  --preview "$work/outline.####.png" >/dev/null
oiiotool "$work/outline.0241.png" -o docs/images/li_river_0241.jpg
# Picture mode: the picture, its painting meshes, and the painting, at half size.
oiiotool samples/paint2d/altai_1280x720.jpg --resize 640x360 -o docs/images/paint2d_altai_input.jpg
"$tsun" paint2d samples/paint2d/altai.yaml -o "$work/altai.exr" --preview "$work/altai.png" \
  --mesh "$work/altai_mesh.png" >/dev/null
oiiotool "$work/altai.png" --resize 640x360 -o docs/images/paint2d_altai.jpg
oiiotool "$work/altai_mesh.png" --resize 640x360 -o docs/images/paint2d_altai_mesh.jpg
echo "wrote docs/images/style_*.jpg, li_river_tsun.jpg, karakoram*.jpg, li_river_0241.jpg, paint2d_altai*.jpg"
