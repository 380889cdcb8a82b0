// Golden-result regression tests of netlists and systems (docs/regression.md).
//
// A golden file lists cases: an analysis (impedance, modes, stiffness,
// response) of an input file with options, the expected numbers, tolerances,
// and the SHA-256 of every input file the numbers were computed from.
// run_golden_file() recomputes every case and compares; a case whose inputs
// changed is reported STALE (the numbers are still compared), so a changed
// netlist is told apart from a change in the physics code.
//
// Comparison (the idea of Xyce's AC comparator): a value a passes against the
// expected b when |a - b| <= absolute + relative * max(|b|, zero_floor), for
// real and complex values alike (complex: the modulus of the difference);
// NaN or Inf never pass. Mode frequencies and impedance resonance peaks use a
// relative frequency tolerance; damping ratios an absolute one.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/network/registry.hpp>

namespace hydronet {

struct Tolerance {
  double relative = 1e-9;
  double absolute = 0.0;
  double zero_floor = 0.0;           // in the quantity's units
  double frequency_relative = 1e-6;  // mode frequencies, resonance peaks
  double damping_absolute = 1e-6;    // damping ratios
  // Reads {"relative", "absolute", "zero_floor", "frequency_relative",
  // "damping_absolute"} over a base; throws InputError naming `where`.
  static Tolerance read(const nlohmann::json& j, const Tolerance& base, const std::string& where);
};

// e = |a - b| / (absolute + relative max(|b|, zero_floor)); passes when e <= 1.
// Infinite for NaN/Inf or a zero allowance with a non-zero difference.
double deviation_ratio(double a, double b, const Tolerance& t);
double deviation_ratio(std::complex<double> a, std::complex<double> b, const Tolerance& t);
// Relative frequency deviation over frequency_relative.
double frequency_ratio(double a, double b, const Tolerance& t);

struct QuantityResult {
  std::string quantity;
  double worst_ratio = 0;     // max deviation ratio (<= 1 passes)
  double worst_relative = 0;  // |a - b| / |b| at the worst point
  std::string where;          // e.g. "f = 2 Hz, Z(chamber,chamber)"
  bool pass = true;
};

struct CaseResult {
  std::string file, name, analysis;
  bool pass = true;
  bool stale = false;
  std::vector<std::string> changed_inputs;
  std::vector<QuantityResult> quantities;
  std::string error;  // bad input in the case (reported, counted as a failure)
};

// Runs every case of a golden file. Throws InputError when the file itself
// is malformed.
std::vector<CaseResult> run_golden_file(const std::string& path, const Registry& registry);

// Recomputes every case and rewrites its expected values and input hashes
// (atomically). Returns the comparison against the old values (what moved).
std::vector<CaseResult> update_golden_file(const std::string& path, const Registry& registry);

// The analysis result of one case, in the golden-file layout (for tests).
nlohmann::json compute_case(const nlohmann::json& c, const std::string& base_dir, const Registry& registry,
                            const std::string& where);
std::vector<QuantityResult> compare_case(const std::string& analysis, const nlohmann::json& expected,
                                         const nlohmann::json& actual, const Tolerance& tol,
                                         const nlohmann::json& per_quantity);

}  // namespace hydronet
