#!/usr/bin/env bash
# Regrades a tsun frame with oiiotool: scales ts'un layers, adds the layers again and applies
# tsun's recombination rule, RGB = paper * (1 - min(ink, 1)) + ink_colour * min(ink, 1), with
# the paper and ink colours from the frame's header.
#   pipeline/comp/regrade.sh IN.exr OUT.exr [LAYER=WEIGHT]... [--matte NAME=WEIGHT]...
#                            [--paper R,G,B] [--ink R,G,B]
#   pipeline/comp/regrade.sh out/li_river_tsun.0001.exr graded.exr hemp_fiber=0.5 boneless=0
#   pipeline/comp/regrade.sh f.0001.exr graded.exr --matte hemp_fiber/342585507840=0
# Layers not named keep weight 1; colours are in the frame's working space (tsun:colorSpace).
# --matte scales the ink of one name of the frame's Cryptomatte (a style, or a stroke as
# `tsun info` and the manifest name it): its matte times ink.Y is that name's ink, so the ink
# becomes ink + (WEIGHT - 1) x matte x ink.Y (times its style's LAYER weight, for a stroke).
# Writes R G B A and the regraded ink.Y, under a temporary name and then renamed.
set -euo pipefail
usage() { echo "usage: $0 IN.exr OUT.exr [LAYER=WEIGHT]... [--matte NAME=WEIGHT]... [--paper R,G,B] [--ink R,G,B]" >&2; exit 2; }
[ $# -ge 2 ] || usage
in=$1 out=$2
shift 2
[ -f "$in" ] || { echo "regrade: no such file: $in" >&2; exit 2; }
[ "$(realpath -m "$in")" != "$(realpath -m "$out")" ] || { echo "regrade: $out is the input" >&2; exit 2; }
info=$(oiiotool --info -v "$in")
attr() { sed -n "s/^ *tsun:$1: \"\{0,1\}\([^\"]*\)\"\{0,1\}$/\1/p" <<<"$info" | tr -d ' '; }
layers=$(attr inkLayers)
paper=$(attr paperColor)
ink=$(attr inkColor)
[ -n "$layers" ] || { echo "regrade: $in has no tsun:inkLayers (not a tsun frame?)" >&2; exit 2; }
declare -A weight
colours=()  # new paper or ink colours go into the header too
mattes=()   # NAME=WEIGHT
while [ $# -gt 0 ]; do
  case $1 in
    --matte) [[ ${2:-} == *=* ]] || usage; mattes+=("$2"); shift 2 ;;
    --paper) paper=$2; colours+=(--attrib:type=float[3] tsun:paperColor "$2"); shift 2 ;;
    --ink) ink=$2; colours+=(--attrib:type=float[3] tsun:inkColor "$2"); shift 2 ;;
    *=*) weight[${1%%=*}]=${1#*=}; shift ;;
    *) usage ;;
  esac
done
for name in "${!weight[@]}"; do
  [[ ",$layers," == *",$name,"* ]] || { echo "regrade: $in has no layer '$name' (it has: $layers)" >&2; exit 2; }
done
# The weighted sum of the layers, one channel.
args=()
for layer in ${layers//,/ }; do
  args+=("$in" --ch "$layer.Y" --mulc "${weight[$layer]:-1}")
  [ ${#args[@]} -le 5 ] || args+=(--add)
done
# Each matte: per rank, (id channel == the name's id) x coverage, summed; its ink is that times
# ink.Y. Ids are compared by their relative difference: two distinct floats differ by at least
# 2^-24 of their size, so 1 - min(|c - id| x 1e8 / |id|, 1) is 1 at the id and 0 elsewhere.
for m in "${mattes[@]}"; do
  name=${m%=*} w=${m##*=}
  found=$(INFO=$info python3 -c '
import json, os, re, struct, sys
name, text = sys.argv[1], os.environ["INFO"]
types = dict(re.findall(r"^ *cryptomatte/(\w+)/name: \"(.*)\"$", text, re.M))
for key, manifest in re.findall(r"^ *cryptomatte/(\w+)/manifest: \"(.*)\"$", text, re.M):
    entries = json.loads(manifest)
    if name in entries:
        value = struct.unpack("<f", struct.pack("<I", int(entries[name], 16)))[0]
        print(types.get(key, ""), repr(value), repr(1e8 / abs(value)))
        break
' "$name")
  [ -n "$found" ] || { echo "regrade: $in has no matte named '$name' (see: tsun info $in)" >&2; exit 2; }
  read -r type id scale <<<"$found"
  prefix=${name%%/*}
  f=$(awk -v w="$w" -v l="${weight[$prefix]:-1}" 'BEGIN { printf "%.9g", (w - 1) * l }')
  n=0
  for layer in $(sed -n "s/^ *channel list: //p" <<<"$info" | tr -d ' ' | tr , '\n' | sed -n "s/^$type\([0-9][0-9]\)\.R$/\1/p"); do
    for pair in R,G B,A; do
      args+=("$in" --ch "$type$layer.${pair%,*}" --absdiffc "$id" --mulc "$scale" --clamp:max=1
             --mulc -1 --addc 1 "$in" --ch "$type$layer.${pair#*,}" --mul)
      [ $n -eq 0 ] || args+=(--add)
      n=$((n + 1))
    done
  done
  args+=("$in" --ch ink.Y --mul --mulc "$f" --add)
done
# ink = min(sum, 1); RGB = paper + (ink_colour - paper) x ink.
diff=$(awk -F, -v i="$ink" 'BEGIN { split(i, c, ",") } { printf "%.9g,%.9g,%.9g", c[1]-$1, c[2]-$2, c[3]-$3 }' <<<"$paper")
tmp="$out.tmp$$.exr"
trap 'rm -f "$tmp"' EXIT
oiiotool "${args[@]}" --chnames ink.Y --dup --clamp:max=1 --ch 0,0,0 --chnames R,G,B \
  --mulc "$diff" --addc "$paper" --ch "R,G,B,A=1.0" --chappend --ch "R,G,B,A,ink.Y" \
  "${colours[@]}" -d float -o "$tmp"
mv "$tmp" "$out"
trap - EXIT
echo "wrote $out"
