// Bounded work in sweeps (core/base/limits.hpp, core/analysis/sweep/):
//  * a variable of a million values is parsed in O(n log n) (the duplicate
//    check was quadratic: hours), and duplicates are still found;
//  * the point count (the product of the axes) is computed without overflow
//    and limited, in a spec and in a result file;
//  * counts read from result files (shards, point indices, frequency points)
//    are range-checked before use (2^31 - 1 shards allocated 8.6 GB; 10^20
//    points overflowed a long);
//  * a checkpoint that is a directory, a device or a FIFO is refused, not read.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/sweep.hpp>
#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/limits.hpp>
#include <hydronet/components/register.hpp>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

using nlohmann::json;

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(SweepLimits, AMillionValuesParseFastAndDuplicatesAreFound) {
  const SweepVariable v = parse_sweep_variable("R_T=1:2:1000000");
  ASSERT_EQ(v.values.size(), 1000000u);
  EXPECT_EQ(v.values.front(), 1.0);
  EXPECT_EQ(v.values.back(), 2.0);
  const InputError e = input_error([] { (void)parse_sweep_variable("R_T=3,1,2,1"); });
  EXPECT_EQ(e.field(), "variables");
  EXPECT_TRUE(has(e.what(), "R_T=3,1,2,1: the value 1 occurs twice")) << e.what();
  EXPECT_TRUE(has(input_error([] { (void)parse_sweep_variable("R_T=1:2:1000001"); }).what(),
                  "must be a whole number from 1 to 1000000 (the limit on a variable's values)"));
}

std::vector<SweepVariable> axes(int count, int values) {
  std::vector<SweepVariable> out;
  for (int k = 0; k < count; ++k) {
    SweepVariable v;
    v.name = "x" + std::to_string(k);
    for (int i = 0; i < values; ++i) v.values.push_back(i);
    out.push_back(v);
  }
  return out;
}

TEST(SweepLimits, PointCountSaturatesInsteadOfOverflowing) {
  EXPECT_EQ(grid_num_points(axes(7, 10)), 10000000);
  EXPECT_TRUE(grid_size_problem(axes(7, 10)).empty());
  EXPECT_EQ(grid_num_points(axes(8, 10)), kMaxSweepPoints + 1);
  EXPECT_EQ(grid_num_points(axes(20, 10)), kMaxSweepPoints + 1);  // 10^20 > 2^63
  EXPECT_EQ(
      grid_size_problem(axes(3, 1000)),
      "1000 x 1000 x 1000 points, more than the limit of 10000000 points of a sweep; split the study into "
      "several sweeps");
}

TEST(SweepLimits, ASpecOverThePointLimitIsRefusedByField) {
  SweepSpec s;
  s.system = source_path("netlists/systems/quarter_car_strut.json");
  s.variables = {parse_sweep_variable("R_B=1e9:2e9:1000000"), parse_sweep_variable("V_P=2e-4:4e-4:20")};
  const InputError e = input_error([&] { SweepEvaluator ev(s, default_registry()); });
  EXPECT_EQ(e.field(), "variables");
  EXPECT_TRUE(has(e.what(), "1000000 x 20 points, more than the limit of 10000000 points")) << e.what();
}

// A result document with no points: `variables` axes of `values` values.
json result_doc(int variables, int values, int shard_index = 0, long long shard_count = 1) {
  json vars = json::array();
  for (const SweepVariable& v : axes(variables, values))
    vars.push_back({{"name", v.name}, {"values", v.values}});
  return {{"format", "hydronet-sweep/1"},
          {"system", "s.json"},
          {"fingerprint", "f"},
          {"variables", vars},
          {"metrics", {"a_w"}},
          {"points", json::array()},
          {"shard", {{"index", shard_index}, {"count", shard_count}}}};
}

TEST(SweepLimits, ResultFilesDeclaringTooManyPointsOrShardsAreRefused) {
  EXPECT_NO_THROW((void)SweepResult::from_json(result_doc(2, 10), "ok.json"));
  std::string m = input_error([] { (void)SweepResult::from_json(result_doc(20, 10), "big.json"); }).what();
  EXPECT_TRUE(has(m, "big.json: /variables: the variables give 10 x 10")) << m;
  EXPECT_TRUE(has(m, "points, more than the limit of 10000000 points")) << m;
  // 2^31 - 1 shards (a vector of that many slots in merge); 2^32 + 1 wrapped to 1 through get<int>().
  for (long long count : {2147483647LL, 4294967297LL, 0LL}) {
    m = input_error([&] { (void)SweepResult::from_json(result_doc(1, 2, 0, count), "sh.json"); }).what();
    EXPECT_TRUE(has(m, "sh.json: /shard/count: " + std::to_string(count) +
                           " must be from 1 to 1000000 (the limit on shards)"))
        << m;
  }
  json doc = result_doc(1, 2, 0, 1);
  doc["shard"]["index"] = 4294967296LL;  // wrapped to 0 through get<int>()
  EXPECT_TRUE(has(input_error([&] { (void)SweepResult::from_json(doc, "sh.json"); }).what(),
                  "sh.json: /shard/index: 4294967296: need 0 <= index < count"));
  doc = result_doc(1, 2);
  doc["points"] = json::array({{{"index", 18446744073709551615ULL}, {"metrics", {1.0}}}});
  EXPECT_TRUE(has(input_error([&] { (void)SweepResult::from_json(doc, "p.json"); }).what(),
                  "p.json: /points/0: /index: 18446744073709551615 is not a point index (out of range)"));
  doc["points"] = json::array({{{"index", 9223372036854775807LL}, {"metrics", {1.0}}}});
  EXPECT_TRUE(has(input_error([&] { (void)SweepResult::from_json(doc, "p.json"); }).what(),
                  "p.json: /points/0: index out of range"));
  doc["points"] = json::array({{{"index", 0}, {"metrics", {1.0}}, {"grid_points", 4294967296LL}}});
  EXPECT_TRUE(has(input_error([&] { (void)SweepResult::from_json(doc, "p.json"); }).what(),
                  "/grid_points: 4294967296 is not a count of frequency points"));
}

TEST(SweepLimits, MergeNamesAFewMissingShardsOfAMillion) {
  const SweepResult a = SweepResult::from_json(result_doc(1, 2, 0, kMaxSweepShards), "a.json");
  const std::string m = input_error([&] { (void)merge_sweep_results({a}, {"a.json"}); }).what();
  EXPECT_TRUE(has(m, "merge: shards 1/1000000, 2/1000000,")) << m.substr(0, 200);
  EXPECT_TRUE(has(m, "10/1000000, and 999989 more are missing")) << m.substr(0, 400);
  EXPECT_LT(m.size(), 400u);
}

TEST(SweepLimits, CheckpointsThatAreNotRegularFilesAreRefusedUnread) {
  const std::string dir = fresh_dir("sweep_limits_checkpoint");
  const std::string fifo = dir + "/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& p : {dir, std::string("/dev/zero"), fifo}) {
    const InputError e = input_error([&] { (void)SweepCheckpoint::read(p, "f", Shard{}, 1); });
    EXPECT_EQ(e.field(), "checkpoint") << p;
    EXPECT_TRUE(has(e.what(), p + ": is ")) << e.what();
    EXPECT_THROW(SweepCheckpoint(p, "f", Shard{}), InputError) << p;
  }
  EXPECT_TRUE(has(input_error([&] { (void)SweepCheckpoint::read(dir, "f", Shard{}, 1); }).what(),
                  dir + ": is a directory; the checkpoint must be a file"));
  // The runner: a directory is not "a checkpoint of an unfinished run".
  SweepSpec s;
  s.system = source_path("netlists/systems/quarter_car_strut.json");
  s.variables = {parse_sweep_variable("R_B=1e9,2e9")};
  const SweepEvaluator ev(s, default_registry());
  SweepRunnerOptions o;
  o.jobs = 1;
  o.checkpoint = dir;
  const InputError e = input_error([&] { SweepRunner r(ev, o); });
  EXPECT_EQ(e.field(), "checkpoint");
  EXPECT_FALSE(has(e.what(), "delete it")) << e.what();
}

}  // namespace
}  // namespace hydronet::test
