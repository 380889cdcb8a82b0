#!/usr/bin/env bash
# The MPI driver on 2 ranks gives the single-process result byte for byte, and
# so does the same sweep as two --shard runs joined by `hydronet merge`.
#   sweep_two_ranks.sh HYDRONET HYDRONET_MPI MPIEXEC WORKDIR
set -euo pipefail
hydronet="$1" hydronet_mpi="$2" mpiexec="$3" work="$4"
rm -rf "$work" && mkdir -p "$work"
args=(netlists/systems/tri_axle_his.json --vary R_T=0.5e9:2e9:3:log --vary R_B=3e9:9e9:4 --vary R_A=0,1.6e9
      --metrics roll_angle,a_w,pitch_angle,dlc.* --quiet --no-progress)
"$hydronet" sweep "${args[@]}" --jobs 1 --json "$work/single.json" --csv "$work/single.csv" > /dev/null
"$mpiexec" -n 2 --oversubscribe "$hydronet_mpi" sweep "${args[@]}" --jobs 1 \
  --json "$work/mpi.json" --csv "$work/mpi.csv" > "$work/mpi.out"
cmp "$work/single.json" "$work/mpi.json"
cmp "$work/single.csv" "$work/mpi.csv"
# Two threads per rank change nothing either.
"$mpiexec" -n 2 --oversubscribe "$hydronet_mpi" sweep "${args[@]}" --jobs 2 --json "$work/mpi2.json" > /dev/null
cmp "$work/single.json" "$work/mpi2.json"
# No per-rank checkpoint is left behind.
if ls "$work"/*.checkpoint* > /dev/null 2>&1; then echo "checkpoint left behind" >&2; exit 1; fi
# A failure on rank 0 after the work (an output into a missing directory) keeps
# every rank's checkpoint; --resume then only writes the result.
if "$mpiexec" -n 2 --oversubscribe "$hydronet_mpi" sweep "${args[@]}" --jobs 1 --json "$work/r.json" \
     --csv "$work/missing/r.csv" > /dev/null 2>&1; then
  echo "expected a failure for the missing output directory" >&2; exit 1
fi
test -s "$work/r.json.checkpoint.rank0" && test -s "$work/r.json.checkpoint.rank1"
"$mpiexec" -n 2 --oversubscribe "$hydronet_mpi" sweep "${args[@]}" --jobs 1 --json "$work/r.json" --resume \
  --budget 0 > /dev/null
cmp "$work/single.json" "$work/r.json"
"$hydronet" sweep "${args[@]}" --shard 0/2 --json "$work/s0.json" > /dev/null
"$hydronet" sweep "${args[@]}" --shard 1/2 --json "$work/s1.json" > /dev/null
"$hydronet" merge "$work/s1.json" "$work/s0.json" --json "$work/merged.json" --quiet > /dev/null
cmp "$work/single.json" "$work/merged.json"
echo "MPI (2 ranks, 1 and 2 threads each) and 2 merged shards match the single-process sweep byte for byte"
