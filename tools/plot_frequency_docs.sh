#!/usr/bin/env bash
# The frequency-domain figures of docs/plots.md, drawn by the commands' own
# --plot (tools/plot_frequency.py), copied to docs/figures/frequency/.
#   tools/plot_frequency_docs.sh [--out DIR]   (HYDRONET=path/to/hydronet, default build/hydronet)
set -euo pipefail
cd "$(dirname "$0")/.."
out=out/frequency
if [ "${1:-}" = "--out" ]; then out="$2"; fi
hydronet=${HYDRONET:-build/hydronet}
run() { echo "+ $hydronet $*" >&2; "$hydronet" "$@" --quiet; }
run stiffness netlists/systems/half_car_his.json --sweep-hz 0.5:20:80:log --plot "$out/half_car_stiffness"
run stiffness netlists/systems/tri_axle_his.json --sweep-hz 0.1:20:60:log --plot "$out/tri_axle_stiffness"
run impedance netlists/circuits/half_car_roll_his.json --ports I_acc,l_top --sweep-hz 0.1:100:80:log \
  --plot "$out/half_car_impedance" --nyquist
run frf netlists/systems/half_car_his.json --outputs roll_angle --sweep-hz 0.3:30:80:log --plot "$out/half_car_frf"
mkdir -p docs/figures/frequency
for f in half_car_stiffness/stiffness_body_roll half_car_stiffness/stiffness_body_bounce \
         tri_axle_stiffness/stiffness_body_roll half_car_impedance/impedance_l_top_l_top \
         half_car_impedance/impedance_l_top_l_top_nyquist half_car_frf/frf_roll_angle; do
  cp "$out/$f.png" "docs/figures/frequency/${f//\//_}.png"
done
