// Netlist reader behaviour: $NAME references, overrides (Netlist::set, --set),
// includes, parameter objects, suggestions, and the JSON reader's positions.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/components/hydraulic/series_branch.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

const char* kFluid = R"("fluid": {"density": 870.0, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9})";

// A single valve from node n to tank: its port impedance at n is exactly R.
std::string valve_netlist(const std::string& params_json, const std::string& r_value) {
  return std::string("{") + kFluid + R"(, "parameters": )" + params_json +
         R"(, "components": [{"name": "ddv", "type": "Valve", "ports": {"a": "n", "b": "tank"},
             "params": {"loss_coefficient": )" +
         r_value + "}}]}";
}

double valve_r(const Network& net) {
  const auto* v = dynamic_cast<const SeriesBranch*>(net.find_component("ddv"));
  EXPECT_NE(v, nullptr);
  return v ? v->resistance() : std::nan("");
}

cplx port_z(const Network& net, const std::string& node, double f_hz) {
  PortImpedance pz(net, {node});
  Eigen::MatrixXcd z;
  pz.compute(cplx(0.0, 2.0 * M_PI * f_hz), z);
  return z(0, 0);
}

// The InputError a callable throws (fails the test when it throws nothing).
using test::input_error;

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(NetlistReader, ResolvesNamedParameterReferences) {
  const Netlist nl = Netlist::parse(valve_netlist(R"({"R_A": 1.6e9})", R"("$R_A")"), "t.json");
  const Network net = nl.build(default_registry());
  EXPECT_EQ(valve_r(net), 1.6e9);
  EXPECT_LT(rel_err(port_z(net, "n", 10.0), cplx(1.6e9, 0.0)), 1e-12);
}

TEST(NetlistReader, SetOverridesTheNamedParameterAndChangesTheResult) {
  Netlist nl = Netlist::parse(valve_netlist(R"({"R_A": 1.6e9})", R"("$R_A")"), "t.json");
  nl.set("R_A", 2.5e9);
  EXPECT_TRUE(nl.parameters().at("R_A").overridden);
  const Network net = nl.build(default_registry());
  EXPECT_EQ(valve_r(net), 2.5e9);
  EXPECT_LT(rel_err(port_z(net, "n", 10.0), cplx(2.5e9, 0.0)), 1e-12);

  nl.set_from_string("R_A=4e8");
  EXPECT_EQ(valve_r(nl.build(default_registry())), 4e8);
  // The build_text helper goes through set_from_string as --set does.
  EXPECT_EQ(valve_r(build_text(valve_netlist(R"({"R_A": 1.6e9})", R"("$R_A")"), {"R_A=7e8"})), 7e8);
}

TEST(NetlistReader, SetOverrideIsValidatedAgainstTheBound) {
  Netlist nl = Netlist::parse(valve_netlist(R"({"R_A": 1.6e9})", R"("$R_A")"), "t.json");
  nl.set("R_A", -1.0);
  const InputError e = input_error([&] { (void)nl.build(default_registry()); });
  EXPECT_TRUE(has(e.what(),
                  "t.json: /components/0/params/loss_coefficient: Valve 'ddv': "
                  "loss_coefficient = $R_A = -1 violates loss_coefficient >= 0"))
      << e.what();
}

TEST(NetlistReader, SetOfAnUnknownNameIsAnErrorNamingTheDefinedNames) {
  Netlist nl = Netlist::parse(valve_netlist(R"({"R_A": 1.6e9, "R_T": 1e9})", R"("$R_A")"), "t.json");
  const InputError e = input_error([&] { nl.set("R_B", 1.0); });
  EXPECT_TRUE(has(e.what(), "t.json: R_B: the netlist defines no parameter 'R_B'")) << e.what();
  EXPECT_EQ(e.field(), "set");  // the CLI shows it as --set
  EXPECT_FALSE(has(e.what(), "--")) << e.what();
  EXPECT_TRUE(has(e.what(), "did you mean 'R_A'?")) << e.what();
  EXPECT_TRUE(has(e.what(), "defined: R_A, R_T")) << e.what();

  Netlist none = Netlist::parse(valve_netlist("{}", "1e9"), "t.json");
  EXPECT_TRUE(has(input_error([&] { none.set("R", 1.0); }).what(), "it defines no parameters"));
}

TEST(NetlistReader, SetFromStringRejectsMalformedAssignments) {
  Netlist nl = Netlist::parse(valve_netlist(R"({"R_A": 1.6e9})", R"("$R_A")"), "t.json");
  EXPECT_TRUE(has(input_error([&] { nl.set_from_string("R_A"); }).what(), "expected NAME=VALUE"));
  EXPECT_TRUE(has(input_error([&] { nl.set_from_string("=5"); }).what(), "expected NAME=VALUE"));
  EXPECT_TRUE(has(input_error([&] { nl.set_from_string("R_A=abc"); }).what(), "'abc' is not a number"));
  EXPECT_TRUE(has(input_error([&] { nl.set_from_string("R_A=1e9x"); }).what(), "has an unknown unit 'x'"));
  EXPECT_TRUE(has(input_error([&] { nl.set_from_string("R_A="); }).what(), "is not a number"));
  EXPECT_TRUE(has(input_error([&] { nl.set_from_string("R_A=inf"); }).what(), "finite"));
  EXPECT_EQ(nl.parameters().at("R_A").value, 1.6e9);  // untouched by the failures
}

TEST(NetlistReader, IncludeMergesFluidAndParameters) {
  write_temp("nl_include/common/oil.json",
             R"({"description": "oil", "fluid": {"density": 850.0, "kinematic_viscosity": 4e-5,
                 "bulk_modulus": 1.4e9}})");
  write_temp("nl_include/common/valves.json",
             R"({"include": ["more.json"], "parameters": {"R_T": {"value": 1e9, "doc": "DDV"}}})");
  write_temp("nl_include/common/more.json", R"({"parameters": {"R_B": 3e9}})");
  const std::string main = write_temp("nl_include/main.json", R"({
    "include": ["common/oil.json", "common/valves.json"],
    "parameters": {"R_A": 2e9},
    "components": [{"name": "ddv", "type": "Valve", "ports": {"a": "n", "b": "tank"},
                    "params": {"loss_coefficient": "$R_B"}}]})");
  const Netlist nl = Netlist::load(main);
  const Fluid f = nl.fluid();
  EXPECT_EQ(f.density, 850.0);
  EXPECT_EQ(f.kinematic_viscosity, 4e-5);
  EXPECT_EQ(f.bulk_modulus, 1.4e9);
  ASSERT_EQ(nl.parameters().size(), 3u);
  EXPECT_EQ(nl.parameters().at("R_A").value, 2e9);
  EXPECT_EQ(nl.parameters().at("R_T").value, 1e9);
  EXPECT_EQ(nl.parameters().at("R_B").value, 3e9);
  EXPECT_TRUE(has(nl.parameters().at("R_B").file, "common/more.json"));
  EXPECT_EQ(nl.parameters().at("R_B").pointer, "/parameters/R_B");
  EXPECT_EQ(valve_r(nl.build(default_registry())), 3e9);
}

TEST(NetlistReader, MainFileOverridesAnIncludedParameter) {
  write_temp("nl_override/inc.json", std::string("{") + kFluid + R"(, "parameters": {"R": 1e9}})");
  const std::string main = write_temp("nl_override/main.json", R"({
    "include": ["inc.json"], "parameters": {"R": 5e9},
    "components": [{"name": "ddv", "type": "Valve", "ports": {"a": "n", "b": "tank"},
                    "params": {"loss_coefficient": "$R"}}]})");
  const Netlist nl = Netlist::load(main);
  EXPECT_EQ(nl.parameters().at("R").value, 5e9);
  EXPECT_EQ(nl.parameters().at("R").file, main);
  EXPECT_EQ(valve_r(nl.build(default_registry())), 5e9);
}

TEST(NetlistReader, IncludesResolveAgainstTheBaseDirectoryForParsedText) {
  const std::string inc = write_temp("nl_parse/base/fluid.json", std::string("{") + kFluid + "}");
  const std::string dir = std::filesystem::path(inc).parent_path().string();
  const Netlist nl = Netlist::parse(
      R"({"include": ["fluid.json"], "components": [{"name": "v", "type": "Volume",
          "ports": {"a": "n"}, "params": {"volume": 1e-4}}]})",
      "mem.json", dir);
  EXPECT_EQ(nl.fluid().bulk_modulus, 1.1e9);
}

TEST(NetlistReader, ParameterObjectsCarryTheirDoc) {
  const Netlist nl = Netlist::parse(
      valve_netlist(R"({"R_A": {"value": 1.6e9, "doc": "roll damper valve"}, "R_T": 2e9})", R"("$R_A")"),
      "t.json");
  EXPECT_EQ(nl.parameters().at("R_A").value, 1.6e9);
  EXPECT_EQ(nl.parameters().at("R_A").doc, "roll damper valve");
  EXPECT_EQ(nl.parameters().at("R_T").doc, "");
  EXPECT_EQ(nl.parameters().at("R_A").pointer, "/parameters/R_A");
  EXPECT_FALSE(nl.parameters().at("R_A").overridden);
  EXPECT_EQ(valve_r(nl.build(default_registry())), 1.6e9);
}

TEST(NetlistReader, DescriptionIsRead) {
  const Netlist nl = Netlist::parse(std::string(R"({"description": "a test", )") + kFluid +
                                        R"(, "components": [{"name": "v", "type": "Volume",
                                        "ports": {"a": "n"}, "params": {"volume": 1e-4}}]})",
                                    "t.json");
  EXPECT_EQ(nl.description(), "a test");
  EXPECT_EQ(nl.file(), "t.json");
  EXPECT_EQ(nl.components().size(), 1u);
  EXPECT_EQ(nl.components()[0].pointer, "/components/0");
}

TEST(DidYouMean, SuggestsTheClosestCandidate) {
  const std::vector<std::string> types = default_registry().names();
  EXPECT_EQ(did_you_mean("Pipee", types), " (did you mean 'Pipe'?)");
  EXPECT_EQ(did_you_mean("volume", types), " (did you mean 'Volume'?)");  // case-insensitive
  EXPECT_EQ(did_you_mean("Acumulator", types), " (did you mean 'Accumulator'?)");
  EXPECT_EQ(did_you_mean("Transformer", types), "");  // nothing close
  EXPECT_EQ(did_you_mean("x", {}), "");
  EXPECT_EQ(did_you_mean("lenght", {"length", "diameter"}), " (did you mean 'length'?)");
}

TEST(DidYouMean, UsedInReaderMessages) {
  const InputError e = input_error([] {
    (void)build_text(R"({"components": [{"name": "p", "type": "Pipee", "ports": {"a": "n", "b": "tank"},
                          "params": {"length": 1, "diameter": 0.02}}]})");
  });
  EXPECT_TRUE(has(e.what(),
                  "test.json: /components/0/type: 'p': unknown component type 'Pipee' "
                  "(did you mean 'Pipe'?)"))
      << e.what();
}

TEST(JsonReader, DuplicateKeyPointerIsExact) {
  const std::string text = std::string("{") + kFluid + R"(, "components": [
      {"name": "v", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-4}},
      {"name": "p", "type": "Pipe", "ports": {"a": "n", "b": "m"},
       "params": {"length": 1.0, "diameter": 0.02, "length": 2.0}}]})";
  const InputError e = input_error([&] { (void)Netlist::parse(text, "dup.json"); });
  ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
  EXPECT_EQ(e.diagnostics()[0].file, "dup.json");
  EXPECT_EQ(e.diagnostics()[0].pointer, "/components/1/params/length");
  EXPECT_TRUE(has(e.what(), "dup.json: /components/1/params/length: duplicate key")) << e.what();
}

TEST(JsonReader, EveryDuplicateKeyIsReportedWithItsPointer) {
  const InputError e = input_error([] {
    (void)parse_json_text(R"({"a": 1, "b": [0, {"c": 1, "c": 2}, [{"d~/": 1, "d~/": 2}]], "a": 3})",
                          "x.json");
  });
  std::vector<std::string> pointers;
  for (const auto& d : e.diagnostics()) pointers.push_back(d.pointer);
  EXPECT_EQ(pointers, (std::vector<std::string>{"/b/1/c", "/b/2/0/d~0~1", "/a"})) << e.what();
}

TEST(JsonReader, SyntaxErrorsGiveLineAndColumn) {
  const InputError e = input_error([] { (void)parse_json_text("{\n  \"a\": 1,\n  \"b\" 2\n}\n", "s.json"); });
  EXPECT_TRUE(has(e.what(), "s.json:3:7: invalid JSON: syntax error")) << e.what();
}

TEST(JsonReader, NumberOverflowIsAnInputErrorWithItsPosition) {
  const InputError e = input_error([] { (void)parse_json_text("{\n  \"a\": -2e999\n}", "o.json"); });
  EXPECT_TRUE(has(e.what(), "o.json:2:8: invalid JSON: number overflow parsing '-2e999'")) << e.what();
}

TEST(JsonReader, DeepNestingIsRefusedNotAStackOverflow) {
  const std::string deep = "{\"a\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
  const InputError e = input_error([&] { (void)parse_json_text(deep, "d.json"); });
  EXPECT_TRUE(has(e.what(), "d.json: /a/0/0/")) << e.what();
  EXPECT_TRUE(has(e.what(), "nested deeper than")) << e.what();
  // Moderate nesting is fine.
  EXPECT_NO_THROW((void)parse_json_text("[" + std::string(50, '[') + std::string(50, ']') + "]", "ok.json"));
}

TEST(JsonReader, MissingFileAndDirectoryAreInputErrors) {
  const std::string dir = std::filesystem::path(write_temp("nl_dir/x.json", "{}")).parent_path().string();
  EXPECT_TRUE(has(input_error([&] { (void)read_json_file(dir + "/nope.json"); }).what(),
                  "nope.json: cannot open file"));
  EXPECT_TRUE(has(input_error([&] { (void)read_json_file(dir); }).what(), "is a directory"));
  EXPECT_TRUE(has(input_error([&] { (void)Netlist::load(dir + "/nope.json"); }).what(), "cannot open file"));
}

TEST(NetlistReader, MissingIncludeIsReportedOnceAtTheIncludeEntry) {
  const std::string main = write_temp("nl_missing_inc/main.json", std::string("{") + kFluid + R"(,
    "include": ["gone.json"],
    "components": [{"name": "v", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-4}}]})");
  const InputError e = input_error([&] { (void)Netlist::load(main); });
  ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
  EXPECT_EQ(e.diagnostics()[0].file, main);
  EXPECT_EQ(e.diagnostics()[0].pointer, "/include/0");
  const std::string msg = e.diagnostics()[0].message;
  EXPECT_TRUE(has(msg, "gone.json: cannot open file")) << msg;
  EXPECT_EQ(msg.find("gone.json"), msg.rfind("gone.json")) << "path printed twice: " << msg;
}

TEST(NetlistReader, AnOverlongIncludePathIsAnInputError) {
  std::string longpath;
  for (int i = 0; i < 3000; ++i) longpath += "a/";
  const std::string main =
      write_temp("nl_long_inc/main.json", std::string("{") + kFluid + R"(, "include": [")" + longpath +
                                              R"(x.json"], "components": [
    {"name": "v", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-4}}]})");
  const InputError e = input_error([&] { (void)Netlist::load(main); });
  EXPECT_EQ(e.diagnostics().at(0).pointer, "/include/0");
}

TEST(NetlistReader, DuplicateComponentNameNamesTheFirstUse) {
  const InputError e = input_error([] {
    (void)build_text(R"({"components": [
        {"name": "v", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-4}},
        {"name": "v", "type": "Volume", "ports": {"a": "m"}, "params": {"volume": 1e-4}}]})");
  });
  EXPECT_TRUE(has(e.what(),
                  "test.json: /components/1/name: 'v': duplicate component name 'v' "
                  "(already used by /components/0)"))
      << e.what();
}

TEST(NetlistReader, AllProblemsAreCollected) {
  const InputError e = input_error([] {
    (void)build_text(R"({"components": [
        {"name": "p", "type": "Pipe", "ports": {"a": "n", "b": "tank"},
         "params": {"length": -1, "diameter": 0, "model": "lumpy"}},
        {"name": "w", "type": "Valve", "ports": {"a": "n"}, "params": {"loss_coefficient": "$X"}}]})");
  });
  EXPECT_EQ(e.diagnostics().size(), 5u) << e.what();
  EXPECT_TRUE(has(e.what(), "/components/0/params/length: Pipe 'p': length = -1 violates length > 0"));
  EXPECT_TRUE(has(e.what(), "/components/0/params/diameter: Pipe 'p': diameter = 0 violates diameter > 0"));
  EXPECT_TRUE(has(e.what(), "/components/0/params/model: Pipe 'p': model = \"lumpy\""));
  EXPECT_TRUE(has(e.what(), "/components/1/ports: Valve 'w': missing port 'b'"));
  EXPECT_TRUE(has(e.what(),
                  "/components/1/params/loss_coefficient: Valve 'w': loss_coefficient = "
                  "\"$X\" refers to undefined parameter 'X'"));
}

TEST(NetlistReader, FloatingSubNetworkNamesItsNodes) {
  const InputError e = input_error([] {
    (void)build_text(R"({"components": [
        {"name": "v", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-4}},
        {"name": "r1", "type": "Valve", "ports": {"a": "x", "b": "y"}, "params": {"loss_coefficient": 1e9}}]})");
  });
  EXPECT_TRUE(has(e.what(), "test.json: nodes x, y have no path to 'tank'")) << e.what();
}

}  // namespace
}  // namespace hydronet::test
