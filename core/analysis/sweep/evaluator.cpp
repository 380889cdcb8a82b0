#include <hydronet/analysis/sweep/evaluator.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <set>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/sha256.hpp>
#include <hydronet/network/ac_solver.hpp>

namespace hydronet {

using nlohmann::json;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

bool matches(const std::string& request, const std::string& key) {
  return request == "all" || key == request ||
         (request.size() > 1 && request.back() == '*' &&
          key.compare(0, request.size() - 1, request, 0, request.size() - 1) == 0);
}

}  // namespace

std::vector<std::string> metric_keys(const std::vector<MetricInfo>& metrics) {
  std::vector<std::string> out;
  for (const auto& m : metrics) out.push_back(m.key);
  return out;
}

std::vector<MetricInfo> resolve_metrics(const std::vector<MetricInfo>& available,
                                        const std::vector<std::string>& requested, const std::string& field) {
  std::vector<std::string> req = requested;
  if (req.empty())
    req = {"roll_angle", "suspension_roll_angle", "pitch_angle", "heave_acceleration", "a_w", "sws.*",
           "dlc.*"};
  std::vector<MetricInfo> out;
  std::set<std::string> seen;
  const bool defaults = requested.empty();
  for (const std::string& r : req) {
    bool found = false;
    for (const MetricInfo& m : available) {
      if (!matches(r, m.key)) continue;
      if (seen.insert(m.key).second) out.push_back(m);
      found = true;
    }
    // The default list names what a vehicle may lack (no roll DOF, no struts).
    if (!found && !defaults)
      throw InputError::for_field(field, r + ": not a metric of this system" +
                                             did_you_mean(r, metric_keys(available)) +
                                             "; metrics: " + join(metric_keys(available)) +
                                             " (or 'all', or a prefix such as 'dlc.*')");
  }
  if (out.empty()) throw InputError::for_field(field, "the system has none of the requested metrics");
  return out;
}

void sort_by_index(std::vector<SweepPoint>& points) {
  std::sort(points.begin(), points.end(),
            [](const SweepPoint& a, const SweepPoint& b) { return a.index < b.index; });
}

SweepEvaluator::SweepEvaluator(SweepSpec spec, const Registry& registry)
    : spec_(std::move(spec)),
      registry_(registry),
      base_(System::load(spec_.system)),
      road_(RoadSpectrum::parse(spec_.road)),
      coherence_(parse_coherence(spec_.coherence)) {
  if (spec_.speed_kmh) check_speed_kmh(*spec_.speed_kmh);
  RandomResponseOptions options;
  options.f_min_hz = spec_.f_min_hz;
  options.f_max_hz = spec_.f_max_hz;
  options.tolerance = spec_.tolerance;
  check_random_response_options(options);
  for (const auto& a : spec_.sets) base_.set_from_string(a);
  check_variables();
  // Values given with a unit are checked as --set checks them: against the unit
  // the parameter is defined with, or (one defined by a bare number) by the
  // build below against the component parameters that use it.
  for (const auto& v : spec_.variables) {
    if (v.first_quantity.empty()) continue;
    try {
      base_.set_from_string(v.name + "=" + v.first_quantity);
    } catch (const InputError& e) {
      throw InputError::for_field("variables", v.spec + ": " + e.what());
    }
  }
  // The metrics from the system as given (built once: a broken system fails here, not per point).
  SystemBuildOptions bo;
  bo.skip_lumped_network = true;
  const SystemModel m = [&] {
    try {
      return base_.build(registry_, bo);
    } catch (const InputError& e) {
      // A variable's unit refused where its parameter is used: say it is --vary's.
      const std::string what = e.what();
      for (const auto& v : spec_.variables)
        if (!v.first_quantity.empty() && what.find("$" + v.name + " ") != std::string::npos)
          throw InputError::for_field("variables", v.spec + ": " + what);
      throw;
    }
  }();
  metrics_ = resolve_metrics(random_response_metrics(m.vehicle), spec_.metrics);
  // Record the speed actually used (the system's operating point when not given).
  if (!spec_.speed_kmh) spec_.speed_kmh = m.operating_point.speed_kmh;

  json canonical = spec_.to_json();
  canonical.erase("system");
  std::string bytes = canonical.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
  for (const auto& k : metrics_) bytes += k.key + ",";
  for (const auto& f : base_.files()) bytes += "\n" + sha256_file(f);
  if (spec_.road.rfind("table:", 0) == 0) bytes += "\n" + sha256_file(spec_.road.substr(6));
  fingerprint_ = sha256_hex(bytes);
}

// Each variable once, with values, naming a parameter of the system (or speed_kmh > 0).
void SweepEvaluator::check_variables() const {
  std::set<std::string> names;
  for (const auto& v : spec_.variables) {
    auto bad = [&](const std::string& why) {
      return InputError::for_field("variables", v.spec + ": " + why);
    };
    if (!names.insert(v.name).second) throw bad("'" + v.name + "' is varied twice");
    if (v.values.empty()) throw bad("no values");
    if (v.name == "speed_kmh") {
      for (double x : v.values)
        if (!(x > 0)) throw bad("speed " + format_number(x) + " km/h must be > 0");
      continue;
    }
    std::vector<std::string> defined;
    if (const Netlist* nl = base_.netlist())
      for (const auto& kv : nl->parameters()) defined.push_back(kv.first);
    for (const auto& kv : base_.vehicle().parameters()) defined.push_back(kv.first);
    if (std::find(defined.begin(), defined.end(), v.name) == defined.end())
      throw bad(spec_.system + " (its netlist and vehicle) defines no parameter '" + v.name + "'" +
                did_you_mean(v.name, defined) + "; parameters: " + join(defined) + ", or speed_kmh");
  }
  const std::string too_many = grid_size_problem(spec_.variables);
  if (!too_many.empty()) throw InputError::for_field("variables", too_many);
}

SweepPoint SweepEvaluator::evaluate(long index) const {
  SweepPoint p;
  p.index = index;
  p.metrics.assign(metrics_.size(), kNaN);
  try {
    System sys = base_;
    double speed = *spec_.speed_kmh;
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

}  // namespace hydronet
