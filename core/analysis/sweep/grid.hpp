// The grid of a design sweep: named variables, the full-factorial point order
// and the split of the points into shards.
//
// A variable is NAME=START:STOP:COUNT[:log] or NAME=V1,V2,... (NAME a netlist
// or vehicle parameter, or speed_kmh). The values are numbers (SI; km/h for
// speed_kmh) or quantities ("20 bar:40 bar:5", "2 L,3 L"), converted to SI as
// --set converts them (core/base/units.hpp; speed_kmh to km/h). Point p of the grid has the variable
// indices of a nested loop with the LAST variable fastest:
// p = ((i_0 n_1 + i_1) n_2 + i_2) ...
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace hydronet {

struct SweepVariable {
  std::string name;            // parameter name, or "speed_kmh"
  std::string spec;            // as given: "R_T=0.5e9:2e9:21:log"
  std::vector<double> values;  // SI (speed_kmh: km/h)
  // Values of a parameter given with a unit ("P_W=20 bar:40 bar:5"): their SI
  // unit ("m^-1 kg s^-2") and the first as written ("20 bar"), which the
  // evaluator checks as --set would; both "" for bare numbers and speed_kmh.
  std::string unit, first_quantity;
};

// "NAME=START:STOP:COUNT[:log]" or "NAME=V1,V2,...", each value a number or a
// quantity; every value of a parameter has a unit of one dimension, or none.
// Throws InputError (field "variables").
SweepVariable parse_sweep_variable(const std::string& text);

// The variables' values at grid point `index` (last variable fastest).
std::vector<double> grid_point_values(const std::vector<SweepVariable>& variables, long index);

// Product of the variables' value counts (1 without variables); saturates at
// kMaxSweepPoints + 1 (limits.hpp) instead of overflowing.
long grid_num_points(const std::vector<SweepVariable>& variables);
// "<n1> x <n2> ... points, more than the limit ..." when the grid has more
// than kMaxSweepPoints points; "" otherwise.
std::string grid_size_problem(const std::vector<SweepVariable>& variables);

struct SweepSpec {
  std::string system;             // system (or vehicle) file
  std::vector<std::string> sets;  // NAME=VALUE, applied before the variables
  std::vector<SweepVariable> variables;
  std::vector<std::string> metrics;  // requested; empty: Table 1 (see resolve_metrics)
  std::string road = "gravel";
  std::string coherence = "isotropic";
  // [km/h], > 0; none: the system's operating point (resolved by SweepEvaluator).
  std::optional<double> speed_kmh;
  double f_min_hz = 0.5, f_max_hz = 80.0, tolerance = 1e-3;
  long num_points() const { return grid_num_points(variables); }
  std::vector<double> point_values(long index) const;  // one per variable
  nlohmann::json to_json() const;                      // canonical form (the "inputs" and "variables")
};

// Points index % count == index of a sweep, for batch schedulers and MPI ranks.
struct Shard {
  int index = 0, count = 1;
  bool contains(long point) const { return point % count == index; }
  static Shard parse(const std::string& text);  // "I/N", 0 <= I < N; InputError (field "shard")
};

}  // namespace hydronet
