#include <hydronet/analysis/sweep/grid.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <utility>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/limits.hpp>
#include <hydronet/base/units.hpp>

namespace hydronet {

using nlohmann::json;

namespace {

// The values of one variable as they are read: each a bare number (SI, km/h
// for speed_kmh) or a quantity converted to that; a parameter's quantities
// share one dimension and are not mixed with bare numbers (a slip: "20:40 bar").
class ValueReader {
 public:
  ValueReader(SweepVariable& v, std::string where) : v_(v), where_(std::move(where)) {}

  InputError bad(const std::string& why) const { return InputError::for_field("variables", where_ + why); }

  double read(std::string text) {
    const auto first = text.find_first_not_of(" \t");
    text = first == std::string::npos ? "" : text.substr(first, text.find_last_not_of(" \t") - first + 1);
    if (const auto x = parse_number(text)) {
      note(text, false, "");
      return *x;
    }
    const bool speed = v_.name == "speed_kmh";
    const Quantity q = parse_quantity(text, speed ? "km/h" : "");
    if (!q.ok) {
      if (!looks_like_quantity(text))
        throw bad("'" + text + "' is not a number or a quantity such as \"35 bar\"");
      throw bad(v_.name + " = \"" + text + "\" " + q.error);
    }
    if (!speed) note(text, q.has_unit, q.si_unit);
    if (!speed && v_.first_quantity.empty()) v_.first_quantity = text;
    return q.value;
  }

 private:
  // Every value of a parameter with a unit of one dimension, or none.
  void note(const std::string& text, bool has_unit, const std::string& si_unit) {
    if (v_.name == "speed_kmh") return;
    if (count_++ == 0) {
      first_ = text;
      v_.unit = has_unit ? si_unit : "";
      return;
    }
    if (has_unit != !v_.unit.empty())
      throw bad("'" + (has_unit ? first_ : text) + "' has no unit while '" + (has_unit ? text : first_) +
                "' has one; give every value with a unit or none (a bare number is SI)");
    if (has_unit && si_unit != v_.unit)
      throw bad("'" + text + "' has the dimension of " + dimension_name(si_unit) + " while '" + first_ +
                "' has the dimension of " + dimension_name(v_.unit));
  }

  SweepVariable& v_;
  std::string where_, first_;
  long count_ = 0;
};

// START:STOP:COUNT[:log] -> COUNT values with exact end points.
std::vector<double> range_values(const std::string& rhs, ValueReader& reader) {
  const std::vector<std::string> f = split(rhs, ':');
  if (f.size() != 3 && f.size() != 4) throw reader.bad("a range is START:STOP:COUNT or START:STOP:COUNT:log");
  const double a = reader.read(f[0]), b = reader.read(f[1]);
  const auto n = parse_number(f[2]);
  if (!n || *n < 1 || *n != std::floor(*n) || *n > static_cast<double>(kMaxSweepValues))
    throw reader.bad("COUNT '" + f[2] + "' must be a whole number from 1 to " +
                     std::to_string(kMaxSweepValues) + " (the limit on a variable's values)");
  const bool log = f.size() == 4;
  if (log && f[3] != "log") throw reader.bad("the fourth field must be 'log', not '" + f[3] + "'");
  if (log && !(a > 0 && b > 0)) throw reader.bad("a log range needs START > 0 and STOP > 0");
  const int count = static_cast<int>(*n);
  std::vector<double> values;
  for (int i = 0; i < count; ++i) {
    if (count == 1) {
      values.push_back(a);
      break;
    }
    const double t = static_cast<double>(i) / (count - 1);
    // a (1 - t) + b t cannot overflow where a + (b - a) t can.
    double x = log ? std::exp(std::log(a) + (std::log(b) - std::log(a)) * t) : a * (1.0 - t) + b * t;
    if (i == 0) x = a;
    if (i == count - 1) x = b;  // exact end points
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
  ValueReader reader(v, where);
  if (rhs.find(':') != std::string::npos) {
    v.values = range_values(rhs, reader);
  } else {
    const std::vector<std::string> items = split(rhs, ',');
    if (static_cast<long>(items.size()) > kMaxSweepValues)
      throw bad(std::to_string(items.size()) + " values, more than the limit of " +
                std::to_string(kMaxSweepValues) + " on a variable's values");
    for (const std::string& item : items) v.values.push_back(reader.read(item));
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
