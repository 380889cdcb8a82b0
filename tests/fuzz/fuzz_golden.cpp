// The golden-file reader: the file at tests/golden/ of the sandbox (the shipped
// golden files' "../../netlists/..." inputs resolve) and every case run. A
// failed or stale case is an answer, not a finding.
#include <hydronet/analysis/regression.hpp>
#include <hydronet/components/register.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydronet;
  const std::string path = fuzz::write_input("tests/golden/fuzz.golden.json", data, size);
  return fuzz::run([&] { (void)run_golden_file(path, default_registry()); });
}
