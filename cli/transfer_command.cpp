// hydronet transfer NETLIST --from N --to ...: pressure transfer ratios.
#include <cstdio>

#include <hydronet/analysis/results.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct TransferOptions {
  std::string netlist, from, to, json_out;
  std::vector<std::string> sets;
  FrequencyOptions freq;
  bool quiet = false;
};

void print_table(const TransferResult& r) {
  std::printf("# pressure transfer p_to/p_from, flow injected at %s\n", r.from.c_str());
  std::printf("%14s %-12s %16s %16s %16s %10s\n", "f [Hz]", "to", "Re H", "Im H", "|H|", "arg [deg]");
  for (std::size_t k = 0; k < r.frequencies_hz.size(); ++k)
    for (std::size_t i = 0; i < r.to.size(); ++i) {
      const cplx v = r.transfer[k][static_cast<Eigen::Index>(i)];
      std::printf("%14.6g %-12s %16.8e %16.8e %16.8e %10.4f\n", r.frequencies_hz[k], r.to[i].c_str(),
                  v.real(), v.imag(), std::abs(v), phase_deg(v));
    }
}

int run(const TransferOptions& o) {
  const Netlist nl = load_with_overrides(o.netlist, o.sets);
  const std::vector<double> freqs = frequencies(o.freq);
  const Network net = nl.build(default_registry());
  TransferResult r;
  solve_all(o.netlist, [&] { r = transfer_ratios(net, o.from, split_list(o.to), freqs); });
  if (!o.quiet) print_table(r);
  if (!o.json_out.empty()) {
    nlohmann::json out = to_json(r);
    out["netlist"] = o.netlist;
    out["parameters"] = parameters_json(nl);
    write_file_atomic(o.json_out, dump_json(out) + "\n");
  }
  return 0;
}

}  // namespace

void add_transfer_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<TransferOptions>();
  CLI::App* cmd =
      app.add_subcommand("transfer", "Pressure transfer ratios p_to/p_from for a flow injected at --from");
  cmd->add_option("NETLIST", o->netlist, "Netlist JSON file")->required();
  cmd->add_option("--from", o->from, "Node where the flow is injected")->required();
  cmd->add_option("--to", o->to, "Nodes N1,N2,... whose pressure is compared")->required();
  add_frequency_options(cmd, o->freq);
  add_set_option(cmd, o->sets);
  add_json_option(cmd, o->json_out);
  cmd->add_flag("--quiet", o->quiet, "Do not print the table");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
