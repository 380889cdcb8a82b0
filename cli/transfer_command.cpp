// hydronet transfer NETLIST --from N --to ...: pressure transfer ratios.
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <hydronet/analysis/results.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/base/parallel.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/frequency_plot.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct TransferOptions {
  std::string netlist, from, to, json_out, csv_out;
  std::vector<std::string> sets;
  FrequencyOptions freq;
  PlotOptions plot;
  bool quiet = false;
  int jobs = 1;  // threads over the frequencies; 0: every core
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

// frequency_hz,from,to,re,im (17 digits; H is dimensionless).
std::string transfer_csv(const TransferResult& r) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "frequency_hz,from,to,re,im\n";
  for (std::size_t k = 0; k < r.frequencies_hz.size(); ++k)
    for (std::size_t i = 0; i < r.to.size(); ++i) {
      const cplx v = r.transfer[k][static_cast<Eigen::Index>(i)];
      csv << r.frequencies_hz[k] << ',' << r.from << ',' << r.to[i] << ',' << v.real() << ',' << v.imag()
          << '\n';
    }
  return csv.str();
}

// A Bode figure per `to` node.
FrequencyPlot transfer_plot(const TransferResult& r, const std::string& netlist) {
  FrequencyPlot plot(r.frequencies_hz);
  const std::string file = std::filesystem::path(netlist).filename().string();
  for (std::size_t i = 0; i < r.to.size(); ++i) {
    ComplexSeries s{"p_" + r.to[i] + " / p_" + r.from, {}, false};
    for (const Eigen::VectorXcd& h : r.transfer) s.values.push_back(h[static_cast<Eigen::Index>(i)]);
    plot.add_complex(
        "transfer_" + r.from + "_to_" + r.to[i],
        "Pressure transfer p_" + r.to[i] + " / p_" + r.from + " (flow injected at " + r.from + ") of " + file,
        "H", "", {s});
  }
  return plot;
}

int run(const TransferOptions& o) {
  const bool table =
      prepare_outputs({{"--json", o.json_out},
                       {"--csv", o.csv_out},
                       {"--plot", o.plot.dir.empty() ? "" : FrequencyPlot::data_path(o.plot.dir)}},
                      o.quiet);
  const Netlist nl = load_with_overrides(o.netlist, o.sets);
  const std::vector<double> freqs = frequencies(o.freq);
  // Only the named nodes are solved for: lumped pipes stamp their exact condensed two-port.
  const Network net = nl.build(default_registry(), BuildOptions::port_analyses());
  TransferResult r;
  solve_all(o.netlist, [&] { r = transfer_ratios(net, o.from, split_list(o.to), freqs, o.jobs); });
  if (table) print_table(r);
  std::string json_text, csv_text;
  if (!o.json_out.empty()) {
    nlohmann::json out = to_json(r);
    out["netlist"] = o.netlist;
    out["parameters"] = parameters_json(nl);
    out["units"] = {{"frequencies_hz", "Hz"}, {"transfer", "1"}};
    json_text = dump_json(out) + "\n";
  }
  if (!o.csv_out.empty()) csv_text = transfer_csv(r);
  const FrequencyPlot plot = o.plot.dir.empty() ? FrequencyPlot({}) : transfer_plot(r, o.netlist);
  draw_and_write(&plot, o.plot, {{o.json_out, json_text}, {o.csv_out, csv_text}});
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
  cmd->add_option("--csv", o->csv_out, "Write results as CSV to FILE");
  cmd->add_option(
         "--jobs,-j", o->jobs,
         "Threads over the frequencies (default 1; 0: every core); the results are identical for any "
         "count")
      ->check(CLI::Range(0, kMaxJobs));
  cmd->add_flag("--quiet", o->quiet, "Do not print the table");
  add_plot_options(cmd, o->plot, "H(f) (Bode: |H| and phase per --to node)");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
