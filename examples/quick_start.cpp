// The README's C++ example: the port impedance of a netlist at a few frequencies.
//   example_quick_start NETLIST PORT [F_HZ...]
// prints {"frequencies_hz": [...], "impedance": [[re, im], ...]} [Pa s m^-3]
// with every digit, so it can be compared with `hydronet impedance --json`.
#include <hydronet/hydronet.hpp>

#include <cstdio>
#include <cstdlib>
#include <vector>

int main(int argc, char** argv) try {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s NETLIST PORT [F_HZ...]\n", argv[0]);
    return 2;
  }
  hydronet::Netlist netlist = hydronet::Netlist::load(argv[1]);  // the file and its includes
  netlist.set("R_T", 2e9);                                       // like --set R_T=2e9
  const hydronet::Network network = netlist.build(hydronet::default_registry());
  hydronet::PortImpedance port(network, {argv[2]});  // p = Z q at the port

  std::vector<double> freqs_hz{0.5, 2.0, 20.0};
  if (argc > 3) freqs_hz.assign(argc - 3, 0.0);
  for (int i = 3; i < argc; ++i) freqs_hz[i - 3] = std::strtod(argv[i], nullptr);
  Eigen::MatrixXcd z;
  std::printf("{\"frequencies_hz\": [");
  for (std::size_t k = 0; k < freqs_hz.size(); ++k) std::printf("%s%.17g", k ? ", " : "", freqs_hz[k]);
  std::printf("], \"impedance\": [");
  for (std::size_t k = 0; k < freqs_hz.size(); ++k) {
    port.compute({0.0, 2.0 * M_PI * freqs_hz[k]}, z);  // s = j omega
    std::printf("%s[%.17g, %.17g]", k ? ", " : "", z(0, 0).real(), z(0, 0).imag());
  }
  std::printf("]}\n");
  return 0;
} catch (const hydronet::InputError& e) {  // bad input: the message names file, pointer, value, rule
  std::fprintf(stderr, "error: %s\n", e.what());
  return 2;
}
