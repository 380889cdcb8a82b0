#!/usr/bin/env bash
# Whole-process timing of the 21 x 21 R_T x R_B sweep of the HIS truck (the
# design study's Figs. 13-17 grid, 441 full evaluations), --jobs 1 against
# --jobs 2, alternated so that both see the same machine load; prints the
# median wall times, evaluations per second and the speed-up.
#   bench/sweep_timing.sh [REPEATS]      (default 5)
set -euo pipefail
cd "$(dirname "$0")/.."
repeats=${1:-5}
hydronet=${HYDRONET:-build/hydronet}
args=(sweep netlists/systems/tri_axle_his.json --vary R_T=0.1e9:10e9:21:log --vary R_B=0.5e9:50e9:21:log
      --quiet --no-progress)
t1=() t2=()
now() { date +%s%N; }  # nanoseconds
for ((r = 0; r < repeats; ++r)); do
  for jobs in 1 2; do
    start=$(now)
    "$hydronet" "${args[@]}" --jobs "$jobs" > /dev/null 2>&1
    elapsed=$(awk -v ns=$(($(now) - start)) 'BEGIN {printf "%.6f", ns / 1e9}')
    if [ "$jobs" = 1 ]; then t1+=("$elapsed"); else t2+=("$elapsed"); fi
  done
done
median() { printf '%s\n' "$@" | sort -g | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}'; }
m1=$(median "${t1[@]}") m2=$(median "${t2[@]}")
awk -v m1="$m1" -v m2="$m2" -v n="$repeats" 'BEGIN {
  printf "441-point sweep, whole process, median of %d:\n", n
  printf "  --jobs 1: %.3f s  (%.0f evaluations/s)\n", m1, 441 / m1
  printf "  --jobs 2: %.3f s  (%.0f evaluations/s)\n", m2, 441 / m2
  printf "  speed-up: %.2f\n", m1 / m2 }'
