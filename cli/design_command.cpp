// hydronet design accumulator | areas | roll-frequency: the HIS design rules
// of Ding et al. (2016) sec. 5.2-5.3 (core/analysis/design.hpp computes them).
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <hydronet/analysis/design.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/base/units.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

using nlohmann::json;

namespace {

constexpr double kDeg = M_PI / 180.0;  // rad per degree

// Physical values are quantities: "35bar", "3 L" or a bare number in the unit
// the help names (read by quantity_option).
struct DesignOptions {
  std::string system, json_out, csv_out;
  bool quiet = false;
  std::vector<std::string> sets;
  std::string precharge_pressure, precharge_volume, working_pressure;
  double gamma = 0;
  std::string roll_angle = "2";
  double lambda = 0, mu = 0;
  std::string a_f, b_m, b_r, l_f, l_m, l_r;  // "" when not given
  std::string target_hz = "2.735";
  std::string vary = "V_P";
  std::string range;
  bool table = false;
  // The accumulator's options, to tell a value given from the default.
  CLI::Option *pp_option = nullptr, *vp_option = nullptr, *pw_option = nullptr, *gamma_option = nullptr;
};

// The value of option `flag` ("35bar", "3 L", "0.05") in `unit`; the dimension must match.
double quantity_option(const std::string& flag, const std::string& text, const std::string& unit) {
  const Quantity q = parse_quantity(text, unit);
  if (q.ok) return q.value;
  // "nan", "inf": a number to the option parser; the design rules name the rule it breaks.
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (!text.empty() && *end == '\0' && !std::isfinite(v)) return v;
  throw InputError(flag + " = \"" + text + "\" " + q.error);
}

// A value given on the command line (checked as given, whatever the system
// holds), else the netlist's parameter named `name`. `field` is the library's
// name of the value (accumulator_design).
double param_or(const System* sys, const std::string& name, const std::string& field,
                const CLI::Option* option, double given, double fallback, bool required) {
  if (option && option->count() > 0) {
    check_accumulator_input(field, given);
    return given;
  }
  if (sys && sys->netlist() && sys->netlist()->parameters().count(name))
    return sys->netlist()->parameters().at(name).value;
  if (required) {
    const std::string flag = name == "P_P"   ? "--precharge-pressure"
                             : name == "V_P" ? "--precharge-volume"
                             : name == "P_W" ? "--working-pressure"
                                             : "--gamma";
    throw InputError("give " + flag + " (or a SYSTEM whose netlist defines " + name + ")");
  }
  return fallback;
}

void print_capacity_tables(double pp, double gamma) {
  std::printf("\ncapacity C [m^3 Pa^-1] over P_W (rows) and V_P (columns), P_P = %g Pa (Fig. 7)\n%12s", pp,
              "P_W \\ V_P");
  const std::vector<double> vps = linear_grid(1e-3, 5e-3, 5), pws = linear_grid(pp, 4 * pp, 7);
  for (double v : vps) std::printf(" %12.3g", v);
  std::printf("\n");
  for (double w : pws) {
    std::printf("%12.4g", w);
    for (double v : vps) std::printf(" %12.4e", accumulator_design(pp, v, w, gamma).capacity);
    std::printf("\n");
  }
  std::printf("\nvolume-change ratio -> capacity-change ratio (Fig. 8): eta_C = 1 - (1 - eta_V)^2\n");
  for (double ev : linear_grid(0.0, 0.5, 6))
    std::printf("  eta_V = %4.0f %%   eta_C = %6.2f %%\n", 100 * ev, 100 * capacity_change_ratio(ev));
}

// A quantity option's value in `unit`, or 0 when it was not given.
double given_quantity(const CLI::Option* option, const std::string& text, const std::string& unit) {
  return option && option->count() > 0 ? quantity_option(option->get_name(), text, unit) : 0.0;
}

json run_accumulator(const DesignOptions& o, const System* s, bool print) {
  const double pp = param_or(s, "P_P", "precharge_pressure", o.pp_option,
                             given_quantity(o.pp_option, o.precharge_pressure, "Pa"), 0, true);
  const double vp = param_or(s, "V_P", "precharge_volume", o.vp_option,
                             given_quantity(o.vp_option, o.precharge_volume, "m^3"), 0, true);
  const double pw = param_or(s, "P_W", "working_pressure", o.pw_option,
                             given_quantity(o.pw_option, o.working_pressure, "Pa"), 0, true);
  const double gamma = param_or(s, "gamma", "gamma", o.gamma_option, o.gamma, 1.4, false);
  const AccumulatorDesign a = accumulator_design(pp, vp, pw, gamma);
  const double roll_angle_deg = quantity_option("--roll-angle-deg", o.roll_angle, "deg");
  if (print) {
    std::printf("accumulator: P_P = %g Pa, V_P = %g m^3, P_W = %g Pa, gamma = %g\n", pp, vp, pw, gamma);
    std::printf("  capacity C            = %.6e m^3 Pa^-1 (the paper prints -C)\n", a.capacity);
    std::printf("  gas volume V_W        = %.6e m^3\n", a.gas_volume);
    std::printf("  volume-change ratio   = %.2f %%\n", 100 * a.volume_change_ratio);
    std::printf("  capacity-change ratio = %.2f %%\n", 100 * a.capacity_change_ratio);
  }
  json out = {{"precharge_pressure", pp},
              {"precharge_volume", vp},
              {"working_pressure", pw},
              {"gamma", gamma},
              {"capacity", a.capacity},
              {"gas_volume", a.gas_volume},
              {"volume_change_ratio", a.volume_change_ratio},
              {"capacity_change_ratio", a.capacity_change_ratio}};
  if (s) {
    const GasVolumeCheck g = gas_volume_check(*s, default_registry(), roll_angle_deg * kDeg);
    if (print) {
      std::printf("  gas-volume rule at %g deg body roll: displaced %.4e m^3 of V_W %.4e m^3: %s\n",
                  roll_angle_deg, g.displaced_volume, g.gas_volume,
                  g.ok ? "OK" : "VIOLATED (the gas volume would reach zero)");
      std::printf("  largest body roll before the gas is used up: %.3f deg\n", g.max_roll_angle / kDeg);
    }
    out["gas_volume_rule"] = {{"roll_angle_deg", roll_angle_deg},
                              {"displaced_volume", g.displaced_volume},
                              {"ok", g.ok},
                              {"max_roll_angle_deg", g.max_roll_angle / kDeg}};
  }
  if (print && o.table) print_capacity_tables(pp, gamma);
  return out;
}

json run_areas(const DesignOptions& o, const System* s, bool print) {
  const auto length = [](const char* flag, const std::string& text) {
    return text.empty() ? 0.0 : quantity_option(flag, text, "m");
  };
  StrutGeometry g{length("--a-f", o.a_f), length("--b-m", o.b_m), length("--b-r", o.b_r),
                  length("--l-f", o.l_f), length("--l-m", o.l_m), length("--l-r", o.l_r)};
  if (s) {
    // Flags given override the system's geometry one by one.
    const StrutGeometry from_sys = strut_geometry(*s, default_registry());
    for (auto [mine, theirs] : {std::pair{&g.a_f, from_sys.a_f},
                                {&g.b_m, from_sys.b_m},
                                {&g.b_r, from_sys.b_r},
                                {&g.l_f, from_sys.l_f},
                                {&g.l_m, from_sys.l_m},
                                {&g.l_r, from_sys.l_r}})
      if (*mine == 0) *mine = theirs;
  }
  for (double v : {g.a_f, g.b_m, g.b_r, g.l_f, g.l_m, g.l_r})
    if (!(v > 0))
      throw InputError("give the geometry --a-f --b-m --b-r --l-f --l-m --l-r (all > 0) or a SYSTEM");
  const auto rules = [&](double lambda) {
    return area_ratio_design(lambda, o.mu, g.a_f, g.b_m, g.b_r, g.l_f, g.l_m, g.l_r);
  };
  const AreaRatioDesign d = rules(o.lambda);
  if (print) {
    std::printf("area ratios: lambda = %g, mu = %g (a_f %g, b_m %g, b_r %g, l_f %g, l_m %g, l_r %g m)\n",
                o.lambda, o.mu, g.a_f, g.b_m, g.b_r, g.l_f, g.l_m, g.l_r);
    std::printf("  no added bounce stiffness: lambda_f = 1 + 2 mu (1 - lambda) = %.6g\n", d.lambda_f);
    std::printf("  pitch factor K_pitch C/(2 S_fT^2) = %.6g m^2\n", d.pitch_factor);
    std::printf("  roll factor  K_roll  C/(2 S_fT^2) = %.6g m^2\n", d.roll_factor);
  }
  if (print && o.table) {
    std::printf("\n%8s %10s %14s %14s   (mu = %g)\n", "lambda", "lambda_f", "pitch factor", "roll factor",
                o.mu);
    for (double l : linear_grid(0.5, 2.0, 16)) {
      const AreaRatioDesign t = rules(l);
      std::printf("%8.3f %10.4f %14.6g %14.6g\n", l, t.lambda_f, t.pitch_factor, t.roll_factor);
    }
  }
  return {{"lambda", o.lambda},
          {"mu", o.mu},
          {"lambda_f", d.lambda_f},
          {"pitch_factor", d.pitch_factor},
          {"roll_factor", d.roll_factor}};
}

json run_roll_frequency(const DesignOptions& o, const System& sys, bool print) {
  const ParameterTable* table = sys.netlist() ? &sys.netlist()->parameters() : nullptr;
  if (!table || !table->count(o.vary))
    throw InputError(o.system + ": --vary " + o.vary + ": the netlist defines no such parameter");
  const double now = table->at(o.vary).value;
  double lo = now / 30, hi = now * 30;
  if (!o.range.empty()) {
    // Bounds in the parameter's unit when it was defined with one ("1 L:5 L").
    const std::string unit = table->at(o.vary).unit;
    const auto bound = [&](const std::string& text) -> std::optional<double> {
      const Quantity q = parse_quantity(text, unit);
      if (q.ok || !q.has_unit) return q.ok ? std::optional<double>(q.value) : std::nullopt;
      throw InputError("--range = \"" + o.range + "\": " + o.vary + " = \"" + text + "\" " + q.error);
    };
    const auto colon = o.range.find(':') == o.range.rfind(':') ? o.range.find(':') : std::string::npos;
    const auto l = colon == std::string::npos ? std::nullopt : bound(o.range.substr(0, colon));
    const auto h = colon == std::string::npos ? std::nullopt : bound(o.range.substr(colon + 1));
    if (!l || !h) throw InputError("--range " + o.range + ": expected LOWER:UPPER, e.g. 1e-4:1e-1");
    lo = *l;
    hi = *h;
  }
  const double target_hz = quantity_option("--target-hz", o.target_hz, "Hz");
  const double roll_angle_deg = quantity_option("--roll-angle-deg", o.roll_angle, "deg");
  const RollFrequencyDesign d =
      design_for_roll_frequency(sys, default_registry(), o.vary, target_hz, lo, hi, roll_angle_deg * kDeg);
  if (print) {
    std::printf("target undamped body roll frequency %g Hz by %s in [%g, %g]\n", target_hz, o.vary.c_str(),
                lo, hi);
    std::printf("  %s = %g gives %g Hz at the lower bound, %s = %g gives %g Hz at the upper bound\n",
                o.vary.c_str(), lo, d.lower_frequency_hz, o.vary.c_str(), hi, d.upper_frequency_hz);
    std::printf("  %s: %s = %.6g -> %.4f Hz\n", d.reached ? "reached" : "NOT reachable in the range; nearest",
                o.vary.c_str(), d.value, d.roll_frequency_hz);
    std::printf(
        "  gas-volume rule at %g deg body roll: displaced %.4e m^3 of V_W %.4e m^3: %s (limit %.3f deg)\n",
        roll_angle_deg, d.gas.displaced_volume, d.gas.gas_volume, d.gas.ok ? "OK" : "VIOLATED",
        d.gas.max_roll_angle / kDeg);
  }
  return {{"parameter", o.vary},
          {"target_hz", target_hz},
          {"value", d.value},
          {"roll_frequency_hz", d.roll_frequency_hz},
          {"reached", d.reached},
          {"range", {lo, hi}},
          {"range_frequencies_hz", {d.lower_frequency_hz, d.upper_frequency_hz}},
          {"gas_volume_rule",
           {{"roll_angle_deg", roll_angle_deg},
            {"ok", d.gas.ok},
            {"displaced_volume", d.gas.displaced_volume},
            {"gas_volume", d.gas.gas_volume},
            {"max_roll_angle_deg", d.gas.max_roll_angle / kDeg}}}};
}

enum class Rule { Accumulator, Areas, RollFrequency };

// The unit of a result value by its key ("capacity"; "value" and "range" are
// in the unit of the parameter varied, `varied_unit`).
std::string result_unit(const std::string& key, const std::string& varied_unit) {
  static const std::map<std::string, std::string> units = {{"precharge_pressure", "Pa"},
                                                           {"working_pressure", "Pa"},
                                                           {"precharge_volume", "m^3"},
                                                           {"gas_volume", "m^3"},
                                                           {"displaced_volume", "m^3"},
                                                           {"capacity", "m^3 Pa^-1"},
                                                           {"gamma", "1"},
                                                           {"volume_change_ratio", "1"},
                                                           {"capacity_change_ratio", "1"},
                                                           {"ok", "1"},
                                                           {"reached", "1"},
                                                           {"lambda", "1"},
                                                           {"mu", "1"},
                                                           {"lambda_f", "1"},
                                                           {"pitch_factor", "m^2"},
                                                           {"roll_factor", "m^2"},
                                                           {"roll_angle_deg", "deg"},
                                                           {"max_roll_angle_deg", "deg"},
                                                           {"target_hz", "Hz"},
                                                           {"roll_frequency_hz", "Hz"},
                                                           {"range_frequencies_hz", "Hz"},
                                                           {"value", varied_unit},
                                                           {"range", varied_unit},
                                                           {"parameter", ""}};
  const auto it = units.find(key);
  return it == units.end() ? "" : it->second;
}

// Every value of the result as (key, value) with nested keys joined by '.'
// ("gas_volume_rule.ok") and array items by their index ("range.0").
void flatten(const json& j, const std::string& key, std::vector<std::pair<std::string, json>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      flatten(*it, key.empty() ? it.key() : key + "." + it.key(), out);
  } else if (j.is_array()) {
    for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], key + "." + std::to_string(i), out);
  } else {
    out.emplace_back(key, j);
  }
}

// The leaf key of "gas_volume_rule.ok" ("ok") or "range.0" ("range").
std::string leaf_key(const std::string& key) {
  std::vector<std::string> parts = split(key, '.');
  while (parts.size() > 1 && !parts.back().empty() &&
         std::isdigit(static_cast<unsigned char>(parts.back()[0])))
    parts.pop_back();
  return parts.back();
}

// --csv: quantity,value,unit, one row per value (17 digits; flags as 1 and 0).
std::string result_csv(const std::vector<std::pair<std::string, json>>& rows, const json& units) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "quantity,value,unit\n";
  for (const auto& [key, v] : rows) {
    csv << key << ',';
    if (v.is_boolean())
      csv << (v.get<bool>() ? 1 : 0);
    else if (v.is_number())
      csv << v.get<double>();
    else if (v.is_string())
      csv << v.get<std::string>();
    csv << ',' << units.value(key, "") << '\n';
  }
  return csv.str();
}

// The unit of the parameter roll-frequency varies: as defined, else the
// "[unit]" that ends its doc (the shipped netlists' convention), else "".
std::string varied_unit(const DesignOptions& o, const System* s) {
  if (!s || !s->netlist() || !s->netlist()->parameters().count(o.vary)) return "";
  const NamedParameter& p = s->netlist()->parameters().at(o.vary);
  if (!p.unit.empty()) return p.unit;
  const auto open = p.doc.rfind('['), close = p.doc.rfind(']');
  return open != std::string::npos && close != std::string::npos && close > open
             ? p.doc.substr(open + 1, close - open - 1)
             : "";
}

int run(const DesignOptions& o, Rule rule) {
  const bool table = prepare_outputs({{"--json", o.json_out}, {"--csv", o.csv_out}}, o.quiet);
  std::optional<System> sys;
  if (!o.system.empty()) sys = load_system(o.system, o.sets);
  const System* s = sys ? &*sys : nullptr;
  json out = rule == Rule::Accumulator ? run_accumulator(o, s, table)
             : rule == Rule::Areas     ? run_areas(o, s, table)
                                       : run_roll_frequency(o, *sys, table);
  std::vector<std::pair<std::string, json>> rows;
  flatten(out, "", rows);
  json units = json::object();
  const std::string vary_unit = rule == Rule::RollFrequency ? varied_unit(o, s) : "";
  for (const auto& row : rows)
    if (row.first != "parameter") units[row.first] = result_unit(leaf_key(row.first), vary_unit);
  out["units"] = units;
  write_outputs({{o.json_out, o.json_out.empty() ? "" : dump_json(out) + "\n"},
                 {o.csv_out, o.csv_out.empty() ? "" : result_csv(rows, units)}});
  return 0;
}

// --json, --csv and --quiet of every design rule.
void add_result_options(CLI::App* c, DesignOptions& o) {
  add_json_option(c, o.json_out, "Write the result as JSON to FILE (with its units)");
  c->add_option("--csv", o.csv_out, "Write the result as CSV to FILE (quantity,value,unit)");
  c->add_flag("--quiet", o.quiet, "Do not print the result");
}

void add_accumulator(CLI::App* design, DesignOptions& o) {
  CLI::App* c =
      design->add_subcommand("accumulator", "Capacity, volume- and capacity-change ratios, gas-volume rule");
  c->add_option("SYSTEM", o.system, "System whose netlist gives P_P, V_P, P_W, gamma and the cylinders");
  o.pp_option = c->add_option("--precharge-pressure", o.precharge_pressure,
                              "P_P [Pa], or with a unit: 35bar (absolute, as the netlist's)");
  o.vp_option = c->add_option("--precharge-volume", o.precharge_volume, "V_P [m^3], or with a unit: 3L");
  o.pw_option =
      c->add_option("--working-pressure", o.working_pressure, "P_W [Pa], or with a unit: 50bar (absolute)");
  o.gamma_option = c->add_option("--gamma", o.gamma, "Polytropic index (default 1.4)");
  c->add_option("--roll-angle-deg", o.roll_angle,
                "Body roll angle for the gas-volume rule [deg, or with a unit: 0.03rad] (default 2)");
  c->add_flag("--table", o.table,
              "Also print the capacity over P_W and V_P (Fig. 7) and eta_C over eta_V (Fig. 8)");
  add_set_option(c, o.sets);
  add_result_options(c, o);
}

void add_areas(CLI::App* design, DesignOptions& o) {
  CLI::App* c = design->add_subcommand(
      "areas", "Piston-area ratio rules: no added bounce stiffness, pitch and roll factors");
  c->add_option("SYSTEM", o.system, "System giving the strut geometry a_f, b_m, b_r, l_f, l_m, l_r");
  c->add_option("--lambda", o.lambda, "lambda = S_iB/S_iT of the middle and rear cylinders")->required();
  c->add_option("--mu", o.mu, "mu = S_iT/S_fT, rear to front top areas")->required();
  c->add_option("--a-f", o.a_f, "CG to front struts [m, or with a unit: 3400mm]");
  c->add_option("--b-m", o.b_m, "CG to middle struts [m]");
  c->add_option("--b-r", o.b_r, "CG to rear struts [m]");
  c->add_option("--l-f", o.l_f, "front strut half spacing [m]");
  c->add_option("--l-m", o.l_m, "middle strut half spacing [m]");
  c->add_option("--l-r", o.l_r, "rear strut half spacing [m]");
  c->add_flag("--table", o.table, "Also print the rules over lambda in 0.5..2 (Fig. 9-12)");
  add_result_options(c, o);
}

void add_roll_frequency(CLI::App* design, DesignOptions& o) {
  CLI::App* c = design->add_subcommand("roll-frequency",
                                       "Find a parameter (default V_P) for a target body roll frequency");
  c->add_option("SYSTEM", o.system, "System with the HIS netlist")->required();
  c->add_option("--target-hz", o.target_hz,
                "Target undamped body roll frequency [Hz] (default 2.735, the paper's)");
  c->add_option("--vary", o.vary, "Named parameter to vary (default V_P)");
  c->add_option("--range", o.range,
                "Search range LOWER:UPPER (default value/30 : value*30); with units when the parameter "
                "has one: 1L:5L");
  c->add_option("--roll-angle-deg", o.roll_angle,
                "Body roll angle for the gas-volume rule [deg, or with a unit: 0.03rad] (default 2)");
  add_set_option(c, o.sets);
  add_result_options(c, o);
}

}  // namespace

void add_design_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<DesignOptions>();
  CLI::App* design = app.add_subcommand(
      "design", "HIS design rules: accumulator capacity, piston-area ratios, roll frequency");
  design->require_subcommand(1);
  add_accumulator(design, *o);
  add_areas(design, *o);
  add_roll_frequency(design, *o);
  const auto acc = design->get_subcommand("accumulator"), areas = design->get_subcommand("areas");
  commands.add(design, [o, acc, areas] {
    return run(*o, acc->parsed() ? Rule::Accumulator : areas->parsed() ? Rule::Areas : Rule::RollFrequency);
  });
}

}  // namespace hydronet::cli
