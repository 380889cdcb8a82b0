// The branched RLC network of the transient oracles (transient_ngspice_test,
// transient_energy_test): its elements and its netlist, driven by a
// FlowSource "src" into n1.
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.hpp"

namespace hydronet::test {

constexpr double kBeta = 1073741824.0;  // 2^30 Pa: V / beta is exact, so C matches the deck bit for bit

struct Element {
  char kind;         // R (Valve), L (Inertance), C (Volume to tank)
  std::string a, b;  // "0" is the tank
  double value;      // R [Pa s m^-3], L [kg m^-4], C [m^3 Pa^-1]
};

// Two inertive branches, leaks to tank, five compliances.
inline std::vector<Element> rlc_elements() {
  return {{'R', "n1", "n2", 1.0e9},  {'L', "n2", "n3", 1.5e7},  {'R', "n3", "n4", 2.0e9},
          {'L', "n4", "n5", 4.0e6},  {'R', "n5", "0", 6.0e9},   {'R', "n3", "n6", 3.0e8},
          {'L', "n6", "n7", 2.5e7},  {'R', "n7", "0", 9.0e9},   {'C', "n1", "0", 4.0e-13},
          {'C', "n3", "0", 9.0e-13}, {'C', "n5", "0", 2.0e-13}, {'C', "n7", "0", 6.0e-13},
          {'C', "n4", "0", 1.0e-13}};
}

// Element k (from 1) is named KIND + k ("R1", "L2", "C9"), as in the SPICE deck.
inline std::string element_name(const std::vector<Element>& elements, std::size_t i) {
  return elements[i].kind + std::to_string(i + 1);
}

inline std::string rlc_netlist(const std::vector<Element>& elements, double source_flow) {
  std::ostringstream nl;
  nl << "{\"fluid\": {\"density\": 870, \"kinematic_viscosity\": 3.2e-5, \"bulk_modulus\": " << num(kBeta)
     << "}, \"components\": [\n"
     << "{\"name\": \"src\", \"type\": \"FlowSource\", \"ports\": {\"a\": \"tank\", \"b\": \"n1\"}, "
        "\"params\": {\"flow\": "
     << num(source_flow) << "}}";
  for (std::size_t i = 0; i < elements.size(); ++i) {
    const Element& e = elements[i];
    const std::string a = e.a == "0" ? "tank" : e.a, b = e.b == "0" ? "tank" : e.b;
    nl << ",\n{\"name\": \"" << element_name(elements, i) << "\", ";
    if (e.kind == 'R')
      nl << "\"type\": \"Valve\", \"ports\": {\"a\": \"" << a << "\", \"b\": \"" << b
         << "\"}, \"params\": {\"loss_coefficient\": " << num(e.value) << "}}";
    else if (e.kind == 'L')
      nl << "\"type\": \"Inertance\", \"ports\": {\"a\": \"" << a << "\", \"b\": \"" << b
         << "\"}, \"params\": {\"inertance\": " << num(e.value) << "}}";
    else
      nl << "\"type\": \"Volume\", \"ports\": {\"a\": \"" << a
         << "\"}, \"params\": {\"volume\": " << num(e.value * kBeta) << ", \"bulk_modulus\": " << num(kBeta)
         << "}}";
  }
  nl << "]}\n";
  return nl.str();
}

}  // namespace hydronet::test
