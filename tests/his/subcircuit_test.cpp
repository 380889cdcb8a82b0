// Sub-circuits in the netlist format, against independent oracles:
//  * a sub-circuit instantiated twice (and nested) equals the same circuit
//    written out flat by hand: identical port impedance matrices;
//  * instance parameters override the sub-circuit's defaults, "$NAME" inside
//    resolves in the instance scope first, then in the enclosing (global) one;
//  * generated names INSTANCE/NODE and INSTANCE/COMPONENT;
//  * the reader's messages for bad instances and definitions;
//  * the shipped roll-resistant HIS netlist: its structure, its mirror
//    symmetry and reciprocity of K_H(s).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <hydronet/components/hydraulic/series_branch.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/component.hpp>
#include <hydronet/network/netlist.hpp>
#include <hydronet/network/strut_stiffness.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

using nlohmann::json;

const char* kFluid = R"("fluid": {"density": 870.0, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9})";
const std::vector<double> kFreqs = {0.3, 2.0, 17.0, 140.0};

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no InputError thrown";
  return "";
}

Network build(const std::string& text) { return Netlist::parse(text, "t.json").build(default_registry()); }

// max over frequencies of max |Z_a - Z_b| / max |Z_b|.
double max_rel_diff(const Network& a, const Network& b, const std::vector<std::string>& ports) {
  PortImpedance pa(a, ports), pb(b, ports);
  Eigen::MatrixXcd za, zb;
  double worst = 0;
  for (double f : kFreqs) {
    const cplx s(0.0, 2.0 * M_PI * f);
    pa.compute(s, za);
    pb.compute(s, zb);
    worst = std::max(worst, (za - zb).cwiseAbs().maxCoeff() / zb.cwiseAbs().maxCoeff());
  }
  return worst;
}

// One leg: in --valve(R)-- m --pipe(L, D)-- out, accumulator on m.
// R and L are the sub-circuit's parameters (defaults 1e9, 2); D, P_P, V_P and
// P_W come from the global scope. The global table also defines an L (7 m):
// inside the sub-circuit the sub-circuit's own L must win.
const char* kLegDef = R"("leg": {
    "doc": "valve, accumulator, line",
    "ports": ["in", "out"],
    "parameters": {"R": 1e9, "L": {"value": 2.0, "doc": "line length [m]"}},
    "components": [
      {"name": "v", "type": "Valve", "ports": {"a": "in", "b": "m"}, "params": {"loss_coefficient": "$R"}},
      {"name": "acc", "type": "Accumulator", "ports": {"a": "m"},
       "params": {"precharge_pressure": "$P_P", "precharge_volume": "$V_P", "working_pressure": "$P_W"}},
      {"name": "p", "type": "Pipe", "ports": {"a": "m", "b": "out"},
       "params": {"length": "$L", "diameter": "$D", "model": "distributed", "friction": "linear"}}]})";

const char* kGlobals =
    R"("parameters": {"D": 0.018, "P_P": 2e6, "V_P": 1e-3, "P_W": 3e6, "L": 7.0, "L_long": 3.5,
                                         "R_big": 4e9})";

// The hand-written flat equivalent of one leg instance.
std::string flat_leg(const std::string& prefix, const std::string& in, const std::string& out,
                     const std::string& r, const std::string& l) {
  return R"({"name": ")" + prefix + R"(_v", "type": "Valve", "ports": {"a": ")" + in + R"(", "b": ")" +
         prefix + R"(_m"}, "params": {"loss_coefficient": )" + r + R"(}},
      {"name": ")" +
         prefix + R"(_acc", "type": "Accumulator", "ports": {"a": ")" + prefix + R"(_m"},
       "params": {"precharge_pressure": 2e6, "precharge_volume": 1e-3, "working_pressure": 3e6}},
      {"name": ")" +
         prefix + R"(_p", "type": "Pipe", "ports": {"a": ")" + prefix + R"(_m", "b": ")" + out + R"("},
       "params": {"length": )" +
         l + R"(, "diameter": 0.018, "model": "distributed", "friction": "linear"}})";
}

// Two instances: X overrides R (a literal) and L (a "$NAME" resolved in the
// global scope), Y keeps the defaults. A volume at n3 and a valve to tank.
std::string two_leg_netlist() {
  return std::string("{") + kFluid + ", " + kGlobals + R"(, "subcircuits": {)" + kLegDef + R"(},
    "components": [
      {"name": "X", "type": "leg", "ports": {"in": "n1", "out": "n2"}, "params": {"R": 2.5e9, "L": "$L_long"}},
      {"name": "Y", "type": "leg", "ports": {"out": "n3", "in": "n2"}},
      {"name": "vol", "type": "Volume", "ports": {"a": "n3"}, "params": {"volume": 4e-4}},
      {"name": "drain", "type": "Valve", "ports": {"a": "n3", "b": "tank"}, "params": {"loss_coefficient": 3e9}}]})";
}

std::string two_leg_flat(const std::string& y_length) {
  return std::string("{") + kFluid + R"(, "components": [)" + flat_leg("X", "n1", "n2", "2.5e9", "3.5") +
         ",\n" + flat_leg("Y", "n2", "n3", "1e9", y_length) + R"(,
      {"name": "vol", "type": "Volume", "ports": {"a": "n3"}, "params": {"volume": 4e-4}},
      {"name": "drain", "type": "Valve", "ports": {"a": "n3", "b": "tank"}, "params": {"loss_coefficient": 3e9}}]})";
}

TEST(Subcircuit, TwoInstancesEqualTheFlatCircuitWrittenByHand) {
  const Network sub = build(two_leg_netlist());
  const Network flat = build(two_leg_flat("2.0"));
  const std::vector<std::string> ports{"n1", "n2", "n3"};
  const double d = max_rel_diff(sub, flat, ports);
  EXPECT_LT(d, 1e-13) << d;
  std::printf("[ measured ] two instances vs flat: max |dZ|/max|Z| = %.3e\n", d);
  // The comparison is sensitive: Y with the global L (7 m) instead of its
  // own default (2 m) is a different circuit.
  EXPECT_GT(max_rel_diff(sub, build(two_leg_flat("7.0")), ports), 1e-3);
  EXPECT_EQ(sub.components().size(), flat.components().size());
}

TEST(Subcircuit, InstanceParametersOverrideDefaultsAndNamesResolveInstanceThenGlobal) {
  const Network net = build(two_leg_netlist());
  const auto r_of = [&](const std::string& name) {
    const auto* v = dynamic_cast<const SeriesBranch*>(net.find_component(name));
    EXPECT_NE(v, nullptr) << name;
    return v ? v->resistance() : std::nan("");
  };
  EXPECT_EQ(r_of("X/v"), 2.5e9);  // instance value
  EXPECT_EQ(r_of("Y/v"), 1e9);    // sub-circuit default
  EXPECT_EQ(r_of("drain"), 3e9);

  // Netlist::set changes the global scope: a global referenced inside the
  // sub-circuit (D) follows it; a global shadowed by a sub-circuit parameter
  // (L) does not reach the instances.
  Netlist nl = Netlist::parse(two_leg_netlist(), "t.json");
  nl.set("L", 11.0);
  EXPECT_LT(max_rel_diff(nl.build(default_registry()), build(two_leg_flat("2.0")), {"n1", "n2", "n3"}),
            1e-13);
  nl.set("D", 0.025);
  EXPECT_GT(max_rel_diff(nl.build(default_registry()), build(two_leg_flat("2.0")), {"n1", "n2", "n3"}), 1e-3);
  // The instance value may itself reference a global ($L_long): it follows --set.
  nl.set("D", 0.018);
  nl.set("L_long", 2.0);
  std::string flat = two_leg_flat("2.0");
  const std::string from = R"("length": 3.5)";
  flat.replace(flat.find(from), from.size(), R"("length": 2.0)");
  EXPECT_LT(max_rel_diff(nl.build(default_registry()), build(flat), {"n1", "n2", "n3"}), 1e-13);
}

// --set INSTANCE.PARAM=VALUE sets a sub-circuit parameter of one instance: the
// same circuit as the flat netlist with that instance's values written by
// hand; a quantity gives the same bits as the number; the other instance keeps
// its values; the messages name the parameters an instance has.
TEST(Subcircuit, SetInstanceParameterEqualsTheFlatCircuitWithThatValue) {
  const auto with_sets = [](const std::vector<std::string>& sets) {
    Netlist nl = Netlist::parse(two_leg_netlist(), "t.json");
    for (const auto& a : sets) nl.set_from_string(a);
    return nl.build(default_registry());
  };
  const std::string y_changed = std::string("{") + kFluid + R"(, "components": [)" +
                                flat_leg("X", "n1", "n2", "2.5e9", "3.5") + ",\n" +
                                flat_leg("Y", "n2", "n3", "4e9", "3.5") + R"(,
      {"name": "vol", "type": "Volume", "ports": {"a": "n3"}, "params": {"volume": 4e-4}},
      {"name": "drain", "type": "Valve", "ports": {"a": "n3", "b": "tank"}, "params": {"loss_coefficient": 3e9}}]})";
  const std::vector<std::string> ports{"n1", "n2", "n3"};
  const Network set = with_sets({"Y.R=4e9", "Y.L=$L_long"});
  EXPECT_LT(max_rel_diff(set, build(y_changed), ports), 1e-13);
  // Sensitive: without the overrides it is another circuit.
  EXPECT_GT(max_rel_diff(build(two_leg_netlist()), build(y_changed), ports), 1e-3);
  // "4e9 Pa s/m^3" is the very double 4e9: bit-identical impedances.
  const Network quantity = with_sets({"Y.R=4e9 Pa s/m^3", "Y.L=3500 mm"});
  EXPECT_EQ(max_rel_diff(quantity, set, ports), 0.0);
  // The value lands on Y's valve only.
  const auto r_of = [](const Network& n, const std::string& name) {
    const auto* v = dynamic_cast<const SeriesBranch*>(n.find_component(name));
    EXPECT_NE(v, nullptr) << name;
    return v ? v->resistance() : std::nan("");
  };
  EXPECT_EQ(r_of(set, "Y/v"), 4e9);
  EXPECT_EQ(r_of(set, "X/v"), 2.5e9);

  const std::string unknown = error_of([&] { with_sets({"Y.Rx=1"}); });
  EXPECT_TRUE(has(
      unknown,
      "Y.Rx: 'Y' is a sub-circuit instance with no parameter 'Rx'; sub-circuit leg declares "
      "L, R (did you mean 'R'?) (Y.L=VALUE sets one for this instance); to change one component of it, name "
      "the component as INSTANCE/COMPONENT.PARAM (Y/v, Y/acc, Y/p)"))
      << unknown;
  // D is the netlist's, read inside the sub-circuit as $D: the message says so.
  const std::string global = error_of([&] { with_sets({"Y.D=0.02"}); });
  EXPECT_TRUE(has(global, "D is a named parameter of the netlist, shared by every instance: --set D=VALUE"))
      << global;
  const std::string wrong_unit = error_of([&] { with_sets({"Y.L=3 bar"}); });
  // L is defined by a bare number: the Pipe that reads it refuses the pressure.
  EXPECT_TRUE(has(wrong_unit,
                  "Pipe 'Y/p': length = $L = 300000 m^-1 kg s^-2 has the dimension of pressure, "
                  "expected length"))
      << wrong_unit;
  const std::string top =
      error_of([&] { Netlist::parse(two_leg_netlist(), "t.json").set_from_string("R=1"); });
  EXPECT_TRUE(has(top, "'R' is a parameter of sub-circuit leg")) << top;
  EXPECT_TRUE(has(top, "--set X.R=VALUE")) << top;
}

TEST(Subcircuit, GeneratedNodeAndComponentNames) {
  const Network net = build(two_leg_netlist());
  const std::vector<std::string> nodes = net.node_names();
  for (const char* n : {"n1", "n2", "n3", "X/m", "Y/m"})
    EXPECT_NE(std::find(nodes.begin(), nodes.end(), n), nodes.end()) << n;
  // Port nodes are the outer nodes, not INSTANCE/PORT.
  for (const char* n : {"X/in", "X/out", "Y/in", "Y/out", "in", "out", "m"})
    EXPECT_EQ(std::find(nodes.begin(), nodes.end(), n), nodes.end()) << n;
  EXPECT_EQ(nodes.size(), 5u);
  for (const char* c : {"X/v", "X/acc", "X/p", "Y/v", "Y/acc", "Y/p", "vol", "drain"})
    EXPECT_NE(net.find_component(c), nullptr) << c;
}

// pair(a, b) = leg "first" (a -> mid, R = R1) + leg "second" (mid -> b,
// R = $R2 resolved in the pair's scope, L = $LP from the global scope).
std::string nested_netlist(const std::string& pair_params) {
  return std::string("{") + kFluid + ", " + kGlobals + R"(, "subcircuits": {)" + kLegDef + R"(,
    "pair": {
      "ports": ["a", "b"],
      "parameters": {"R1": 1.5e9, "R2": 3e9},
      "components": [
        {"name": "first", "type": "leg", "ports": {"in": "a", "out": "mid"}, "params": {"R": "$R1"}},
        {"name": "second", "type": "leg", "ports": {"in": "mid", "out": "b"}, "params": {"R": "$R2", "L": "$L_long"}},
        {"name": "trap", "type": "Volume", "ports": {"a": "mid"}, "params": {"volume": 2e-4}}]}},
    "components": [
      {"name": "P", "type": "pair", "ports": {"a": "n1", "b": "n2"})" +
         pair_params + R"(},
      {"name": "drain", "type": "Valve", "ports": {"a": "n2", "b": "tank"}, "params": {"loss_coefficient": 3e9}}]})";
}

std::string nested_flat(const std::string& r1, const std::string& r2) {
  return std::string("{") + kFluid + R"(, "components": [)" + flat_leg("P_first", "n1", "P_mid", r1, "2.0") +
         ",\n" + flat_leg("P_second", "P_mid", "n2", r2, "3.5") + R"(,
      {"name": "P_trap", "type": "Volume", "ports": {"a": "P_mid"}, "params": {"volume": 2e-4}},
      {"name": "drain", "type": "Valve", "ports": {"a": "n2", "b": "tank"}, "params": {"loss_coefficient": 3e9}}]})";
}

TEST(Subcircuit, NestedSubcircuitsEqualTheFlatCircuit) {
  const Network sub = build(nested_netlist(""));
  const double d = max_rel_diff(sub, build(nested_flat("1.5e9", "3e9")), {"n1", "n2"});
  EXPECT_LT(d, 1e-13) << d;
  std::printf("[ measured ] nested vs flat: max |dZ|/max|Z| = %.3e\n", d);
  // The outer instance's parameters reach the inner instances through "$R2".
  const Network over = build(nested_netlist(R"(, "params": {"R2": "$R_big"})"));
  EXPECT_LT(max_rel_diff(over, build(nested_flat("1.5e9", "4e9")), {"n1", "n2"}), 1e-13);
  EXPECT_GT(max_rel_diff(over, sub, {"n1", "n2"}), 1e-3);

  const std::vector<std::string> nodes = sub.node_names();
  for (const char* n : {"n1", "n2", "P/mid", "P/first/m", "P/second/m"})
    EXPECT_NE(std::find(nodes.begin(), nodes.end(), n), nodes.end()) << n;
  EXPECT_EQ(nodes.size(), 5u);
  for (const char* c : {"P/first/v", "P/first/acc", "P/second/p", "P/trap"})
    EXPECT_NE(sub.find_component(c), nullptr) << c;
}

// A netlist with the leg sub-circuit and one instance given as JSON text.
std::string with_instance(const std::string& instance) {
  return std::string("{") + kFluid + ", " + kGlobals + R"(, "subcircuits": {)" + kLegDef + R"(},
    "components": [)" +
         instance + R"(,
      {"name": "drain", "type": "Valve", "ports": {"a": "n2", "b": "tank"}, "params": {"loss_coefficient": 3e9}}]})";
}

TEST(Subcircuit, UnknownPortMissingPortAndUnknownParameterAreReported) {
  const std::string unknown_port = error_of([] {
    build(
        with_instance(R"({"name": "X", "type": "leg", "ports": {"in": "n1", "out": "n2", "outlet": "n3"}})"));
  });
  EXPECT_TRUE(
      has(unknown_port, "t.json: /components/0/ports/outlet: sub-circuit leg 'X': unknown port 'outlet'"))
      << unknown_port;
  EXPECT_TRUE(has(unknown_port, "leg has ports in, out")) << unknown_port;

  const std::string missing =
      error_of([] { build(with_instance(R"({"name": "X", "type": "leg", "ports": {"in": "n1"}})")); });
  EXPECT_TRUE(has(missing, "t.json: /components/0/ports: sub-circuit leg 'X': missing port 'out'"))
      << missing;

  const std::string no_ports = error_of([] { build(with_instance(R"({"name": "X", "type": "leg"})")); });
  EXPECT_TRUE(has(no_ports, "missing \"ports\": {PORT: NODE} for ports in, out")) << no_ports;

  const std::string param = error_of([] {
    build(with_instance(
        R"({"name": "X", "type": "leg", "ports": {"in": "n1", "out": "n2"}, "params": {"Rr": 1e9}})"));
  });
  EXPECT_TRUE(has(param, "/components/0/params/Rr: sub-circuit leg 'X': unknown parameter 'Rr'")) << param;
  EXPECT_TRUE(has(param, "leg declares L, R")) << param;

  // An instance parameter is checked as a number; "$NAME" must resolve.
  const std::string ref = error_of([] {
    build(with_instance(
        R"({"name": "X", "type": "leg", "ports": {"in": "n1", "out": "n2"}, "params": {"R": "$nope"}})"));
  });
  EXPECT_TRUE(has(ref, "nope")) << ref;
}

TEST(Subcircuit, RecursiveInstantiationIsReported) {
  const std::string self = std::string("{") + kFluid + R"(, "subcircuits": {
      "loop": {"ports": ["a"], "components": [
        {"name": "v", "type": "Valve", "ports": {"a": "a", "b": "tank"}, "params": {"loss_coefficient": 1e9}},
        {"name": "again", "type": "loop", "ports": {"a": "a"}}]}},
    "components": [{"name": "L", "type": "loop", "ports": {"a": "n"}}]})";
  const std::string e1 = error_of([&] { build(self); });
  EXPECT_TRUE(has(e1, "sub-circuit 'loop' instantiates itself (loop -> loop)")) << e1;

  const std::string mutual = std::string("{") + kFluid + R"(, "subcircuits": {
      "ping": {"ports": ["a"], "components": [{"name": "x", "type": "pong", "ports": {"a": "a"}}]},
      "pong": {"ports": ["a"], "components": [
        {"name": "v", "type": "Valve", "ports": {"a": "a", "b": "tank"}, "params": {"loss_coefficient": 1e9}},
        {"name": "y", "type": "ping", "ports": {"a": "a"}}]}},
    "components": [{"name": "P", "type": "ping", "ports": {"a": "n"}}]})";
  const std::string e2 = error_of([&] { build(mutual); });
  EXPECT_TRUE(has(e2, "sub-circuit 'ping' instantiates itself (ping -> pong -> ping)")) << e2;
}

TEST(Subcircuit, DefinedTwiceInTwoIncludedFilesIsReported) {
  const std::string leg_file = std::string("{") + R"("subcircuits": {)" + kLegDef + "}}";
  write_temp("his_sub_twice/a.json", leg_file);
  write_temp("his_sub_twice/b.json", leg_file);
  const std::string main = write_temp("his_sub_twice/main.json", std::string("{") + kFluid + ", " + kGlobals +
                                                                     R"(, "include": ["a.json", "b.json"],
      "components": [{"name": "X", "type": "leg", "ports": {"in": "n1", "out": "tank"}}]})");
  const std::string e = error_of([&] { Netlist::load(main); });
  EXPECT_TRUE(has(e, "b.json: /subcircuits/leg: sub-circuit 'leg' is already defined in")) << e;
  EXPECT_TRUE(has(e, "a.json: /subcircuits/leg")) << e;
}

TEST(Subcircuit, BadDefinitionsAreReported) {
  const auto netlist_with = [](const std::string& def) {
    return std::string("{") + kFluid + R"(, "subcircuits": {"bad": )" + def + R"(},
      "components": [{"name": "v", "type": "Valve", "ports": {"a": "n", "b": "tank"}, "params": {"loss_coefficient": 1e9}}]})";
  };
  const std::string no_ports = error_of([&] {
    Netlist::parse(netlist_with(R"({"ports": [], "components": [{"name": "v", "type": "Valve",
        "ports": {"a": "x", "b": "tank"}, "params": {"loss_coefficient": 1}}]})"),
                   "t.json");
  });
  EXPECT_TRUE(has(no_ports, "t.json: /subcircuits/bad: sub-circuit 'bad': needs \"ports\": [NODE, ...]"))
      << no_ports;
  const std::string no_components =
      error_of([&] { Netlist::parse(netlist_with(R"({"ports": ["x"], "components": []})"), "t.json"); });
  EXPECT_TRUE(has(no_components,
                  "t.json: /subcircuits/bad: sub-circuit 'bad': needs a non-empty \"components\" array"))
      << no_components;
  const std::string missing_components =
      error_of([&] { Netlist::parse(netlist_with(R"({"ports": ["x"]})"), "t.json"); });
  EXPECT_TRUE(has(missing_components, "needs a non-empty \"components\" array")) << missing_components;
  const std::string tank_port = error_of([&] {
    Netlist::parse(netlist_with(R"({"ports": ["tank"], "components": [{"name": "v", "type": "Valve",
        "ports": {"a": "tank", "b": "x"}, "params": {"loss_coefficient": 1}}]})"),
                   "t.json");
  });
  EXPECT_TRUE(has(tank_port, "a port must name an inner node (not 'tank')")) << tank_port;
  const std::string not_object = error_of([&] { Netlist::parse(netlist_with("[1, 2]"), "t.json"); });
  EXPECT_TRUE(has(not_object, "a sub-circuit must be an object")) << not_object;
  // A sub-circuit may not shadow a component type.
  const std::string shadow =
      std::string("{") + kFluid + R"(, "subcircuits": {"Valve": {"ports": ["a"], "components": [
      {"name": "v", "type": "Volume", "ports": {"a": "a"}, "params": {"volume": 1e-4}}]}},
    "components": [{"name": "v", "type": "Valve", "ports": {"a": "n", "b": "tank"}, "params": {"loss_coefficient": 1e9}}]})";
  const std::string e = error_of([&] { build(shadow); });
  EXPECT_TRUE(has(e, "t.json: /subcircuits/Valve: sub-circuit 'Valve': the name is a component type")) << e;
}

TEST(Subcircuit, InstanceNamesMustBeUniqueAmongTheirSiblings) {
  // Two instances of different sub-circuits under one name would merge their
  // inner nodes ("X/m") silently, with no component name in common.
  const std::string text =
      std::string("{") + kFluid + ", " + kGlobals + R"(, "subcircuits": {)" + kLegDef + R"(,
    "other": {"ports": ["in"], "components": [
      {"name": "w", "type": "Valve", "ports": {"a": "in", "b": "m"}, "params": {"loss_coefficient": 1e9}},
      {"name": "vol", "type": "Volume", "ports": {"a": "m"}, "params": {"volume": 1e-4}}]}},
    "components": [
      {"name": "X", "type": "leg", "ports": {"in": "n1", "out": "n2"}},
      {"name": "X", "type": "other", "ports": {"in": "n1"}},
      {"name": "drain", "type": "Valve", "ports": {"a": "n2", "b": "tank"}, "params": {"loss_coefficient": 3e9}}]})";
  const std::string e = error_of([&] { build(text); });
  EXPECT_TRUE(has(e, "t.json: /components/1/name")) << e;
  EXPECT_TRUE(has(e, "duplicate component name 'X'")) << e;

  // An instance and a plain component of the same name are also a clash.
  const std::string clash =
      with_instance(R"({"name": "drain", "type": "leg", "ports": {"in": "n1", "out": "n2"}})");
  const std::string e2 = error_of([&] { build(clash); });
  EXPECT_TRUE(has(e2, "duplicate component name 'drain'")) << e2;
}

// ---------------------------------------------------------------------------
// The shipped roll-resistant tri-axle HIS netlist.

Netlist shipped() { return Netlist::load(source_path("netlists/circuits/roll_resistant_tri_axle.json")); }

TEST(Subcircuit, ShippedHisNetlistHasTheExpectedStructure) {
  const Netlist nl = shipped();
  const Network net = nl.build(default_registry());
  std::map<std::string, int> count;
  for (const auto& c : net.components()) ++count[c->type()];
  EXPECT_EQ(net.components().size(), 44u);
  EXPECT_EQ(count["Cylinder"], 6);
  EXPECT_EQ(count["Accumulator"], 2);
  EXPECT_EQ(count["Valve"], 14);
  EXPECT_EQ(count["Pipe"], 22);
  EXPECT_EQ(count.size(), 4u);

  const std::vector<std::string> nodes = net.node_names();
  const auto has_node = [&](const std::string& n) {
    return std::find(nodes.begin(), nodes.end(), n) != nodes.end();
  };
  for (const std::string inst : {"I", "II"}) {
    for (const std::string j :
         {"A", "B", "C", "D", "E", "acc", "st7", "st10", "st14", "st20", "st22", "st26", "st28"})
      EXPECT_TRUE(has_node(inst + "/" + j)) << inst << "/" << j;
    // The sub-circuit's ports are the cylinder chambers, not INSTANCE/stK.
    for (const std::string p : {"st1", "st2", "st3", "st4", "st5", "st6"})
      EXPECT_FALSE(has_node(inst + "/" + p));
  }
  for (const std::string c : {"fl", "fr", "ml", "mr", "rl", "rr"}) {
    EXPECT_TRUE(has_node(c + "_top")) << c;
    EXPECT_TRUE(has_node(c + "_bottom")) << c;
    EXPECT_TRUE(has_node("strut_" + c)) << c;
  }
  // 2 x 13 inner nodes, 12 chambers, 6 struts.
  EXPECT_EQ(nodes.size(), 44u);

  // Circuit I: left tops + right bottoms; circuit II the mirror (paper 0.2).
  const std::map<std::string, std::pair<std::string, std::string>> ddv = {
      {"ddv_st1", {"fl_top", "fr_top"}}, {"ddv_st2", {"fr_bottom", "fl_bottom"}},
      {"ddv_st3", {"ml_top", "mr_top"}}, {"ddv_st4", {"mr_bottom", "ml_bottom"}},
      {"ddv_st5", {"rl_top", "rr_top"}}, {"ddv_st6", {"rr_bottom", "rl_bottom"}}};
  for (const auto& [name, chambers] : ddv) {
    for (int k = 0; k < 2; ++k) {
      const std::string comp = (k == 0 ? "I/" : "II/") + name;
      const std::string chamber = k == 0 ? chambers.first : chambers.second;
      std::size_t idx = net.components().size();
      for (std::size_t i = 0; i < net.components().size(); ++i)
        if (net.components()[i]->name() == comp) idx = i;
      ASSERT_LT(idx, net.components().size()) << comp;
      const std::vector<int>& ports = net.component_ports(idx);
      EXPECT_TRUE(std::find(ports.begin(), ports.end(), net.node_index(chamber)) != ports.end()) << comp;
    }
  }

  // Every line is distributed with linear friction (and so not lumped).
  const SubcircuitDef& sc = nl.subcircuits().at("his_circuit");
  int pipes = 0;
  for (const auto& e : sc.components) {
    if (e.json["type"] != "Pipe") continue;
    ++pipes;
    EXPECT_EQ(e.json["params"]["model"], "distributed") << e.json["name"];
    EXPECT_EQ(e.json["params"]["friction"], "linear") << e.json["name"];
  }
  EXPECT_EQ(pipes, 11);
  for (const auto& c : net.components()) {
    if (c->type() == "Pipe") {
      EXPECT_EQ(dynamic_cast<const LumpedComponent*>(c.get()), nullptr) << c->name();
    }
  }
}

TEST(Subcircuit, ShippedHisStrutStiffnessIsMirrorSymmetricAndReciprocal) {
  const Network net = shipped().build(default_registry());
  const std::vector<std::string> struts{"strut_fl", "strut_fr", "strut_ml",
                                        "strut_mr", "strut_rl", "strut_rr"};
  StrutStiffness kh_of(net, struts);
  const int mirror[6] = {1, 0, 3, 2, 5, 4};
  Eigen::MatrixXcd k;
  double worst_mirror = 0, worst_recip = 0;
  for (double f : {0.05, 0.5, 1.0, 2.735, 10.0, 45.0}) {
    kh_of.compute(cplx(0.0, 2.0 * M_PI * f), k);
    const double scale = k.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j) {
        worst_mirror = std::max(worst_mirror, std::abs(k(mirror[i], mirror[j]) - k(i, j)) / scale);
        worst_recip = std::max(worst_recip, std::abs(k(j, i) - k(i, j)) / scale);
      }
    // Left and right are coupled: the circuits are cross-connected.
    EXPECT_GT(std::abs(k(0, 1)), 1e-3 * scale);
  }
  EXPECT_LT(worst_mirror, 1e-12) << worst_mirror;
  EXPECT_LT(worst_recip, 1e-12) << worst_recip;
  std::printf("[ measured ] K_H mirror %.3e, reciprocity %.3e (relative to max |K_H|)\n", worst_mirror,
              worst_recip);
}

}  // namespace
}  // namespace hydronet::test
