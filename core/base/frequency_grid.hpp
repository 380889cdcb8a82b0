// Frequency lists for analyses: "--freq-hz 1,2.5,10" and
// "--sweep-hz START:STOP:COUNT[:log|:lin]" (COUNT points including both ends).
// All frequencies must be finite and > 0 [Hz]: compliances make s = 0 singular.
#pragma once

#include <string>
#include <vector>

namespace hydronet {

// Throws InputError naming the option and the bad item.
std::vector<double> parse_frequency_list(const std::string& text, const std::string& option = "--freq-hz");
std::vector<double> parse_frequency_sweep(const std::string& text, const std::string& option = "--sweep-hz");
std::vector<double> linear_grid(double start, double stop, int count);
std::vector<double> log_grid(double start, double stop, int count);

}  // namespace hydronet
