// Helpers shared by the sub-commands: the common options (frequencies,
// --set, --json), loading with overrides, all-or-nothing output, plot scripts.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <complex>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet::cli {

struct FrequencyOptions {
  std::string list;   // --freq-hz
  std::string sweep;  // --sweep-hz
};

// "a, b,c" -> {"a", "b", "c"}: spaces around each item are dropped (every list option).
std::vector<std::string> split_list(const std::string& s);
// --freq-hz and --sweep-hz (exclusive).
void add_frequency_options(CLI::App* cmd, FrequencyOptions& f);
std::vector<double> frequencies(const FrequencyOptions& f);
// --set NAME=VALUE (repeatable).
void add_set_option(
    CLI::App* cmd, std::vector<std::string>& sets,
    const std::string& help =
        "Override a named parameter NAME=VALUE or a component parameter COMPONENT.PARAM=VALUE (repeatable)");
// --json FILE.
void add_json_option(CLI::App* cmd, std::string& path,
                     const std::string& help = "Write results as JSON to FILE");
Netlist load_with_overrides(const std::string& path, const std::vector<std::string>& sets);
// segments > 0 overrides the lumped segments per distributed line.
System load_system(const std::string& path, const std::vector<std::string>& sets, int segments = 0);
nlohmann::json parameters_json(const Netlist& nl);
// --operating-point given|equilibrium: what the frequency-domain analyses
// linearise about (the accumulators' declared working pressures, or their
// pressures at the static equilibrium; analysis/equilibrium.hpp).
void add_operating_point_option(CLI::App* cmd, std::string& operating_point);
// `system` itself for "given" (or ""), linearised about its equilibrium for "equilibrium".
System at_operating_point(const System& system, const std::string& operating_point);
// An output file and the option that names it ("--csv", "out.csv").
struct OutputFile {
  std::string option;
  std::string path;
};
// InputError when two outputs name one file: the same path spelled differently
// (./out, dir/../out) or a link to it (device and inode when it exists). Empty
// paths, "-" and devices (/dev/null) are never in conflict. Called before any work.
void check_distinct_outputs(const std::vector<OutputFile>& outputs);
// The rule every command applies to its result outputs and --quiet
// (docs/cli.md, "Output files"); call it before any work:
//  - the outputs name distinct files (check_distinct_outputs) and at most one is "-";
//  - when one is "-" (standard output), the table is not printed, so that the
//    output can be piped alone (`--csv - | head`);
//  - --quiet with no output file prints a note on stderr: the results are
//    computed (the inputs are checked) but nothing is shown or written.
// Returns whether the command prints its table.
bool prepare_outputs(const std::vector<OutputFile>& outputs, bool quiet);
// Writes every output, or none: when a later file cannot be written the
// earlier ones are removed again, so a failed run leaves no output behind.
void write_outputs(const std::vector<std::pair<std::string, std::string>>& files);
// Creates the directory of `option` (e.g. "--plot DIR"); InputError when it cannot.
void make_output_dir(const std::string& dir, const std::string& option);
// A support script (tools/NAME): beside an installed hydronet
// (<prefix>/share/hydronet/tools/NAME), else in the source tree it was built from.
std::string tool_path(const std::string& name);
// The Python interpreter for the plotting scripts (found by CMake; $HYDRONET_PYTHON overrides).
std::string python_interpreter();
// Runs args[0] with args (no shell); quiet sends its stdout to /dev/null.
// Returns its exit status (-1 when it could not be started or was killed).
int run_program(const std::vector<std::string>& args, bool quiet);
double phase_deg(std::complex<double> z);
// What a file holds, told by its keys (docs/cli.md, `check`): "bodies" is a
// vehicle, "vehicle" a system, anything else a netlist. Reads the file.
enum class FileKind { Netlist, Vehicle, System };
FileKind file_kind(const std::string& path);
const char* kind_name(FileKind k);
// v for printf: a NaN without its sign bit, so tables print "nan", never "-nan".
inline double table_value(double v) { return std::isnan(v) ? std::fabs(v) : v; }

}  // namespace hydronet::cli
