// hydronet impedance NETLIST --ports ...: the port impedance matrix Z(f).
#include <algorithm>
#include <cstdio>
#include <filesystem>

#include <hydronet/analysis/results.hpp>
#include <hydronet/base/parallel.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/frequency_plot.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct ImpedanceOptions {
  std::string netlist, ports, json_out, csv_out;
  std::vector<std::string> sets;
  FrequencyOptions freq;
  PlotOptions plot;
  bool quiet = false;
  int jobs = 1;  // threads over the frequencies; 0: every core
};

void print_table(const ImpedanceResult& r, const std::string& netlist) {
  std::printf("# port impedance of %s (p = Z q, q injected into the network)\n", netlist.c_str());
  std::printf("%14s %-12s %-12s %16s %16s %16s %10s\n", "f [Hz]", "port i", "port j", "Re Z [Pa s m^-3]",
              "Im Z [Pa s m^-3]", "|Z| [Pa s m^-3]", "arg [deg]");
  const int np = static_cast<int>(r.ports.size());
  for (std::size_t k = 0; k < r.frequencies_hz.size(); ++k)
    for (int i = 0; i < np; ++i)
      for (int j = 0; j < np; ++j) {
        const cplx v = r.impedance[k](i, j);
        std::printf("%14.6g %-12s %-12s %16.8e %16.8e %16.8e %10.4f\n", r.frequencies_hz[k],
                    r.ports[i].c_str(), r.ports[j].c_str(), v.real(), v.imag(), std::abs(v), phase_deg(v));
      }
}

// A Bode figure per port pair i <= j; Z(j, i) beside Z(i, j),
// dashed, only when the network is not reciprocal there.
FrequencyPlot impedance_plot(const ImpedanceResult& r, const std::string& netlist) {
  FrequencyPlot plot(r.frequencies_hz);
  const std::string file = std::filesystem::path(netlist).filename().string();
  const int np = static_cast<int>(r.ports.size());
  for (int i = 0; i < np; ++i)
    for (int j = i; j < np; ++j) {
      ComplexSeries ij{"Z(" + r.ports[i] + ", " + r.ports[j] + ")", {}, false};
      ComplexSeries ji{"Z(" + r.ports[j] + ", " + r.ports[i] + ")", {}, true};
      double scale = 0, asym = 0;
      for (const Eigen::MatrixXcd& z : r.impedance) {
        ij.values.push_back(z(i, j));
        ji.values.push_back(z(j, i));
        scale = std::max(scale, std::abs(z(i, j)));
        asym = std::max(asym, std::abs(z(i, j) - z(j, i)));
      }
      std::vector<ComplexSeries> series{ij};
      if (asym > 1e-9 * scale) series.push_back(ji);
      const std::string what = i == j ? "Driving-point impedance Z(" + r.ports[i] + ", " + r.ports[i] +
                                            ") = p_" + r.ports[i] + " / q_" + r.ports[i]
                                      : "Transfer impedance Z(" + r.ports[i] + ", " + r.ports[j] + ") = p_" +
                                            r.ports[i] + " / q_" + r.ports[j];
      plot.add_complex("impedance_" + r.ports[i] + "_" + r.ports[j], what + " of " + file, "Z", "Pa s m^-3",
                       series);
    }
  return plot;
}

int run(const ImpedanceOptions& o) {
  const bool table =
      prepare_outputs({{"--json", o.json_out},
                       {"--csv", o.csv_out},
                       {"--plot", o.plot.dir.empty() ? "" : FrequencyPlot::data_path(o.plot.dir)}},
                      o.quiet);
  const Netlist nl = load_with_overrides(o.netlist, o.sets);
  const std::vector<double> freqs = frequencies(o.freq);
  // Only the named nodes are solved for: lumped pipes stamp their exact condensed two-port.
  const Network net = nl.build(default_registry(), BuildOptions::port_analyses());
  // Solve everything first: a failure leaves no output file behind.
  ImpedanceResult r;
  solve_all(o.netlist, [&] { r = port_impedance(net, split_list(o.ports), freqs, o.jobs); });
  if (table) print_table(r, o.netlist);
  std::string json_text, csv_text;
  if (!o.json_out.empty()) {
    nlohmann::json out = to_json(r);
    out["netlist"] = o.netlist;
    out["parameters"] = parameters_json(nl);
    out["units"] = {{"frequencies_hz", "Hz"}, {"impedance", "Pa s m^-3"}};
    json_text = dump_json(out) + "\n";
  }
  if (!o.csv_out.empty()) csv_text = to_csv(r);
  const FrequencyPlot plot = o.plot.dir.empty() ? FrequencyPlot({}) : impedance_plot(r, o.netlist);
  draw_and_write(&plot, o.plot, {{o.json_out, json_text}, {o.csv_out, csv_text}});
  return 0;
}

}  // namespace

void add_impedance_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<ImpedanceOptions>();
  CLI::App* cmd = app.add_subcommand("impedance", "Port impedance matrix Z(f) of a netlist (p = Z q)");
  cmd->add_option("NETLIST", o->netlist, "Netlist JSON file")->required();
  cmd->add_option("--ports", o->ports, "Port nodes N1,N2,...")->required();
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
  add_plot_options(cmd, o->plot, "Z(f) (Bode: |Z| and phase per port pair)");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
