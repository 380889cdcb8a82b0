// Feasible-set selection and the best compromise of a sweep result
// (Ding et al. 2016 Fig. 20-21): upper limits on the indexes define the
// feasible set; the best compromise is the feasible point with the largest
// mean eta_k(x) = (max_k - x_k)/(max_k - min_k) over the feasible set.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace hydronet {

class SweepEvaluator;
struct SweepResult;

struct SweepLimit {
  std::string metric;
  double upper = 0;
  // "METRIC<=VALUE" or "METRIC=VALUE"; InputError (field "limits").
  static SweepLimit parse(const std::string& text);
};

struct SelectionSpec {
  std::vector<SweepLimit> limits;
  std::vector<std::string> metrics;  // normalised indexes (empty: all metrics of the sweep)
  std::string group_by;              // a variable: one selection per value
  bool empty() const { return limits.empty() && group_by.empty() && metrics.empty(); }
};

struct SelectionGroup {
  bool has_value = false;
  double value = 0;                         // of the group_by variable
  std::vector<long> feasible;               // point indices meeting every limit (and evaluated)
  long best = -1;                           // feasible point with the largest mean eta (-1: none feasible)
  std::vector<double> min, max;             // per selection metric over the feasible set
  std::map<long, std::vector<double>> eta;  // per feasible point
};

struct Selection {
  SelectionSpec spec;
  std::vector<std::string> metrics;  // resolved
  std::vector<SelectionGroup> groups;
};

// eta_k(x) = (max_k - x_k)/(max_k - min_k) over the feasible set (1 when max = min).
// InputError with field "limits", "group_by" or "selection_metrics" for names
// the sweep does not have.
Selection select_points(const SweepResult& result, const SelectionSpec& spec);
// Checks the names in `spec` against the sweep's metrics and variables before
// anything is evaluated (InputError as select_points would throw).
void check_selection(const SweepEvaluator& evaluator, const SelectionSpec& spec);

}  // namespace hydronet
