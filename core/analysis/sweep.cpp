#include <hydronet/analysis/sweep.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>

#include <hydronet/analysis/road.hpp>
#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/sha256.hpp>
#include <hydronet/network/ac_solver.hpp>

namespace hydronet {

using nlohmann::json;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<std::string> keys_of(const std::vector<MetricInfo>& m) {
  std::vector<std::string> out;
  for (const auto& x : m) out.push_back(x.key);
  return out;
}

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

}  // namespace

// ---------------------------------------------------------------- variables

SweepVariable parse_sweep_variable(const std::string& text) {
  const std::string where = "--vary " + text + ": ";
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError(where + "expected NAME=START:STOP:COUNT[:log] or NAME=V1,V2,...");
  SweepVariable v;
  v.name = text.substr(0, eq);
  v.spec = text;
  const std::string rhs = text.substr(eq + 1);
  if (rhs.find(':') != std::string::npos) {
    const std::vector<std::string> f = split(rhs, ':');
    if (f.size() != 3 && f.size() != 4)
      throw InputError(where + "a range is START:STOP:COUNT or START:STOP:COUNT:log");
    const auto a = parse_number(f[0]), b = parse_number(f[1]), n = parse_number(f[2]);
    if (!a || !b) throw InputError(where + "START and STOP must be numbers");
    if (!n || *n < 1 || *n != std::floor(*n) || *n > 1e6)
      throw InputError(where + "COUNT '" + f[2] + "' must be a whole number from 1 to 1000000");
    const bool log = f.size() == 4;
    if (log && f[3] != "log") throw InputError(where + "the fourth field must be 'log', not '" + f[3] + "'");
    if (log && !(*a > 0 && *b > 0)) throw InputError(where + "a log range needs START > 0 and STOP > 0");
    const int count = static_cast<int>(*n);
    for (int i = 0; i < count; ++i) {
      if (count == 1) {
        v.values.push_back(*a);
        break;
      }
      const double t = static_cast<double>(i) / (count - 1);
      // a (1 - t) + b t cannot overflow where a + (b - a) t can.
      double x = log ? std::exp(std::log(*a) + (std::log(*b) - std::log(*a)) * t) : *a * (1.0 - t) + *b * t;
      if (i == 0) x = *a;
      if (i == count - 1) x = *b;  // exact end points
      v.values.push_back(x);
    }
  } else {
    for (std::string item : split(rhs, ',')) {
      while (!item.empty() && std::isspace(static_cast<unsigned char>(item.back()))) item.pop_back();
      const auto x = parse_number(item);
      if (!x) throw InputError(where + "'" + item + "' is not a number");
      v.values.push_back(*x);
    }
  }
  for (std::size_t i = 0; i < v.values.size(); ++i) {
    if (!std::isfinite(v.values[i]))
      throw InputError(where + "value " + std::to_string(i + 1) + " is not finite");
    for (std::size_t k = 0; k < i; ++k)
      if (v.values[k] == v.values[i])
        throw InputError(where + "the value " + format_number(v.values[i]) +
                         " occurs twice (its points would be computed twice)");
  }
  return v;
}

long SweepSpec::num_points() const {
  long n = 1;
  for (const auto& v : variables) n *= static_cast<long>(v.values.size());
  return n;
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

void sort_by_index(std::vector<SweepPoint>& points) {
  std::sort(points.begin(), points.end(),
            [](const SweepPoint& a, const SweepPoint& b) { return a.index < b.index; });
}

json SweepSpec::to_json() const {
  json vars = json::array();
  for (const auto& v : variables) vars.push_back(v.spec);
  return {{"system", system},       {"set", sets},
          {"vary", vars},           {"metrics", metrics},
          {"road", road},           {"coherence", coherence},
          {"speed_kmh", speed_kmh}, {"band_hz", {f_min_hz, f_max_hz}},
          {"tolerance", tolerance}};
}

std::vector<MetricInfo> resolve_metrics(const std::vector<MetricInfo>& available,
                                        const std::vector<std::string>& requested,
                                        const std::string& option) {
  std::vector<std::string> req = requested;
  if (req.empty())
    req = {"roll_angle", "suspension_roll_angle", "pitch_angle", "heave_acceleration", "a_w", "sws.*",
           "dlc.*"};
  std::vector<MetricInfo> out;
  std::set<std::string> seen;
  auto take = [&](const MetricInfo& m) {
    if (seen.insert(m.key).second) out.push_back(m);
  };
  const bool defaults = requested.empty();
  for (const std::string& r : req) {
    bool found = false;
    for (const MetricInfo& m : available) {
      const bool match =
          r == "all" || m.key == r ||
          (r.size() > 1 && r.back() == '*' && m.key.compare(0, r.size() - 1, r, 0, r.size() - 1) == 0);
      if (match) {
        take(m);
        found = true;
      }
    }
    // The default list names what a vehicle may lack (no roll DOF, no struts).
    if (!found && !defaults)
      throw InputError(option + " " + r + ": not a metric of this system" +
                       did_you_mean(r, keys_of(available)) + "; metrics: " + join(keys_of(available)) +
                       " (or 'all', or a prefix such as 'dlc.*')");
  }
  if (out.empty()) throw InputError(option + ": the system has none of the requested metrics");
  return out;
}

Shard Shard::parse(const std::string& text) {
  const auto slash = text.find('/');
  const std::string where = "--shard " + text + ": ";
  if (slash == std::string::npos) throw InputError(where + "expected I/N, e.g. 0/4");
  const auto i = parse_number(text.substr(0, slash)), n = parse_number(text.substr(slash + 1));
  if (!i || !n || *i != std::floor(*i) || *n != std::floor(*n) || *n < 1 || *i < 0 || *i >= *n || *n > 1e6)
    throw InputError(where + "need whole numbers 0 <= I < N");
  return {static_cast<int>(*i), static_cast<int>(*n)};
}

// ---------------------------------------------------------------- evaluator

SweepEvaluator::SweepEvaluator(SweepSpec spec, const Registry& registry)
    : spec_(std::move(spec)),
      registry_(registry),
      base_(System::load(spec_.system)),
      road_(RoadSpectrum::parse(spec_.road)),
      coherence_(parse_coherence(spec_.coherence)) {
  if (spec_.speed_kmh != 0 && !(spec_.speed_kmh > 0 && std::isfinite(spec_.speed_kmh)))
    throw InputError("--speed-kmh " + format_number(spec_.speed_kmh) + ": the speed must be > 0 km/h");
  if (!(spec_.f_min_hz > 0) || !(spec_.f_max_hz > spec_.f_min_hz) || !std::isfinite(spec_.f_max_hz))
    throw InputError("--band-hz / --band-max-hz: need 0 < LOW < HIGH, both finite");
  if (!(spec_.tolerance > 0 && spec_.tolerance < 1)) throw InputError("--tolerance: need 0 < TOL < 1");
  for (const auto& a : spec_.sets) base_.set_from_string(a);
  std::set<std::string> names;
  double points = 1;
  for (const auto& v : spec_.variables) {
    if (!names.insert(v.name).second)
      throw InputError("--vary " + v.spec + ": '" + v.name + "' is varied twice");
    if (v.values.empty()) throw InputError("--vary " + v.spec + ": no values");
    points *= static_cast<double>(v.values.size());
    if (v.name == "speed_kmh") {
      for (double x : v.values)
        if (!(x > 0))
          throw InputError("--vary " + v.spec + ": speed " + format_number(x) + " km/h must be > 0");
      continue;
    }
    std::vector<std::string> defined;
    if (const Netlist* nl = base_.netlist())
      for (const auto& kv : nl->parameters()) defined.push_back(kv.first);
    for (const auto& kv : base_.vehicle().parameters()) defined.push_back(kv.first);
    if (std::find(defined.begin(), defined.end(), v.name) == defined.end())
      throw InputError("--vary " + v.spec + ": " + spec_.system +
                       " (its netlist and vehicle) defines no parameter '" + v.name + "'" +
                       did_you_mean(v.name, defined) + "; parameters: " + join(defined) + ", or speed_kmh");
  }
  if (points > 1e8) throw InputError("--vary: " + format_number(points) + " points is more than 1e8");
  // The metrics from the system as given (built once: a broken system fails here, not per point).
  SystemBuildOptions bo;
  bo.skip_lumped_network = true;
  const SystemModel m = base_.build(registry_, bo);
  metrics_ = resolve_metrics(random_response_metrics(m.vehicle), spec_.metrics);
  // Record the speed actually used (the system's operating point when not given).
  if (spec_.speed_kmh == 0) spec_.speed_kmh = m.operating_point.speed_kmh;

  json canonical = spec_.to_json();
  canonical.erase("system");
  std::string bytes = canonical.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
  for (const auto& k : metrics_) bytes += k.key + ",";
  for (const auto& f : base_.files()) bytes += "\n" + sha256_file(f);
  if (spec_.road.rfind("table:", 0) == 0) bytes += "\n" + sha256_file(spec_.road.substr(6));
  fingerprint_ = sha256_hex(bytes);
}

SweepPoint SweepEvaluator::evaluate(long index) const {
  SweepPoint p;
  p.index = index;
  p.metrics.assign(metrics_.size(), kNaN);
  try {
    System sys = base_;
    double speed = spec_.speed_kmh;
    const std::vector<double> values = spec_.point_values(index);
    for (std::size_t k = 0; k < values.size(); ++k) {
      if (spec_.variables[k].name == "speed_kmh")
        speed = values[k];
      else
        sys.set(spec_.variables[k].name, values[k]);
    }
    SystemBuildOptions bo;
    bo.skip_lumped_network = true;
    const SystemModel m = sys.build(registry_, bo);
    if (!(speed > 0)) speed = m.operating_point.speed_kmh;
    const RoadInputs road(m.vehicle, road_, speed / 3.6, coherence_);
    RandomResponseOptions ro;
    ro.f_min_hz = spec_.f_min_hz;
    ro.f_max_hz = spec_.f_max_hz;
    ro.tolerance = spec_.tolerance;
    ro.psd_outputs.clear();
    const RandomResponse r = random_response(m, road, ro);
    std::vector<std::string> missing;
    for (std::size_t i = 0; i < metrics_.size(); ++i) {
      const auto it = r.rms.find(metrics_[i].key);
      if (it == r.rms.end())
        missing.push_back(metrics_[i].key);
      else
        p.metrics[i] = it->second;
    }
    p.grid_points = r.grid_points;
    p.converged = r.converged;
    if (!missing.empty())
      p.error = "no value for " + join(missing) + " at this point (e.g. a tyre with no static load)";
  } catch (const std::exception& e) {
    // InputError and SingularError carry the file and rule; keep the message whole.
    p.error = e.what();
    std::fill(p.metrics.begin(), p.metrics.end(), kNaN);
  }
  return p;
}

std::vector<SweepPoint> run_sweep_points(const SweepEvaluator& ev, const std::vector<long>& indices,
                                         const SweepRunOptions& opt) {
  std::vector<SweepPoint> done;
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  const std::size_t limit =
      opt.budget >= 0 ? std::min(indices.size(), static_cast<std::size_t>(opt.budget)) : indices.size();
  done.reserve(limit);
  if (opt.jobs < 1 || opt.jobs > kMaxSweepJobs)
    throw InputError("--jobs " + std::to_string(opt.jobs) + ": need 1 to " + std::to_string(kMaxSweepJobs));
  auto worker = [&] {
    while (!failed && !(opt.cancel && opt.cancel->load())) {
      const std::size_t i = next++;
      if (i >= limit) break;
      SweepPoint p = ev.evaluate(indices[i]);
      std::lock_guard<std::mutex> lock(mutex);
      try {
        if (opt.on_point) opt.on_point(p);
        done.push_back(std::move(p));
      } catch (...) {
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  const int jobs = std::max(1, std::min<int>(opt.jobs, static_cast<int>(std::max<std::size_t>(1, limit))));
  if (jobs == 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    try {
      for (int t = 0; t < jobs; ++t) pool.emplace_back(worker);
    } catch (const std::system_error&) {
      // The system refuses more threads: go on with those that started.
      if (pool.empty()) worker();
    }
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  sort_by_index(done);
  return done;
}

// ---------------------------------------------------------------- points and results

json sweep_point_json(const SweepPoint& p) {
  json m = json::array();
  for (double x : p.metrics) m.push_back(number_or_null(x));
  json j = {{"index", p.index}, {"metrics", m}, {"grid_points", p.grid_points}, {"converged", p.converged}};
  if (!p.ok()) j["error"] = p.error;
  return j;
}

SweepPoint sweep_point_from_json(const json& j, std::size_t nm, const std::string& where) {
  auto bad = [&](const std::string& why) { return InputError(where + ": " + why); };
  if (!j.is_object() || !j.contains("index") || !j["index"].is_number_integer() || !j.contains("metrics") ||
      !j["metrics"].is_array())
    throw bad("a point needs an integer \"index\" and a \"metrics\" array");
  SweepPoint p;
  p.index = j["index"].get<long>();
  if (j["metrics"].size() != nm)
    throw bad("point " + std::to_string(p.index) + " has " + std::to_string(j["metrics"].size()) +
              " metrics, expected " + std::to_string(nm));
  for (const auto& x : j["metrics"]) {
    if (x.is_null())
      p.metrics.push_back(kNaN);
    else if (x.is_number())
      p.metrics.push_back(x.get<double>());
    else
      throw bad("point " + std::to_string(p.index) + ": metric values must be numbers or null");
  }
  if (j.contains("grid_points") && j["grid_points"].is_number_integer())
    p.grid_points = j["grid_points"].get<int>();
  if (j.contains("converged") && j["converged"].is_boolean()) p.converged = j["converged"].get<bool>();
  if (j.contains("error")) {
    if (!j["error"].is_string())
      throw bad("point " + std::to_string(p.index) + ": \"error\" must be a string");
    p.error = j["error"].get<std::string>();
  }
  return p;
}

SweepResult SweepResult::from(const SweepEvaluator& ev, Shard shard, std::vector<SweepPoint> points) {
  SweepResult r;
  r.spec_json = ev.spec().to_json();
  r.system = ev.spec().system;
  r.variables = ev.spec().variables;
  r.metrics = ev.metrics();
  r.fingerprint = ev.fingerprint();
  r.num_points = ev.num_points();
  r.shard = shard;
  r.points = std::move(points);
  sort_by_index(r.points);
  return r;
}

std::vector<double> SweepResult::point_values(long index) const {
  return grid_point_values(variables, index);
}

int SweepResult::metric_column(const std::string& key) const {
  for (std::size_t i = 0; i < metrics.size(); ++i)
    if (metrics[i].key == key) return static_cast<int>(i);
  return -1;
}

json SweepResult::to_json() const {
  json vars = json::array();
  for (const auto& v : variables) vars.push_back({{"name", v.name}, {"spec", v.spec}, {"values", v.values}});
  json keys = json::array(), units = json::object();
  for (const auto& m : metrics) {
    keys.push_back(m.key);
    units[m.key] = m.unit;
  }
  json pts = json::array();
  for (const SweepPoint& p : points) {
    json j = sweep_point_json(p);
    j["values"] = point_values(p.index);
    pts.push_back(j);
  }
  json out = {{"format", format},
              {"system", system},
              {"inputs", spec_json},
              {"variables", vars},
              {"metrics", keys},
              {"units", units},
              {"num_points", num_points},
              {"fingerprint", fingerprint},
              {"shard", {{"index", shard.index}, {"count", shard.count}}},
              {"points", pts}};
  if (selection) {
    const Selection& s = *selection;
    json limits = json::array();
    for (const auto& l : s.spec.limits) limits.push_back({{"metric", l.metric}, {"upper", l.upper}});
    json groups = json::array();
    for (const SelectionGroup& g : s.groups) {
      json eta = json::object();
      for (const auto& kv : g.eta) eta[std::to_string(kv.first)] = kv.second;
      json jg = {{"feasible", g.feasible},
                 {"best", g.best >= 0 ? json(g.best) : json(nullptr)},
                 {"min", g.min},
                 {"max", g.max},
                 {"eta", eta}};
      if (g.has_value) jg["value"] = g.value;
      groups.push_back(jg);
    }
    out["selection"] = {{"limits", limits},
                        {"metrics", s.metrics},
                        {"group_by", s.spec.group_by.empty() ? json(nullptr) : json(s.spec.group_by)},
                        {"groups", groups}};
  }
  return out;
}

SweepResult SweepResult::from_json(const json& doc, const std::string& file) {
  auto bad = [&](const std::string& ptr, const std::string& why) {
    return InputError(file + ": " + ptr + ": " + why);
  };
  if (!doc.is_object()) throw InputError(file + ": a sweep result must be a JSON object");
  if (!doc.contains("format") || doc["format"] != "hydronet-sweep/1")
    throw bad("/format", "not a hydronet sweep result (expected \"hydronet-sweep/1\")");
  for (const char* k : {"system", "fingerprint"})
    if (!doc.contains(k) || !doc[k].is_string()) throw bad(std::string("/") + k, "missing or not a string");
  for (const char* k : {"variables", "metrics", "points"})
    if (!doc.contains(k) || !doc[k].is_array()) throw bad(std::string("/") + k, "missing or not an array");
  SweepResult r;
  r.system = doc["system"].get<std::string>();
  r.fingerprint = doc["fingerprint"].get<std::string>();
  if (doc.contains("inputs") && !doc["inputs"].is_object()) throw bad("/inputs", "must be an object");
  r.spec_json = doc.value("inputs", json::object());
  for (std::size_t k = 0; k < doc["variables"].size(); ++k) {
    const json& v = doc["variables"][k];
    const std::string ptr = "/variables/" + std::to_string(k);
    if (!v.is_object() || !v.contains("name") || !v["name"].is_string() || !v.contains("values") ||
        !v["values"].is_array() || v["values"].empty())
      throw bad(ptr, "a variable needs a \"name\" and a non-empty \"values\" array");
    SweepVariable sv;
    sv.name = v["name"].get<std::string>();
    sv.spec = v.value("spec", sv.name);
    for (const auto& x : v["values"]) {
      if (!x.is_number()) throw bad(ptr + "/values", "values must be numbers");
      sv.values.push_back(x.get<double>());
    }
    r.variables.push_back(sv);
  }
  const json units = doc.value("units", json::object());
  for (const auto& m : doc["metrics"]) {
    if (!m.is_string()) throw bad("/metrics", "metric names must be strings");
    const std::string key = m.get<std::string>();
    r.metrics.push_back(
        {key, units.contains(key) && units[key].is_string() ? units[key].get<std::string>() : ""});
  }
  r.num_points = 1;
  for (const auto& v : r.variables) r.num_points *= static_cast<long>(v.values.size());
  if (doc.contains("num_points") && doc["num_points"] != r.num_points)
    throw bad("/num_points", "does not match the variables (" + std::to_string(r.num_points) + ")");
  if (doc.contains("shard")) {
    const json& sh = doc["shard"];
    if (!sh.is_object() || !sh.value("index", json()).is_number_integer() ||
        !sh.value("count", json()).is_number_integer())
      throw bad("/shard", "expected {\"index\": I, \"count\": N}");
    r.shard = {sh["index"].get<int>(), sh["count"].get<int>()};
    if (r.shard.count < 1 || r.shard.index < 0 || r.shard.index >= r.shard.count)
      throw bad("/shard", "need 0 <= index < count");
  }
  std::set<long> seen;
  for (std::size_t k = 0; k < doc["points"].size(); ++k) {
    SweepPoint p =
        sweep_point_from_json(doc["points"][k], r.metrics.size(), file + ": /points/" + std::to_string(k));
    if (p.index < 0 || p.index >= r.num_points)
      throw bad("/points/" + std::to_string(k), "index out of range");
    if (!r.shard.contains(p.index))
      throw bad("/points/" + std::to_string(k), "point not in this file's shard");
    if (!seen.insert(p.index).second) throw bad("/points/" + std::to_string(k), "point listed twice");
    r.points.push_back(std::move(p));
  }
  sort_by_index(r.points);
  return r;
}

std::string SweepResult::to_csv() const {
  std::ostringstream out;
  out << "index";
  for (const auto& v : variables) out << ',' << v.name;
  for (const auto& m : metrics) out << ',' << m.key;
  out << ",grid_points,converged,error\n";
  for (const SweepPoint& p : points) {
    out << p.index;
    for (double x : point_values(p.index)) out << ',' << json(x).dump();
    for (double x : p.metrics) {
      out << ',';
      if (std::isfinite(x)) out << json(x).dump();
    }
    out << ',' << p.grid_points << ',' << (p.converged ? 1 : 0) << ',';
    if (!p.ok()) {
      std::string e = p.error;
      std::replace(e.begin(), e.end(), '\n', ' ');
      std::string quoted = "\"";
      for (char c : e) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
      out << quoted << '"';
    }
    out << '\n';
  }
  return out.str();
}

// ---------------------------------------------------------------- selection

SweepLimit SweepLimit::parse(const std::string& text) {
  SweepLimit l;
  for (const char* op : {">=", ">", "<"})
    if (text.find(op) != std::string::npos &&
        !(std::string(op) == "<" && text.find("<=") != std::string::npos))
      throw InputError("--limit " + text +
                       ": only upper limits METRIC<=VALUE are supported (every index is "
                       "smaller-is-better), not '" +
                       op + "'");
  auto pos = text.find("<=");
  std::size_t skip = 2;
  if (pos == std::string::npos) {
    pos = text.find('=');
    skip = 1;
  }
  if (pos == std::string::npos || pos == 0)
    throw InputError("--limit " + text +
                     ": expected METRIC<=VALUE (an upper limit; every index is smaller-is-better)");
  l.metric = text.substr(0, pos);
  const auto v = parse_number(text.substr(pos + skip));
  if (!v) throw InputError("--limit " + text + ": '" + text.substr(pos + skip) + "' is not a number");
  l.upper = *v;
  return l;
}

Selection select_points(const SweepResult& r, const SelectionSpec& spec) {
  Selection sel;
  sel.spec = spec;
  const std::vector<MetricInfo> chosen = resolve_metrics(
      r.metrics, spec.metrics.empty() ? std::vector<std::string>{"all"} : spec.metrics, "--select-metrics");
  std::vector<int> cols;
  for (const auto& m : chosen) {
    sel.metrics.push_back(m.key);
    cols.push_back(r.metric_column(m.key));
  }
  std::vector<std::pair<int, double>> limits;
  for (const auto& l : spec.limits) {
    const int c = r.metric_column(l.metric);
    if (c < 0)
      throw InputError("--limit " + l.metric + "<=" + format_number(l.upper) + ": '" + l.metric +
                       "' is not a metric of the sweep" + did_you_mean(l.metric, keys_of(r.metrics)) +
                       "; metrics: " + join(keys_of(r.metrics)));
    limits.emplace_back(c, l.upper);
  }
  int gvar = -1;
  if (!spec.group_by.empty()) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < r.variables.size(); ++k) {
      names.push_back(r.variables[k].name);
      if (r.variables[k].name == spec.group_by) gvar = static_cast<int>(k);
    }
    if (gvar < 0)
      throw InputError("--group-by " + spec.group_by + ": not a variable of the sweep" +
                       did_you_mean(spec.group_by, names) + "; variables: " + join(names));
  }
  // Group of a point: the digit of the group variable in the point index.
  long stride = 1;
  if (gvar >= 0)
    for (std::size_t k = static_cast<std::size_t>(gvar) + 1; k < r.variables.size(); ++k)
      stride *= static_cast<long>(r.variables[k].values.size());
  const std::size_t ngroups = gvar >= 0 ? r.variables[gvar].values.size() : 1;
  sel.groups.resize(ngroups);
  for (std::size_t g = 0; g < ngroups; ++g)
    if (gvar >= 0) {
      sel.groups[g].has_value = true;
      sel.groups[g].value = r.variables[gvar].values[g];
    }
  std::vector<std::vector<const SweepPoint*>> members(ngroups);
  for (const SweepPoint& p : r.points) {
    if (!p.ok()) continue;
    bool ok = true;
    for (const auto& [c, upper] : limits) ok = ok && p.metrics[c] <= upper;
    for (int c : cols) ok = ok && std::isfinite(p.metrics[c]);
    if (!ok) continue;
    const std::size_t g =
        gvar >= 0 ? static_cast<std::size_t>((p.index / stride) % static_cast<long>(ngroups)) : 0;
    members[g].push_back(&p);
  }
  for (std::size_t g = 0; g < ngroups; ++g) {
    SelectionGroup& G = sel.groups[g];
    if (members[g].empty()) continue;
    G.min.assign(cols.size(), std::numeric_limits<double>::infinity());
    G.max.assign(cols.size(), -std::numeric_limits<double>::infinity());
    for (const SweepPoint* p : members[g]) {
      G.feasible.push_back(p->index);
      for (std::size_t k = 0; k < cols.size(); ++k) {
        G.min[k] = std::min(G.min[k], p->metrics[cols[k]]);
        G.max[k] = std::max(G.max[k], p->metrics[cols[k]]);
      }
    }
    double best = -1;
    for (const SweepPoint* p : members[g]) {
      std::vector<double> eta(cols.size());
      double mean = 0;
      for (std::size_t k = 0; k < cols.size(); ++k) {
        const double range = G.max[k] - G.min[k];
        eta[k] = range > 0 ? (G.max[k] - p->metrics[cols[k]]) / range : 1.0;
        mean += eta[k] / static_cast<double>(cols.size());
      }
      if (mean > best) {  // ties keep the lower index
        best = mean;
        G.best = p->index;
      }
      G.eta[p->index] = eta;
    }
  }
  return sel;
}

void check_selection(const SweepEvaluator& ev, const SelectionSpec& spec) {
  if (spec.empty()) return;
  SweepResult probe;  // no points: only the names are checked
  probe.variables = ev.spec().variables;
  probe.metrics = ev.metrics();
  (void)select_points(probe, spec);
}

// ---------------------------------------------------------------- merging shards

SweepResult merge_sweep_results(const std::vector<SweepResult>& shards,
                                const std::vector<std::string>& files) {
  if (shards.empty()) throw InputError("merge: no sweep files given");
  const SweepResult& a = shards.front();
  std::vector<int> seen_shard(static_cast<std::size_t>(a.shard.count), -1);
  for (std::size_t k = 0; k < shards.size(); ++k) {
    const SweepResult& s = shards[k];
    if (s.fingerprint != a.fingerprint)
      throw InputError(files[k] + ": not a shard of the same sweep as " + files[0] +
                       " (the fingerprints differ: other inputs, options or file contents)");
    if (s.shard.count != a.shard.count)
      throw InputError(files[k] + ": shard " + std::to_string(s.shard.index) + "/" +
                       std::to_string(s.shard.count) + " does not match " + files[0] + " (/" +
                       std::to_string(a.shard.count) + ")");
    int& slot = seen_shard[static_cast<std::size_t>(s.shard.index)];
    if (slot >= 0)
      throw InputError(files[k] + ": shard " + std::to_string(s.shard.index) + " is also in " + files[slot]);
    slot = static_cast<int>(k);
  }
  std::vector<std::string> missing;
  for (std::size_t i = 0; i < seen_shard.size(); ++i)
    if (seen_shard[i] < 0) missing.push_back(std::to_string(i) + "/" + std::to_string(a.shard.count));
  if (!missing.empty()) throw InputError("merge: shards " + join(missing) + " are missing");
  SweepResult out = a;
  out.shard = {0, 1};
  out.points.clear();
  out.selection.reset();
  for (const auto& s : shards) out.points.insert(out.points.end(), s.points.begin(), s.points.end());
  sort_by_index(out.points);
  if (static_cast<long>(out.points.size()) != out.num_points)
    throw InputError("merge: the shards hold " + std::to_string(out.points.size()) + " of " +
                     std::to_string(out.num_points) +
                     " points (an unfinished shard? finish it with --resume)");
  return out;
}

// ---------------------------------------------------------------- checkpoints

SweepCheckpoint::SweepCheckpoint(const std::string& path, const std::string& fingerprint, Shard shard)
    : path_(path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const bool fresh = !fs::exists(path, ec) || fs::file_size(path, ec) == 0;
  if (!fresh) {
    // Drop a torn last line so that appended points start on a line of their own.
    std::ifstream in(path, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto last = text.rfind('\n');
    const std::uintmax_t keep = last == std::string::npos ? 0 : last + 1;
    if (keep != text.size()) fs::resize_file(path, keep, ec);
  }
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw InputError(path + ": cannot open the checkpoint for writing (does its directory exist?)");
  if (fresh || std::filesystem::file_size(path, ec) == 0) {
    const json h = {{"checkpoint", "hydronet-sweep/1"},
                    {"fingerprint", fingerprint},
                    {"shard", {{"index", shard.index}, {"count", shard.count}}}};
    const std::string line = h.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
    if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0)
      throw InputError(path + ": cannot write the checkpoint");
  }
}

SweepCheckpoint::~SweepCheckpoint() {
  if (file_) std::fclose(file_);
}

void SweepCheckpoint::append(const SweepPoint& p) {
  const std::string line = sweep_point_json(p).dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
  if (std::fputs(line.c_str(), file_) < 0 || std::fflush(file_) != 0)
    throw InputError(path_ + ": cannot write the checkpoint (disk full?)");
}

std::vector<SweepPoint> SweepCheckpoint::read(const std::string& path, const std::string& fingerprint,
                                              Shard shard, std::size_t num_metrics, long num_points) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": the checkpoint is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read the checkpoint");
  std::vector<std::string> lines;
  std::string line;
  bool torn = false;
  while (std::getline(in, line)) {
    if (in.eof()) torn = true;  // no newline after the last line
    lines.push_back(line);
  }
  if (torn) lines.pop_back();
  if (lines.empty()) return {};
  json head;
  try {
    head = json::parse(lines[0]);
  } catch (const json::exception&) {
    throw InputError(path + ":1: not a hydronet sweep checkpoint");
  }
  const auto string_at = [&](const char* key) {
    return head.is_object() && head.contains(key) && head[key].is_string() ? head[key].get<std::string>()
                                                                           : "";
  };
  const auto int_at = [](const json& o, const char* key) {
    return o.is_object() && o.contains(key) && o[key].is_number_integer() ? o[key].get<long>() : -1L;
  };
  if (string_at("checkpoint") != "hydronet-sweep/1")
    throw InputError(path + ":1: not a hydronet sweep checkpoint");
  if (string_at("fingerprint") != fingerprint)
    throw InputError(path +
                     ": the checkpoint belongs to a different sweep (the inputs, options or input files "
                     "changed); delete it to start again");
  const json sh = head.contains("shard") ? head["shard"] : json();
  if (int_at(sh, "index") != shard.index || int_at(sh, "count") != shard.count)
    throw InputError(path + ": the checkpoint is for shard " + std::to_string(int_at(sh, "index")) + "/" +
                     std::to_string(int_at(sh, "count")) + ", not " + std::to_string(shard.index) + "/" +
                     std::to_string(shard.count));
  std::vector<SweepPoint> out;
  std::set<long> seen;
  for (std::size_t k = 1; k < lines.size(); ++k) {
    const std::string where = path + ":" + std::to_string(k + 1);
    json j;
    try {
      j = json::parse(lines[k]);
    } catch (const json::exception&) {
      throw InputError(where + ": not a JSON line (a damaged checkpoint; delete it to start again)");
    }
    SweepPoint p = sweep_point_from_json(j, num_metrics, where);
    if (p.index < 0 || (num_points >= 0 && p.index >= num_points))
      throw InputError(where + ": point " + std::to_string(p.index) + " is not a point of this sweep (0 .. " +
                       std::to_string(num_points - 1) + "); a damaged checkpoint: delete it to start again");
    if (!shard.contains(p.index))
      throw InputError(where + ": point " + std::to_string(p.index) + " is not in this shard");
    if (seen.insert(p.index).second) out.push_back(std::move(p));
  }
  return out;
}

}  // namespace hydronet
