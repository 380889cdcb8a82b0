// docs/components.md and docs/netlist.schema.json are generated from the
// component declarations; this fails when the committed copies are stale.
// Regenerate on purpose with:
//   build/hydronet components --markdown > docs/components.md
//   build/hydronet components --schema   > docs/netlist.schema.json
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include <hydronet/components/register.hpp>
#include <hydronet/network/reference_docs.hpp>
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

TEST(ReferenceDocs, EveryExpectedTypeIsRegistered) {
  // The explicit registration list must hold every shipped type.
  for (const char* t :
       {"Valve", "Orifice", "Inertance", "Volume", "Accumulator", "Pipe", "FlowSource", "PressureSource"})
    EXPECT_NE(default_registry().find(t), nullptr) << t;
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
