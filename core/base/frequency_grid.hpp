// Frequency lists for analyses: "1,2.5,10" (a list) and
// "START:STOP:COUNT[:log|:lin]" (a sweep of COUNT points including both ends).
//
// Accepted frequencies: kMinFrequencyHz <= f <= kMaxFrequencyHz. s = 0 is
// singular for any compliance. The models are lumped and one-dimensional:
// vehicle modes lie at 0.1-100 Hz, line acoustics stop being plane waves
// below ~1e5 Hz, so the range spans every meaningful use with decades to spare
// (1e-6 Hz, a period of 12 days, is quasi-static; 1e9 Hz is the asymptote the
// component tests check). Outside it s, s^2 and their products with the
// parameters (compliances ~1e-13, masses ~1e4) leave the range where double
// arithmetic keeps its digits, overflowing to inf/NaN at 1e300 Hz.
// At most kMaxFrequencies frequencies per analysis: every frequency keeps its
// result in memory (a sweep of 1e7 points is a typing error, not a study).
#pragma once

#include <string>
#include <vector>

namespace hydronet {

inline constexpr double kMinFrequencyHz = 1e-6;
inline constexpr double kMaxFrequencyHz = 1e9;
inline constexpr int kMaxFrequencies = 100000;

// Throws InputError::for_field(field, ...) naming the bad item.
std::vector<double> parse_frequency_list(const std::string& text, const std::string& field = "freq_hz");
std::vector<double> parse_frequency_sweep(const std::string& text, const std::string& field = "sweep_hz");
// Frequencies given as numbers by a caller [Hz]: 1 .. kMaxFrequencies of them,
// each within kMinFrequencyHz .. kMaxFrequencyHz, else
// InputError::for_field(field, ...).
void check_frequencies(const std::vector<double>& freqs_hz, const std::string& field = "freqs_hz");
std::vector<double> linear_grid(double start, double stop, int count);
std::vector<double> log_grid(double start, double stop, int count);

}  // namespace hydronet
