// The vehicle reader: parse, then build the model (bodies, DOFs, struts).
#include <hydronet/vehicle/vehicle.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydronet;
  return fuzz::run([&] {
    const Vehicle vehicle = Vehicle::parse(fuzz::text(data, size), "fuzz.json");
    (void)vehicle.build();
  });
}
