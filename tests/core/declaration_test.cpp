// Declarations: typed parameter handles (ParamList, TypeDecl), matrix entries
// by local index (LocalEntries), the transducer description (piston_areas)
// and the one accumulator-capacity formula.
#include <gtest/gtest.h>

#include <stdexcept>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/parameter.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/component.hpp>
#include <hydronet/network/fluid.hpp>
#include <hydronet/network/registry.hpp>
#include <hydronet/vehicle/system.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

TEST(ParamList, HandlesReadTheDeclaredValues) {
  ParamList list;
  const Param<double> volume = list.real("volume", "m^3", "Fluid volume").greater_than(0);
  const Param<long> segments = list.integer("segments", "Sections").with_default(3).at_least(1);
  const Param<std::string> model = list.choice("model", {"a", "b"}, "Model").with_default("b");
  ASSERT_EQ(list.specs().size(), 3u);
  EXPECT_EQ(list.specs()[0].rule(), "volume > 0");
  EXPECT_EQ(list.specs()[1].default_text(), "3");
  EXPECT_EQ(list.specs()[2].default_text(), "\"b\"");
  Diagnostics d;
  const ParamValues v =
      read_params(list.specs(), nlohmann::json{{"volume", 2e-3}}, {"f.json", "/p", "X 'x'"}, {}, d);
  EXPECT_TRUE(d.empty());
  EXPECT_EQ(v[volume], 2e-3);
  EXPECT_EQ(v[segments], 3);
  EXPECT_EQ(v[model], "b");
  EXPECT_TRUE(v.given(volume));
  EXPECT_FALSE(v.given(segments));
  EXPECT_EQ(v.show(volume), "volume = 0.002");
}

TEST(ParamList, DuplicateNameIsADeveloperError) {
  ParamList list;
  list.real("x", "m", "first");
  EXPECT_THROW(list.real("x", "m", "second"), std::logic_error);
}

TEST(ParamList, AHandleOfAnotherDeclarationIsCaught) {
  ParamList mine, other;
  mine.real("a", "m", "a");
  const Param<double> foreign = other.real("b", "m", "b");
  Diagnostics d;
  const ParamValues v = read_params(mine.specs(), nlohmann::json{{"a", 1.0}}, {"f.json", "/p", ""}, {}, d);
  EXPECT_THROW((void)v[foreign], std::logic_error);
}

TEST(TypeDecl, BuildsTheTypeInDeclarationOrder) {
  TypeDecl t("Thing", "A thing", "x = y");
  t.port("a", Domain::Hydraulic, "one").port("m", Domain::Mechanical, "two");
  const Param<double> r = t.real("r", "Pa", "R").at_least(0);
  const ComponentType type = t.done([r](ComponentContext& ctx) -> std::unique_ptr<Component> {
    (void)ctx.params()[r];
    return nullptr;
  });
  EXPECT_EQ(type.name, "Thing");
  EXPECT_EQ(type.equations, "x = y");
  ASSERT_EQ(type.ports.size(), 2u);
  EXPECT_EQ(type.ports[1].domain, Domain::Mechanical);
  ASSERT_EQ(type.params.size(), 1u);
  EXPECT_EQ(type.params[0].rule(), "r >= 0");
  EXPECT_TRUE(type.create);
}

// Records the reserved entries; slot ids count up from 0.
class RecordingSetup final : public SetupContext {
 public:
  int port(std::size_t i) const override { return static_cast<int>(i); }
  int add_unknown(const std::string&, UnknownKind) override { return next_++; }
  int entry(int row, int col) override {
    if (row == kGround || col == kGround) return -1;
    entries.emplace_back(row, col);
    return static_cast<int>(entries.size()) - 1;
  }
  std::vector<std::pair<int, int>> entries;

 private:
  int next_ = 10;
};

TEST(LocalEntries, ReservesTheStencilByLocalIndex) {
  RecordingSetup ctx;
  LocalEntries<3> e;
  e.reserve(ctx, {4, kGround, 7}, {{0, 0}, {0, 2}, {1, 2}, {2, 1}, {2, 2}});
  EXPECT_EQ(ctx.entries, (std::vector<std::pair<int, int>>{{4, 4}, {4, 7}, {7, 7}}));
  EXPECT_EQ(e(0, 0), 0);
  EXPECT_EQ(e(0, 2), 1);
  EXPECT_EQ(e(2, 2), 2);
  EXPECT_EQ(e(1, 2), -1);  // on the reference
  EXPECT_EQ(e(2, 0), -1);  // not in the stencil
}

TEST(LocalEntries, ReserveAllIsTheDenseBlock) {
  RecordingSetup ctx;
  LocalEntries<2> e;
  e.reserve_all(ctx, {1, 3});
  EXPECT_EQ(ctx.entries, (std::vector<std::pair<int, int>>{{1, 1}, {1, 3}, {3, 1}, {3, 3}}));
  EXPECT_EQ(e(1, 0), 2);
}

TEST(PistonAreas, CylinderDescribesItsChambers) {
  const Network net = test::build_text(R"({"components": [
    {"name": "cyl", "type": "Cylinder", "ports": {"top": "t", "bottom": "b", "strut": "s"},
     "params": {"area_top": 2e-3, "area_bottom": 1.5e-3, "dead_volume_top": 1e-4, "dead_volume_bottom": 1e-4}},
    {"name": "vt", "type": "Volume", "ports": {"a": "t"}, "params": {"volume": 1e-3}}]})");
  const Component& cyl = *net.components()[0];
  const std::vector<PistonArea> a = cyl.piston_areas(2);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].hydraulic_port, 0u);
  EXPECT_EQ(a[0].area, 2e-3);  // top: shrinks on compression
  EXPECT_EQ(a[1].hydraulic_port, 1u);
  EXPECT_EQ(a[1].area, -1.5e-3);  // bottom: grows
  EXPECT_TRUE(cyl.piston_areas(0).empty());
  EXPECT_TRUE(net.components()[1]->piston_areas(0).empty());
}

TEST(AccumulatorCapacity, OneFormulaForThePaperAndPolytropicLaws) {
  // The paper's Fig. 7 check values (P_P = 1 MPa, V_P = 3 L, gamma = 1.4).
  EXPECT_NEAR(accumulator_capacity(1e6, 3e-3, 1e6, 1.4), 2.1429e-9, 0.0001e-9);
  EXPECT_NEAR(accumulator_capacity(1e6, 3e-3, 2e6, 1.4), 5.357e-10, 0.001e-10);
  // At P_W = P_P both laws give V_P/(gamma P_P).
  EXPECT_DOUBLE_EQ(accumulator_capacity(1e6, 3e-3, 1e6, 1.4, true), 3e-3 / (1.4 * 1e6));
}

TEST(SystemBuildOptions, CarriesTheNetworkOptions) {
  BuildOptions o;
  o.rigid_fluid = true;
  o.lossless = true;
  const SystemBuildOptions s = o;
  EXPECT_TRUE(s.rigid_fluid);
  EXPECT_TRUE(s.lossless);
  EXPECT_FALSE(s.skip_lumped_network);
}

}  // namespace
}  // namespace hydronet
