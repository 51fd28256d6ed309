#!/usr/bin/env bash
# Renders every reference scene with two builds of btfx and compares the PNG files byte for byte (a
# tolerance diff is not enough for a change that must not move a pixel: a refactoring, a new frame
# model). Inputs are made once, by the first build, so both builds draw the same numbers.
#
#   scripts/compare_renders.sh OLD_BTFX NEW_BTFX [WORK_DIR]
#
# What is drawn: scenes/synthetic_strip.json (the tests/references/synthetic_strip.png scene) from a model
# of every method (svd, tpe3, tpe4, tucker, lum/chroma tpe3, with alpha), on both render paths, with and
# without alpha, twisted (the deformation path), and from the raw database; and `btfx demo` end to end
# (its lit_mesh.png is the tests/references/lit_torus.png pass; its post box renders go through
# synth, acquire and compress, so they also show whether those stages changed). Exit 0 when every PNG is
# identical, 1 when any differs (each is listed), 2 on bad usage.
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 OLD_BTFX NEW_BTFX [WORK_DIR]" >&2
  exit 2
fi
old=$(realpath "$1") new=$(realpath "$2")
root=$(cd "$(dirname "$0")/.." && pwd)
work=${3:-$(mktemp -d)}
mkdir -p "$work/in" "$work/old" "$work/new"
echo "compare_renders: old $old, new $new, in $work"

# Inputs, made by the old build.
"$old" bench compress --polygons 4 --write-db "$work/in/strip.btfdb" > /dev/null
"$old" bench compress --polygons 4 --write-db "$work/in/alpha.btfdb" --alpha 1 > /dev/null
for m in svd tpe3 tpe4 tucker; do
  "$old" compress "$work/in/strip.btfdb" -o "$work/in/strip_$m.btfm" --method $m > /dev/null
done
"$old" compress "$work/in/strip.btfdb" -o "$work/in/strip_lumchroma.btfm" --method tpe3 --colour lumchroma > /dev/null
"$old" compress "$work/in/alpha.btfdb" -o "$work/in/alpha_tpe3.btfm" --method tpe3 > /dev/null
sed 's/"turntable_deg": 0/"turntable_deg": 0, "twist_deg_per_unit": 20/' "$root/scenes/synthetic_strip.json" > "$work/in/twisted.json"

render() { # name, render arguments...
  local name=$1
  shift
  "$old" render "$@" -o "$work/old/$name.png" > /dev/null
  "$new" render "$@" -o "$work/new/$name.png" > /dev/null
}
scene=$root/scenes/synthetic_strip.json
for model in "$work"/in/*.btfm; do
  m=$(basename "$model" .btfm)
  for path in decode factored; do
    render "${m}_$path" "$scene" --model "$model" --path $path
    render "${m}_${path}_twisted" "$work/in/twisted.json" --model "$model" --path $path
  done
  render "${m}_noalpha" "$scene" --model "$model" --no-alpha
done
render database "$scene" --database "$work/in/strip.btfdb"
render database_alpha "$scene" --database "$work/in/alpha.btfdb"

# The demo end to end, each build on its own.
(cd "$work/old" && "$old" demo -o demo --size 192 144 --polygons 2 --mesh-polygons 300 > demo.log)
(cd "$work/new" && "$new" demo -o demo --size 192 144 --polygons 2 --mesh-polygons 300 > demo.log)

status=0 same=0
while IFS= read -r -d '' a; do
  rel=${a#"$work/old/"}
  b=$work/new/$rel
  if [ ! -f "$b" ]; then
    echo "  missing in new: $rel"
    status=1
  elif cmp -s "$a" "$b"; then
    same=$((same + 1))
  else
    echo "  differs: $rel"
    status=1
  fi
done < <(find "$work/old" -name '*.png' -print0 | sort -z)
echo "compare_renders: $same PNG files identical$([ $status -eq 0 ] && echo ", none differs" || echo "; some differ (above)")"
exit $status
