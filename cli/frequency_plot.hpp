// --plot DIR [--nyquist] of the frequency-domain commands (impedance, transfer,
// frf, stiffness): the command describes its figures here, the data goes to
// DIR/plot_data.json and tools/plot_frequency.py draws them (matplotlib),
// Bode plots of complex results (Nyquist on request), curves of real ones.
#pragma once

#include <CLI/CLI.hpp>

#include <complex>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace hydronet::cli {

struct PlotOptions {
  std::string dir;  // --plot DIR; empty: no plots
  bool nyquist = false;
};
// --plot DIR and, for complex results, --nyquist (which needs --plot).
void add_plot_options(CLI::App* cmd, PlotOptions& o, const std::string& what, bool complex_results = true);

// One curve: a label and its values per frequency.
struct ComplexSeries {
  std::string label;
  std::vector<std::complex<double>> values;
  bool dashed = false;
};
struct RealSeries {
  std::string label;
  std::vector<double> values;
  bool dashed = false;
};
// One panel of a real figure: the quantity ("K"), its unit ("N m/rad"), a title.
struct RealPanel {
  std::string quantity, unit, title;
  std::vector<RealSeries> series;
};

class FrequencyPlot {
 public:
  explicit FrequencyPlot(std::vector<double> frequencies_hz);
  // A Bode figure (and a Nyquist one with --nyquist) of a complex quantity, e.g.
  // stem "impedance_a_b", quantity "Z", unit "Pa s/m^3" ("" = dimensionless).
  void add_complex(const std::string& stem, const std::string& title, const std::string& quantity,
                   const std::string& unit, const std::vector<ComplexSeries>& series);
  // Panels of real curves against frequency, one below the other.
  void add_real(const std::string& stem, const std::string& title, const std::vector<RealPanel>& panels);
  // The plot data file the command writes under --plot DIR.
  static std::string data_path(const std::string& dir);
  // Draws every figure into o.dir (created when absent), or none: on failure
  // nothing is left there and the error is an InputError naming --plot.
  void draw(const PlotOptions& o) const;
  // Removes what draw() wrote (a later output could not be written).
  static void remove_drawn(const std::string& dir);

 private:
  std::string unique_stem(const std::string& stem);
  std::vector<double> freqs_;
  nlohmann::json figures_ = nlohmann::json::array();
  std::vector<std::string> stems_;
};

// Draws `plot` (when o.dir is set), then writes the files (cli_util
// write_outputs); when a file cannot be written the plots are removed again.
void draw_and_write(const FrequencyPlot* plot, const PlotOptions& o,
                    const std::vector<std::pair<std::string, std::string>>& files);

}  // namespace hydronet::cli
