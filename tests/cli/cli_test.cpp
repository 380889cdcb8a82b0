// The hydronet command line, run as a process (run_cli): outputs agree with the
// library, frequency options, exit codes and messages for bad input, and no
// output file after a failed run.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string example() { return source_path("netlists/examples/strut_accumulator_line.json"); }

// A path in the test temp dir that does not exist yet.
std::string fresh_output(const std::string& name) {
  const std::string p = write_temp("cli_out/" + name, "");
  fs::remove(p);
  return p;
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

// Valid netlist that passes the structural check but is singular at every
// frequency: two ideal connections (R = 0) in parallel from n to tank.
std::string singular_netlist() {
  return write_temp("cli_singular.json", R"({
    "fluid": {"density": 870.0, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [
      {"name": "v", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-4}},
      {"name": "s1", "type": "Valve", "ports": {"a": "n", "b": "tank"}, "params": {"loss_coefficient": 0}},
      {"name": "s2", "type": "Valve", "ports": {"a": "n", "b": "tank"}, "params": {"loss_coefficient": 0}}]})");
}

// Expects a bad-input failure: exit 2, `message` on stderr, no internal error.
void expect_input_error(const CliResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, message)) << "expected: " << message << "\nstderr:\n" << r.err;
  EXPECT_FALSE(has(r.err, "internal error")) << r.err;
}

TEST(CliImpedance, JsonOutputEqualsTheLibraryResult) {
  const std::string out = fresh_output("z.json");
  const CliResult r =
      run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1,10", "--json", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;  // --quiet
  const json j = read_json(out);
  ASSERT_TRUE(j.contains("frequencies_hz"));
  ASSERT_TRUE(j.contains("ports"));
  ASSERT_TRUE(j.contains("impedance"));
  EXPECT_EQ(j["frequencies_hz"], json::array({1.0, 10.0}));
  EXPECT_EQ(j["ports"], json::array({"chamber"}));
  EXPECT_EQ(j["parameters"]["R_T"], 1.0e9);

  const Network net = Netlist::load(example()).build(default_registry());
  PortImpedance pz(net, {"chamber"});
  const std::vector<double> f = {1.0, 10.0};
  ASSERT_EQ(j["impedance"].size(), f.size());
  for (std::size_t k = 0; k < f.size(); ++k) {
    Eigen::MatrixXcd z;
    pz.compute(cplx(0.0, 2.0 * M_PI * f[k]), z);
    const json& zk = j["impedance"][k];
    ASSERT_EQ(zk.size(), 1u);
    ASSERT_EQ(zk[0].size(), 1u);
    ASSERT_EQ(zk[0][0].size(), 2u);  // [re, im]
    const cplx cli(zk[0][0][0].get<double>(), zk[0][0][1].get<double>());
    EXPECT_LT(rel_err(cli, z(0, 0)), 1e-12) << "f = " << f[k] << ": " << cli << " vs " << z(0, 0);
  }
}

TEST(CliImpedance, TwoPortMatrixLayoutIsImpedanceKIJ) {
  const std::string out = fresh_output("z2.json");
  const CliResult r =
      run_cli({"impedance", example(), "--ports", "chamber,acc", "--freq-hz", "5", "--json", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = read_json(out);
  const Network net = Netlist::load(example()).build(default_registry());
  PortImpedance pz(net, {"chamber", "acc"});
  Eigen::MatrixXcd z;
  pz.compute(cplx(0.0, 2.0 * M_PI * 5.0), z);
  for (int i = 0; i < 2; ++i)
    for (int jj = 0; jj < 2; ++jj) {
      const json& v = j["impedance"][0][i][jj];
      EXPECT_LT(rel_err(cplx(v[0].get<double>(), v[1].get<double>()), z(i, jj)), 1e-12) << i << jj;
    }
}

TEST(CliImpedance, SetOverrideChangesTheResultLikeNetlistSet) {
  const std::string out = fresh_output("zset.json");
  const CliResult r = run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "2", "--set",
                               "R_T=3e9", "--set", "L_main=2", "--json", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = read_json(out);
  EXPECT_EQ(j["parameters"]["R_T"], 3e9);
  Netlist nl = Netlist::load(example());
  nl.set("R_T", 3e9);
  nl.set("L_main", 2.0);
  const Network net = nl.build(default_registry());
  PortImpedance pz(net, {"chamber"});
  Eigen::MatrixXcd z;
  pz.compute(cplx(0.0, 2.0 * M_PI * 2.0), z);
  const json& v = j["impedance"][0][0][0];
  EXPECT_LT(rel_err(cplx(v[0].get<double>(), v[1].get<double>()), z(0, 0)), 1e-12);
  // ... and differs from the unmodified netlist.
  const Network base = Netlist::load(example()).build(default_registry());
  PortImpedance pb(base, {"chamber"});
  Eigen::MatrixXcd zb;
  pb.compute(cplx(0.0, 2.0 * M_PI * 2.0), zb);
  EXPECT_GT(rel_err(zb(0, 0), z(0, 0)), 1e-3);
}

TEST(CliImpedance, LogSweepHasCountPointsWithExactEnds) {
  const std::string out = fresh_output("sweep.json");
  const CliResult r = run_cli({"impedance", example(), "--ports", "chamber", "--sweep-hz", "0.5:2000:9:log",
                               "--json", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<double> f = read_json(out)["frequencies_hz"].get<std::vector<double>>();
  ASSERT_EQ(f.size(), 9u);
  EXPECT_EQ(f.front(), 0.5);
  EXPECT_EQ(f.back(), 2000.0);
  const double ratio = std::pow(2000.0 / 0.5, 1.0 / 8.0);
  for (std::size_t k = 1; k < f.size(); ++k) EXPECT_NEAR(f[k] / f[k - 1], ratio, 1e-12 * ratio) << k;
  EXPECT_EQ(read_json(out)["impedance"].size(), 9u);
}

TEST(CliImpedance, LinearSweepAndCsv) {
  const std::string out = fresh_output("lin.json");
  const std::string csv = fresh_output("lin.csv");
  const CliResult r = run_cli(
      {"impedance", example(), "--ports", "chamber", "--sweep-hz", "10:50:5", "--json", out, "--csv", csv});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "# port impedance of")) << r.out;
  EXPECT_EQ(read_json(out)["frequencies_hz"], json::array({10.0, 20.0, 30.0, 40.0, 50.0}));
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header, "frequency_hz,port_i,port_j,re_pa_s_per_m3,im_pa_s_per_m3");
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 5);
}

TEST(CliImpedance, PortThatIsNoNodeIsRefusedListingTheNodes) {
  const std::string out = fresh_output("badport.json");
  const CliResult r =
      run_cli({"impedance", example(), "--ports", "chamberr", "--freq-hz", "1", "--json", out});
  expect_input_error(r, "--ports: no node named 'chamberr' (did you mean 'chamber'?)");
  expect_input_error(r, "nodes: chamber, st7, B, st14, acc");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliImpedance, TankIsNotAPort) {
  const std::string out = fresh_output("tank.json");
  const CliResult r = run_cli({"impedance", example(), "--ports", "tank", "--freq-hz", "1", "--json", out});
  expect_input_error(r, "--ports: 'tank' is the pressure reference");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliImpedance, DuplicateAndEmptyPortsAreRefused) {
  expect_input_error(run_cli({"impedance", example(), "--ports", "acc,acc", "--freq-hz", "1"}),
                     "node 'acc' is listed twice");
  expect_input_error(run_cli({"impedance", example(), "--ports", "acc,", "--freq-hz", "1"}),
                     "no node named ''");
}

TEST(CliImpedance, NonPositiveFrequenciesAreRefused) {
  expect_input_error(run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz=-5"}),
                     "--freq-hz: frequency -5 violates 1e-06 Hz <= frequency <= 1e+09 Hz");
  expect_input_error(run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1,0"}),
                     "--freq-hz: frequency 0 violates 1e-06 Hz <= frequency <= 1e+09 Hz");
  expect_input_error(run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1,x"}),
                     "--freq-hz: 'x' is not a number");
  expect_input_error(run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1,,2"}),
                     "--freq-hz: '' is not a number");
  expect_input_error(run_cli({"impedance", example(), "--ports", "chamber", "--sweep-hz", "-1:10:3"}),
                     "--sweep-hz: frequency -1 violates 1e-06 Hz <= frequency <= 1e+09 Hz");
  expect_input_error(run_cli({"impedance", example(), "--ports", "chamber", "--sweep-hz", "0:10:3:log"}),
                     "--sweep-hz: frequency 0 violates 1e-06 Hz <= frequency <= 1e+09 Hz");
}

// A frequency outside the accepted range used to print NaN with exit 0.
TEST(CliImpedance, FrequenciesOutsideTheModelRangeAreRefused) {
  const std::string rule = "violates 1e-06 Hz <= frequency <= 1e+09 Hz";
  for (const char* f : {"1e308", "1e300", "1e-300", "2e9", "9e-7"})
    expect_input_error(run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", f}),
                       std::string("--freq-hz: frequency ") + f + " " + rule);
  expect_input_error(
      run_cli({"impedance", example(), "--ports", "chamber", "--sweep-hz", "1e-308:1e308:5:log"}),
      "--sweep-hz: frequency 1e-308 " + rule);
  expect_input_error(run_cli({"impedance", example(), "--ports", "chamber", "--sweep-hz", "1:1e308:5:log"}),
                     "--sweep-hz: frequency 1e308 " + rule);
  // The ends themselves are accepted.
  const CliResult ends = run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1e-6,1e9"});
  EXPECT_EQ(ends.exit_code, 0) << ends.err;
  EXPECT_EQ(ends.out.find("nan"), std::string::npos) << ends.out;
}

TEST(CliImpedance, TooManyFrequenciesAreRefused) {
  expect_input_error(run_cli({"impedance", example(), "--ports", "chamber", "--sweep-hz", "1:10:10000000"}),
                     "--sweep-hz: COUNT '10000000' must be an integer in 1..100000");
  expect_input_error(run_cli({"impedance", example(), "--ports", "chamber", "--sweep-hz", "1:10:100001"}),
                     "--sweep-hz: COUNT '100001' must be an integer in 1..100000");
}

TEST(CliImpedance, MalformedSweepsAreRefused) {
  const auto sweep = [](const std::string& s) {
    return run_cli({"impedance", example(), "--ports", "chamber", "--sweep-hz", s});
  };
  expect_input_error(sweep("1:10"), "--sweep-hz: '1:10' must be START:STOP:COUNT[:log|:lin]");
  expect_input_error(sweep("1:10:3:log:x"), "must be START:STOP:COUNT[:log|:lin]");
  expect_input_error(sweep("a:10:3"), "--sweep-hz: START 'a' is not a number");
  expect_input_error(sweep("1:b:3"), "--sweep-hz: STOP 'b' is not a number");
  expect_input_error(sweep("1:10:2.5"), "--sweep-hz: COUNT '2.5' must be an integer");
  expect_input_error(sweep("1:10:0"), "--sweep-hz: COUNT '0' must be an integer");
  expect_input_error(sweep("10:1:3"), "--sweep-hz: STOP 1 is below START 10");
  expect_input_error(sweep("1:10:3:cubic"), "--sweep-hz: spacing 'cubic' must be 'log' or 'lin'");
}

TEST(CliImpedance, FrequenciesAreRequiredAndExclusive) {
  expect_input_error(run_cli({"impedance", example(), "--ports", "chamber"}),
                     "give the frequencies with --freq-hz");
  const CliResult both =
      run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--sweep-hz", "1:2:2"});
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_TRUE(has(both.err, "excludes")) << both.err;
}

TEST(CliImpedance, UnknownSetNameListsTheDefinedNames) {
  const std::string out = fresh_output("set.json");
  const CliResult r = run_cli(
      {"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--set", "R_X=1e9", "--json", out});
  // The library names the field ("set"); the CLI shows the flag, then the file.
  expect_input_error(
      r, "hydronet: error: --set: " + example() + ": R_X: the netlist defines no parameter 'R_X'");
  expect_input_error(r, "defined: L_main, P_P, P_W, R_A, R_T, V_P");
  EXPECT_FALSE(fs::exists(out));
  expect_input_error(
      run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--set", "R_T=fast"}),
      "hydronet: error: --set: R_T=fast: 'fast' is not a number");
}

TEST(CliImpedance, SetValueViolatingABoundIsReported) {
  expect_input_error(run_cli({"check", example(), "--set", "R_T=-1"}),
                     "/components/1/params/loss_coefficient: Valve 'ddv': loss_coefficient = "
                     "$R_T = -1 violates loss_coefficient >= 0");
}

// A subnormal length passes "> 0" but made every product NaN (exit 0).
TEST(CliImpedance, SubnormalSetValueIsRefusedNamingTheComponent) {
  expect_input_error(
      run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--set", "L_main=1e-320"}),
      "/components/2/params/length: Pipe 'main_line': length = $L_main = 1e-320 violates length "
      "is finite and 0 or of magnitude >= 2.2250738585072014e-308");
  // In range one by one, but the line's inertance rho l/A overflows.
  expect_input_error(
      run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--set", "L_main=1e306"}),
      "Pipe 'main_line': inertance rho l/A = inf from length = $L_main = 1e+306, diameter = 0.02");
}

// The backstop: every value in range, but Z = 2e308 (two valves of 1e308 in
// series) overflows. Refused naming the file, the frequency and the port.
TEST(CliImpedance, NonFiniteResultIsAnErrorNamingFrequencyAndPort) {
  const std::string net = write_temp(
      "huge_valves.json",
      R"({"fluid": {"density": 870, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9}, "components": [)"
      R"({"name": "a", "type": "Valve", "ports": {"a": "n", "b": "m"}, "params": {"loss_coefficient": 1e308}},)"
      R"({"name": "b", "type": "Valve", "ports": {"a": "m", "b": "tank"}, "params": {"loss_coefficient": 1e308}}]})");
  const std::string out = fresh_output("huge_valves_out.json");
  const CliResult r = run_cli({"impedance", net, "--ports", "n", "--freq-hz", "1,2", "--json", out});
  expect_input_error(r, "huge_valves.json: the result is not finite at f = 1 Hz: impedance Z(n, n) = inf");
  EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliImpedance, SingularNetworkFailsNamingTheFileAndLeavesNoOutput) {
  const std::string net = singular_netlist();
  const std::string out = fresh_output("singular.json");
  const std::string csv = fresh_output("singular.csv");
  const CliResult r =
      run_cli({"impedance", net, "--ports", "n", "--freq-hz", "1,2", "--json", out, "--csv", csv});
  expect_input_error(r, "cli_singular.json: the network is singular at f = 1 Hz");
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(csv));
  EXPECT_FALSE(leftover_temporary(out));
}

TEST(CliImpedance, FloatingNetworkFailsNamingTheNodesAndLeavesNoOutput) {
  const std::string net = write_temp("cli_floating.json", R"({
    "fluid": {"density": 870.0, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [
      {"name": "v", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-4}},
      {"name": "r", "type": "Valve", "ports": {"a": "p", "b": "q"}, "params": {"loss_coefficient": 1e9}}]})");
  const std::string out = fresh_output("floating.json");
  const CliResult r = run_cli({"impedance", net, "--ports", "n", "--freq-hz", "1", "--json", out});
  expect_input_error(r, "cli_floating.json: nodes p, q have no path to 'tank'");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliImpedance, UnwritableSecondOutputRemovesTheFirst) {
  const std::string out = fresh_output("first.json");
  const CliResult r = run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--json", out,
                               "--csv", "/nonexistent-dir/z.csv", "--quiet"});
  expect_input_error(r, "/nonexistent-dir/z.csv: cannot write file");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliImpedance, MissingNetlistIsAnInputError) {
  const std::string out = fresh_output("missing.json");
  expect_input_error(
      run_cli({"impedance", "/nonexistent/net.json", "--ports", "a", "--freq-hz", "1", "--json", out}),
      "/nonexistent/net.json: cannot open file");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliArguments, UnknownSubcommandAndOptionAreRefused) {
  expect_input_error(run_cli({"impedanse", example()}),
                     "unknown subcommand 'impedanse' (did you mean 'impedance'?)");
  expect_input_error(run_cli({"frobnicate"}),
                     "subcommands: impedance, transfer, check, describe, components");
  const CliResult opt = run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--bogus"});
  EXPECT_EQ(opt.exit_code, 2);
  EXPECT_TRUE(has(opt.err, "--bogus")) << opt.err;
  const CliResult none = run_cli({});
  EXPECT_EQ(none.exit_code, 2);
  const CliResult noports = run_cli({"impedance", example(), "--freq-hz", "1"});
  EXPECT_EQ(noports.exit_code, 2);
  EXPECT_TRUE(has(noports.err, "--ports")) << noports.err;
}

TEST(CliArguments, HelpAndVersionSucceed) {
  const CliResult help = run_cli({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_TRUE(has(help.out, "impedance")) << help.out;
  const CliResult version = run_cli({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_TRUE(has(version.out, "hydronet")) << version.out;
}

TEST(CliCheck, ShippedExampleIsOkWithASummary) {
  const CliResult r = run_cli({"check", example()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(has(r.out, "strut_accumulator_line.json: OK")) << r.out;
  EXPECT_TRUE(has(r.out, "components: 6 (1 Accumulator, 2 Pipe, 2 Valve, 1 Volume)")) << r.out;
  EXPECT_TRUE(has(r.out, "nodes: 5 plus tank")) << r.out;
  EXPECT_TRUE(has(r.out, "fluid: rho = 870 kg m^-3")) << r.out;
  EXPECT_TRUE(has(r.out, "R_T")) << r.out;
  EXPECT_TRUE(has(r.out, "direction damper valve loss coefficient")) << r.out;  // parameter doc
}

TEST(CliCheck, SetIsShownInTheSummary) {
  const CliResult r = run_cli({"check", example(), "--set", "R_A=5e8"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "5e+08") || has(r.out, "500000000")) << r.out;
  EXPECT_TRUE(has(r.out, "(--set)")) << r.out;
}

TEST(CliComponents, ListsAllTypes) {
  const CliResult r = run_cli({"components"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* t : {"Accumulator", "CheckValve", "FlowSource", "Inertance", "Orifice", "Pipe",
                        "PressureSource", "ReliefValve", "Valve", "Volume"})
    EXPECT_TRUE(has(r.out, t)) << t << "\n" << r.out;
  std::istringstream lines(r.out);
  std::string line;
  int n = 0;
  while (std::getline(lines, line))
    if (!line.empty()) ++n;
  // One line per registered type (the ten above and any added since).
  EXPECT_EQ(static_cast<std::size_t>(n), default_registry().names().size()) << r.out;
  EXPECT_GE(n, 8) << r.out;
}

TEST(CliTransfer, WorksAndEqualsTheLibrary) {
  const std::string out = fresh_output("h.json");
  const CliResult r = run_cli(
      {"transfer", example(), "--from", "chamber", "--to", "B,acc", "--freq-hz", "1,10", "--json", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "# pressure transfer")) << r.out;
  const json j = read_json(out);
  EXPECT_EQ(j["from"], "chamber");
  EXPECT_EQ(j["to"], json::array({"B", "acc"}));
  const Network net = Netlist::load(example()).build(default_registry());
  TransferRatio tr(net, "chamber", {"B", "acc"});
  const std::vector<double> f = {1.0, 10.0};
  ASSERT_EQ(j["transfer"].size(), 2u);
  for (std::size_t k = 0; k < f.size(); ++k) {
    Eigen::VectorXcd h;
    tr.compute(cplx(0.0, 2.0 * M_PI * f[k]), h);
    for (int i = 0; i < 2; ++i) {
      const json& v = j["transfer"][k][i];
      EXPECT_LT(rel_err(cplx(v[0].get<double>(), v[1].get<double>()), h[i]), 1e-12) << k << i;
    }
  }
}

// Oracle: the serial run. Threads share the frequencies, each with its own
// factorisation primed at the first frequency (base/parallel.hpp): the files
// are byte-identical for any --jobs, on a multi-port impedance and a transfer.
TEST(CliJobs, ImpedanceAndTransferAreIdenticalForAnyThreadCount) {
  const std::vector<std::vector<std::string>> commands = {
      {"impedance", example(), "--ports", "chamber,acc", "--sweep-hz", "0.5:500:37:log", "--quiet"},
      {"transfer", example(), "--from", "chamber", "--to", "B,acc", "--sweep-hz", "0.5:500:37:log",
       "--quiet"}};
  for (const auto& command : commands) {
    std::string serial;
    for (const std::string jobs : {"1", "2", "3", "0", "40"}) {
      const std::string out = fresh_output(command[0] + "_jobs" + jobs + ".json");
      const std::string csv = fresh_output(command[0] + "_jobs" + jobs + ".csv");
      std::vector<std::string> args = command;
      args.insert(args.end(), {"--jobs", jobs, "--json", out, "--csv", csv});
      const CliResult r = run_cli(args);
      ASSERT_EQ(r.exit_code, 0) << command[0] << " --jobs " << jobs << ": " << r.err;
      const std::string text = slurp(out) + slurp(csv);
      ASSERT_GT(text.size(), 1000u) << command[0];
      if (jobs == "1")
        serial = text;
      else
        EXPECT_EQ(text, serial) << command[0] << " --jobs " << jobs;
    }
  }
}

TEST(CliJobs, ThreadCountOutOfRangeIsRefused) {
  for (const std::string jobs : {"-1", "257", "two"}) {
    const CliResult r =
        run_cli({"impedance", example(), "--ports", "chamber", "--freq-hz", "1", "--jobs", jobs, "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << jobs << ": " << r.err;
    EXPECT_TRUE(has(r.err, "--jobs")) << r.err;
  }
}

// Oracle: the library on the network of the sections (2N unknowns). The CLI
// stamps a lumped Pipe as its condensed two-port; impedance and transfer of a
// 500-section line agree with the sections' solve to 1e-12.
TEST(CliImpedance, LumpedPipeAsItsTwoPortEqualsTheSections) {
  const std::string netlist = write_temp("cli_lumped_line.json", R"({
    "fluid": {"density": 870.0, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9},
    "components": [
      {"name": "line", "type": "Pipe", "ports": {"a": "in", "b": "out"},
       "params": {"length": 10, "diameter": 0.012, "model": "lumped", "segments": 500}},
      {"name": "v", "type": "Volume", "ports": {"a": "out"}, "params": {"volume": 1e-4}}]})");
  const std::string zout = fresh_output("lumped_z.json"), hout = fresh_output("lumped_h.json");
  const CliResult rz = run_cli(
      {"impedance", netlist, "--ports", "in,out", "--freq-hz", "0.1,7,130", "--json", zout, "--quiet"});
  ASSERT_EQ(rz.exit_code, 0) << rz.err;
  const CliResult rh =
      run_cli({"transfer", netlist, "--from", "in", "--to", "out", "--freq-hz", "0.1,7,130", "--json", hout});
  ASSERT_EQ(rh.exit_code, 0) << rh.err;
  const json z = read_json(zout), h = read_json(hout);
  const Network sections = Netlist::load(netlist).build(default_registry());
  EXPECT_EQ(sections.size(), 2 * 500 + 1);
  PortImpedance pi(sections, {"in", "out"});
  TransferRatio tr(sections, "in", {"out"});
  const std::vector<double> f = {0.1, 7.0, 130.0};
  for (std::size_t k = 0; k < f.size(); ++k) {
    Eigen::MatrixXcd want;
    pi.compute(cplx(0.0, 2.0 * M_PI * f[k]), want);
    for (int i = 0; i < 2; ++i)
      for (int jj = 0; jj < 2; ++jj) {
        const json& v = z["impedance"][k][i][jj];
        EXPECT_LT(rel_err(cplx(v[0].get<double>(), v[1].get<double>()), want(i, jj)), 1e-12) << k << i << jj;
      }
    Eigen::VectorXcd hw;
    tr.compute(cplx(0.0, 2.0 * M_PI * f[k]), hw);
    const json& v = h["transfer"][k][0];
    EXPECT_LT(rel_err(cplx(v[0].get<double>(), v[1].get<double>()), hw[0]), 1e-12) << k;
  }
}

TEST(CliTransfer, BadNodesAreRefusedAndLeaveNoOutput) {
  const std::string out = fresh_output("hbad.json");
  expect_input_error(
      run_cli({"transfer", example(), "--from", "nowhere", "--to", "acc", "--freq-hz", "1", "--json", out}),
      "--from: no node named 'nowhere'");
  expect_input_error(
      run_cli({"transfer", example(), "--from", "chamber", "--to", "tank", "--freq-hz", "1", "--json", out}),
      "--to: 'tank' is the pressure reference");
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace hydronet::test
