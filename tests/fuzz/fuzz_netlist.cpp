// The netlist reader: parse (includes resolve in the sandbox, so the shipped
// "../common/..." includes are found), then build the network (parameters,
// expressions, sub-circuit expansion, every component's checks).
#include <hydronet/components/register.hpp>
#include <hydronet/network/netlist.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydronet;
  return fuzz::run([&] {
    const Netlist netlist =
        Netlist::parse(fuzz::text(data, size), "fuzz.json", fuzz::sandbox() + "/circuits");
    (void)netlist.build(default_registry());
  });
}
