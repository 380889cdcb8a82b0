// Circuit diagrams (netlist_diagram, system_diagram): the DOT text read back
// has exactly the netlist's components, nodes and connections, one cluster per
// sub-circuit instance, the struts of a system, and survives hostile names.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <hydronet/components/register.hpp>
#include <hydronet/network/diagram.hpp>
#include <hydronet/vehicle/system_diagram.hpp>
#include "diagram/dot_parse.hpp"
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

const char* kFluid = R"("fluid": {"density": 870.0, "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9})";

// A cylinder whose chambers feed two instances of one sub-circuit (a valve and
// a line to an accumulator, one valve to tank): 2 + 2 x 3 components.
std::string small_netlist() {
  return std::string("{") + kFluid + R"(,
    "parameters": {"R": 1e9},
    "subcircuits": {"branch": {"ports": ["p"], "components": [
      {"name": "v", "type": "Valve", "ports": {"a": "p", "b": "m"}, "params": {"loss_coefficient": "$R"}},
      {"name": "line", "type": "Pipe", "ports": {"a": "m", "b": "acc"},
       "params": {"length": 10, "diameter": 0.012}},
      {"name": "gas", "type": "Accumulator", "ports": {"a": "acc"},
       "params": {"precharge_pressure": 2e6, "precharge_volume": 0.003, "working_pressure": 3.5e6}}]}},
    "components": [
      {"name": "cyl", "type": "Cylinder", "ports": {"top": "t", "bottom": "b", "strut": "s"},
       "params": {"area_top": 0.005, "area_bottom": 0.003}},
      {"name": "I", "type": "branch", "doc": "top side", "ports": {"p": "t"}},
      {"name": "II", "type": "branch", "ports": {"p": "b"}},
      {"name": "leak", "type": "Valve", "ports": {"a": "b", "b": "tank"}, "params": {"loss_coefficient": 1e12}}]})";
}

// The ids a component's edges reach, each once per port.
std::multiset<std::string> neighbours(const DotGraph& g, const std::string& component) {
  std::multiset<std::string> out;
  for (const auto& e : g.edges) {
    if (e.tail == component) out.insert(e.head);
    if (e.head == component) out.insert(e.tail);
  }
  return out;
}

std::string label(const DotGraph& g, const std::string& id, const char* attr = "label") {
  const auto it = g.nodes.find(id);
  if (it == g.nodes.end() || !it->second.attrs.count(attr)) return "<none>";
  return show_label(it->second.attrs.at(attr));
}

TEST(Diagram, HasExactlyTheNetlistsComponentsNodesAndConnections) {
  const Netlist nl = Netlist::parse(small_netlist(), "small.json");
  const DotGraph g = parse_dot(netlist_diagram(nl, default_registry()));
  ASSERT_TRUE(g.ok) << g.error;
  // Oracle: the netlist above, flattened by hand.
  const std::map<std::string, std::multiset<std::string>> expected{
      {"c:cyl", {"n:t", "n:b", "n:s"}},      {"c:leak", {"n:b", "t:leak:b"}}, {"c:I/v", {"n:t", "n:I/m"}},
      {"c:I/line", {"n:I/m", "n:I/acc"}},    {"c:I/gas", {"n:I/acc"}},        {"c:II/v", {"n:b", "n:II/m"}},
      {"c:II/line", {"n:II/m", "n:II/acc"}}, {"c:II/gas", {"n:II/acc"}},
  };
  const std::set<std::string> nodes{"n:t",     "n:b",    "n:s",      "n:I/m",
                                    "n:I/acc", "n:II/m", "n:II/acc", "t:leak:b"};
  std::set<std::string> seen;
  std::size_t port_count = 0;
  for (const auto& [id, ports] : expected) {
    EXPECT_EQ(neighbours(g, id), ports) << id;
    port_count += ports.size();
    seen.insert(id);
  }
  for (const auto& n : nodes) seen.insert(n);
  std::set<std::string> drawn;
  for (const auto& kv : g.nodes) drawn.insert(kv.first);
  EXPECT_EQ(drawn, seen);
  EXPECT_EQ(g.edges.size(), port_count);  // one edge per port, no other
  // Every edge joins a component to a node.
  for (const auto& e : g.edges) EXPECT_NE(e.tail.substr(0, 2) == "c:", e.head.substr(0, 2) == "c:");
  // Shapes: hydraulic nodes circles, the strut a diamond, the tank its own symbol.
  EXPECT_EQ(g.nodes.at("n:t").attrs.at("shape"), "circle");
  EXPECT_EQ(g.nodes.at("n:s").attrs.at("shape"), "diamond");
  EXPECT_EQ(g.nodes.at("t:leak:b").attrs.at("shape"), "invtriangle");
  // The cylinder names its ports on its edges.
  for (const auto& e : g.edges)
    if (e.tail == "c:cyl") {
      const std::string port = e.head == "n:s" ? "strut" : e.head == "n:t" ? "top" : "bottom";
      EXPECT_EQ(show_label(e.attrs.at("label")), port);
    }
}

TEST(Diagram, LabelsGiveTypeNameAndParametersWithUnits) {
  const Netlist nl = Netlist::parse(small_netlist(), "small.json");
  const DotGraph g = parse_dot(netlist_diagram(nl, default_registry()));
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_EQ(label(g, "c:I/line"), "Pipe line\nL = 10 m, d = 12 mm");
  EXPECT_EQ(label(g, "c:I/v"), "Valve v\nR = 1e9 Pa s m^-3 ($R)");
  EXPECT_EQ(label(g, "c:I/gas"), "Accumulator gas\nP_P = 2 MPa, V_P = 3 L\nP_W = 3.5 MPa");
  EXPECT_EQ(label(g, "c:cyl"), "Cylinder cyl\nS_top = 50 cm^2, S_bottom = 30 cm^2");
  EXPECT_EQ(label(g, "n:I/m", "xlabel"), "m");
  EXPECT_EQ(label(g, "n:t", "xlabel"), "t");
  EXPECT_EQ(show_label(g.graph_attrs.at("label")), "small.json");
}

TEST(Diagram, EachInstanceIsAClusterHoldingItsComponentsAndInnerNodes) {
  const Netlist nl = Netlist::parse(small_netlist(), "small.json");
  const DotGraph g = parse_dot(netlist_diagram(nl, default_registry()));
  ASSERT_TRUE(g.ok) << g.error;
  ASSERT_EQ(g.clusters.size(), 2u);
  ASSERT_TRUE(g.clusters.count("cluster_i:I") && g.clusters.count("cluster_i:II"));
  EXPECT_EQ(show_label(g.clusters.at("cluster_i:I").at("label")), "I (branch)\ntop side");
  EXPECT_EQ(show_label(g.clusters.at("cluster_i:II").at("label")), "II (branch)");
  for (const auto& [id, node] : g.nodes) {
    // Instance members (a '/' in the name) sit in their instance's cluster; port nodes outside.
    const std::size_t slash = id.find('/');
    const std::vector<std::string> want =
        slash == std::string::npos ? std::vector<std::string>{}
                                   : std::vector<std::string>{"cluster_i:" + id.substr(2, slash - 2)};
    EXPECT_EQ(node.clusters, want) << id;
  }
}

TEST(Diagram, NestedInstancesNest) {
  const std::string text = std::string("{") + kFluid + R"(,
    "subcircuits": {
      "leaf": {"ports": ["p"], "components": [{"name": "vol", "type": "Volume", "ports": {"a": "p"},
                                               "params": {"volume": 1e-4}}]},
      "pair": {"ports": ["p"], "components": [
        {"name": "A", "type": "leaf", "ports": {"p": "p"}},
        {"name": "v", "type": "Valve", "ports": {"a": "p", "b": "q"}, "params": {"loss_coefficient": 1e9}},
        {"name": "B", "type": "leaf", "ports": {"p": "q"}}]}},
    "components": [{"name": "X", "type": "pair", "ports": {"p": "n"}},
                   {"name": "r", "type": "Valve", "ports": {"a": "n", "b": "tank"}, "params": {"loss_coefficient": 1e9}}]})";
  const DotGraph g = parse_dot(netlist_diagram(Netlist::parse(text, "nested.json"), default_registry()));
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_EQ(g.clusters.size(), 3u);
  EXPECT_EQ(g.nodes.at("c:X/A/vol").clusters, (std::vector<std::string>{"cluster_i:X", "cluster_i:X/A"}));
  EXPECT_EQ(g.nodes.at("c:X/B/vol").clusters, (std::vector<std::string>{"cluster_i:X", "cluster_i:X/B"}));
  EXPECT_EQ(g.nodes.at("c:X/v").clusters, (std::vector<std::string>{"cluster_i:X"}));
  EXPECT_EQ(g.nodes.at("n:X/q").clusters, (std::vector<std::string>{"cluster_i:X"}));
  EXPECT_TRUE(g.nodes.at("n:n").clusters.empty());
}

TEST(Diagram, TriAxleHasBothCircuitsAsClusters) {
  const Netlist nl = Netlist::load(source_path("netlists/circuits/roll_resistant_tri_axle.json"));
  const DotGraph g = parse_dot(netlist_diagram(nl, default_registry()));
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_EQ(g.clusters.size(), 2u);
  std::map<std::string, int> per_cluster;
  int components = 0;
  for (const auto& [id, node] : g.nodes)
    if (id.rfind("c:", 0) == 0) {
      ++components;
      per_cluster[node.clusters.empty() ? "" : node.clusters.back()]++;
    }
  EXPECT_EQ(components, 6 + 2 * 19);  // six cylinders, 19 components per circuit
  EXPECT_EQ(per_cluster["cluster_i:I"], 19);
  EXPECT_EQ(per_cluster["cluster_i:II"], 19);
  EXPECT_EQ(per_cluster[""], 6);
}

TEST(Diagram, SystemTiesEachCylinderStrutToItsVehicleStrut) {
  const System sys = System::load(source_path("netlists/systems/tri_axle_his.json"));
  const DotGraph g = parse_dot(system_diagram(sys, default_registry()));
  ASSERT_TRUE(g.ok) << g.error;
  // The "attach" section of tri_axle_his.json.
  const std::map<std::string, std::string> attach{{"strut_fl", "fl"}, {"strut_fr", "fr"}, {"strut_ml", "ml"},
                                                  {"strut_mr", "mr"}, {"strut_rl", "rl"}, {"strut_rr", "rr"}};
  std::map<std::string, std::string> drawn;
  for (const auto& e : g.edges)
    if (e.head.rfind("a:", 0) == 0) drawn[e.tail.substr(2)] = e.head.substr(2);
  EXPECT_EQ(drawn, attach);
  for (const auto& kv : attach) {
    EXPECT_EQ(g.nodes.at("a:" + kv.second).clusters, std::vector<std::string>{"cluster_a"});
    EXPECT_EQ(g.nodes.at("n:" + kv.first).attrs.at("shape"), "diamond");
    EXPECT_EQ(label(g, "a:" + kv.second).substr(0, 9), "strut " + kv.second + "\n");
  }
  EXPECT_EQ(g.clusters.size(), 3u);  // circuits I and II, the vehicle
}

TEST(Diagram, SystemWithoutNetlistShowsItsStruts) {
  const System sys = System::load(source_path("netlists/systems/half_car.json"));
  const DotGraph g = parse_dot(system_diagram(sys, default_registry()));
  ASSERT_TRUE(g.ok) << g.error;
  EXPECT_TRUE(g.edges.empty());
  EXPECT_FALSE(g.nodes.empty());
  for (const auto& kv : g.nodes) EXPECT_EQ(kv.first.substr(0, 2), "a:");
}

TEST(Diagram, HostileNamesStayInsideTheirStrings) {
  // Every character a name may hold that means something to DOT or to a label.
  const std::string bad = R"(q"u\o\N\l{}[];->=&amp;<b>,#)";
  nlohmann::json doc = nlohmann::json::parse(std::string("{") + kFluid + "}");
  doc["components"] = {
      {{"name", bad}, {"type", "Volume"}, {"ports", {{"a", bad + "n"}}}, {"params", {{"volume", 1e-4}}}}};
  doc["subcircuits"] = {
      {"sub",
       {{"ports", {"p"}},
        {"components",
         {{{"name", "v"}, {"type", "Volume"}, {"ports", {{"a", "p"}}}, {"params", {{"volume", 1e-4}}}}}}}}};
  doc["components"].push_back({{"name", bad + "i"},
                               {"type", "sub"},
                               {"doc", "line\nbreak \x01 \"end"},
                               {"ports", {{"p", bad + "n"}}}});
  const Netlist nl = Netlist::parse(doc.dump(), "t\"i\\tle\x1b[31m\xff.json");
  const std::string dot = netlist_diagram(nl, default_registry());
  const DotGraph g = parse_dot(dot);
  ASSERT_TRUE(g.ok) << g.error << "\n" << dot;
  EXPECT_EQ(label(g, "c:" + std::string(R"(q"u\\o\\N\\l{}[];->=&amp;amp;<b>,#)")),
            "Volume " + bad + "\nV = 100 mL");
  EXPECT_EQ(label(g, "n:" + std::string(R"(q"u\\o\\N\\l{}[];->=&amp;amp;<b>,#n)"), "xlabel"), bad + "n");
  EXPECT_EQ(g.clusters.size(), 1u);
  EXPECT_EQ(show_label(g.clusters.begin()->second.at("label")), bad + "i (sub)\nline\\nbreak \\x01 \"end");
  // The title: control characters and the invalid byte shown as \xNN, all valid UTF-8.
  EXPECT_EQ(show_label(g.graph_attrs.at("label")), "t\"i\\tle\\x1B[31m\\xFF.json");
  EXPECT_EQ(valid_utf8(dot), dot);
  for (char c : dot) EXPECT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << int(c);
}

TEST(Diagram, DotStringEscapesQuotesBackslashesControlsAndBadUtf8) {
  EXPECT_EQ(dot_string("a\"b\\c"), R"("a\"b\\c")");
  EXPECT_EQ(dot_string("x\ny\x01z\xff"), R"("x\\ny\\x01z\\xFF")");
  EXPECT_EQ(dot_string("&lt;"), "\"&amp;lt;\"");
  EXPECT_EQ(dot_string("\xc2\xb5m"), "\"\xc2\xb5m\"");  // valid UTF-8 kept
  EXPECT_EQ(dot_label({"A \"1\"", "B\\"}), R"("A \"1\"\nB\\")");
}

TEST(Diagram, EngineeringValues) {
  EXPECT_EQ(engineering_value(0.012, "m"), "12 mm");
  EXPECT_EQ(engineering_value(10, "m"), "10 m");
  EXPECT_EQ(engineering_value(0.0509117, "m"), "50.91 mm");
  EXPECT_EQ(engineering_value(3.5e6, "Pa"), "3.5 MPa");
  EXPECT_EQ(engineering_value(1.1e9, "Pa"), "1.1 GPa");
  EXPECT_EQ(engineering_value(0.003, "m^3"), "3 L");
  EXPECT_EQ(engineering_value(0.0002, "m^3"), "200 mL");
  EXPECT_EQ(engineering_value(1e9, "kg s^-1 m^-4"), "1e9 Pa s m^-3");
  EXPECT_EQ(engineering_value(0, "kg s^-1 m^-4"), "0 Pa s m^-3");
  EXPECT_EQ(engineering_value(0, "m"), "0 m");
  EXPECT_EQ(engineering_value(1.4, "1"), "1.4");
  EXPECT_EQ(engineering_value(2.5e-5, "m^3 s^-1 Pa^-1"), "2.5e-5 m^3 s^-1 Pa^-1");
  EXPECT_EQ(engineering_value(-0.9, "m"), "-900 mm");
}

TEST(Diagram, InvalidNetlistIsRefusedWithTheBuildMessage) {
  const Netlist nl = Netlist::parse(
      std::string("{") + kFluid + R"(, "components": [{"name": "v", "type": "Valve", "ports": {"a": "n"}}]})",
      "bad.json");
  const InputError e = input_error([&] { (void)netlist_diagram(nl, default_registry()); });
  EXPECT_NE(std::string(e.what()).find("bad.json"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("missing port 'b'"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace hydronet::test
