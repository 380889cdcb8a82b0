// Parameter expressions ("-$l_tf", "$x_pivot + $b_wm"): the evaluator against
// hand-computed values, its error messages, and the shipped truck staying
// mirror-symmetric when a sweep or --set changes its geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/base/expression.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/system.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

ParameterTable table() {
  ParameterTable t;
  t["a"].value = 1.5;
  t["b"].value = -0.25;
  t["D_main"].value = 0.02;
  return t;
}

TEST(Expression, ValuesFollowPrecedenceAndSigns) {
  const ParameterTable t = table();
  struct Case {
    const char* text;
    double value;
  } cases[] = {{"$a", 1.5},           {"-$a", -1.5},
               {"+$a", 1.5},          {"--$a", 1.5},
               {"$a + $b * 2", 1.0},  {"($a + $b) * 2", 2.5},
               {"2*-$a", -3.0},       {"1e-3*$a", 1.5e-3},
               {"$a / $b", -6.0},     {"$a - $b - 1", 0.75},  // left-associative
               {"$a / 3 / 0.5", 1.0}, {"  ( $D_main / 2 ) * ( $D_main/2 ) ", 1e-4}};
  for (const Case& c : cases) {
    const ExpressionValue e = evaluate_expression(c.text, t);
    EXPECT_TRUE(e.ok) << c.text << ": " << e.error;
    EXPECT_DOUBLE_EQ(e.value, c.value) << c.text;
  }
}

TEST(Expression, ErrorsNameTheCharacterAndTheUndefinedNames) {
  const ParameterTable t = table();
  auto error = [&](const char* text) { return evaluate_expression(text, t); };
  EXPECT_EQ(error("$a +").error, "a number, $NAME or '(' expected at character 5");
  EXPECT_EQ(error("$a $b").error, "unexpected '$' at character 4");
  EXPECT_EQ(error("($a").error, "')' expected at character 4");
  EXPECT_EQ(error("2*$").error, "a parameter name expected after '$' at character 4");
  EXPECT_EQ(error("$a/0").error, "the value is not finite");
  // Deep nesting is an error, not a stack overflow; long sign chains are fine.
  EXPECT_EQ(
      error((std::string(100000, '(') + "$a").c_str()).error.rfind("parentheses nested more than 64 deep", 0),
      0u);
  EXPECT_DOUBLE_EQ(evaluate_expression(std::string(100001, '-') + "$a", t).value, -1.5);
  // An undefined name is reported once however often it is used.
  EXPECT_EQ(error("$zz * $zz").undefined, std::vector<std::string>{"zz"});
  const ExpressionValue u = error("$zz + $a + $yy");
  EXPECT_FALSE(u.ok);
  EXPECT_TRUE(u.error.empty());
  EXPECT_EQ(u.undefined, (std::vector<std::string>{"zz", "yy"}));
}

TEST(Expression, ComponentParametersTakeExpressions) {
  // A valve of loss 2 R: Z = 2R at any frequency (p_a - p_b = R q, a to tank).
  const std::string text = R"({"parameters": {"R": 1e9}, "components": [
      {"name": "v", "type": "Valve", "ports": {"a": "n", "b": "tank"}, "params": {"loss_coefficient": "2*$R"}},
      {"name": "c", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-9}}]})";
  const Network net = test::build_text(text);
  const cplx s = test::s_at(2.0);
  // Valve in parallel with a tiny volume: Z = 1 / (1/(2R) + s C), C = V/beta.
  const double c = 1e-9 / 1.1e9;
  const cplx expected = 1.0 / (1.0 / 2e9 + s * c);
  EXPECT_LT(std::abs(test::port_z(net, "n", s) - expected), 1e-12 * std::abs(expected));
  EXPECT_TRUE(test::fails_with(
      R"({"parameters": {"R": 1e9}, "components": [
      {"name": "v", "type": "Valve", "ports": {"a": "n", "b": "tank"}, "params": {"loss_coefficient": "2*$RR"}}]})",
      "/components/0/params/loss_coefficient: Valve 'v': loss_coefficient = \"2*$RR\" refers "
      "to undefined parameter 'RR' (did you mean 'R'?)"));
  EXPECT_TRUE(test::fails_with(
      R"j({"parameters": {"R": 1e9}, "components": [
      {"name": "v", "type": "Valve", "ports": {"a": "n", "b": "tank"}, "params": {"loss_coefficient": "2*$R)"}}]})j",
      "loss_coefficient = \"2*$R)\" is not a valid expression: unexpected ')' at character 5"));
  // The value is checked like a number, the message shows the expression.
  EXPECT_TRUE(test::fails_with(R"({"parameters": {"R": 1e9}, "components": [
      {"name": "v", "type": "Valve", "ports": {"a": "n", "b": "tank"}, "params": {"loss_coefficient": "-$R"}}]})",
                               "loss_coefficient = -$R = -1e+09 violates"));
}

// The conventional truck with changed geometry, on an isotropic road: left and
// right indexes must agree (mirror symmetry) -- true only if the right-hand
// coordinates follow the parameters.
struct Corners {
  double sws_f, sws_f_right, dlc_m, dlc_m_right, load_r, load_r_right;
};
Corners truck_corners(const std::string& vehicle_file) {
  System sys = System::load(vehicle_file);
  for (const char* a : {"l_tf=1.1", "l_sr=0.8", "x_pivot=-1.4", "b_wm=0.7", "c_tf=2000", "c_tr=2000"})
    sys.set_from_string(a);
  const SystemModel m = sys.build(default_registry());
  const RoadInputs road(m.vehicle, RoadSpectrum::parse("gravel"), 20.0, Coherence::Isotropic);
  RandomResponseOptions o;
  o.psd_outputs.clear();
  const RandomResponse r = random_response(m, road, o);
  return {r.rms.at("sws.fl"), r.rms.at("sws.fr"),     r.rms.at("dlc.ml"),
          r.rms.at("dlc.mr"), r.static_load.at("rl"), r.static_load.at("rr")};
}

TEST(Expression, TruckStaysSymmetricWhenItsGeometryChanges) {
  const Corners c = truck_corners(test::source_path("netlists/vehicles/tri_axle_truck.json"));
  EXPECT_NEAR(c.sws_f_right, c.sws_f, 1e-9 * c.sws_f);
  EXPECT_NEAR(c.dlc_m_right, c.dlc_m, 1e-9 * c.dlc_m);
  EXPECT_NEAR(c.load_r_right, c.load_r, 1e-9 * c.load_r);
  // Control: with the right-hand front coordinates written as numbers (as the
  // file was), the same override breaks the symmetry, so the check has teeth.
  std::ifstream in(test::source_path("netlists/vehicles/tri_axle_truck.json"));
  std::stringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  for (std::size_t p = text.find("\"-$l_tf\""); p != std::string::npos; p = text.find("\"-$l_tf\""))
    text.replace(p, 8, "-1.02");
  const Corners bad = truck_corners(test::write_temp("expression/truck_literals.json", text));
  EXPECT_GT(std::abs(bad.sws_f_right - bad.sws_f), 1e-3 * bad.sws_f);
}

}  // namespace
}  // namespace hydronet
