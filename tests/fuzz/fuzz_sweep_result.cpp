// The sweep result reader (hydronet-sweep/1 documents, as `merge` and `select`
// read them), then what is done with a result: written back (JSON, CSV) and
// merged as the one shard of a sweep.
#include <hydronet/analysis/sweep/result_io.hpp>
#include <hydronet/base/json_io.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydronet;
  return fuzz::run([&] {
    const std::string file = "fuzz.sweep.json";
    const SweepResult result = SweepResult::from_json(parse_json_text(fuzz::text(data, size), file), file);
    (void)result.to_json().dump();
    (void)result.to_csv();
    (void)merge_sweep_results({result}, {file});
  });
}
