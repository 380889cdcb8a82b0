#include <hydronet/analysis/sweep/selection.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <hydronet/analysis/sweep/result_io.hpp>
#include <hydronet/base/diagnostics.hpp>

namespace hydronet {

namespace {

// The column of the group_by variable (-1: no grouping).
int group_variable(const SweepResult& r, const std::string& group_by) {
  if (group_by.empty()) return -1;
  std::vector<std::string> names;
  int found = -1;
  for (std::size_t k = 0; k < r.variables.size(); ++k) {
    names.push_back(r.variables[k].name);
    if (r.variables[k].name == group_by) found = static_cast<int>(k);
  }
  if (found >= 0) return found;
  throw InputError::for_field("group_by", group_by + ": not a variable of the sweep" +
                                              did_you_mean(group_by, names) + "; variables: " + join(names));
}

// Range of each selection column over the group's feasible points, then eta
// and the best compromise (largest mean eta; ties keep the lower index).
void score_group(const std::vector<const SweepPoint*>& members, const std::vector<int>& cols,
                 SelectionGroup& G) {
  if (members.empty()) return;
  G.min.assign(cols.size(), std::numeric_limits<double>::infinity());
  G.max.assign(cols.size(), -std::numeric_limits<double>::infinity());
  for (const SweepPoint* p : members) {
    G.feasible.push_back(p->index);
    for (std::size_t k = 0; k < cols.size(); ++k) {
      G.min[k] = std::min(G.min[k], p->metrics[cols[k]]);
      G.max[k] = std::max(G.max[k], p->metrics[cols[k]]);
    }
  }
  double best = -1;
  for (const SweepPoint* p : members) {
    std::vector<double> eta(cols.size());
    double mean = 0;
    for (std::size_t k = 0; k < cols.size(); ++k) {
      const double range = G.max[k] - G.min[k];
      eta[k] = range > 0 ? (G.max[k] - p->metrics[cols[k]]) / range : 1.0;
      mean += eta[k] / static_cast<double>(cols.size());
    }
    if (mean > best) {
      best = mean;
      G.best = p->index;
    }
    G.eta[p->index] = eta;
  }
}

}  // namespace

SweepLimit SweepLimit::parse(const std::string& text) {
  auto bad = [&](const std::string& why) { return InputError::for_field("limits", text + ": " + why); };
  SweepLimit l;
  for (const char* op : {">=", ">", "<"})
    if (text.find(op) != std::string::npos &&
        !(std::string(op) == "<" && text.find("<=") != std::string::npos))
      throw bad("only upper limits METRIC<=VALUE are supported (every index is smaller-is-better), not '" +
                std::string(op) + "'");
  auto pos = text.find("<=");
  std::size_t skip = 2;
  if (pos == std::string::npos) {
    pos = text.find('=');
    skip = 1;
  }
  if (pos == std::string::npos || pos == 0)
    throw bad("expected METRIC<=VALUE (an upper limit; every index is smaller-is-better)");
  l.metric = text.substr(0, pos);
  const auto v = parse_number(text.substr(pos + skip));
  if (!v) throw bad("'" + text.substr(pos + skip) + "' is not a number");
  l.upper = *v;
  return l;
}

Selection select_points(const SweepResult& r, const SelectionSpec& spec) {
  Selection sel;
  sel.spec = spec;
  const std::vector<MetricInfo> chosen = resolve_metrics(
      r.metrics, spec.metrics.empty() ? std::vector<std::string>{"all"} : spec.metrics, "selection_metrics");
  std::vector<int> cols;
  for (const auto& m : chosen) {
    sel.metrics.push_back(m.key);
    cols.push_back(r.metric_column(m.key));
  }
  std::vector<std::pair<int, double>> limits;
  for (const auto& l : spec.limits) {
    const int c = r.metric_column(l.metric);
    if (c < 0)
      throw InputError::for_field("limits", l.metric + "<=" + format_number(l.upper) + ": '" + l.metric +
                                                "' is not a metric of the sweep" +
                                                did_you_mean(l.metric, metric_keys(r.metrics)) +
                                                "; metrics: " + join(metric_keys(r.metrics)));
    limits.emplace_back(c, l.upper);
  }
  const int gvar = group_variable(r, spec.group_by);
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
  for (std::size_t g = 0; g < ngroups; ++g) score_group(members[g], cols, sel.groups[g]);
  return sel;
}

void check_selection(const SweepEvaluator& ev, const SelectionSpec& spec) {
  if (spec.empty()) return;
  SweepResult probe;  // no points: only the names are checked
  probe.variables = ev.spec().variables;
  probe.metrics = ev.metrics();
  (void)select_points(probe, spec);
}

}  // namespace hydronet
