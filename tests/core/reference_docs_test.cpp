// docs/components.md and docs/netlist.schema.json are generated from the
// component declarations; this fails when the committed copies are stale.
// Regenerate on purpose with:
//   build/hydronet components --markdown > docs/components.md
//   build/hydronet components --schema   > docs/netlist.schema.json
//   build/hydronet components --vehicle-schema > docs/vehicle.schema.json
//   build/hydronet components --system-schema  > docs/system.schema.json
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <hydronet/components/register.hpp>
#include <hydronet/network/reference_docs.hpp>
#include <hydronet/vehicle/vehicle.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

TEST(ReferenceDocs, ComponentsMarkdownIsUpToDate) {
  EXPECT_EQ(test::slurp(test::source_path("docs/components.md")), components_markdown(default_registry()))
      << "docs/components.md is stale: regenerate it with `hydronet components --markdown`";
}

TEST(ReferenceDocs, SchemaIsUpToDate) {
  const auto committed = nlohmann::json::parse(test::slurp(test::source_path("docs/netlist.schema.json")));
  EXPECT_EQ(committed, netlist_schema(default_registry()))
      << "docs/netlist.schema.json is stale: regenerate it with `hydronet components --schema`";
}

TEST(ReferenceDocs, VehicleAndSystemSchemasAreUpToDate) {
  EXPECT_EQ(nlohmann::json::parse(test::slurp(test::source_path("docs/vehicle.schema.json"))),
            vehicle_schema())
      << "docs/vehicle.schema.json is stale: regenerate it with `hydronet components --vehicle-schema`";
  EXPECT_EQ(nlohmann::json::parse(test::slurp(test::source_path("docs/system.schema.json"))), system_schema())
      << "docs/system.schema.json is stale: regenerate it with `hydronet components --system-schema`";
}

TEST(ReferenceDocs, VehicleSchemaHasEveryBodyKindAndItsKeys) {
  const nlohmann::json body = vehicle_schema()["definitions"]["body"];
  std::vector<std::string> kinds;
  for (const auto& k : body_kind_specs()) kinds.push_back(k.name);
  EXPECT_EQ(kinds, (std::vector<std::string>{"rigid", "axle", "wheel", "beam"}));
  EXPECT_EQ(body["properties"]["kind"]["enum"], nlohmann::json(kinds));
  // rigid: its declared numeric keys with their rules, and its DOF map.
  const nlohmann::json rigid = body["allOf"][0]["then"]["properties"];
  EXPECT_EQ(rigid["mass"]["anyOf"][0]["minimum"], 0.0);
  EXPECT_EQ(rigid["mass"]["default"], 0.0);
  EXPECT_TRUE(rigid.contains("dofs"));
  EXPECT_FALSE(rigid.contains("pivot"));
  EXPECT_TRUE(body["allOf"][3]["then"]["properties"].contains("pivot"));
}

TEST(ReferenceDocs, EveryExpectedTypeIsRegistered) {
  // The generated registration list must hold every shipped type, each in its group.
  for (const char* t : {"Valve", "Orifice", "Inertance", "Volume", "Accumulator", "Pipe", "FlowSource",
                        "PressureSource", "Cylinder", "CheckValve", "ReliefValve"})
    EXPECT_NE(default_registry().find(t), nullptr) << t;
  Registry hydraulic, transducers;
  register_hydraulic_components(hydraulic);
  register_transducer_components(transducers);
  EXPECT_EQ(hydraulic.names().size(), 10u);
  EXPECT_EQ(transducers.names(), std::vector<std::string>{"Cylinder"});
}

TEST(ReferenceDocs, EquationsAreShownAsWritten) {
  // The equations text of a declaration appears verbatim in docs/components.md.
  const std::string md = components_markdown(default_registry());
  const std::string& eq = default_registry().find("Cylinder")->equations;
  EXPECT_NE(md.find(eq.substr(1, eq.size() - 2)), std::string::npos);
  EXPECT_NE(eq.find("f        = S_top p_top - S_bottom p_bottom + s c_f delta"), std::string::npos);
}

TEST(ReferenceDocs, EveryParameterIsDocumented) {
  // Metadata walk (the Hopsan idea): every declared port and parameter has a doc
  // string, every real parameter a unit.
  for (const auto& kv : default_registry().types()) {
    const ComponentType& t = kv.second;
    EXPECT_FALSE(t.summary.empty()) << t.name;
    EXPECT_FALSE(t.equations.empty()) << t.name;
    for (const auto& p : t.ports) EXPECT_FALSE(p.doc.empty()) << t.name << "." << p.name;
    for (const auto& p : t.params) {
      EXPECT_FALSE(p.doc.empty()) << t.name << "." << p.name;
      if (p.kind == ParamKind::Real) {
        EXPECT_FALSE(p.unit.empty()) << t.name << "." << p.name;
      }
    }
  }
}

}  // namespace
}  // namespace hydronet
