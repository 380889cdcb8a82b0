// The system reader: a file in the sandbox beside vehicles/ and circuits/ (the
// shipped systems' "../vehicles/x.json" resolve), loaded and built.
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/system.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydronet;
  const std::string path = fuzz::write_input("input/system.json", data, size);
  return fuzz::run([&] {
    const System system = System::load(path);
    (void)system.build(default_registry());
  });
}
