// Issue 14, "one CLI": check and describe for every kind of file, --set on
// component parameters, one output rule (-, --quiet), one message prefix,
// misspelt options, lists with spaces, and the message fixes.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

using nlohmann::json;

std::string example() { return source_path("netlists/examples/strut_accumulator_line.json"); }
std::string his_system() { return source_path("netlists/systems/half_car_his.json"); }
std::string quarter_system() { return source_path("netlists/systems/quarter_car_strut.json"); }
std::string quarter_vehicle() { return source_path("netlists/vehicles/quarter_car.json"); }
std::string quarter_circuit() { return source_path("netlists/circuits/quarter_car_strut.json"); }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(CliOne, CheckTellsNetlistsVehiclesAndSystemsApart) {
  const CliResult n = run_cli({"check", example()});
  EXPECT_EQ(n.exit_code, 0) << n.err;
  EXPECT_TRUE(has(n.out, ": OK (netlist)")) << n.out;
  const CliResult v = run_cli({"check", quarter_vehicle()});
  EXPECT_EQ(v.exit_code, 0) << v.err;
  EXPECT_TRUE(has(v.out, ": OK (vehicle)")) << v.out;
  const CliResult s = run_cli({"check", his_system()});
  EXPECT_EQ(s.exit_code, 0) << s.err;
  EXPECT_TRUE(has(s.out, ": OK (system)")) << s.out;
  EXPECT_TRUE(has(s.out, "attach: ")) << s.out;
  EXPECT_FALSE(has(s.err + s.out, "unknown key 'attach'"));
}

TEST(CliOne, CheckNotesNoCylinderStrut) {
  const CliResult r = run_cli({"check", quarter_circuit()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(has(r.out, "has a single connection (a closed end or an injection point)") &&
               has(r.out, "strut"))
      << r.out;
}

TEST(CliOne, DescribeListsParametersWithUnitsAndJson) {
  const CliResult r = run_cli({"describe", his_system(), "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json d = json::parse(r.out);  // only the JSON on standard output
  EXPECT_EQ(d["kind"], "system");
  EXPECT_FALSE(d["vehicle"]["roads"].empty());
  EXPECT_FALSE(d["vehicle"]["outputs"].empty());
  EXPECT_FALSE(d["attach"].empty());
  bool unit_seen = false;
  for (const auto& c : d["netlist"]["components"])
    for (const auto& p : c["params"]) unit_seen = unit_seen || (p["name"] == "diameter" && p["unit"] == "m");
  EXPECT_TRUE(unit_seen) << d["netlist"]["components"].dump();
  const CliResult t = run_cli({"describe", example()});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_TRUE(has(t.out, "named parameters")) << t.out;
  EXPECT_TRUE(has(t.out, "[m]")) << t.out;
}

// The impedance at one frequency with one override, as JSON.
json impedance_with(const std::vector<std::string>& sets) {
  std::vector<std::string> args{"impedance", example(), "--ports", "chamber", "--freq-hz",
                                "3",         "--json",  "-",       "--quiet"};
  for (const auto& s : sets) args.insert(args.end(), {"--set", s});
  const CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? json::parse(r.out)["impedance"] : json();
}

TEST(CliOne, SetReachesComponentParameters) {
  const json base = impedance_with({});
  const json changed = impedance_with({"main_line.length=8"});
  EXPECT_NE(base, changed);
  // The same as the named parameter the netlist ties that length to.
  EXPECT_EQ(changed, impedance_with({"L_main=8"}));
}

TEST(CliOne, SetComponentErrorsNameComponentAndParameter) {
  const CliResult a = run_cli({"check", example(), "--set", "mian_line.length=8"});
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_TRUE(has(a.err, "hydronet: error: --set: mian_line.length: ")) << a.err;
  EXPECT_TRUE(has(a.err, "(did you mean 'main_line'?)")) << a.err;
  const CliResult b = run_cli({"check", example(), "--set", "main_line.lenght=8"});
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_TRUE(has(b.err, "Pipe 'main_line' has no parameter 'lenght' (did you mean 'length'?); parameters: "))
      << b.err;
  const CliResult c = run_cli({"check", his_system(), "--set", "nope.x=1"});
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_TRUE(has(c.err, "has no component 'nope'")) << c.err;
}

TEST(CliOne, MisspeltOptionSaysSo) {
  const CliResult r = run_cli({"impedance", example(), "--port", "chamber", "--freq-hz", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "hydronet: error: unknown option '--port' of 'impedance' (did you mean '--ports'?)"))
      << r.err;
}

TEST(CliOne, ParseErrorsHaveThePrefix) {
  const CliResult r = run_cli({"impedance", example(), "--freq-hz", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("hydronet: error: --ports is required", 0), 0u) << r.err;
  const CliResult h = run_cli({"modes", "--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_TRUE(has(h.out, "Usage: hydronet modes")) << h.out;
}

TEST(CliOne, ListsAcceptSpacesAfterCommas) {
  const CliResult r =
      run_cli({"impedance", example(), "--ports", "chamber, acc", "--freq-hz", "1, 2", "--csv", "-"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "1,chamber,acc,")) << r.out;
}

TEST(CliOne, DashOutputIsAloneOnStandardOutputAndOnlyOnce) {
  const CliResult r = run_cli({"modes", quarter_system(), "--csv", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("mode,frequency_hz,damping_ratio,dominant_dof,", 0), 0u) << r.out;
  const CliResult two = run_cli({"modes", quarter_system(), "--csv", "-", "--json", "-"});
  EXPECT_EQ(two.exit_code, 2);
  EXPECT_TRUE(has(two.err, "only one output may be \"-\"")) << two.err;
}

TEST(CliOne, QuietWithoutOutputNotes) {
  const CliResult r = run_cli({"modes", quarter_system(), "--quiet"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(has(r.err, "hydronet: note: --quiet without --json FILE or --csv FILE")) << r.err;
}

TEST(CliOne, PipeClosedEarlyEndsQuietly) {
  const std::string cmd = std::string(HYDRONET_CLI) + " impedance " + example() +
                          " --ports chamber --sweep-hz 1:100:20000 --quiet --csv - 2>&1 | head -1";
  FILE* p = ::popen(cmd.c_str(), "r");
  ASSERT_NE(p, nullptr);
  std::string out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p) != nullptr) out += buf;
  ::pclose(p);
  EXPECT_EQ(out, "frequency_hz,port_i,port_j,re_pa_s_per_m3,im_pa_s_per_m3\n");
}

TEST(CliOne, ResponseHasUnitsQuietAndNoRollModeOnAQuarterCar) {
  const CliResult r = run_cli({"response", quarter_system(), "--json", "-"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  ASSERT_TRUE(j.contains("units")) << r.out;
  EXPECT_EQ(j["units"]["rms"]["heave_acceleration"], "m s^-2");
  EXPECT_FALSE(j["modes"].contains("body_roll_frequency_hz"));
  const CliResult t = run_cli({"response", quarter_system()});
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_FALSE(has(t.out, "body roll mode")) << t.out;
  EXPECT_TRUE(has(t.out, "[m s^-2]")) << t.out;
  const CliResult q = run_cli({"response", quarter_system(), "--quiet", "--csv", "-"});
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(q.out.rfind("system,metric,rms,unit\n", 0), 0u) << q.out;
}

TEST(CliOne, TankInCapitalsIsNamed) {
  const CliResult r = run_cli({"impedance", example(), "--ports", "Tank", "--freq-hz", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "(did you mean 'tank'?)")) << r.err;
}

}  // namespace
}  // namespace hydronet::test

namespace hydronet::test {
namespace {

TEST(CliOne, MissingNetlistOfASystemNamesSystemKeyAndResolvedPath) {
  const std::string dir = fresh_dir("cliux_missing_netlist");
  const std::string sys = dir + "/sys.json";
  {
    std::FILE* f = std::fopen(sys.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f, R"({"vehicle": "%s", "netlist": "missing_circuit.json", "attach": {"strut": "s"}})",
                 source_path("netlists/vehicles/quarter_car.json").c_str());
    std::fclose(f);
  }
  const CliResult r = run_cli({"check", sys});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.err.find("in " + sys + " /netlist = \"missing_circuit.json\" (" +
                         std::filesystem::path(dir + "/missing_circuit.json").lexically_normal().string() +
                         "): ") != std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace hydronet::test
