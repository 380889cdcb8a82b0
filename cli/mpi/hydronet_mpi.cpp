// hydronet_mpi: the hydronet command line with `sweep` split over MPI ranks.
//
//   mpirun -n 4 hydronet_mpi sweep SYSTEM --vary ... --json out.json [--jobs T]
//
// Rank r evaluates the points p with p % size == r (the same split as
// `--shard r/size`), each with --jobs threads, and keeps its own checkpoint
// (FILE.checkpoint.rank<r>); rank 0 gathers every point and writes the one
// result file, identical to a single-process run. Points travel as the JSON of
// the checkpoint lines, whose numbers round-trip exactly. Other commands run
// on rank 0 only. An input error on any rank aborts the job (exit 2).
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <hydronet/analysis/sweep.hpp>
#include "cli/subcommands.hpp"

namespace {

using hydronet::SweepPoint;

// Every rank's points as checkpoint lines, concatenated on rank 0.
std::vector<SweepPoint> gather(const std::vector<SweepPoint>& local, std::size_t num_metrics) {
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const std::string text = hydronet::sweep_points_to_lines(local);
  int len = static_cast<int>(text.size());
  std::vector<int> lens(static_cast<std::size_t>(size)), offsets(static_cast<std::size_t>(size));
  MPI_Gather(&len, 1, MPI_INT, lens.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  int total = 0;
  if (rank == 0)
    for (int r = 0; r < size; ++r) {
      offsets[static_cast<std::size_t>(r)] = total;
      total += lens[static_cast<std::size_t>(r)];
    }
  std::string all(rank == 0 ? static_cast<std::size_t>(total) : 0, '\0');
  MPI_Gatherv(text.data(), len, MPI_CHAR, all.data(), lens.data(), offsets.data(), MPI_CHAR, 0,
              MPI_COMM_WORLD);
  if (rank != 0) return {};
  return hydronet::sweep_points_from_lines(all, num_metrics, "MPI gather");
}

bool any(bool mine) {
  int in = mine ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  return out != 0;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const bool is_sweep = argc > 1 && std::string(argv[1]) == "sweep";
  int code = 0;
  if (is_sweep) {
    hydronet::cli::Distribution d;
    d.rank = rank;
    d.size = size;
    d.gather = gather;
    d.any = any;
    code = hydronet::cli::main_entry(argc, argv, d);
    // 1 and 2 are errors (already printed); the other ranks may be waiting in a collective.
    if (code == 1 || code == 2) MPI_Abort(MPI_COMM_WORLD, code);
  } else if (rank == 0) {
    code = hydronet::cli::main_entry(argc, argv, {});
  }
  MPI_Finalize();
  return code;
}
