// Sweep results on disk: the result document (JSON format hydronet-sweep/1,
// and CSV), the merge of the shards of one sweep, and the checkpoint format
// that lets an interrupted run resume (see runner.hpp).
#pragma once

#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/sweep/evaluator.hpp>
#include <hydronet/analysis/sweep/grid.hpp>
#include <hydronet/analysis/sweep/selection.hpp>

namespace hydronet {

struct SweepResult {
  std::string format = "hydronet-sweep/1";
  nlohmann::json spec_json;  // SweepSpec::to_json()
  std::string system;
  std::vector<SweepVariable> variables;
  std::vector<MetricInfo> metrics;
  std::string fingerprint;
  long num_points = 0;
  Shard shard;
  std::vector<SweepPoint> points;  // sorted by index
  std::optional<Selection> selection;

  static SweepResult from(const SweepEvaluator& evaluator, Shard shard, std::vector<SweepPoint> points);
  std::vector<double> point_values(long index) const;
  int metric_column(const std::string& key) const;  // -1 if absent
  nlohmann::json to_json() const;
  static SweepResult from_json(const nlohmann::json& doc, const std::string& file);  // InputError
  std::string to_csv() const;
};

// One result from the shards of one sweep: same fingerprint, every point once.
SweepResult merge_sweep_results(const std::vector<SweepResult>& shards,
                                const std::vector<std::string>& files);

// ---- Checkpoints ----
// JSON lines: a header {"checkpoint": "hydronet-sweep/1", "fingerprint", "shard"}
// then one line per finished point, flushed as it is written. A torn last line
// (a killed process) is ignored.
// InputError (field "checkpoint") when `path` names a directory, a device, a
// FIFO or a socket, or holds control characters; a missing file is fine (a new
// checkpoint).
void check_checkpoint_path(const std::string& path);

class SweepCheckpoint {
 public:
  // Opens for appending; writes the header when the file is new or empty.
  SweepCheckpoint(const std::string& path, const std::string& fingerprint, Shard shard);
  ~SweepCheckpoint();
  SweepCheckpoint(const SweepCheckpoint&) = delete;
  SweepCheckpoint& operator=(const SweepCheckpoint&) = delete;
  void append(const SweepPoint& point);
  // The points of an existing checkpoint; InputError when it belongs to another sweep or shard.
  // Indices outside 0 .. num_points-1 are refused (num_points < 0: not checked).
  static std::vector<SweepPoint> read(const std::string& path, const std::string& fingerprint, Shard shard,
                                      std::size_t num_metrics, long num_points = -1);

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
};

// One point as a checkpoint line holds it (numbers round-trip exactly; NaN as null).
nlohmann::json sweep_point_json(const SweepPoint& point);
SweepPoint sweep_point_from_json(const nlohmann::json& j, std::size_t num_metrics, const std::string& where);
// Points as checkpoint lines, one JSON line each (to move them between processes),
// and back, sorted by index.
std::string sweep_points_to_lines(const std::vector<SweepPoint>& points);
std::vector<SweepPoint> sweep_points_from_lines(const std::string& text, std::size_t num_metrics,
                                                const std::string& where);

}  // namespace hydronet
