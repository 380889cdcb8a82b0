// Helpers for the tests/his tests: variants of the shipped HIS netlist and
// system written to the test temp dir (the includes and the vehicle made
// absolute, so the variants load from anywhere).
#pragma once

#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace hydronet::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes NAME.json (the shipped roll_resistant_tri_axle.json after `edit`)
// and NAME_system.json (tri_axle_his.json pointing at it); returns the
// system's path.
inline std::string his_variant_system(const std::string& name,
                                      const std::function<void(nlohmann::json& netlist)>& edit) {
  nlohmann::json nl =
      nlohmann::json::parse(read_text(source_path("netlists/circuits/roll_resistant_tri_axle.json")));
  nl.erase("$schema");
  nl["include"] = {source_path("netlists/common/iso_vg32.json")};
  edit(nl);
  nlohmann::json sys = nlohmann::json::parse(read_text(source_path("netlists/systems/tri_axle_his.json")));
  sys["vehicle"] = source_path("netlists/vehicles/tri_axle_truck.json");
  sys["netlist"] = name + ".json";
  write_temp(name + ".json", nl.dump(1));
  return write_temp(name + "_system.json", sys.dump(1));
}

}  // namespace hydronet::test
