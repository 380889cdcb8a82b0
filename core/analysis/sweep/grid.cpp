#include <hydronet/analysis/sweep/grid.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/limits.hpp>

namespace hydronet {

using nlohmann::json;

namespace {

// START:STOP:COUNT[:log] -> COUNT values with exact end points.
std::vector<double> range_values(const std::string& rhs, const std::string& where) {
  auto bad = [&](const std::string& why) { return InputError::for_field("variables", where + why); };
  const std::vector<std::string> f = split(rhs, ':');
  if (f.size() != 3 && f.size() != 4) throw bad("a range is START:STOP:COUNT or START:STOP:COUNT:log");
  const auto a = parse_number(f[0]), b = parse_number(f[1]), n = parse_number(f[2]);
  if (!a || !b) throw bad("START and STOP must be numbers");
  if (!n || *n < 1 || *n != std::floor(*n) || *n > static_cast<double>(kMaxSweepValues))
    throw bad("COUNT '" + f[2] + "' must be a whole number from 1 to " + std::to_string(kMaxSweepValues) +
              " (the limit on a variable's values)");
  const bool log = f.size() == 4;
  if (log && f[3] != "log") throw bad("the fourth field must be 'log', not '" + f[3] + "'");
  if (log && !(*a > 0 && *b > 0)) throw bad("a log range needs START > 0 and STOP > 0");
  const int count = static_cast<int>(*n);
  std::vector<double> values;
  for (int i = 0; i < count; ++i) {
    if (count == 1) {
      values.push_back(*a);
      break;
    }
    const double t = static_cast<double>(i) / (count - 1);
    // a (1 - t) + b t cannot overflow where a + (b - a) t can.
    double x = log ? std::exp(std::log(*a) + (std::log(*b) - std::log(*a)) * t) : *a * (1.0 - t) + *b * t;
    if (i == 0) x = *a;
    if (i == count - 1) x = *b;  // exact end points
    values.push_back(x);
  }
  return values;
}

}  // namespace

SweepVariable parse_sweep_variable(const std::string& text) {
  const std::string where = text + ": ";
  auto bad = [&](const std::string& why) { return InputError::for_field("variables", where + why); };
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0) throw bad("expected NAME=START:STOP:COUNT[:log] or NAME=V1,V2,...");
  SweepVariable v;
  v.name = text.substr(0, eq);
  v.spec = text;
  const std::string rhs = text.substr(eq + 1);
  if (rhs.find(':') != std::string::npos) {
    v.values = range_values(rhs, where);
  } else {
    const std::vector<std::string> items = split(rhs, ',');
    if (static_cast<long>(items.size()) > kMaxSweepValues)
      throw bad(std::to_string(items.size()) + " values, more than the limit of " +
                std::to_string(kMaxSweepValues) + " on a variable's values");
    for (std::string item : items) {
      while (!item.empty() && std::isspace(static_cast<unsigned char>(item.back()))) item.pop_back();
      const auto x = parse_number(item);
      if (!x) throw bad("'" + item + "' is not a number");
      v.values.push_back(*x);
    }
  }
  for (std::size_t i = 0; i < v.values.size(); ++i)
    if (!std::isfinite(v.values[i])) throw bad("value " + std::to_string(i + 1) + " is not finite");
  // Duplicates by sorting a copy: O(n log n) for a million values.
  std::vector<double> sorted = v.values;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice != sorted.end())
    throw bad("the value " + format_number(*twice) + " occurs twice (its points would be computed twice)");
  return v;
}

long grid_num_points(const std::vector<SweepVariable>& variables) {
  long n = 1;
  for (const auto& v : variables) {
    const long k = static_cast<long>(v.values.size());
    if (k == 0) return 0;
    n = n > kMaxSweepPoints / k ? kMaxSweepPoints + 1 : n * k;  // saturates, never overflows
  }
  return n;
}

std::string grid_size_problem(const std::vector<SweepVariable>& variables) {
  if (grid_num_points(variables) <= kMaxSweepPoints) return "";
  std::string counts;
  for (const auto& v : variables) counts += (counts.empty() ? "" : " x ") + std::to_string(v.values.size());
  return counts + " points, more than the limit of " + std::to_string(kMaxSweepPoints) +
         " points of a sweep; split the study into several sweeps";
}

std::vector<double> grid_point_values(const std::vector<SweepVariable>& variables, long index) {
  std::vector<double> out(variables.size());
  for (std::size_t k = variables.size(); k-- > 0;) {
    const long n = static_cast<long>(variables[k].values.size());
    out[k] = variables[k].values[static_cast<std::size_t>(index % n)];
    index /= n;
  }
  return out;
}

std::vector<double> SweepSpec::point_values(long index) const { return grid_point_values(variables, index); }

json SweepSpec::to_json() const {
  json vars = json::array();
  for (const auto& v : variables) vars.push_back(v.spec);
  // No speed yet (before SweepEvaluator resolves it) is written as 0.
  return {{"system", system},
          {"set", sets},
          {"vary", vars},
          {"metrics", metrics},
          {"road", road},
          {"coherence", coherence},
          {"speed_kmh", speed_kmh.value_or(0.0)},
          {"band_hz", {f_min_hz, f_max_hz}},
          {"tolerance", tolerance}};
}

Shard Shard::parse(const std::string& text) {
  const auto slash = text.find('/');
  auto bad = [&](const std::string& why) { return InputError::for_field("shard", text + ": " + why); };
  if (slash == std::string::npos) throw bad("expected I/N, e.g. 0/4");
  const auto i = parse_number(text.substr(0, slash)), n = parse_number(text.substr(slash + 1));
  if (!i || !n || *i != std::floor(*i) || *n != std::floor(*n) || *n < 1 || *i < 0 || *i >= *n ||
      *n > static_cast<double>(kMaxSweepShards))
    throw bad("need whole numbers 0 <= I < N <= " + std::to_string(kMaxSweepShards) +
              " (the limit on shards)");
  return {static_cast<int>(*i), static_cast<int>(*n)};
}

}  // namespace hydronet
