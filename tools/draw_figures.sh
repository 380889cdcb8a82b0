#!/usr/bin/env bash
# The circuit diagrams of docs (docs/figures/circuits/): `hydronet draw` of each
# shipped circuit and HIS system, as DOT and as SVG rendered by Graphviz's dot.
#   tools/draw_figures.sh            # rewrite docs/figures/circuits/
#   tools/draw_figures.sh --check    # exit 1 when a committed .dot is stale or an .svg is missing
# HYDRONET names the executable (default build/hydronet).
set -euo pipefail
cd "$(dirname "$0")/.."
hydronet=${HYDRONET:-build/hydronet}
out=docs/figures/circuits
check=0
[ "${1:-}" = "--check" ] && check=1
inputs=(netlists/circuits/*.json netlists/systems/half_car_his.json netlists/systems/tri_axle_his.json)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
for f in "${inputs[@]}"; do
  name=$(basename "$f" .json)
  [[ $f == netlists/systems/* ]] && name="system_$name"
  # Paths relative to the source root: the diagrams' titles do not depend on where it is.
  "$hydronet" draw "$f" -o "$tmp/$name.dot"
  if ((check)); then
    if ! cmp -s "$tmp/$name.dot" "$out/$name.dot"; then
      echo "draw_figures: $out/$name.dot is stale (run tools/draw_figures.sh)" >&2
      status=1
    fi
    test -s "$out/$name.svg" || { echo "draw_figures: missing $out/$name.svg" >&2; status=1; }
  else
    mkdir -p "$out"
    cp "$tmp/$name.dot" "$out/$name.dot"
    dot -Tsvg -o "$out/$name.svg" "$out/$name.dot"
    echo "$out/$name.svg"
  fi
done
exit "$status"
