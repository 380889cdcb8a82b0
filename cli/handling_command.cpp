// hydronet handling SYSTEM [--compare OTHER]: the steady-state handling of a
// system (core/analysis/handling.hpp): roll gradient, the roll moment each
// axle reacts, the lateral load transfer ratio per axle against a_y, the
// first wheel lift and the static rollover threshold, two systems side by side.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <hydronet/analysis/handling.hpp>
#include <hydronet/base/constants.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct HandlingCliOptions {
  std::string file, compare, json_out, csv_out, plot_dir;
  std::vector<std::string> sets;
  double ay_max_g = 1.0;
  int points = 21;
  bool no_p_delta = false, quiet = false;
};

constexpr double kDegPerRad = 180.0 / M_PI;

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// a_y in g, or "none" (infinite: no tyre unloads / the stiffness never fails).
std::string in_g(double ay) {
  if (!std::isfinite(ay)) return "none";
  char b[32];
  std::snprintf(b, sizeof b, "%.4f", ay / standard_gravity);
  return b;
}

void print_results(const std::vector<HandlingResult>& rs, bool p_delta) {
  std::printf(
      "# steady-state handling (a_y positive to the left; static circuit stiffness at 1e-6 Hz; "
      "P-delta %s)\n",
      p_delta ? "on" : "off");
  std::printf("%-34s", "quantity");
  for (const auto& r : rs) std::printf(" %18s", stem(r.file).c_str());
  std::printf("  unit\n");
  auto row = [&](const std::string& name, const std::string& unit, auto value) {
    std::printf("%-34s", name.c_str());
    for (const auto& r : rs) std::printf(" %18s", value(r).c_str());
    std::printf("  %s\n", unit.c_str());
  };
  auto num = [](double v, const char* fmt) {
    char b[32];
    std::snprintf(b, sizeof b, fmt, v);
    return std::string(b);
  };
  row("weight", "N", [&](const HandlingResult& r) { return num(r.weight, "%.1f"); });
  row("roll gradient", "deg/g",
      [&](const HandlingResult& r) { return num(r.roll_gradient * standard_gravity * kDegPerRad, "%.4f"); });
  for (std::size_t i = 0; i < rs.front().axles.size(); ++i)
    row("roll moment share " + rs.front().axles[i], "1", [&](const HandlingResult& r) {
      return i < r.roll_share.size() ? num(r.roll_share[i], "%.4f") : std::string("-");
    });
  row("first wheel lift", "g", [&](const HandlingResult& r) { return in_g(r.first_lift_ay); });
  row("first wheel to lift", "",
      [&](const HandlingResult& r) { return r.lifts.empty() ? std::string("-") : r.lifts.front().tyre; });
  row("static rollover threshold", "g", [&](const HandlingResult& r) { return in_g(r.rollover_ay); });
  row("circuit static convergence", "1",
      [&](const HandlingResult& r) { return num(r.circuit_convergence, "%.2e"); });
  for (const auto& r : rs) {
    std::printf("\n# %s: tyres in the order they lift:", stem(r.file).c_str());
    for (const auto& l : r.lifts) std::printf(" %s at %s g;", l.tyre.c_str(), in_g(l.ay).c_str());
    std::printf("\n");
  }
  std::printf(
      "\n# lateral load transfer ratio (N_right - N_left) / (N_right + N_left) per axle; body roll [deg]\n");
  std::printf("%8s", "ay [g]");
  for (const auto& r : rs) {
    for (const auto& a : r.axles) std::printf(" %26s", (stem(r.file) + ":" + a).substr(0, 26).c_str());
    std::printf(" %26s", (stem(r.file) + ":roll").substr(0, 26).c_str());
  }
  std::printf("\n");
  for (std::size_t k = 0; k < rs.front().ay.size(); ++k) {
    std::printf("%8.4f", rs.front().ay[k] / standard_gravity);
    for (const auto& r : rs) {
      for (const auto& l : r.lltr) std::printf(" %26.6f", table_value(l[k]));
      std::printf(" %26.6f", table_value(r.roll[k] * kDegPerRad));
    }
    std::printf("\n");
  }
}

nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json to_json(const std::vector<HandlingResult>& rs, bool p_delta) {
  nlohmann::json out;
  out["p_delta"] = p_delta;
  out["units"] = {
      {"ay", "m s^-2"}, {"roll_gradient", "deg/g"}, {"roll", "deg"}, {"weight", "N"}, {"tyre_load", "N"}};
  for (const auto& r : rs) {
    nlohmann::json j;
    j["file"] = r.file;
    j["weight"] = r.weight;
    j["roll_gradient"] = r.roll_gradient * standard_gravity * kDegPerRad;
    nlohmann::json share = nlohmann::json::object(), lltr = nlohmann::json::object();
    for (std::size_t i = 0; i < r.axles.size(); ++i) {
      share[r.axles[i]] = r.roll_share[i];
      nlohmann::json col = nlohmann::json::array();
      for (double v : r.lltr[i]) col.push_back(finite_or_null(v));
      lltr[r.axles[i]] = col;
    }
    j["roll_moment_share"] = share;
    j["first_lift_ay"] = finite_or_null(r.first_lift_ay);
    j["rollover_ay"] = finite_or_null(r.rollover_ay);
    nlohmann::json lifts = nlohmann::json::array();
    for (const auto& l : r.lifts) lifts.push_back({{"tyre", l.tyre}, {"ay", l.ay}});
    j["lifts"] = lifts;
    j["circuit_convergence"] = r.circuit_convergence;
    nlohmann::json roll = nlohmann::json::array();
    for (double v : r.roll) roll.push_back(finite_or_null(v * kDegPerRad));
    nlohmann::json loads = nlohmann::json::object();
    for (std::size_t t = 0; t < r.tyres.size(); ++t) {
      nlohmann::json col = nlohmann::json::array();
      for (double v : r.tyre_load[t]) col.push_back(finite_or_null(v));
      loads[r.tyres[t]] = col;
    }
    j["table"] = {{"ay", r.ay}, {"lltr", lltr}, {"roll", roll}, {"tyre_load", loads}};
    out["systems"].push_back(j);
  }
  return out;
}

std::string to_csv(const std::vector<HandlingResult>& rs) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "ay_m_s2";
  for (const auto& r : rs) {
    for (const auto& a : r.axles) csv << ',' << stem(r.file) << ":lltr." << a;
    csv << ',' << stem(r.file) << ":roll_deg";
  }
  csv << '\n';
  for (std::size_t k = 0; k < rs.front().ay.size(); ++k) {
    csv << rs.front().ay[k];
    for (const auto& r : rs) {
      for (const auto& l : r.lltr) csv << ',' << l[k];
      csv << ',' << r.roll[k] * kDegPerRad;
    }
    csv << '\n';
  }
  return csv.str();
}

int run(const HandlingCliOptions& o) {
  const std::string plot_data =
      o.plot_dir.empty() ? "" : (std::filesystem::path(o.plot_dir) / "handling.json").string();
  const bool table =
      prepare_outputs({{"--json", o.json_out}, {"--csv", o.csv_out}, {"--plot", plot_data}}, o.quiet);
  HandlingOptions opts;
  opts.p_delta = !o.no_p_delta;
  opts.ay_max = o.ay_max_g * standard_gravity;
  opts.table_points = o.points;
  std::vector<HandlingResult> rs;
  for (const std::string& f : {o.file, o.compare}) {
    if (f.empty()) continue;
    const System sys = load_system(f, o.sets);
    const SystemModel model = sys.build(default_registry(), SystemBuildOptions::frequency_domain());
    solve_all(f, [&] { rs.push_back(handling(model, opts)); });
  }
  if (table) print_results(rs, opts.p_delta);
  const std::string json_text = dump_json(to_json(rs, opts.p_delta), 1) + "\n";
  write_outputs(
      {{o.json_out, o.json_out.empty() ? "" : json_text}, {o.csv_out, o.csv_out.empty() ? "" : to_csv(rs)}});
  if (!o.plot_dir.empty()) {
    make_output_dir(o.plot_dir, "--plot");
    write_outputs({{plot_data, json_text}});
    const std::vector<std::string> args{python_interpreter(), tool_path("plot_handling.py"), plot_data,
                                        o.plot_dir};
    if (run_program(args, /*quiet=*/true) != 0)
      throw InputError("--plot " + o.plot_dir + ": the plotting script failed (" + args[1] +
                       "); is python3-matplotlib installed? (tools/setup.sh)");
  }
  return 0;
}

}  // namespace

void add_handling_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<HandlingCliOptions>();
  CLI::App* cmd = app.add_subcommand("handling",
                                     "Steady-state handling: roll gradient, roll moment per axle, load "
                                     "transfer, wheel lift, rollover threshold");
  cmd->add_option("SYSTEM", o->file, "System (or vehicle) JSON file whose vehicle has a \"lateral\" block")
      ->required();
  cmd->add_option("--compare", o->compare, "A second system, printed beside the first (e.g. TUCS vs THIS)");
  cmd->add_option("--ay-max", o->ay_max_g, "End of the load-transfer table [g] (default 1)")
      ->check(CLI::Range(1e-3, 100.0));
  cmd->add_option("--points", o->points, "Rows of the load-transfer table (default 21)")
      ->check(CLI::Range(2, 10001));
  cmd->add_flag("--no-p-delta", o->no_p_delta,
                "Leave out the gravity stiffness of the rolled masses (as the transient does)");
  add_set_option(cmd, o->sets);
  add_json_option(cmd, o->json_out, "Write the results as JSON to FILE");
  cmd->add_option("--csv", o->csv_out, "Write the load-transfer table as CSV to FILE");
  cmd->add_option("--plot", o->plot_dir, "Plot load transfer and roll against a_y (PNG and SVG) into DIR");
  cmd->add_flag("--quiet", o->quiet, "Do not print the table");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
