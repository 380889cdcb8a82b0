// Frequency lists for analyses: "1,2.5,10" (a list) and
// "START:STOP:COUNT[:log|:lin]" (a sweep of COUNT points including both ends).
// All frequencies must be finite and > 0 [Hz]: compliances make s = 0 singular.
#pragma once

#include <string>
#include <vector>

namespace hydronet {

// Throws InputError::for_field(field, ...) naming the bad item.
std::vector<double> parse_frequency_list(const std::string& text, const std::string& field = "freq_hz");
std::vector<double> parse_frequency_sweep(const std::string& text, const std::string& field = "sweep_hz");
// Frequencies given as numbers by a caller [Hz]: at least one, each finite and
// > 0, else InputError::for_field(field, ...).
void check_frequencies(const std::vector<double>& freqs_hz, const std::string& field = "freqs_hz");
std::vector<double> linear_grid(double start, double stop, int count);
std::vector<double> log_grid(double start, double stop, int count);

}  // namespace hydronet
