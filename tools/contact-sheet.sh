#!/usr/bin/env bash
# tools/contact-sheet.sh FRAME.exr SHEET.png [TILE_WIDTH] [PREVIEW.png]
# One picture of a frame and each of its layers, as ink on white (ink.Y, every style layer from
# the header's tsun:inkLayers, water.Y, luminance.Y as it is), each tile labelled, so a reader
# sees what each layer adds. Uses OpenImageIO's oiiotool. Writes SHEET.png atomically.
set -euo pipefail
exr=${1:?usage: contact-sheet.sh FRAME.exr SHEET.png [TILE_WIDTH] [PREVIEW.png]}
sheet=${2:?usage: contact-sheet.sh FRAME.exr SHEET.png [TILE_WIDTH] [PREVIEW.png]}
tile=${3:-480}
preview=${4:-}  # the frame as tsun shows it (its --preview), first on the sheet
[ -f "$exr" ] || { echo "contact-sheet: error: no such file: $exr" >&2; exit 2; }
layers=$(oiiotool --info -v "$exr" | sed -n 's/.*tsun:inkLayers: "\(.*\)"/\1/p' | tr -d ' ' | tr ',' ' ')
[ -n "$layers" ] || { echo "contact-sheet: error: $exr has no tsun:inkLayers" >&2; exit 2; }
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
font=/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf  # Debian fonts-dejavu-core
args=()
n=0
add() {  # channel label invert
  local out="$work/$n.png"
  if [ "$3" = yes ]; then
    oiiotool "$exr" --ch "$1" --clamp:min=0:max=1 --invert:chbegin=0:chend=1 --resize "${tile}x0" \
      --ch 0,0,0 --text:x=8:y=22:size=18:color=0.8,0.1,0.1:font=$font "$2" -d uint8 -o "$out"
  else
    oiiotool "$exr" --ch "$1" --clamp:min=0:max=1 --resize "${tile}x0" \
      --ch 0,0,0 --text:x=8:y=22:size=18:color=0.8,0.1,0.1:font=$font "$2" -d uint8 -o "$out"
  fi
  args+=("$out"); n=$((n + 1))
}
if [ -n "$preview" ]; then
  oiiotool "$preview" --ch R,G,B --resize "${tile}x0" \
    --text:x=8:y=22:size=18:color=0.8,0.1,0.1:font=$font "painting" -d uint8 -o "$work/painting.png"
  args+=("$work/painting.png")
fi
add ink.Y "ink.Y (all layers)" yes
for l in $layers; do add "$l.Y" "$l" yes; done
add water.Y "water.Y" yes
add luminance.Y "luminance.Y" no
count=${#args[@]}
cols=3
rows=$(( (count + cols - 1) / cols ))
tmp="$(dirname "$sheet")/.$(basename "$sheet").tmp.png"
oiiotool "${args[@]}" --mosaic:pad=4 "${cols}x${rows}" -d uint8 -o "$tmp"
mv -f "$tmp" "$sheet"
echo "wrote $sheet ($count tiles)"
