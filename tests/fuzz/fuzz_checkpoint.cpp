// The sweep checkpoint reader, as a resumed run calls it (fingerprint, shard,
// metric and point counts of the sweep; corpus/checkpoint/ uses these), and
// the same lines as the MPI driver gathers them (no header).
#include <hydronet/analysis/sweep/result_io.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydronet;
  static const std::string fingerprint = "fuzz-fingerprint";
  const std::string path = fuzz::write_input("input/checkpoint.jsonl", data, size);
  fuzz::run([&] { (void)SweepCheckpoint::read(path, fingerprint, Shard{0, 2}, 3, 40); });
  fuzz::run([&] { (void)sweep_points_from_lines(fuzz::text(data, size), 3, "gathered points"); });
  return 0;
}
