// Bounded work for any input, through the hydronet executable: every file a
// command reads refuses /dev/zero (never read: it never ends), a checkpoint
// that is a directory is refused as such, and counts that would hang, wrap or
// allocate without bound (lumped segments, sweep points, shards) end in exit
// 2 naming the file, the pointer or the flag, and the limit.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

using nlohmann::json;

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

std::string quarter() { return source_path("netlists/systems/quarter_car_strut.json"); }

void expect_refused(const std::vector<std::string>& args, const std::string& message) {
  const CliResult r = run_cli(args);
  std::string cmd;
  for (const auto& a : args) cmd += a + " ";
  EXPECT_EQ(r.exit_code, 2) << cmd << "\n" << r.err;
  EXPECT_TRUE(has(r.err, message)) << cmd << "\n" << r.err;
}

TEST(LimitsCli, DevZeroIsRefusedByEveryReader) {
  const std::string dir = fresh_dir("limits_cli/devzero");
  const std::string vehicle = source_path("netlists/vehicles/quarter_car.json");
  const std::string sys_vehicle = write_temp("limits_cli/devzero/v.json", R"({"vehicle": "/dev/zero"})");
  const std::string sys_netlist =
      write_temp("limits_cli/devzero/n.json",
                 R"({"vehicle": ")" + vehicle + R"(", "netlist": "/dev/zero", "attach": {}})");
  const std::string include = write_temp("limits_cli/devzero/inc.json", R"({"include": ["/dev/zero"]})");
  const std::string zero = "/dev/zero: is not a regular file";
  expect_refused({"check", "/dev/zero"}, zero);
  expect_refused({"check", include}, "inc.json: /include/0: " + zero);
  expect_refused({"modes", sys_vehicle}, zero);
  expect_refused({"modes", sys_netlist}, zero);
  expect_refused({"response", quarter(), "--road", "table:/dev/zero"}, "--road: " + zero);
  expect_refused({"select", "/dev/zero"}, zero);
  expect_refused({"merge", "/dev/zero"}, zero);
  expect_refused({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--no-progress", "--quiet", "--checkpoint",
                  "/dev/zero", "--resume"},
                 "--checkpoint: /dev/zero: is not a regular file");
}

TEST(LimitsCli, ACheckpointDirectoryIsRefusedAsSuch) {
  const std::string dir = fresh_dir("limits_cli/ckdir");
  const CliResult r =
      run_cli({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--no-progress", "--quiet", "--checkpoint", dir});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "--checkpoint: " + dir + ": is a directory; the checkpoint must be a file"))
      << r.err;
  EXPECT_FALSE(has(r.err, "delete it")) << r.err;
}

TEST(LimitsCli, SystemLumpedSegmentsAreBounded) {
  const std::string base = source_path("netlists/systems") + "/";
  for (const char* n : {"100000", "2147483647", "4294967297"}) {
    const std::string sys =
        write_temp("limits_cli/segments.json", R"({"vehicle": ")" + base +
                                                   R"(../vehicles/half_car_roll.json", "netlist": ")" + base +
                                                   R"(../circuits/half_car_roll_his.json",
        "attach": {"strut_l": "l", "strut_r": "r"}, "modes": {"lumped_segments": )" +
                                                   n + "}}");
    const std::string message = "segments.json: /modes/lumped_segments: lumped_segments = " + std::string(n) +
                                " must be a whole number from 1 to 1000";
    expect_refused({"modes", sys}, message);
    expect_refused({"frf", sys, "--freq-hz", "1"}, message);
  }
}

TEST(LimitsCli, SweepPointsAreBoundedBeforeAnythingIsEvaluated) {
  // The million values are checked for duplicates in O(n log n); the product is over the limit.
  expect_refused(
      {"sweep", quarter(), "--vary", "R_B=1:2:1000000", "--vary", "V_P=2e-4:4e-4:20", "--no-progress"},
      "--vary: 1000000 x 20 points, more than the limit of 10000000 points");
}

json empty_result(const json& variables, long long shard_count) {
  return {{"format", "hydronet-sweep/1"},
          {"system", "s.json"},
          {"fingerprint", "f"},
          {"variables", variables},
          {"metrics", {"a_w"}},
          {"points", json::array()},
          {"shard", {{"index", 0}, {"count", shard_count}}}};
}

TEST(LimitsCli, SweepFilesDeclaringHugeCountsAreRefused) {
  json vars = json::array();
  for (int k = 0; k < 20; ++k)
    vars.push_back({{"name", "x" + std::to_string(k)}, {"values", {1, 2, 3, 4, 5, 6, 7, 8, 9, 10}}});
  const std::string points = write_temp("limits_cli/points.json", empty_result(vars, 1).dump());
  for (const char* command : {"select", "merge"})
    expect_refused({command, points}, "points.json: /variables: the variables give");
  const std::string shards =
      write_temp("limits_cli/shards.json",
                 empty_result(json::array({{{"name", "x"}, {"values", {1, 2}}}}), 2147483647LL).dump());
  expect_refused({"merge", shards}, "shards.json: /shard/count: 2147483647 must be from 1 to 1000000");
}

}  // namespace
}  // namespace hydronet::test
