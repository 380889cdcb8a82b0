// The result writers, the netlist check and field-named errors seen through the
// CLI: what `hydronet` prints is what the library writes (results_test.cpp has
// the library side).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/design.hpp>
#include <hydronet/analysis/regression.hpp>
#include <hydronet/analysis/results.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist_check.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using nlohmann::json;

std::string example() { return test::source_path("netlists/examples/strut_accumulator_line.json"); }

using test::input_error;

// The CLI's --json is the library's writer plus the CLI's keys, byte for byte.
TEST(Results, CliImpedanceJsonIsTheLibraryWriter) {
  const std::string out = test::fresh_dir("results_cli") + "/z.json";
  const auto r = test::run_cli(
      {"impedance", example(), "--ports", "chamber", "--freq-hz", "1,10", "--json", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  json lib =
      to_json(port_impedance(Netlist::load(example()).build(default_registry()), {"chamber"}, {1.0, 10.0}));
  json cli = json::parse(test::slurp(out));
  for (const char* key : {"netlist", "parameters", "units"}) {
    ASSERT_TRUE(cli.contains(key)) << key;
    lib[key] = cli[key];
  }
  EXPECT_EQ(lib.dump() + "\n", test::slurp(out));
}

// The library speaks in fields; the CLI prefixes every line with the flag.
TEST(LibraryErrors, NameFieldsNotFlags) {
  const InputError f = input_error([] { (void)parse_frequency_list("1,x"); });
  EXPECT_EQ(f.field(), "freq_hz");
  EXPECT_EQ(std::string(f.what()).find("--"), std::string::npos) << f.what();
  EXPECT_EQ(input_error([] { (void)parse_frequency_sweep("1:2"); }).field(), "sweep_hz");
  EXPECT_EQ(input_error([] { (void)RoadSpectrum::parse("bumpy"); }).field(), "road");
  EXPECT_EQ(input_error([] { (void)parse_coherence("partial"); }).field(), "coherence");
  const InputError s = input_error([] { check_speed_kmh(-1); });
  EXPECT_EQ(s.field(), "speed_kmh");
  EXPECT_EQ(std::string(s.what()),
            "-1: the speed must be 0.1 .. 1500 km/h (a creep to above the land speed record)");
  EXPECT_NO_THROW(check_speed_kmh(60));
  EXPECT_EQ(input_error([] { check_speed_kmh(INFINITY); }).field(), "speed_kmh");
  const Network net = Netlist::load(example()).build(default_registry());
  const InputError p = input_error([&] { (void)resolve_hydraulic_nodes(net, {"tank", "nowhere"}); });
  EXPECT_EQ(p.field(), "ports");
  EXPECT_EQ(std::string(p.what()).find("--"), std::string::npos) << p.what();
  EXPECT_EQ(input_error([&] { TransferRatio(net, "nowhere", {"chamber"}); }).field(), "from");
  const auto r = test::run_cli({"impedance", example(), "--ports", "tank,nowhere", "--freq-hz", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("hydronet: error: --ports: 'tank' is the pressure reference"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("\n--ports: no node named 'nowhere'"), std::string::npos) << r.err;
}

TEST(CheckNetlist, SummaryAndNotesAreWhatTheCliPrints) {
  const Netlist nl = Netlist::load(example());
  const NetlistCheck c = check_netlist(nl, default_registry());
  const Network net = nl.build(default_registry());
  EXPECT_EQ(c.num_components, net.components().size());
  EXPECT_EQ(c.unknowns, net.size());
  EXPECT_EQ(c.nonzeros, net.pattern().nnz());
  int total = 0;
  for (const auto& kv : c.components_by_type) total += kv.second;
  EXPECT_EQ(static_cast<std::size_t>(total), c.num_components);
  EXPECT_EQ(c.notes.size(), c.single_connection_nodes.size());
  const auto r = test::run_cli({"check", example()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& note : c.notes) EXPECT_NE(r.out.find("  note: " + note + "\n"), std::string::npos) << note;
  EXPECT_NE(r.out.find("unknowns: " + std::to_string(c.unknowns) + ";"), std::string::npos) << r.out;
}

TEST(Regression, UnknownAnalysisIsBadInputNotAFailedCase) {
  test::write_temp("golden_unknown/net.json", R"({
    "fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [{"name": "v", "type": "Valve", "ports": {"a": "p", "b": "tank"}, "params": {"loss_coefficient": 2e9}}]})");
  const std::string golden = test::write_temp("golden_unknown/net.golden.json", R"({"cases": [
    {"name": "x", "analysis": "impedence", "input": "net.json", "options": {"ports": ["p"], "freq_hz": [1]},
     "expected": {}}]})");
  const InputError e = input_error([&] { (void)run_golden_file(golden, default_registry()); });
  EXPECT_NE(std::string(e.what()).find(
                "/cases/0/analysis: 'impedence' must be impedance, modes, stiffness or response"),
            std::string::npos)
      << e.what();
  const auto r = test::run_cli({"regress", golden});
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
}

}  // namespace
}  // namespace hydronet
