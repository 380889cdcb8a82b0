#!/usr/bin/env bash
# The damper-valve design study of Ding et al. (2016) sec. 5.4 (Figs. 13-21) on
# the shipped HIS truck. Each study is one `hydronet sweep` command (printed
# before it runs; docs/design-study.md lists them); the figures go to
# OUT/<study>/ as PNG and SVG with the sweep's JSON and CSV.
#   tools/design_study.sh [--out DIR] [--jobs N] [--docs] [STUDY ...]
#   STUDY: rt-rb (Figs. 13-17) | ra (Figs. 18-19) | radar (Fig. 20)
#          | feasible (feasible set, best compromise) | pw (Fig. 21)
#          | speed (the optimum against the forward speed, omitted in the paper) | all (default)
#   --docs: also copy the PNGs shown in docs/design-study.md to docs/figures/design-study/
set -euo pipefail
cd "$(dirname "$0")/.."

out=out/design-study
jobs=0
docs=0
studies=()
while (($#)); do
  case "$1" in
    --out) out="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --docs) docs=1; shift ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) studies+=("$1"); shift ;;
  esac
done
((${#studies[@]})) || studies=(all)

hydronet=${HYDRONET:-build/hydronet}
system=netlists/systems/tri_axle_his.json
# The indexes of the paper's radar chart (Fig. 20).
radar=roll_angle,pitch_angle,a_w,sws.fl,sws.fr,sws.rl,sws.rr,dlc.fl,dlc.fr,dlc.rl,dlc.rr

run() {
  local name="$1"; shift
  mkdir -p "$out/$name"
  local cmd=("$hydronet" sweep "$system" "$@" --jobs "$jobs" --quiet
             --json "$out/$name/sweep.json" --csv "$out/$name/sweep.csv" --plot "$out/$name")
  echo "+ ${cmd[*]}" >&2
  "${cmd[@]}"
}

study() {
  case "$1" in
    rt-rb)  # Figs. 13-17: top and bottom direction-damper loss coefficients, R_A = 0.
      run rt_rb --vary R_T=0.1e9:10e9:21:log --vary R_B=0.5e9:50e9:21:log ;;
    ra)     # Figs. 18-19: the roll damper valve from 0 to 10e9 at R_T = 1e9, R_B = 6e9.
      run ra --set R_T=1e9 --set R_B=6e9 --vary R_A=0:10e9:21 ;;
    radar)  # Fig. 20: normalised indexes eta for six roll-damper settings at P_W = 2.0 MPa.
      run radar --set P_W=2.0e6 --set R_T=1e9 --set R_B=6e9 --vary R_A=0,0.2e9,1e9,1.6e9,5e9,10e9 \
          --select-metrics "$radar" ;;
    feasible)  # Feasible set under an upper limit on RAD, and its best compromise.
      run feasible --vary R_T=0.25e9:4e9:5:log --vary R_B=1.5e9:24e9:5:log --vary R_A=0,0.4e9,1.6e9,6.4e9 \
          --limit 'roll_angle<=4.5e-3' --select-metrics "$radar" ;;
    pw)     # Fig. 21: the best compromise for P_W = 2.0, 1.5, 1.0, 0.5 MPa (P_P = 0.4 MPa, see docs).
      run pw --set P_P=0.4e6 --vary P_W=2.0e6,1.5e6,1.0e6,0.5e6 --vary R_T=0.25e9:4e9:5:log \
          --vary R_B=1.5e9:24e9:5:log --vary R_A=0,0.4e9,1.6e9,6.4e9 --group-by P_W --select-metrics "$radar" ;;
    speed)  # The paper's "optimal damping when the forward speed changes" (omitted there).
      run speed --vary speed_kmh=36,54,72,90 --vary R_T=0.25e9:4e9:5:log --vary R_B=1.5e9:24e9:5:log \
          --vary R_A=0,0.4e9,1.6e9,6.4e9 --group-by speed_kmh --select-metrics "$radar" ;;
    all) for s in rt-rb ra radar feasible pw speed; do study "$s"; done ;;
    *) echo "design_study.sh: unknown study '$1' (rt-rb, ra, radar, feasible, pw, speed, all)" >&2; exit 2 ;;
  esac
}

for s in "${studies[@]}"; do study "$s"; done

# The figures docs/design-study.md shows, as docs/figures/design-study/<study>_<figure>.png.
if ((docs)); then
  shown=(rt_rb/contour_roll_angle rt_rb/contour_a_w rt_rb/contour_pitch_angle rt_rb/contour_roll_angle_vs_pad_aw
         rt_rb/dlc_sws_vs_rad ra/lines_body ra/lines_dlc radar/radar feasible/feasible feasible/radar
         pw/optimum_by_group pw/radar_optimum speed/optimum_by_group)
  mkdir -p docs/figures/design-study
  for f in "${shown[@]}"; do
    if [ -f "$out/$f.png" ]; then cp "$out/$f.png" "docs/figures/design-study/${f//\//_}.png"; fi
  done
fi
