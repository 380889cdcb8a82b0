// hydronet frf SYSTEM: frequency responses of named outputs to each road input.
#include <cstdio>
#include <filesystem>

#include <hydronet/analysis/results.hpp>
#include <hydronet/components/register.hpp>
#include "cli/cli_util.hpp"
#include "cli/frequency_plot.hpp"
#include "cli/subcommands.hpp"

namespace hydronet::cli {

namespace {

struct FrfOptions {
  std::string system, outputs, road, json_out, csv_out;
  std::vector<std::string> sets;
  std::string operating_point = "given";
  FrequencyOptions freq;
  PlotOptions plot;
  bool quiet = false;
};

// "m s^-2" -> "m s^-2 m^-1": the output per metre of road input (as in the JSON).
std::string per_metre(const std::string& unit) {
  return unit.empty() || unit == "1" ? "m^-1" : unit + " m^-1";
}

void print_table(const FrfResult& r, const std::string& system) {
  std::printf("# frequency response of %s per metre of road input\n", system.c_str());
  std::printf("%12s %-34s %-6s %16s %10s  %s\n", "f [Hz]", "output", "road", "|H|", "arg [deg]", "unit");
  for (std::size_t k = 0; k < r.frequencies_hz.size(); ++k)
    for (std::size_t o = 0; o < r.outputs.size(); ++o)
      for (std::size_t i = 0; i < r.roads.size(); ++i) {
        const cplx h = r.response[k][o][r.road_index[i]];
        std::printf("%12.6g %-34s %-6s %16.8e %10.4f  %s\n", r.frequencies_hz[k], r.outputs[o].name.c_str(),
                    r.roads[i].c_str(), std::abs(h), phase_deg(h), per_metre(r.outputs[o].unit).c_str());
      }
}

// A Bode figure per output, a curve per road input.
FrequencyPlot frf_plot(const FrfResult& r, const std::string& system) {
  FrequencyPlot plot(r.frequencies_hz);
  const std::string file = std::filesystem::path(system).filename().string();
  for (std::size_t o = 0; o < r.outputs.size(); ++o) {
    std::vector<ComplexSeries> series;
    for (std::size_t i = 0; i < r.roads.size(); ++i) {
      ComplexSeries s{"road " + r.roads[i], {}, false};
      for (const auto& per_freq : r.response) s.values.push_back(per_freq[o][r.road_index[i]]);
      series.push_back(std::move(s));
    }
    plot.add_complex("frf_" + r.outputs[o].name,
                     "Response of " + r.outputs[o].name + " per metre of road input, " + file, "H",
                     per_metre(r.outputs[o].unit), series);
  }
  return plot;
}

int run(const FrfOptions& o) {
  const bool table =
      prepare_outputs({{"--json", o.json_out},
                       {"--csv", o.csv_out},
                       {"--plot", o.plot.dir.empty() ? "" : FrequencyPlot::data_path(o.plot.dir)}},
                      o.quiet);
  const System sys = at_operating_point(load_system(o.system, o.sets), o.operating_point);
  const std::vector<double> freqs = frequencies(o.freq);
  const SystemModel model = sys.build(default_registry(), SystemBuildOptions::frequency_domain());
  FrfResult r;
  solve_all(o.system, [&] { r = frequency_responses(model, split_list(o.outputs), o.road, freqs); });
  if (table) print_table(r, o.system);
  std::string json_text, csv_text;
  if (!o.json_out.empty()) {
    nlohmann::json out = to_json(r);
    out["system"] = o.system;
    json_text = dump_json(out) + "\n";
  }
  if (!o.csv_out.empty()) csv_text = to_csv(r);
  const FrequencyPlot plot = o.plot.dir.empty() ? FrequencyPlot({}) : frf_plot(r, o.system);
  draw_and_write(&plot, o.plot, {{o.json_out, json_text}, {o.csv_out, csv_text}});
  return 0;
}

}  // namespace

void add_frf_command(CLI::App& app, CommandSet& commands) {
  auto o = std::make_shared<FrfOptions>();
  CLI::App* cmd = app.add_subcommand("frf", "Frequency responses of named outputs to each road input");
  cmd->add_option("SYSTEM", o->system, "System JSON file (or a vehicle file)")->required();
  cmd->add_option("--outputs", o->outputs, "Outputs NAME1,NAME2,... (default: all)");
  cmd->add_option("--road", o->road, "Road input to print (default: all)");
  add_frequency_options(cmd, o->freq);
  add_set_option(cmd, o->sets);
  add_operating_point_option(cmd, o->operating_point);
  add_json_option(cmd, o->json_out);
  cmd->add_option("--csv", o->csv_out, "Write results as CSV to FILE");
  cmd->add_flag("--quiet", o->quiet, "Do not print the table");
  add_plot_options(cmd, o->plot, "the responses (Bode: |H| and phase per output)");
  commands.add(cmd, [o] { return run(*o); });
}

}  // namespace hydronet::cli
