#include "cli/commands.hpp"
#include "cli/cli_util.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <utility>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist.hpp>
#include <hydronet/network/reference_docs.hpp>
#include <hydronet/vehicle/vehicle.hpp>

namespace hydronet::cli {

using nlohmann::json;

Commands::Commands(CLI::App& app) {
  impedance_ = app.add_subcommand("impedance", "Port impedance matrix Z(f) of a netlist (p = Z q)");
  impedance_->add_option("NETLIST", netlist_, "Netlist JSON file")->required();
  impedance_->add_option("--ports", ports_, "Port nodes N1,N2,...")->required();
  add_frequency_options(impedance_, freq_);
  impedance_->add_option("--set", sets_, "Override a named parameter NAME=VALUE (repeatable)");
  impedance_->add_option("--json", json_out_, "Write results as JSON to FILE");
  impedance_->add_option("--csv", csv_out_, "Write results as CSV to FILE");
  impedance_->add_flag("--quiet", quiet_, "Do not print the table");

  transfer_ =
      app.add_subcommand("transfer", "Pressure transfer ratios p_to/p_from for a flow injected at --from");
  transfer_->add_option("NETLIST", netlist_, "Netlist JSON file")->required();
  transfer_->add_option("--from", from_, "Node where the flow is injected")->required();
  transfer_->add_option("--to", to_, "Nodes N1,N2,... whose pressure is compared")->required();
  add_frequency_options(transfer_, freq_);
  transfer_->add_option("--set", sets_, "Override a named parameter NAME=VALUE (repeatable)");
  transfer_->add_option("--json", json_out_, "Write results as JSON to FILE");
  transfer_->add_flag("--quiet", quiet_, "Do not print the table");

  check_ = app.add_subcommand("check", "Validate a netlist and summarise it");
  check_->add_option("NETLIST", netlist_, "Netlist JSON file")->required();
  check_->add_option("--set", sets_, "Override a named parameter NAME=VALUE (repeatable)");

  components_ = app.add_subcommand("components", "List component types, or print the generated reference");
  auto* md = components_->add_flag("--markdown", markdown_, "Print docs/components.md");
  auto* sc = components_->add_flag("--schema", schema_, "Print docs/netlist.schema.json");
  auto* vs = components_->add_flag("--vehicle-schema", "Print docs/vehicle.schema.json");
  auto* ss = components_->add_flag("--system-schema", "Print docs/system.schema.json");
  md->excludes(sc)->excludes(vs)->excludes(ss);
  sc->excludes(vs)->excludes(ss);
  vs->excludes(ss);
  add_system_commands(app);
  add_design_commands(app);
  add_response_command(app);
  add_regress_command(app);
  add_sweep_commands(app, sweep_commands_, distribution_);
}

int Commands::run() {
  if (*impedance_) return run_impedance();
  if (*transfer_) return run_transfer();
  if (*check_) return run_check();
  if (*components_) return run_components();
  if (*modes_) return run_modes();
  if (*frf_) return run_frf();
  if (*stiffness_) return run_stiffness();
  if (*design_) return run_design();
  if (*response_) return run_response();
  if (*regress_) return run_regress();
  return sweep_commands_.run_parsed();  // 2 when none was given
}

int Commands::run_impedance() {
  const Netlist nl = load_with_overrides(netlist_, sets_);
  const std::vector<double> freqs = frequencies(freq_);
  const Network net = nl.build(default_registry());
  const std::vector<std::string> ports = split_list(ports_);
  PortImpedance pz(net, ports);

  // Solve everything first: a failure leaves no output file behind.
  std::vector<Eigen::MatrixXcd> z(freqs.size());
  solve_all(netlist_, [&] {
    for (std::size_t k = 0; k < freqs.size(); ++k) pz.compute(cplx(0.0, 2.0 * M_PI * freqs[k]), z[k]);
  });

  const int np = pz.num_ports();
  std::string json_text, csv_text;
  if (!quiet_) {
    std::printf("# port impedance of %s (p = Z q, q injected into the network)\n", netlist_.c_str());
    std::printf("%14s %-12s %-12s %16s %16s %16s %10s\n", "f [Hz]", "port i", "port j", "Re Z [Pa s/m^3]",
                "Im Z [Pa s/m^3]", "|Z| [Pa s/m^3]", "arg [deg]");
    for (std::size_t k = 0; k < freqs.size(); ++k)
      for (int i = 0; i < np; ++i)
        for (int j = 0; j < np; ++j) {
          const cplx v = z[k](i, j);
          std::printf("%14.6g %-12s %-12s %16.8e %16.8e %16.8e %10.4f\n", freqs[k], ports[i].c_str(),
                      ports[j].c_str(), v.real(), v.imag(), std::abs(v), phase_deg(v));
        }
  }
  if (!json_out_.empty()) {
    json out;
    out["netlist"] = netlist_;
    out["parameters"] = parameters_json(nl);
    out["units"] = {{"frequencies_hz", "Hz"}, {"impedance", "Pa s m^-3"}};
    out["frequencies_hz"] = freqs;
    out["ports"] = ports;
    json imp = json::array();
    for (const auto& zk : z) {
      json m = json::array();
      for (int i = 0; i < np; ++i) {
        json row = json::array();
        for (int j = 0; j < np; ++j) row.push_back(cplx_json(zk(i, j)));
        m.push_back(row);
      }
      imp.push_back(m);
    }
    out["impedance"] = imp;
    json_text = out.dump() + "\n";
  }
  if (!csv_out_.empty()) {
    std::ostringstream csv;
    csv.precision(17);
    csv << "frequency_hz,port_i,port_j,re_pa_s_per_m3,im_pa_s_per_m3\n";
    for (std::size_t k = 0; k < freqs.size(); ++k)
      for (int i = 0; i < np; ++i)
        for (int j = 0; j < np; ++j)
          csv << freqs[k] << ',' << ports[i] << ',' << ports[j] << ',' << z[k](i, j).real() << ','
              << z[k](i, j).imag() << '\n';
    csv_text = csv.str();
  }
  write_outputs({{json_out_, json_text}, {csv_out_, csv_text}});
  return 0;
}

int Commands::run_transfer() {
  const Netlist nl = load_with_overrides(netlist_, sets_);
  const std::vector<double> freqs = frequencies(freq_);
  const Network net = nl.build(default_registry());
  const std::vector<std::string> to = split_list(to_);
  TransferRatio tr(net, from_, to);
  std::vector<Eigen::VectorXcd> h(freqs.size());
  solve_all(netlist_, [&] {
    for (std::size_t k = 0; k < freqs.size(); ++k) tr.compute(cplx(0.0, 2.0 * M_PI * freqs[k]), h[k]);
  });
  if (!quiet_) {
    std::printf("# pressure transfer p_to/p_from, flow injected at %s\n", from_.c_str());
    std::printf("%14s %-12s %16s %16s %16s %10s\n", "f [Hz]", "to", "Re H", "Im H", "|H|", "arg [deg]");
    for (std::size_t k = 0; k < freqs.size(); ++k)
      for (std::size_t i = 0; i < to.size(); ++i) {
        const cplx v = h[k][i];
        std::printf("%14.6g %-12s %16.8e %16.8e %16.8e %10.4f\n", freqs[k], to[i].c_str(), v.real(), v.imag(),
                    std::abs(v), phase_deg(v));
      }
  }
  if (!json_out_.empty()) {
    json out;
    out["netlist"] = netlist_;
    out["parameters"] = parameters_json(nl);
    out["frequencies_hz"] = freqs;
    out["from"] = from_;
    out["to"] = to;
    json t = json::array();
    for (const auto& hk : h) {
      json row = json::array();
      for (Eigen::Index i = 0; i < hk.size(); ++i) row.push_back(cplx_json(hk[i]));
      t.push_back(row);
    }
    out["transfer"] = t;
    write_file_atomic(json_out_, out.dump() + "\n");
  }
  return 0;
}

int Commands::run_check() {
  const Netlist nl = load_with_overrides(netlist_, sets_);
  const Network net = nl.build(default_registry());
  const Fluid fluid = nl.fluid();
  std::map<std::string, int> by_type;
  for (const auto& c : net.components()) ++by_type[c->type()];
  // Nodes touched by one port only: legal (a blocked line end, an injection
  // point) but worth a look, since a misspelt node name also looks like this.
  std::map<std::string, int> uses;
  for (const auto& e : nl.components())
    if (e.json.contains("ports"))
      for (auto it = e.json["ports"].begin(); it != e.json["ports"].end(); ++it)
        if (it->is_string()) ++uses[it->get<std::string>()];
  std::printf("%s: OK\n", netlist_.c_str());
  if (!nl.description().empty()) std::printf("  %s\n", nl.description().c_str());
  std::printf("  components: %zu (", net.components().size());
  bool first = true;
  for (const auto& kv : by_type) {
    std::printf("%s%d %s", first ? "" : ", ", kv.second, kv.first.c_str());
    first = false;
  }
  std::printf(")\n  nodes: %zu plus tank; unknowns: %d; matrix non-zeros: %d\n", net.node_names().size(),
              net.size(), net.pattern().nnz());
  std::printf("  fluid: rho = %g kg/m^3, nu = %g m^2/s, beta_e = %g Pa\n", fluid.density,
              fluid.kinematic_viscosity, fluid.effective_bulk_modulus());
  if (!nl.parameters().empty()) {
    std::printf("  parameters:\n");
    for (const auto& kv : nl.parameters())
      std::printf("    %-16s = %-14s%s%s\n", kv.first.c_str(), format_number(kv.second.value).c_str(),
                  kv.second.overridden ? " (--set)" : "",
                  kv.second.doc.empty() ? "" : ("  " + kv.second.doc).c_str());
  }
  for (const auto& kv : uses)
    if (kv.second == 1 && kv.first != kTankNode)
      std::printf("  note: node '%s' has a single connection (a closed end or an injection point)\n",
                  kv.first.c_str());
  return 0;
}

int Commands::run_components() {
  const Registry& reg = default_registry();
  if (markdown_) {
    std::cout << components_markdown(reg);
    return 0;
  }
  if (schema_) {
    std::cout << netlist_schema(reg).dump(2) << "\n";
    return 0;
  }
  if (components_->count("--vehicle-schema")) {
    std::cout << vehicle_schema().dump(2) << "\n";
    return 0;
  }
  if (components_->count("--system-schema")) {
    std::cout << system_schema().dump(2) << "\n";
    return 0;
  }
  for (const auto& kv : reg.types()) std::printf("%-16s %s\n", kv.first.c_str(), kv.second.summary.c_str());
  return 0;
}

}  // namespace hydronet::cli
