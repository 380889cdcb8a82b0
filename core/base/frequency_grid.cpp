#include <hydronet/base/frequency_grid.hpp>

#include <cmath>
#include <cstdlib>

#include <hydronet/base/diagnostics.hpp>

namespace hydronet {

namespace {
bool to_number(const std::string& s, double& v) {
  const auto x = parse_number(s);
  if (x) v = *x;
  return x.has_value();
}

// The accepted range, as messages state it.
std::string range_rule() {
  return format_number(kMinFrequencyHz) + " Hz <= frequency <= " + format_number(kMaxFrequencyHz) +
         " Hz (s = 0 is singular for any compliance; beyond these bounds the lumped models mean nothing and "
         "s^2 times the parameters loses its digits or overflows)";
}

bool in_range(double f) { return f >= kMinFrequencyHz && f <= kMaxFrequencyHz; }

void check_in_range(double f, const std::string& field, const std::string& item) {
  if (!in_range(f)) throw InputError::for_field(field, "frequency " + item + " violates " + range_rule());
}

void check_count(std::size_t count, const std::string& field) {
  if (count > static_cast<std::size_t>(kMaxFrequencies))
    throw InputError::for_field(field, std::to_string(count) + " frequencies exceed the limit of " +
                                           std::to_string(kMaxFrequencies) + " per analysis");
}
}  // namespace

std::vector<double> parse_frequency_list(const std::string& text, const std::string& field) {
  std::vector<double> out;
  for (const auto& item : split(text, ',')) {
    double v;
    if (!to_number(item, v))
      throw InputError::for_field(field, "'" + item + "' is not a number (expected F1,F2,... in Hz)");
    check_in_range(v, field, item);
    out.push_back(v);
  }
  check_count(out.size(), field);
  return out;
}

void check_frequencies(const std::vector<double>& freqs_hz, const std::string& field) {
  if (freqs_hz.empty()) throw InputError::for_field(field, field + ": give at least one frequency");
  check_count(freqs_hz.size(), field);
  for (double f : freqs_hz)
    if (!in_range(f))
      throw InputError::for_field(field,
                                  field + ": frequency " + format_number(f) + " violates " + range_rule());
}

std::vector<double> linear_grid(double start, double stop, int count) {
  std::vector<double> f(count);
  for (int k = 0; k < count; ++k) f[k] = count == 1 ? start : start + (stop - start) * k / (count - 1.0);
  return f;
}

std::vector<double> log_grid(double start, double stop, int count) {
  std::vector<double> f(count);
  const double ratio = stop / start;
  for (int k = 0; k < count; ++k) f[k] = count == 1 ? start : start * std::pow(ratio, k / (count - 1.0));
  if (count > 1) f.back() = stop;
  return f;
}

std::vector<double> parse_frequency_sweep(const std::string& text, const std::string& field) {
  const auto parts = split(text, ':');
  if (parts.size() < 3 || parts.size() > 4)
    throw InputError::for_field(field, "'" + text + "' must be START:STOP:COUNT[:log|:lin]");
  double start, stop, count;
  if (!to_number(parts[0], start))
    throw InputError::for_field(field, "START '" + parts[0] + "' is not a number");
  if (!to_number(parts[1], stop))
    throw InputError::for_field(field, "STOP '" + parts[1] + "' is not a number");
  const std::string max_count = std::to_string(kMaxFrequencies);
  if (!to_number(parts[2], count) || std::floor(count) != count || count < 1 || count > kMaxFrequencies)
    throw InputError::for_field(field, "COUNT '" + parts[2] + "' must be an integer in 1.." + max_count +
                                           " (the limit of frequencies per analysis)");
  check_in_range(start, field, parts[0]);
  check_in_range(stop, field, parts[1]);
  if (stop < start) throw InputError::for_field(field, "STOP " + parts[1] + " is below START " + parts[0]);
  const std::string mode = parts.size() == 4 ? parts[3] : "lin";
  if (mode == "log") return log_grid(start, stop, static_cast<int>(count));
  if (mode == "lin") return linear_grid(start, stop, static_cast<int>(count));
  throw InputError::for_field(field, "spacing '" + mode + "' must be 'log' or 'lin'");
}

}  // namespace hydronet
