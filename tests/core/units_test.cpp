// Unit strings (core/base/units.cpp) and where they are read: component and
// fluid parameters, vehicles, the "parameters" table, --set and system files.
// Oracles: SI values worked out by hand, the JSON parser's reading of the same
// decimal number written in SI (bit for bit), and results of the same system
// computed from SI numbers (bit for bit).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/parameter.hpp>
#include <hydronet/base/parameter_table.hpp>
#include <hydronet/base/units.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/fluid.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/system.hpp>
#include <hydronet/vehicle/vehicle.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

using nlohmann::json;

// Captures notes for one test (the default handler prints each once to stderr).
class NoteCapture {
 public:
  NoteCapture() {
    previous_ = set_note_handler([this](const Diagnostic& d) { notes.push_back(d.str()); });
  }
  ~NoteCapture() { set_note_handler(previous_); }
  NoteCapture(const NoteCapture&) = delete;
  NoteCapture& operator=(const NoteCapture&) = delete;
  std::vector<std::string> notes;

 private:
  NoteHandler previous_;
};

TEST(Units, ConvertsToTheDeclaredUnit) {
  struct Case {
    const char* text;
    const char* unit;
    double si;
  };
  const Case cases[] = {
      {"35 bar", "Pa", 3.5e6},
      {"50 mm", "m", 0.05},
      {"12mm", "m", 0.012},
      {"3 L", "m^3", 0.003},
      {"1.6e9 Pa s/m^3", "kg s^-1 m^-4", 1.6e9},
      {"250 cm^3", "m^3", 2.5e-4},
      {"0.7 mm^2", "m^2", 7e-7},
      {"-3.25 mm", "m", -0.00325},
      {"1e-3 mm", "m", 1e-6},
      {"2.5 MPa", "Pa", 2.5e6},
      {"0.1 kPa", "Pa", 100},
      {"850 kg/m^3", "kg m^-3", 850},
      {"46 cSt", "m^2 s^-1", 4.6e-5},
      {"5 %", "1", 0.05},
      {"1.5 GPa", "Pa", 1.5e9},
      {"20 mL", "m^3", 2e-5},
      {"0.3 g/cm^3", "kg m^-3", 300},
      {"  7.5e2   mm  ", "m", 0.75},
      {"+4 t", "kg", 4000},
      {"1e9 kg s^-1 m^-4", "kg s^-1 m^-4", 1e9},
      {"20 deg", "deg", 20},
      {"120 kN/m", "N m^-1", 1.2e5},
  };
  for (const auto& c : cases) {
    const Quantity q = parse_quantity(c.text, c.unit);
    ASSERT_TRUE(q.ok) << c.text << ": " << q.error;
    EXPECT_TRUE(q.has_unit) << c.text;
    EXPECT_EQ(q.value, c.si) << c.text << " in " << c.unit;  // bit for bit
  }
  // Not a power of ten: one multiplication by UDUNITS' factor.
  EXPECT_NEAR(parse_quantity("1 rad", "deg").value, 180 / M_PI, 1e-13);
  EXPECT_NEAR(parse_quantity("1 inch", "m").value, 0.0254, 1e-17);
  EXPECT_NEAR(parse_quantity("100 psi", "Pa").value, 689475.729316836, 1e-6);
  // A bare number is taken as it is.
  const Quantity bare = parse_quantity("35", "Pa");
  EXPECT_TRUE(bare.ok);
  EXPECT_FALSE(bare.has_unit);
  EXPECT_EQ(bare.value, 35);
  // No target: to SI, with the SI unit remembered.
  const Quantity si = parse_quantity("35 bar", "");
  EXPECT_EQ(si.value, 3.5e6);
  EXPECT_EQ(si.si_unit, "m^-1 kg s^-2");
  EXPECT_EQ(parse_quantity("3 L", "").si_unit, "m^3");
}

// "<digits with a point> <unit>" against the SI decimal written out by moving
// the point in the text and read by the JSON parser: bit for bit, for every
// mantissa and scale. A multiplication would miss some (counted, so the test
// is known to have teeth).
TEST(Units, DecimalScalingsAreBitIdenticalToTheSiLiteral) {
  const std::pair<const char*, int> scales[] = {{"mm", -3}, {"cm", -2}, {"um", -6}, {"bar", 5},  {"kPa", 3},
                                                {"MPa", 6}, {"L", -3},  {"mL", -6}, {"cm^3", -6}};
  const auto target = [](const std::string& unit) {
    if (unit == "mm" || unit == "cm" || unit == "um") return "m";
    if (unit == "L" || unit == "mL" || unit == "cm^3") return "m^3";
    return "Pa";
  };
  // "123.45" shifted by k decimal places, as a plain decimal text.
  const auto shifted = [](const std::string& digits_with_point, int k) {
    std::string digits;
    long point = 0;
    for (char c : digits_with_point)
      if (c == '.')
        point = static_cast<long>(digits.size());
      else
        digits += c;
    if (digits_with_point.find('.') == std::string::npos) point = static_cast<long>(digits.size());
    point += k;
    while (point <= 0) {
      digits.insert(digits.begin(), '0');
      ++point;
    }
    while (point > static_cast<long>(digits.size())) digits += '0';
    std::string whole = digits.substr(0, static_cast<std::size_t>(point));
    while (whole.size() > 1 && whole[0] == '0') whole.erase(0, 1);  // JSON has no leading zeros
    return whole + "." + digits.substr(static_cast<std::size_t>(point)) + "0";
  };
  int multiplications_off = 0, checked = 0;
  for (int i = 1; i < 2000; i += 7) {
    for (const std::string& mantissa :
         {std::to_string(i), std::to_string(i / 100) + "." + std::to_string(i % 100),
          "0.0" + std::to_string(i)}) {
      for (const auto& [unit, k] : scales) {
        const std::string text = mantissa + " " + unit;
        const double expected = json::parse(shifted(mantissa, k)).get<double>();
        const Quantity q = parse_quantity(text, target(unit));
        ASSERT_TRUE(q.ok) << text << ": " << q.error;
        ASSERT_EQ(q.value, expected) << text;
        ++checked;
        if (std::stod(mantissa) * std::pow(10.0, k) != expected) ++multiplications_off;
      }
    }
  }
  EXPECT_GT(checked, 2000);
  EXPECT_GT(multiplications_off, 0);
}

TEST(Units, DimensionErrorsNameBothDimensions) {
  EXPECT_EQ(parse_quantity("12 bar", "m").error, "has the dimension of pressure, expected length");
  EXPECT_EQ(parse_quantity("3 L", "Pa").error, "has the dimension of volume, expected pressure");
  EXPECT_EQ(parse_quantity("1e9 Pa", "kg s^-1 m^-4").error,
            "has the dimension of pressure, expected hydraulic resistance");
  EXPECT_EQ(parse_quantity("5 kg", "N m^-1").error, "has the dimension of mass, expected stiffness");
  EXPECT_EQ(parse_quantity("5 m^5", "m").error, "has the dimension of m^5, expected length");
  EXPECT_EQ(dimension_name("m^3 s^-1"), "volume flow");
  EXPECT_EQ(dimension_name("kg m^-3"), "density");
  EXPECT_EQ(dimension_name("Pa s"), "dynamic viscosity");
  EXPECT_EQ(dimension_name("N s m^-1"), "damping");
  EXPECT_EQ(dimension_name("kg m^-4"), "hydraulic inertance");
  EXPECT_EQ(dimension_name("m^3 s^-1 Pa^-1"), "m^4 kg^-1 s");  // no name: the SI expression
}

TEST(Units, GarbageIsRefusedWithTheReason) {
  const std::string not_quantity = "is not a quantity: expected a number and a unit";
  EXPECT_NE(parse_quantity("35 barr", "Pa").error.find("has an unknown unit 'barr'"), std::string::npos);
  EXPECT_NE(parse_quantity("35 Pa^", "Pa").error.find("unknown unit 'Pa^'"), std::string::npos);
  EXPECT_EQ(parse_quantity("1e400 Pa", "Pa").error, "is beyond the range of a double in Pa");
  EXPECT_EQ(parse_quantity("1e400", "Pa").error, "is beyond the range of a double");
  EXPECT_EQ(parse_quantity("1e308 GPa", "Pa").error, "is beyond the range of a double in Pa");
  for (const char* text : {"nan Pa", "inf Pa", " ", "", "bar", "35 12", "35 -bar", "e5 Pa", "- 3 mm"}) {
    const Quantity q = parse_quantity(text, "Pa");
    EXPECT_FALSE(q.ok) << text;
    EXPECT_EQ(q.error.rfind(not_quantity, 0), 0u) << text << ": " << q.error;
  }
  EXPECT_FALSE(parse_quantity("0x10 Pa", "Pa").ok);  // "0" and the unit "x10 Pa"
  EXPECT_FALSE(looks_like_quantity("$P_P"));
  EXPECT_FALSE(looks_like_quantity("bar"));
  EXPECT_TRUE(looks_like_quantity("35bar"));
}

// Every unit a parameter declares must parse, and have a named dimension
// (messages speak of "length", not "m"); the vehicle's springs, dampers, tyres
// and points declare theirs inline (core/vehicle/vehicle.cpp): listed here.
TEST(Units, EveryDeclaredUnitParses) {
  std::vector<std::pair<std::string, std::string>> declared;  // where, unit
  for (const auto& kv : default_registry().types())
    for (const auto& p : kv.second.params)
      if (p.kind != ParamKind::Choice) declared.emplace_back(kv.first + "." + p.name, p.unit);
  for (const auto& p : Fluid::specs()) declared.emplace_back("fluid." + p.name, p.unit);
  for (const auto& body : body_kind_specs())
    for (const auto& p : body.params) declared.emplace_back(body.name + "." + p.name, p.unit);
  for (const char* u : {"N m^-1", "N s m^-1", "m"}) declared.emplace_back("vehicle element", u);
  EXPECT_GT(declared.size(), 45u);
  for (const auto& [where, unit] : declared) {
    std::string why;
    EXPECT_TRUE(unit_parses(unit, &why)) << where << ": '" << unit << "': " << why;
    EXPECT_NE(dimension_name(unit), "") << where;
    if (unit == "1") continue;  // "0.25 1" reads as 0.25 followed by a number: refused
    EXPECT_TRUE(parse_quantity("1 " + unit, unit).ok) << where;
    EXPECT_EQ(parse_quantity("0.25 " + unit, unit).value, 0.25) << where;
  }
}

Network build(const std::string& params) {
  return test::build_text(R"({"components": [
    {"name": "v", "type": "Volume", "ports": {"a": "n"}, "params": {"volume": 1e-4}},
    {"name": "line", "type": "Pipe", "ports": {"a": "n", "b": "far"}, "params": )" +
                          params + R"(},
    {"name": "v2", "type": "Volume", "ports": {"a": "far"}, "params": {"volume": "100 cm^3"}}]})");
}

TEST(Units, NetlistParametersTakeQuantities) {
  const auto s = test::s_at(7.0);
  const auto z_si = test::port_z(build(R"({"length": 2.5, "diameter": 0.012})"), "n", s);
  const auto z_units = test::port_z(build(R"({"length": "2500 mm", "diameter": "12mm"})"), "n", s);
  EXPECT_EQ(z_si, z_units);  // bit for bit
  // A pipe to tank with `diameter` as written.
  const auto diameter = [](const std::string& value) {
    return R"({"components": [{"name": "line", "type": "Pipe", "ports": {"a": "n", "b": "tank"},
      "params": {"length": 1, "diameter": )" +
           value + "}}]}";
  };
  EXPECT_TRUE(test::fails_with(diameter(R"("12 bar")"),
                               "/components/0/params/diameter: Pipe 'line': diameter = \"12 bar\" has the "
                               "dimension of pressure, expected length"));
  EXPECT_TRUE(test::fails_with(diameter(R"("12 mmm")"),
                               "Pipe 'line': diameter = \"12 mmm\" has an unknown unit 'mmm'"));
  EXPECT_TRUE(
      test::fails_with(diameter(R"("-12 mm")"), "diameter = \"-12 mm\" = -0.012 violates diameter > 0"));
  EXPECT_TRUE(
      test::fails_with(diameter(R"("0.012")"),
                       "diameter = \"0.012\" is a number in a string: write it as a JSON number (in m) "
                       "or with a unit"));
  // The fluid too.
  EXPECT_TRUE(
      test::fails_with(R"({"fluid": {"density": "870 kg/m^3", "kinematic_viscosity": "32 cSt",
      "bulk_modulus": "1.1 GPa s"}, "components": [{"name": "v", "type": "Volume", "ports": {"a": "n"},
      "params": {"volume": 1e-4}}]})",
                       "bulk_modulus = \"1.1 GPa s\" has the dimension of dynamic viscosity, expected "
                       "pressure"));
}

TEST(Units, NamedParametersRememberTheirUnit) {
  Diagnostics d;
  ParameterTable t;
  read_parameter_table(json::parse(R"({"R_T": "1e9 Pa s/m^3", "P_P": {"value": "35 bar", "doc": "precharge"},
                                       "D": 0.012, "V": "3 L", "bad": "3 LL", "q": "7"})"),
                       "f.json", false, t, d);
  EXPECT_EQ(t.at("R_T").value, 1e9);
  EXPECT_EQ(t.at("R_T").unit, "m^-4 kg s^-1");
  EXPECT_EQ(t.at("P_P").value, 3.5e6);
  EXPECT_EQ(t.at("P_P").doc, "precharge");
  EXPECT_EQ(t.at("D").unit, "");
  EXPECT_EQ(t.at("V").value, 0.003);
  ASSERT_EQ(d.size(), 2u) << d.str();
  EXPECT_EQ(d.items()[0].pointer, "/parameters/bad");
  EXPECT_NE(d.items()[0].message.find("parameter bad = \"3 LL\" has an unknown unit 'LL'"),
            std::string::npos);
  EXPECT_NE(d.items()[1].message.find("parameter q = \"7\" is a number in a string"), std::string::npos);

  // "$NAME" alone is checked against the declared unit; a bare named number is not.
  const std::string head = R"({"parameters": {"P": "35 bar", "D": "12 mm", "L": 2},
    "components": [{"name": "line", "type": "Pipe", "ports": {"a": "n", "b": "far"}, "params": )";
  const std::string tail =
      R"(}, {"name": "v", "type": "Volume", "ports": {"a": "far"}, "params": {"volume": 1e-4}}]})";
  EXPECT_TRUE(
      test::fails_with(head + R"({"length": "$L", "diameter": "$P"})" + tail,
                       "Pipe 'line': diameter = $P = 3.5e+06 m^-1 kg s^-2 has the dimension of pressure, "
                       "expected length"));
  const auto s = test::s_at(3.0);
  EXPECT_EQ(test::port_z(test::build_text(head + R"({"length": "$L", "diameter": "$D"})" + tail), "n", s),
            test::port_z(test::build_text(head + R"({"length": 2, "diameter": 0.012})" + tail), "n", s));
  // Expressions of several names are not checked (docs/netlist-format.md, Units).
  EXPECT_NO_THROW(test::build_text(head + R"({"length": "$L", "diameter": "$P * 1e-8 + 0.001"})" + tail));
}

TEST(Units, SetTakesQuantitiesCheckedAgainstTheDefinition) {
  ParameterTable t;
  Diagnostics d;
  read_parameter_table(json::parse(R"({"P_P": "20 bar", "V_P": 0.001})"), "f.json", false, t, d);
  set_parameter_from_string(t, "f.json", "P_P=35bar");
  EXPECT_EQ(t.at("P_P").value, 3.5e6);
  set_parameter_from_string(t, "f.json", "P_P=35 bar");
  EXPECT_EQ(t.at("P_P").value, 3.5e6);
  set_parameter_from_string(t, "f.json", "P_P=2e6");
  EXPECT_EQ(t.at("P_P").value, 2e6);
  const InputError e = test::input_error([&] { set_parameter_from_string(t, "f.json", "P_P=3L"); });
  EXPECT_EQ(e.field(), "set");
  EXPECT_NE(std::string(e.what()).find("P_P = \"3L\" has the dimension of volume, expected pressure"),
            std::string::npos)
      << e.what();
  // A bare definition takes the unit given, and keeps it.
  set_parameter_from_string(t, "f.json", "V_P=0.5 L");
  EXPECT_EQ(t.at("V_P").value, 0.0005);
  EXPECT_EQ(t.at("V_P").unit, "m^3");
  EXPECT_NE(
      std::string(test::input_error([&] { set_parameter_from_string(t, "f.json", "V_P=3 bar"); }).what())
          .find("has the dimension of pressure, expected volume"),
      std::string::npos);
  EXPECT_NE(std::string(test::input_error([&] { set_parameter_from_string(t, "f.json", "P_P=abc"); }).what())
                .find("'abc' is not a number or a quantity"),
            std::string::npos);
  EXPECT_NE(std::string(test::input_error([&] { set_parameter_from_string(t, "f.json", "Q=3 bar"); }).what())
                .find("defines no parameter 'Q'"),
            std::string::npos);
}

TEST(Units, BareNumbersFarOutsideTheTypicalRangeGetANote) {
  NoteCapture capture;
  EXPECT_NO_THROW(build(R"({"length": 2.5, "diameter": 12})"));
  ASSERT_EQ(capture.notes.size(), 1u);
  EXPECT_EQ(capture.notes[0],
            "test.json: /components/1/params/diameter: Pipe 'line': diameter = 12 is far above the typical "
            "0.001..0.5 m for this parameter; bare numbers are SI (m): did you mean \"12 mm\"?");
  capture.notes.clear();
  EXPECT_NO_THROW(test::build_text(R"({"components": [{"name": "v", "type": "Volume", "ports": {"a": "n"},
      "params": {"volume": 1e-4, "bulk_modulus": 1500}}]})"));
  ASSERT_EQ(capture.notes.size(), 1u);
  EXPECT_NE(capture.notes[0].find("bulk_modulus = 1500 is far below the typical 1e+08..1e+10 Pa"),
            std::string::npos)
      << capture.notes[0];
  EXPECT_NE(capture.notes[0].find("did you mean \"1500 MPa\"?"), std::string::npos) << capture.notes[0];
  // Inside the range, or within 10 times of it, or with a unit: no note.
  capture.notes.clear();
  build(R"({"length": 2.5, "diameter": 4})");
  build(R"({"length": 2.5, "diameter": "12 m"})");
  build(R"({"length": 2.5, "diameter": 0.012})");
  EXPECT_TRUE(capture.notes.empty()) << capture.notes.front();
}

// A shipped system with every length, pressure and volume of its netlist
// written with a unit ("40 mm", "0.4 L"): the coupled response is bit for bit
// the one of the SI file.
std::string in_unit(double si, int k, const std::string& unit) {
  // The shortest text of si, its decimal exponent moved by -k: "0.04" -> "4e1 mm".
  char buf[40];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, si);
    if (std::strtod(buf, nullptr) == si) break;
  }
  const std::string t = buf;
  const auto e = t.find('e');
  return t.substr(0, e) + "e" + std::to_string(std::stoi(t.substr(e + 1)) - k) + " " + unit;
}

TEST(Units, ShippedSystemWithUnitsIsBitIdentical) {
  const std::string dir = test::fresh_dir("units_system");
  json net = json::parse(test::slurp(test::source_path("netlists/circuits/roll_resistant_tri_axle.json")));
  for (auto& inc : net["include"]) inc = test::source_path("netlists/circuits/" + inc.get<std::string>());
  int converted = 0;
  for (auto& c : net["components"]) {
    const ComponentType* type = default_registry().find(c["type"].get<std::string>());
    if (!type || !c.contains("params")) continue;
    for (const auto& spec : type->params) {
      if (!c["params"].contains(spec.name) || !c["params"][spec.name].is_number()) continue;
      const double v = c["params"][spec.name].get<double>();
      if (spec.unit == "m") c["params"][spec.name] = in_unit(v, -3, "mm"), ++converted;
      if (spec.unit == "m^2") c["params"][spec.name] = in_unit(v, -6, "mm^2"), ++converted;
      if (spec.unit == "m^3") c["params"][spec.name] = in_unit(v, -3, "L"), ++converted;
      if (spec.unit == "Pa") c["params"][spec.name] = in_unit(v, 5, "bar"), ++converted;
    }
  }
  for (auto it = net["parameters"].begin(); it != net["parameters"].end(); ++it) {
    json& value = it->is_object() ? (*it)["value"] : *it;
    const std::string doc = it->is_object() && it->contains("doc") ? (*it)["doc"].get<std::string>() : "";
    if (doc.find("[m^3]") != std::string::npos) value = in_unit(value.get<double>(), -3, "L"), ++converted;
    if (doc.find("[Pa]") != std::string::npos) value = in_unit(value.get<double>(), 5, "bar"), ++converted;
    if (doc.find("[m]") != std::string::npos) value = in_unit(value.get<double>(), -3, "mm"), ++converted;
    if (doc.find("[kg s^-1 m^-4]") != std::string::npos)
      value = in_unit(value.get<double>(), 0, "Pa s/m^3"), ++converted;
  }
  ASSERT_GT(converted, 5);
  const std::string netlist = dir + "/net.json";
  std::ofstream(netlist) << net.dump(1);
  json sys = json::parse(test::slurp(test::source_path("netlists/systems/tri_axle_his.json")));
  sys["vehicle"] = test::source_path(
      "netlists/vehicles/" + sys["vehicle"].get<std::string>().substr(std::string("../vehicles/").size()));
  sys["netlist"] = netlist;
  const std::string with_units = dir + "/sys.json";
  std::ofstream(with_units) << sys.dump(1);

  const System a = System::load(test::source_path("netlists/systems/tri_axle_his.json"));
  const System b = System::load(with_units);
  const SystemModel ma = a.build(default_registry()), mb = b.build(default_registry());
  CoupledResponse ra(ma), rb(mb);
  Eigen::MatrixXcd xa, xb;
  for (double f : {0.3, 1.0, 2.7, 8.0, 25.0}) {
    ra.compute(test::s_at(f), xa);
    rb.compute(test::s_at(f), xb);
    ASSERT_EQ(xa.rows(), xb.rows());
    ASSERT_EQ(xa.cols(), xb.cols());
    for (Eigen::Index i = 0; i < xa.size(); ++i) EXPECT_EQ(xa(i), xb(i)) << "f = " << f << ", entry " << i;
  }
  // P_P is now defined in bar: an override must be a pressure.
  System c = b;
  EXPECT_NE(std::string(test::input_error([&] { c.set_from_string("P_P=3 L"); }).what())
                .find("P_P = \"3 L\" has the dimension of volume, expected pressure"),
            std::string::npos);
}

TEST(Units, SystemFileOverridesTakeQuantities) {
  const std::string dir = test::fresh_dir("units_overrides");
  json sys = json::parse(test::slurp(test::source_path("netlists/systems/tri_axle_his.json")));
  sys["vehicle"] = test::source_path(
      "netlists/vehicles/" + sys["vehicle"].get<std::string>().substr(std::string("../vehicles/").size()));
  sys["netlist"] = test::source_path(
      "netlists/circuits/" + sys["netlist"].get<std::string>().substr(std::string("../circuits/").size()));
  sys["parameters"] = {{"c_tf", "2 kN s/m"}, {"P_P", "35 bar"}};
  std::ofstream(dir + "/good.json") << sys.dump();
  const System good = System::load(dir + "/good.json");
  EXPECT_EQ(good.vehicle().parameters().at("c_tf").value, 2000);
  EXPECT_EQ(good.netlist()->parameters().at("P_P").value, 3.5e6);
  sys["parameters"] = {{"c_tf", "2 kN s/m x"}};
  std::ofstream(dir + "/bad.json") << sys.dump();
  const InputError e = test::input_error([&] { System::load(dir + "/bad.json"); });
  EXPECT_NE(std::string(e.what()).find("bad.json: /parameters/c_tf: "), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("has an unknown unit 'kN s/m x'"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace hydronet
