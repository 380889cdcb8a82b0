#include "cli/frequency_plot.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/json_io.hpp>
#include "cli/cli_util.hpp"

namespace hydronet::cli {

using nlohmann::json;

void add_plot_options(CLI::App* cmd, PlotOptions& o, const std::string& what, bool complex_results) {
  auto* plot = cmd->add_option("--plot", o.dir, "Write PNG and SVG plots of " + what + " to DIR");
  if (complex_results)
    cmd->add_flag("--nyquist", o.nyquist,
                  "With --plot: also Nyquist plots (Im against Re) of the complex results")
        ->needs(plot);
}

FrequencyPlot::FrequencyPlot(std::vector<double> frequencies_hz) : freqs_(std::move(frequencies_hz)) {}

// File names from node and output names: letters, digits, '_', '-', '.' kept,
// anything else '_'; a repeated stem gets _2, _3, ...
std::string FrequencyPlot::unique_stem(const std::string& stem) {
  std::string s;
  for (char c : stem) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '_' || c == '-' || c == '.';
    s += keep ? c : '_';
  }
  std::string out = s;
  for (int k = 2; std::find(stems_.begin(), stems_.end(), out) != stems_.end(); ++k)
    out = s + "_" + std::to_string(k);
  stems_.push_back(out);
  return out;
}

void FrequencyPlot::add_complex(const std::string& stem, const std::string& title,
                                const std::string& quantity, const std::string& unit,
                                const std::vector<ComplexSeries>& series) {
  json list = json::array();
  for (const ComplexSeries& c : series) {
    json re = json::array(), im = json::array();
    for (const auto& z : c.values) {
      re.push_back(z.real());
      im.push_back(z.imag());
    }
    list.push_back({{"label", c.label}, {"re", re}, {"im", im}, {"style", c.dashed ? "--" : "-"}});
  }
  figures_.push_back({{"kind", "complex"},
                      {"stem", unique_stem(stem)},
                      {"title", title},
                      {"quantity", quantity},
                      {"unit", unit},
                      {"series", list}});
}

void FrequencyPlot::add_real(const std::string& stem, const std::string& title,
                             const std::vector<RealPanel>& panels) {
  json list = json::array();
  for (const RealPanel& p : panels) {
    json series = json::array();
    for (const RealSeries& r : p.series)
      series.push_back({{"label", r.label}, {"y", r.values}, {"style", r.dashed ? "--" : "-"}});
    list.push_back({{"quantity", p.quantity}, {"unit", p.unit}, {"title", p.title}, {"series", series}});
  }
  figures_.push_back({{"kind", "real"}, {"stem", unique_stem(stem)}, {"title", title}, {"panels", list}});
}

std::string FrequencyPlot::data_path(const std::string& dir) {
  return (std::filesystem::path(dir) / "plot_data.json").string();
}

void FrequencyPlot::draw(const PlotOptions& o) const {
  std::error_code ec;
  const bool existed = std::filesystem::exists(o.dir, ec);
  make_output_dir(o.dir, "--plot");
  const json data = {{"format", "hydronet-frequency-plot/1"},
                     {"frequencies_hz", freqs_},
                     {"nyquist", o.nyquist},
                     {"figures", figures_}};
  const std::string path = data_path(o.dir);
  write_file_atomic(path, dump_json(data) + "\n");
  const std::vector<std::string> args{python_interpreter(), tool_path("plot_frequency.py"), path, o.dir};
  if (run_program(args, /*quiet=*/true) != 0) {
    std::remove(path.c_str());                         // the script itself leaves no figure behind
    if (!existed) std::filesystem::remove(o.dir, ec);  // only when empty
    throw InputError("--plot " + o.dir + ": the plotting script failed (" + join(args, " ") +
                     "); is python3-matplotlib installed? (tools/setup.sh)");
  }
}

void FrequencyPlot::remove_drawn(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path manifest = fs::path(dir) / "plots.json";
  std::ifstream in(manifest);
  const json m = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (m.is_object() && m.contains("figures") && m["figures"].is_array())
    for (const json& f : m["figures"])
      if (f.contains("files") && f["files"].is_array())
        for (const json& name : f["files"])
          if (name.is_string()) std::remove((fs::path(dir) / name.get<std::string>()).c_str());
  std::remove(manifest.c_str());
  std::remove(data_path(dir).c_str());
}

void draw_and_write(const FrequencyPlot* plot, const PlotOptions& o,
                    const std::vector<std::pair<std::string, std::string>>& files) {
  const bool plotting = plot != nullptr && !o.dir.empty();
  if (plotting) plot->draw(o);
  try {
    write_outputs(files);
  } catch (...) {
    if (plotting) FrequencyPlot::remove_drawn(o.dir);
    throw;
  }
}

}  // namespace hydronet::cli
