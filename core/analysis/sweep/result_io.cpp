#include <hydronet/analysis/sweep/result_io.hpp>

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/base/limits.hpp>

namespace hydronet {

using nlohmann::json;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

// The value of `j` when it is an integer from lo to hi (nlohmann's get<int>()
// would wrap a larger one silently).
std::optional<long> integer_in(const json& j, long lo, long hi) {
  if (j.is_number_unsigned()) {
    const auto u = j.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<long>::max())) return std::nullopt;
    const auto v = static_cast<long>(u);
    return v >= lo && v <= hi ? std::optional<long>(v) : std::nullopt;
  }
  if (!j.is_number_integer()) return std::nullopt;
  const auto v = j.get<std::int64_t>();
  return v >= lo && v <= hi ? std::optional<long>(static_cast<long>(v)) : std::nullopt;
}

// One line of JSON, nesting bounded like every input (json_io).
json parse_line(const std::string& line, const std::string& where) {
  try {
    return parse_json_text(line, where);
  } catch (const InputError&) {
    return json::value_t::discarded;
  }
}

}  // namespace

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
  // The range of the sweep is the caller's check; here only what a long holds.
  const std::optional<long> index =
      integer_in(j["index"], std::numeric_limits<long>::min(), std::numeric_limits<long>::max());
  if (!index) throw bad("/index: " + show_json(j["index"]) + " is not a point index (out of range)");
  p.index = *index;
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
  if (j.contains("grid_points") && j["grid_points"].is_number_integer()) {
    const std::optional<long> g = integer_in(j["grid_points"], 0, std::numeric_limits<int>::max());
    if (!g)
      throw bad("point " + std::to_string(p.index) + ": /grid_points: " + show_json(j["grid_points"]) +
                " is not a count of frequency points");
    p.grid_points = static_cast<int>(*g);
  }
  if (j.contains("converged") && j["converged"].is_boolean()) p.converged = j["converged"].get<bool>();
  if (j.contains("error")) {
    if (!j["error"].is_string())
      throw bad("point " + std::to_string(p.index) + ": \"error\" must be a string");
    p.error = j["error"].get<std::string>();
  }
  return p;
}

std::string sweep_points_to_lines(const std::vector<SweepPoint>& points) {
  std::string text;
  for (const auto& p : points)
    text += sweep_point_json(p).dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
  return text;
}

std::vector<SweepPoint> sweep_points_from_lines(const std::string& text, std::size_t num_metrics,
                                                const std::string& where) {
  std::vector<SweepPoint> out;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string line = text.substr(start, end == std::string::npos ? std::string::npos : end - start);
    const json j = parse_line(line, where);
    if (j.is_discarded()) throw InputError(where + ": not a JSON line");
    out.push_back(sweep_point_from_json(j, num_metrics, where));
    if (end == std::string::npos) break;
    start = end + 1;
  }
  sort_by_index(out);
  return out;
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
    if (v.contains("spec") && !v["spec"].is_string())
      throw bad(ptr + "/spec", "must be a string, got " + show_json(v["spec"]));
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
  const std::string too_many = grid_size_problem(r.variables);
  if (!too_many.empty()) throw bad("/variables", "the variables give " + too_many);
  r.num_points = grid_num_points(r.variables);
  if (doc.contains("num_points") && doc["num_points"] != r.num_points)
    throw bad("/num_points", "does not match the variables (" + std::to_string(r.num_points) + ")");
  if (doc.contains("shard")) {
    const json& sh = doc["shard"];
    if (!sh.is_object() || !sh.value("index", json()).is_number_integer() ||
        !sh.value("count", json()).is_number_integer())
      throw bad("/shard", "expected {\"index\": I, \"count\": N}");
    const std::optional<long> count = integer_in(sh["count"], 1, kMaxSweepShards);
    if (!count)
      throw bad("/shard/count", show_json(sh["count"]) + " must be from 1 to " +
                                    std::to_string(kMaxSweepShards) + " (the limit on shards)");
    const std::optional<long> index = integer_in(sh["index"], 0, *count - 1);
    if (!index) throw bad("/shard/index", show_json(sh["index"]) + ": need 0 <= index < count");
    r.shard = {static_cast<int>(*index), static_cast<int>(*count)};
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
  std::size_t num_missing = 0;
  for (std::size_t i = 0; i < seen_shard.size(); ++i)
    if (seen_shard[i] < 0 && ++num_missing <= 10)
      missing.push_back(std::to_string(i) + "/" + std::to_string(a.shard.count));
  if (num_missing > missing.size())
    missing.push_back("and " + std::to_string(num_missing - missing.size()) + " more");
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
                     " points (an unfinished shard? resume it from its checkpoint)");
  return out;
}

// ---------------------------------------------------------------- checkpoints

void check_checkpoint_path(const std::string& path) {
  check_path_text(path, "checkpoint");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return;  // a new checkpoint
  if (S_ISDIR(st.st_mode))
    throw InputError::for_field("checkpoint", path +
                                                  ": is a directory; the checkpoint must be a file (name a "
                                                  "file inside the directory)");
  if (!S_ISREG(st.st_mode))
    throw InputError::for_field("checkpoint",
                                path +
                                    ": is not a regular file (a device, FIFO or socket); the checkpoint "
                                    "must be a regular file");
}

SweepCheckpoint::SweepCheckpoint(const std::string& path, const std::string& fingerprint, Shard shard)
    : path_(path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  check_checkpoint_path(path);
  const bool fresh = !fs::exists(path, ec) || fs::file_size(path, ec) == 0;
  if (!fresh) {
    // Drop a torn last line so that appended points start on a line of their own.
    const std::string text = read_text_file(path, "checkpoint");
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
  check_checkpoint_path(path);
  const std::string text = read_text_file(path, "checkpoint");
  // Whole lines only: a last line without its newline is torn (a killed process).
  std::vector<std::string> lines;
  for (std::size_t start = 0, end = 0; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    lines.push_back(text.substr(start, end - start));
  if (lines.empty()) return {};
  const json head = parse_line(lines[0], path + ":1");
  if (head.is_discarded()) throw InputError(path + ":1: not a hydronet sweep checkpoint");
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
    const json j = parse_line(lines[k], where);
    if (j.is_discarded())
      throw InputError(where + ": not a JSON line (a damaged checkpoint; delete it to start again)");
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
