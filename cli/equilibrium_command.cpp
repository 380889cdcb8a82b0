// hydronet equilibrium SYSTEM: the static equilibrium under gravity with the circuit.
#include <cstdio>
#include <sstream>

#include <hydronet/analysis/equilibrium.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct EquilibriumCliOptions {
  std::string system, json_out, csv_out;
  std::vector<std::string> sets;
  bool quiet = false;
};

void print_table(const std::string& file, const Equilibrium& eq) {
  if (eq.accumulators.empty())
    std::printf("# static equilibrium of %s under gravity (no accumulator: one linear solve)\n",
                file.c_str());
  else
    std::printf("# static equilibrium of %s under gravity (%d secant pass%s on the gas law)\n", file.c_str(),
                eq.iterations, eq.iterations == 1 ? "" : "es");
  std::printf(
      "# from the reference state: springs and tyres unloaded, the circuit charged to its accumulators' "
      "working_pressure\n");
  std::printf("%-24s %16s\n", "DOF", "value [m, rad]");
  for (const auto& d : eq.dofs) std::printf("%-24s %16.6e\n", d.name.c_str(), table_value(d.value));
  if (!eq.struts.empty()) {
    std::printf("\n%-16s %-16s %16s %16s %16s\n", "strut", "node", "compression [m]", "force [N]",
                "preload [N]");
    for (const auto& s : eq.struts)
      std::printf("%-16s %-16s %16.6e %16.6e %16.6e\n", s.name.c_str(), s.node.empty() ? "-" : s.node.c_str(),
                  table_value(s.compression), table_value(s.force), table_value(s.preload));
  }
  double total = 0;
  std::printf("\n%-24s %16s\n", "tyre", "load [N]");
  for (const auto& t : eq.tyres) {
    std::printf("%-24s %16.6e\n", t.name.c_str(), table_value(t.load));
    total += t.load;
  }
  std::printf("%-24s %16.6e\n", "(sum: the weight)", table_value(total));
  if (!eq.accumulators.empty()) {
    std::printf("\n%-20s %-16s %6s %16s %16s %16s\n", "accumulator", "node", "island", "charge [Pa]",
                "pressure [Pa]", "gas volume [m^3]");
    for (const auto& a : eq.accumulators)
      std::printf("%-20s %-16s %6d %16.6e %16.6e %16.6e\n", a.name.c_str(), a.node.c_str(), a.island,
                  table_value(a.charge_pressure), table_value(a.pressure), table_value(a.gas_volume));
  }
  if (!eq.nodes.empty()) {
    std::printf("\n%-24s %6s %16s %16s\n", "node", "island", "charge [Pa]", "pressure [Pa]");
    for (const auto& n : eq.nodes)
      std::printf("%-24s %6d %16.6e %16.6e\n", n.name.c_str(), n.island, table_value(n.charge),
                  table_value(n.pressure));
  }
}

nlohmann::json equilibrium_json(const std::string& file, const Equilibrium& eq) {
  nlohmann::json out;
  out["system"] = file;
  out["iterations"] = eq.iterations;
  out["converged"] = eq.converged;
  nlohmann::json dofs = nlohmann::json::object();
  for (const auto& d : eq.dofs) dofs[d.name] = d.value;
  out["dofs"] = dofs;
  out["struts"] = nlohmann::json::array();
  for (const auto& s : eq.struts)
    out["struts"].push_back({{"name", s.name},
                             {"node", s.node},
                             {"compression", s.compression},
                             {"force", s.force},
                             {"preload", s.preload}});
  nlohmann::json tyres = nlohmann::json::object();
  for (const auto& t : eq.tyres) tyres[t.name] = t.load;
  out["tyre_loads"] = tyres;
  out["accumulators"] = nlohmann::json::array();
  for (const auto& a : eq.accumulators)
    out["accumulators"].push_back({{"name", a.name},
                                   {"node", a.node},
                                   {"island", a.island},
                                   {"charge_pressure", a.charge_pressure},
                                   {"pressure", a.pressure},
                                   {"gas_volume", a.gas_volume},
                                   {"charge_gas_volume", a.charge_gas_volume}});
  out["nodes"] = nlohmann::json::array();
  for (const auto& n : eq.nodes)
    out["nodes"].push_back(
        {{"name", n.name}, {"island", n.island}, {"charge", n.charge}, {"pressure", n.pressure}});
  out["units"] = {{"dofs", "m or rad"}, {"compression", "m"},          {"force", "N"},
                  {"tyre_loads", "N"},  {"pressure", "Pa (absolute)"}, {"gas_volume", "m^3"}};
  return out;
}

std::string equilibrium_csv(const Equilibrium& eq) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "kind,name,quantity,value,unit\n";
  for (const auto& d : eq.dofs)
    csv << "dof," << d.name << ",displacement," << table_value(d.value) << ",m or rad\n";
  for (const auto& s : eq.struts) {
    csv << "strut," << s.name << ",compression," << table_value(s.compression) << ",m\n";
    csv << "strut," << s.name << ",force," << table_value(s.force) << ",N\n";
    csv << "strut," << s.name << ",preload," << table_value(s.preload) << ",N\n";
  }
  for (const auto& t : eq.tyres) csv << "tyre," << t.name << ",load," << table_value(t.load) << ",N\n";
  for (const auto& a : eq.accumulators) {
    csv << "accumulator," << a.name << ",pressure," << table_value(a.pressure) << ",Pa\n";
    csv << "accumulator," << a.name << ",gas_volume," << table_value(a.gas_volume) << ",m^3\n";
  }
  for (const auto& n : eq.nodes)
    csv << "node," << n.name << ",pressure," << table_value(n.pressure) << ",Pa\n";
  return csv.str();
}

int run(const EquilibriumCliOptions& o) {
  const bool table = prepare_outputs({{"--json", o.json_out}, {"--csv", o.csv_out}}, o.quiet);
  const System sys = load_system(o.system, o.sets);
  Equilibrium eq;
  solve_all(o.system, [&] { eq = static_equilibrium(sys, default_registry()); });
  if (table) print_table(o.system, eq);
  const std::string json_text = o.json_out.empty() ? "" : dump_json(equilibrium_json(o.system, eq)) + "\n";
  const std::string csv_text = o.csv_out.empty() ? "" : equilibrium_csv(eq);
  write_outputs({{o.json_out, json_text}, {o.csv_out, csv_text}});
  return 0;
}

}  // namespace

void add_equilibrium_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<EquilibriumCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "equilibrium",
      "Static equilibrium under gravity with the circuit: DOFs, strut compressions and forces, tyre loads, "
      "accumulator and node pressures (the gas law exact)");
  cmd->add_option("SYSTEM", o->system, "System JSON file (or a vehicle file)")->required();
  add_set_option(cmd, o->sets);
  add_json_option(cmd, o->json_out, "Write the equilibrium as JSON to FILE");
  cmd->add_option("--csv", o->csv_out,
                  "Write the equilibrium as CSV to FILE (kind,name,quantity,value,unit)");
  cmd->add_flag("--quiet", o->quiet, "Do not print the tables");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
