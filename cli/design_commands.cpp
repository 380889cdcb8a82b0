// hydronet design accumulator | areas | roll-frequency: the HIS design rules
// of Ding et al. (2016) sec. 5.2-5.3 (core/design.hpp).
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <hydronet/analysis/design.hpp>
#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/system.hpp>
#include "cli/cli_util.hpp"
#include "cli/commands.hpp"

namespace hydronet::cli {

using nlohmann::json;

namespace {
constexpr double kDeg = M_PI / 180.0;

double param_or(const System* sys, const std::string& name, double given, double fallback, bool required) {
  if (given > 0) return given;
  if (sys && sys->netlist() && sys->netlist()->parameters().count(name))
    return sys->netlist()->parameters().at(name).value;
  if (required) {
    const std::string option = name == "P_P"   ? "--precharge-pressure"
                               : name == "V_P" ? "--precharge-volume"
                               : name == "P_W" ? "--working-pressure"
                                               : "--gamma";
    throw InputError("give " + option + " (or a SYSTEM whose netlist defines " + name + ")");
  }
  return fallback;
}
}  // namespace

void Commands::add_design_commands(CLI::App& app) {
  DesignOptions& o = design_opts_;
  design_ = app.add_subcommand("design",
                               "HIS design rules: accumulator capacity, piston-area ratios, roll frequency");
  design_->require_subcommand(1);

  design_acc_ =
      design_->add_subcommand("accumulator", "Capacity, volume- and capacity-change ratios, gas-volume rule");
  design_acc_->add_option("SYSTEM", system_,
                          "System whose netlist gives P_P, V_P, P_W, gamma and the cylinders");
  design_acc_->add_option("--precharge-pressure", o.precharge_pressure, "P_P [Pa]");
  design_acc_->add_option("--precharge-volume", o.precharge_volume, "V_P [m^3]");
  design_acc_->add_option("--working-pressure", o.working_pressure, "P_W [Pa]");
  design_acc_->add_option("--gamma", o.gamma, "Polytropic index (default 1.4)");
  design_acc_->add_option("--roll-angle-deg", o.roll_angle_deg,
                          "Body roll angle for the gas-volume rule [deg] (default 2)");
  design_acc_->add_flag("--table", o.table,
                        "Also print the capacity over P_W and V_P (Fig. 7) and eta_C over eta_V (Fig. 8)");
  design_acc_->add_option("--set", sets_, "Override a named parameter NAME=VALUE (repeatable)");
  design_acc_->add_option("--json", json_out_, "Write results as JSON to FILE");

  design_areas_ = design_->add_subcommand(
      "areas", "Piston-area ratio rules: no added bounce stiffness, pitch and roll factors");
  design_areas_->add_option("SYSTEM", system_,
                            "System giving the strut geometry a_f, b_m, b_r, l_f, l_m, l_r");
  design_areas_->add_option("--lambda", o.lambda, "lambda = S_iB/S_iT of the middle and rear cylinders")
      ->required();
  design_areas_->add_option("--mu", o.mu, "mu = S_iT/S_fT, rear to front top areas")->required();
  design_areas_->add_option("--a-f", o.a_f, "CG to front struts [m]");
  design_areas_->add_option("--b-m", o.b_m, "CG to middle struts [m]");
  design_areas_->add_option("--b-r", o.b_r, "CG to rear struts [m]");
  design_areas_->add_option("--l-f", o.l_f, "front strut half spacing [m]");
  design_areas_->add_option("--l-m", o.l_m, "middle strut half spacing [m]");
  design_areas_->add_option("--l-r", o.l_r, "rear strut half spacing [m]");
  design_areas_->add_flag("--table", o.table, "Also print the rules over lambda in 0.5..2 (Fig. 9-12)");
  design_areas_->add_option("--json", json_out_, "Write results as JSON to FILE");

  design_roll_ = design_->add_subcommand("roll-frequency",
                                         "Find a parameter (default V_P) for a target body roll frequency");
  design_roll_->add_option("SYSTEM", system_, "System with the HIS netlist")->required();
  design_roll_->add_option("--target-hz", o.target_hz,
                           "Target undamped body roll frequency [Hz] (default 2.735, the paper's)");
  design_roll_->add_option("--vary", o.vary, "Named parameter to vary (default V_P)");
  design_roll_->add_option("--range", o.range, "Search range LOWER:UPPER (default value/30 : value*30)");
  design_roll_->add_option("--roll-angle-deg", o.roll_angle_deg,
                           "Body roll angle for the gas-volume rule [deg] (default 2)");
  design_roll_->add_option("--set", sets_, "Override a named parameter NAME=VALUE (repeatable)");
  design_roll_->add_option("--json", json_out_, "Write results as JSON to FILE");
}

int Commands::run_design() {
  DesignOptions& o = design_opts_;
  const Registry& reg = default_registry();
  std::optional<System> sys;
  if (!system_.empty()) {
    sys = System::load(system_);
    for (const auto& a : sets_) sys->set_from_string(a);
  }
  json out;
  if (*design_acc_) {
    const System* s = sys ? &*sys : nullptr;
    const double pp = param_or(s, "P_P", o.precharge_pressure, 0, true);
    const double vp = param_or(s, "V_P", o.precharge_volume, 0, true);
    const double pw = param_or(s, "P_W", o.working_pressure, 0, true);
    const double gamma = param_or(s, "gamma", o.gamma, 1.4, false);
    const AccumulatorDesign a = accumulator_design(pp, vp, pw, gamma);
    std::printf("accumulator: P_P = %g Pa, V_P = %g m^3, P_W = %g Pa, gamma = %g\n", pp, vp, pw, gamma);
    std::printf("  capacity C            = %.6e m^3/Pa (the paper prints -C)\n", a.capacity);
    std::printf("  gas volume V_W        = %.6e m^3\n", a.gas_volume);
    std::printf("  volume-change ratio   = %.2f %%\n", 100 * a.volume_change_ratio);
    std::printf("  capacity-change ratio = %.2f %%\n", 100 * a.capacity_change_ratio);
    out = {{"precharge_pressure", pp},
           {"precharge_volume", vp},
           {"working_pressure", pw},
           {"gamma", gamma},
           {"capacity", a.capacity},
           {"gas_volume", a.gas_volume},
           {"volume_change_ratio", a.volume_change_ratio},
           {"capacity_change_ratio", a.capacity_change_ratio}};
    if (s) {
      const GasVolumeCheck g = gas_volume_check(*s, reg, o.roll_angle_deg * kDeg);
      std::printf("  gas-volume rule at %g deg body roll: displaced %.4e m^3 of V_W %.4e m^3: %s\n",
                  o.roll_angle_deg, g.displaced_volume, g.gas_volume,
                  g.ok ? "OK" : "VIOLATED (the gas volume would reach zero)");
      std::printf("  largest body roll before the gas is used up: %.3f deg\n", g.max_roll_angle / kDeg);
      out["gas_volume_rule"] = {{"roll_angle_deg", o.roll_angle_deg},
                                {"displaced_volume", g.displaced_volume},
                                {"ok", g.ok},
                                {"max_roll_angle_deg", g.max_roll_angle / kDeg}};
    }
    if (o.table) {
      std::printf("\ncapacity C [m^3/Pa] over P_W (rows) and V_P (columns), P_P = %g Pa (Fig. 7)\n%12s", pp,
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
        std::printf("  eta_V = %4.0f %%   eta_C = %6.2f %%\n", 100 * ev, 100 * (1 - (1 - ev) * (1 - ev)));
    }
  } else if (*design_areas_) {
    double g[6] = {o.a_f, o.b_m, o.b_r, o.l_f, o.l_m, o.l_r};
    if (sys) {
      const SystemModel m = sys->build(reg);
      const WheelStations& ws = m.vehicle.wheel_stations;
      if (!ws.defined)
        throw InputError(system_ + ": the vehicle declares no wheel_stations (corners fl..rr)");
      const auto& st = m.vehicle.struts;
      const double from_sys[6] = {st[ws.struts[0]].x,           -st[ws.struts[2]].x,
                                  -st[ws.struts[4]].x,          std::abs(st[ws.struts[0]].y),
                                  std::abs(st[ws.struts[2]].y), std::abs(st[ws.struts[4]].y)};
      for (int i = 0; i < 6; ++i)
        if (g[i] == 0) g[i] = from_sys[i];
    }
    for (double v : g)
      if (!(v > 0))
        throw InputError("give the geometry --a-f --b-m --b-r --l-f --l-m --l-r (all > 0) or a SYSTEM");
    const AreaRatioDesign d = area_ratio_design(o.lambda, o.mu, g[0], g[1], g[2], g[3], g[4], g[5]);
    std::printf("area ratios: lambda = %g, mu = %g (a_f %g, b_m %g, b_r %g, l_f %g, l_m %g, l_r %g m)\n",
                o.lambda, o.mu, g[0], g[1], g[2], g[3], g[4], g[5]);
    std::printf("  no added bounce stiffness: lambda_f = 1 + 2 mu (1 - lambda) = %.6g\n", d.lambda_f);
    std::printf("  pitch factor K_pitch C/(2 S_fT^2) = %.6g m^2\n", d.pitch_factor);
    std::printf("  roll factor  K_roll  C/(2 S_fT^2) = %.6g m^2\n", d.roll_factor);
    out = {{"lambda", o.lambda},
           {"mu", o.mu},
           {"lambda_f", d.lambda_f},
           {"pitch_factor", d.pitch_factor},
           {"roll_factor", d.roll_factor}};
    if (o.table) {
      std::printf("\n%8s %10s %14s %14s   (mu = %g)\n", "lambda", "lambda_f", "pitch factor", "roll factor",
                  o.mu);
      for (double l : linear_grid(0.5, 2.0, 16)) {
        const AreaRatioDesign t = area_ratio_design(l, o.mu, g[0], g[1], g[2], g[3], g[4], g[5]);
        std::printf("%8.3f %10.4f %14.6g %14.6g\n", l, t.lambda_f, t.pitch_factor, t.roll_factor);
      }
    }
  } else if (*design_roll_) {
    const ParameterTable* table = sys->netlist() ? &sys->netlist()->parameters() : nullptr;
    if (!table || !table->count(o.vary))
      throw InputError(system_ + ": --vary " + o.vary + ": the netlist defines no such parameter");
    const double now = table->at(o.vary).value;
    double lo = now / 30, hi = now * 30;
    if (!o.range.empty()) {
      // Each side must be a whole number (the strings outlive the end pointers).
      const auto colon = o.range.find(':');
      const auto number = [](const std::string& text, double& v) {
        char* end = nullptr;
        v = std::strtod(text.c_str(), &end);
        return !text.empty() && end != text.c_str() && *end == '\0';
      };
      if (colon == std::string::npos || !number(o.range.substr(0, colon), lo) ||
          !number(o.range.substr(colon + 1), hi))
        throw InputError("--range " + o.range + ": expected LOWER:UPPER, e.g. 1e-4:1e-1");
    }
    const RollFrequencyDesign d =
        design_for_roll_frequency(*sys, reg, o.vary, o.target_hz, lo, hi, o.roll_angle_deg * kDeg);
    std::printf("target undamped body roll frequency %g Hz by %s in [%g, %g]\n", o.target_hz, o.vary.c_str(),
                lo, hi);
    std::printf("  %s = %g gives %g Hz at the lower bound, %s = %g gives %g Hz at the upper bound\n",
                o.vary.c_str(), lo, d.lower_frequency_hz, o.vary.c_str(), hi, d.upper_frequency_hz);
    std::printf("  %s: %s = %.6g -> %.4f Hz\n", d.reached ? "reached" : "NOT reachable in the range; nearest",
                o.vary.c_str(), d.value, d.roll_frequency_hz);
    std::printf(
        "  gas-volume rule at %g deg body roll: displaced %.4e m^3 of V_W %.4e m^3: %s (limit %.3f deg)\n",
        o.roll_angle_deg, d.gas.displaced_volume, d.gas.gas_volume, d.gas.ok ? "OK" : "VIOLATED",
        d.gas.max_roll_angle / kDeg);
    out = {{"parameter", o.vary},
           {"target_hz", o.target_hz},
           {"value", d.value},
           {"roll_frequency_hz", d.roll_frequency_hz},
           {"reached", d.reached},
           {"range", {lo, hi}},
           {"range_frequencies_hz", {d.lower_frequency_hz, d.upper_frequency_hz}},
           {"gas_volume_rule",
            {{"roll_angle_deg", o.roll_angle_deg},
             {"ok", d.gas.ok},
             {"displaced_volume", d.gas.displaced_volume},
             {"gas_volume", d.gas.gas_volume},
             {"max_roll_angle_deg", d.gas.max_roll_angle / kDeg}}}};
  }
  if (!json_out_.empty()) write_outputs({{json_out_, out.dump() + "\n"}});
  return 0;
}

}  // namespace hydronet::cli
