// The road PSD table reader (road "table:FILE"), then the spectrum across and
// beyond the table: every value must be finite and >= 0 (a PSD).
#include <cmath>

#include <hydronet/analysis/road.hpp>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydronet;
  const std::string path = fuzz::write_input("input/road.csv", data, size);
  return fuzz::run([&] {
    const RoadSpectrum road = RoadSpectrum::parse("table:" + path);
    for (double n = 1e-4; n < 1e3; n *= 1.37) {
      const double g = road.spatial_psd(n);
      if (!(std::isfinite(g) && g >= 0))
        fuzz::finding("road table", ("G_d(" + format_number(n) + ") = " + format_number(g)).c_str());
    }
  });
}
