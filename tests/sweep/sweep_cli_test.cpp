// `hydronet sweep | merge | select` run as processes (run_cli), against oracles
// written here: the library's result for the same spec, the single-process run
// (for --jobs, shards + merge, --budget/--resume and a real SIGINT), a by-hand
// best compromise over the saved JSON, and exit 2 with no output for bad input.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include <hydronet/analysis/sweep.hpp>
#include <hydronet/components/register.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string truck() { return source_path("netlists/systems/tri_axle_his.json"); }
std::string quarter() { return source_path("netlists/systems/quarter_car_strut.json"); }

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::string> cat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// The quarter-car grid used by the cheap tests: 3 x 2 points.
const std::vector<std::string> kQuarterGrid = {
    "sweep", quarter(), "--vary", "R_B=1e9,2e9,4e9", "--vary", "V_P=2e-4:4e-4:2", "--no-progress", "--quiet"};
// A truck grid with the cheap metrics: 2 x 3 points.
const std::vector<std::string> kTruckGrid = {
    "sweep",         truck(),         "--vary",    "R_T=1e9,2e9",
    "--vary",        "R_B=3e9:6e9:3", "--metrics", "roll_angle,a_w,dlc.fl",
    "--no-progress", "--quiet"};

// --jobs 1 and --jobs 2 write byte-identical JSON, equal to the library's
// result for the same spec; the CSV has one row per point with the documented
// header and the JSON's numbers.
TEST(SweepCli, JobsIdenticalAndCsv) {
  const std::string dir = fresh_dir("sweep_cli/jobs");
  const CliResult r1 =
      run_cli(cat(kTruckGrid, {"--jobs", "1", "--json", dir + "/j1.json", "--csv", dir + "/j1.csv"}));
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const CliResult r2 = run_cli(cat(kTruckGrid, {"--jobs", "2", "--json", dir + "/j2.json"}));
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const std::string j1 = slurp(dir + "/j1.json");
  EXPECT_EQ(j1, slurp(dir + "/j2.json"));
  EXPECT_TRUE(has(r2.err, "6 new points")) << r2.err;
  EXPECT_FALSE(fs::exists(dir + "/j1.json.checkpoint"));

  SweepSpec spec;
  spec.system = truck();
  spec.variables = {parse_sweep_variable("R_T=1e9,2e9"), parse_sweep_variable("R_B=3e9:6e9:3")};
  spec.metrics = {"roll_angle", "a_w", "dlc.fl"};
  const SweepEvaluator ev(spec, default_registry());
  SweepRunOptions o;
  o.jobs = 2;
  const SweepResult lib = SweepResult::from(ev, Shard{}, run_sweep_points(ev, {0, 1, 2, 3, 4, 5}, o));
  EXPECT_EQ(j1, lib.to_json().dump(1) + "\n");

  const json doc = json::parse(j1);
  const std::vector<std::string> csv = lines_of(slurp(dir + "/j1.csv"));
  ASSERT_EQ(csv.size(), 1u + doc["num_points"].get<std::size_t>());
  EXPECT_EQ(csv[0], "index,R_T,R_B,roll_angle,a_w,dlc.fl,grid_points,converged,error");
  for (std::size_t p = 0; p < 6; ++p) {
    std::vector<std::string> f;
    std::stringstream row(csv[p + 1]);
    std::string cell;
    while (std::getline(row, cell, ',')) f.push_back(cell);
    if (!csv[p + 1].empty() && csv[p + 1].back() == ',') f.push_back("");
    ASSERT_EQ(f.size(), 9u) << csv[p + 1];
    const json& pt = doc["points"][p];
    EXPECT_EQ(std::stol(f[0]), pt["index"].get<long>());
    for (std::size_t k = 0; k < 2; ++k)
      EXPECT_EQ(std::strtod(f[1 + k].c_str(), nullptr), pt["values"][k].get<double>());
    for (std::size_t k = 0; k < 3; ++k)
      EXPECT_EQ(std::strtod(f[3 + k].c_str(), nullptr), pt["metrics"][k].get<double>()) << csv[p + 1];
    EXPECT_EQ(std::stoi(f[6]), pt["grid_points"].get<int>());
    EXPECT_EQ(f[7], pt["converged"].get<bool>() ? "1" : "0");
    EXPECT_EQ(f[8], "");
  }
}

// Values with units ("200 cm^3:400 cm^3:2", "1 GPa s/m^3,...") give the very
// points and metrics of the SI form, bit for bit; a unit of the wrong dimension
// or mixed with bare numbers is refused before any point is evaluated.
TEST(SweepCli, VaryTakesUnitsBitIdenticalToSi) {
  const std::string dir = fresh_dir("sweep_cli/units");
  const std::vector<std::string> tail = {"--metrics", "sws.s,dlc.w", "--no-progress", "--quiet"};
  const CliResult si = run_cli(cat({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--vary", "V_P=2e-4:4e-4:3",
                                    "--vary", "speed_kmh=36,72", "--json", dir + "/si.json"},
                                   tail));
  ASSERT_EQ(si.exit_code, 0) << si.err;
  const CliResult units = run_cli(
      cat({"sweep", quarter(), "--vary", "R_B=1 GPa s/m^3, 2e9 Pa s m^-3", "--vary", "V_P=200 cm^3:0.4 L:3",
           "--vary", "speed_kmh=10 m/s,72 km/h", "--json", dir + "/units.json"},
          tail));
  ASSERT_EQ(units.exit_code, 0) << units.err;
  const json a = json::parse(slurp(dir + "/si.json")), b = json::parse(slurp(dir + "/units.json"));
  ASSERT_EQ(a["points"].size(), 12u);
  ASSERT_EQ(b["points"].size(), 12u);
  for (std::size_t p = 0; p < 12; ++p) {
    const json& x = a["points"][p];
    const json& y = b["points"][p];
    for (std::size_t k = 0; k < 3; ++k)  // exact: 1 GPa = 1e9, 200 cm^3 = 2e-4, 10 m/s = 36 km/h
      EXPECT_EQ(x["values"][k].get<double>(), y["values"][k].get<double>()) << p << " " << k;
    for (std::size_t k = 0; k < 2; ++k)
      EXPECT_EQ(x["metrics"][k].get<double>(), y["metrics"][k].get<double>()) << p << " " << k;
  }
  EXPECT_EQ(b["variables"][1]["spec"], "V_P=200 cm^3:0.4 L:3");  // recorded as given

  auto expect_refused = [&](const std::string& vary, const std::vector<std::string>& parts) {
    const CliResult r = run_cli(
        {"sweep", quarter(), "--vary", vary, "--json", dir + "/bad.json", "--no-progress", "--quiet"});
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(has(r.err, "hydronet: error: --vary: " + vary + ": ")) << r.err;
    for (const auto& p : parts) EXPECT_TRUE(has(r.err, p)) << "expected '" << p << "' in\n" << r.err;
    EXPECT_FALSE(fs::exists(dir + "/bad.json"));
  };
  // V_P is defined by a bare number: its Accumulator's precharge_volume [m^3] checks it.
  expect_refused("V_P=2 bar:4 bar:2", {"pressure", "volume"});
  expect_refused("V_P=200:400 cm^3:2", {"'200' has no unit while '400 cm^3' has one"});
  expect_refused("V_P=200 cm^3,3 bar", {"'3 bar' has the dimension of pressure while '200 cm^3'"});
  expect_refused("V_P=2 barr:3 barr:2", {"V_P = \"2 barr\" has an unknown unit 'barr'"});
  expect_refused("speed_kmh=10 bar,20 bar", {"speed_kmh = \"10 bar\" has the dimension of pressure"});
}

// "-" is standard output: the CSV (or JSON) alone, no summary, no file named
// "-" or checkpoint "-.checkpoint"; the same rows as a CSV file.
TEST(SweepCli, DashIsStandardOutputAlone) {
  const std::string dir = fresh_dir("sweep_cli/dash");
  const std::vector<std::string> grid = {"sweep",     quarter(), "--vary",       "V_P=2e-4,3e-4",
                                         "--metrics", "sws.s",   "--no-progress"};
  const CliResult csv = run_cli(cat(grid, {"--csv", "-"}));
  ASSERT_EQ(csv.exit_code, 0) << csv.err;
  ASSERT_EQ(run_cli(cat(grid, {"--csv", dir + "/s.csv"})).exit_code, 0);
  EXPECT_EQ(csv.out, slurp(dir + "/s.csv"));
  EXPECT_EQ(csv.out.rfind("index,V_P,sws.s,", 0), 0u) << csv.out;
  EXPECT_FALSE(fs::exists("-"));
  EXPECT_FALSE(fs::exists("-.checkpoint"));
  const CliResult js = run_cli(cat(grid, {"--json", "-", "--quiet"}));
  ASSERT_EQ(js.exit_code, 0) << js.err;
  EXPECT_EQ(json::parse(js.out)["num_points"], 2);
  const CliResult two = run_cli(cat(grid, {"--json", "-", "--csv", "-"}));
  EXPECT_EQ(two.exit_code, 2);
  EXPECT_TRUE(has(two.err, "only one output may be \"-\"")) << two.err;
}

// --shard 0/2 and 1/2, then merge (in either order): byte-identical to the single run.
TEST(SweepCli, ShardsMergeToSingleRun) {
  const std::string dir = fresh_dir("sweep_cli/shards");
  ASSERT_EQ(run_cli(cat(kQuarterGrid, {"--jobs", "2", "--json", dir + "/all.json"})).exit_code, 0);
  for (const char* s : {"0", "1"}) {
    const CliResult r = run_cli(cat(
        kQuarterGrid, {"--jobs", "1", "--shard", std::string(s) + "/2", "--json", dir + "/s" + s + ".json"}));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(has(r.out, "3 of 6 points (shard " + std::string(s) + "/2)")) << r.out;
  }
  const CliResult m =
      run_cli({"merge", dir + "/s0.json", dir + "/s1.json", "--json", dir + "/merged.json", "--quiet"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  EXPECT_EQ(slurp(dir + "/merged.json"), slurp(dir + "/all.json"));
  const CliResult m2 =
      run_cli({"merge", dir + "/s1.json", dir + "/s0.json", "--json", dir + "/merged2.json", "--quiet"});
  ASSERT_EQ(m2.exit_code, 0) << m2.err;
  EXPECT_EQ(slurp(dir + "/merged2.json"), slurp(dir + "/all.json"));
  // A shard cannot be selected from before the merge; one shard alone does not merge.
  const CliResult sel = run_cli({"select", dir + "/s0.json"});
  EXPECT_EQ(sel.exit_code, 2);
  EXPECT_TRUE(has(sel.err, "merge the shards first")) << sel.err;
  const CliResult one = run_cli({"merge", dir + "/s1.json", "--json", dir + "/one.json"});
  EXPECT_EQ(one.exit_code, 2);
  EXPECT_TRUE(has(one.err, "shards 0/2 are missing")) << one.err;
  EXPECT_FALSE(fs::exists(dir + "/one.json"));
}

// --budget stops with exit 4 and a checkpoint only; a rerun without --resume, or
// of another sweep, is refused (exit 2, naming the checkpoint); --resume finishes with
// a result byte-identical to an uninterrupted run and removes the checkpoint.
TEST(SweepCli, BudgetAndResume) {
  const std::string dir = fresh_dir("sweep_cli/budget");
  const std::string out = dir + "/run.json", ck = out + ".checkpoint";
  ASSERT_EQ(run_cli(cat(kQuarterGrid, {"--json", dir + "/ref.json", "--jobs", "2"})).exit_code, 0);

  const CliResult b1 =
      run_cli(cat(kQuarterGrid, {"--json", out, "--csv", dir + "/run.csv", "--jobs", "2", "--budget", "2"}));
  EXPECT_EQ(b1.exit_code, 4) << b1.err;
  EXPECT_TRUE(has(b1.err, "2 of 6 points done")) << b1.err;
  EXPECT_TRUE(has(b1.err, "--resume")) << b1.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(dir + "/run.csv"));
  ASSERT_TRUE(fs::exists(ck));
  EXPECT_EQ(lines_of(slurp(ck)).size(), 3u);  // header + 2 points

  // The checkpoint of another sweep (another --set) is refused on --resume and left alone.
  const CliResult other = run_cli(cat(kQuarterGrid, {"--json", out, "--set", "R_V=2e9", "--resume"}));
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_TRUE(has(other.err, ck + ": the checkpoint belongs to a different sweep")) << other.err;
  EXPECT_EQ(lines_of(slurp(ck)).size(), 3u);

  const CliResult again = run_cli(cat(kQuarterGrid, {"--json", out, "--csv", dir + "/run.csv"}));
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_TRUE(has(again.err, "--resume: " + ck + ": a checkpoint of an unfinished run exists")) << again.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(lines_of(slurp(ck)).size(), 3u);

  const CliResult b2 =
      run_cli(cat(kQuarterGrid, {"--json", out, "--csv", dir + "/run.csv", "--resume", "--budget", "2"}));
  EXPECT_EQ(b2.exit_code, 4) << b2.err;
  EXPECT_EQ(lines_of(slurp(ck)).size(), 5u);
  const CliResult fin =
      run_cli(cat(kQuarterGrid, {"--json", out, "--csv", dir + "/run.csv", "--resume", "--jobs", "1"}));
  EXPECT_EQ(fin.exit_code, 0) << fin.err;
  EXPECT_TRUE(has(fin.err, "2 new points")) << fin.err;
  EXPECT_EQ(slurp(out), slurp(dir + "/ref.json"));
  EXPECT_EQ(lines_of(slurp(dir + "/run.csv")).size(), 7u);
  EXPECT_FALSE(fs::exists(ck));
}

// SIGINT during a sweep (hydronet run as a child process): the run ends with
// exit 130 and a checkpoint holding the finished points; --resume then
// completes it, byte-identical to an uninterrupted run. The signal is sent
// when the checkpoint holds its first point (the handler is installed and
// the sweep is running), not after a fixed time, so a slow machine (a
// sanitizer build) sees the same sequence as a fast one.
TEST(SweepCli, InterruptedRunResumes) {
  const std::string dir = fresh_dir("sweep_cli/interrupt");
  const std::vector<std::string> grid = {
      "sweep",         truck(),         "--vary",    "R_T=1e9:2e9:8",
      "--vary",        "R_B=3e9:6e9:8", "--metrics", "roll_angle,a_w,dlc.fl",
      "--no-progress", "--quiet"};
  const std::string out = dir + "/run.json", ck = out + ".checkpoint";
  ASSERT_EQ(run_cli(cat(grid, {"--jobs", "2", "--json", dir + "/ref.json"})).exit_code, 0);

  std::vector<std::string> args = cat(cat({HYDRONET_CLI}, grid), {"--jobs", "1", "--json", out});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string err_file = dir + "/int.err";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, HYDRONET_CLI, &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  // Header line and one point line written (flushed per point), or the child gone.
  const auto points_in_checkpoint = [&] {
    const std::string text = fs::exists(ck) ? slurp(ck) : std::string();
    return std::count(text.begin(), text.end(), '\n') - 1;
  };
  int status = 0;
  bool exited = false;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(10);
  while (points_in_checkpoint() < 1 && std::chrono::steady_clock::now() < deadline) {
    if (waitpid(pid, &status, WNOHANG) == pid) {
      exited = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  ASSERT_FALSE(exited) << "the sweep ended before a point was checkpointed (status " << status
                       << "): " << slurp(err_file);
  ASSERT_EQ(kill(pid, SIGINT), 0);
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "status " << status;
  const std::string err = slurp(err_file);
  if (WEXITSTATUS(status) == 0) {
    // The remaining points finished between the first checkpoint line and the signal.
    std::printf("[ sweep    ] not interrupted: the sweep finished before the signal arrived\n");
    EXPECT_EQ(slurp(out), slurp(dir + "/ref.json"));
    EXPECT_FALSE(fs::exists(ck));
    return;
  }
  ASSERT_EQ(WEXITSTATUS(status), 130) << err;
  EXPECT_TRUE(has(err, "continue with --resume")) << err;
  EXPECT_FALSE(fs::exists(out));
  ASSERT_TRUE(fs::exists(ck));
  const std::vector<std::string> lines = lines_of(slurp(ck));
  ASSERT_GE(lines.size(), 2u) << "no finished point in the checkpoint";
  EXPECT_LT(lines.size(), 65u);
  std::printf("[ sweep    ] interrupted with %zu of 64 points in the checkpoint\n", lines.size() - 1);
  const CliResult fin = run_cli(cat(grid, {"--jobs", "2", "--json", out, "--resume"}));
  ASSERT_EQ(fin.exit_code, 0) << fin.err;
  EXPECT_EQ(slurp(out), slurp(dir + "/ref.json"));
  EXPECT_FALSE(fs::exists(ck));
}

// select --limit roll_angle<=X --group-by R_B on a saved result: prints "Best
// compromise" and writes the same result plus a selection whose feasible sets
// and best points match a by-hand computation over the saved JSON (and select_points).
TEST(SweepCli, SelectMatchesHandCheck) {
  const std::string dir = fresh_dir("sweep_cli/select");
  ASSERT_EQ(run_cli(cat(kTruckGrid, {"--jobs", "2", "--json", dir + "/res.json"})).exit_code, 0);
  const json res = json::parse(slurp(dir + "/res.json"));
  // X = the 4th smallest roll angle: 4 of 6 points feasible.
  std::vector<double> roll;
  for (const auto& p : res["points"]) roll.push_back(p["metrics"][0].get<double>());
  std::vector<double> sorted = roll;
  std::sort(sorted.begin(), sorted.end());
  const double x = sorted[3];
  const CliResult r = run_cli({"select", dir + "/res.json", "--limit", "roll_angle<=" + num(x), "--group-by",
                               "R_B", "--json", dir + "/sel.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "Best compromise")) << r.out;
  EXPECT_TRUE(has(r.out, "R_B=3e+09: ")) << r.out;
  json sel = json::parse(slurp(dir + "/sel.json"));
  ASSERT_TRUE(sel.contains("selection"));
  const json s = sel["selection"];
  EXPECT_EQ(s["group_by"], "R_B");
  EXPECT_EQ(s["metrics"], json({"roll_angle", "a_w", "dlc.fl"}));
  ASSERT_EQ(s["groups"].size(), 3u);

  // By hand: group g holds points 3i + g; feasible if roll <= x; eta over the group.
  const std::size_t nm = 3;
  std::size_t feasible_total = 0;
  for (std::size_t g = 0; g < 3; ++g) {
    std::vector<std::size_t> feas;
    for (std::size_t i = 0; i < 2; ++i)
      if (roll[3 * i + g] <= x) feas.push_back(3 * i + g);
    feasible_total += feas.size();
    const json& G = s["groups"][g];
    EXPECT_EQ(G["value"].get<double>(), res["variables"][1]["values"][g].get<double>());
    std::vector<long> jf = G["feasible"].get<std::vector<long>>();
    ASSERT_EQ(jf.size(), feas.size()) << "group " << g;
    for (std::size_t k = 0; k < feas.size(); ++k) EXPECT_EQ(jf[k], static_cast<long>(feas[k]));
    long best = -1;
    double best_mean = -1;
    for (std::size_t p : feas) {
      double mean = 0;
      for (std::size_t k = 0; k < nm; ++k) {
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t q : feas) {
          lo = std::min(lo, res["points"][q]["metrics"][k].get<double>());
          hi = std::max(hi, res["points"][q]["metrics"][k].get<double>());
        }
        const double v = res["points"][p]["metrics"][k].get<double>();
        mean += (hi > lo ? (hi - v) / (hi - lo) : 1.0) / static_cast<double>(nm);
      }
      if (mean > best_mean + 1e-12) {
        best_mean = mean;
        best = static_cast<long>(p);
      }
    }
    if (best < 0)
      EXPECT_TRUE(G["best"].is_null());
    else
      EXPECT_EQ(G["best"].get<long>(), best) << "group " << g;
  }
  EXPECT_EQ(feasible_total, 4u);

  // The library on the same file agrees.
  const SweepResult lib = SweepResult::from_json(res, "res.json");
  SelectionSpec spec;
  spec.limits = {SweepLimit::parse("roll_angle<=" + num(x))};
  spec.group_by = "R_B";
  const Selection ls = select_points(lib, spec);
  for (std::size_t g = 0; g < 3; ++g) {
    const json& jb = s["groups"][g]["best"];
    EXPECT_EQ(jb.is_null() ? -1L : jb.get<long>(), ls.groups[g].best);
  }
  // Apart from the selection the written file is the result itself.
  sel.erase("selection");
  EXPECT_EQ(sel, res);
}

// A failing point (P_W below the precharge) is exit 3 with the results written:
// the error on stdout and in the JSON, null metrics, the other point fine.
TEST(SweepCli, FailedPointExitsThree) {
  const std::string dir = fresh_dir("sweep_cli/failed");
  const CliResult r = run_cli({"sweep", truck(), "--vary", "P_W=1.5e6,3.5e6", "--metrics", "roll_angle",
                               "--jobs", "1", "--no-progress", "--json", dir + "/f.json"});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_TRUE(has(r.out, "point 0 (P_W=1.5e+06) failed:")) << r.out;
  EXPECT_TRUE(has(r.out, "# 1 failed")) << r.out;
  const json doc = json::parse(slurp(dir + "/f.json"));
  EXPECT_TRUE(doc["points"][0]["metrics"][0].is_null());
  EXPECT_TRUE(has(doc["points"][0]["error"].get<std::string>(), "precharge_pressure"));
  EXPECT_FALSE(doc["points"][1].contains("error"));
  EXPECT_GT(doc["points"][1]["metrics"][0].get<double>(), 0.0);
  EXPECT_FALSE(fs::exists(dir + "/f.json.checkpoint"));
}

// Bad input: exit 2, a message naming the input and the rule, no file written.
TEST(SweepCli, BadInputExitsTwoAndWritesNothing) {
  const std::string dir = fresh_dir("sweep_cli/bad");
  const std::string out = dir + "/o.json", csv = dir + "/o.csv";
  auto expect_bad = [&](const std::vector<std::string>& args, const std::vector<std::string>& parts) {
    const CliResult r = run_cli(cat(args, {"--json", out, "--csv", csv}));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    for (const auto& p : parts) EXPECT_TRUE(has(r.err, p)) << "expected '" << p << "' in\n" << r.err;
    EXPECT_FALSE(has(r.err, "internal error")) << r.err;
    EXPECT_EQ(files_in(dir), std::vector<std::string>{"notes.json"}) << r.err;
  };
  write_temp("sweep_cli/bad/notes.json", R"({"format": "something-else", "points": []})");
  expect_bad({"sweep", quarter(), "--vary", "R_BB=1e9,2e9"},
             {"--vary: R_BB=1e9,2e9: ", "did you mean 'R_B'"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--shard", "2/2"},
             {"--shard: 2/2: need whole numbers 0 <= I < N"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--group-by", "V_P"},
             {"--group-by: V_P: not a variable of the sweep", "did you mean 'R_B'"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--limit", "sws.s<="},
             {"--limit: sws.s<=: '' is not a number"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--limit", "sws.s"},
             {"--limit: sws.s: expected METRIC<=VALUE"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--limit", "sws.s>=1"},
             {"--limit: sws.s>=1: only upper limits"});
  // Selection names are checked before any point is evaluated: no checkpoint is left.
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--limit", "sws.ss<=1"},
             {"--limit: sws.ss<=1: 'sws.ss' is not a metric", "did you mean 'sws.s'"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--select-metrics", "dlc.ww"},
             {"--select-metrics: dlc.ww: not a metric", "did you mean 'dlc.w'"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9:2e9:2.5"}, {"--vary: R_B=1e9:2e9:2.5: COUNT '2.5'"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--metrics", "sws.ss"},
             {"--metrics: sws.ss: not a metric", "did you mean 'sws.s'"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--jobs", "-1"},
             {"--jobs: -1: need 1 to 256 (0: every core)"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--budget", "-2"}, {"--budget: need N >= 0"});
  expect_bad({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--speed-kmh", "-5"},
             {"--speed-kmh: -5: the speed must be 0.1 .. 1500 km/h"});
  // --resume needs a checkpoint name.
  const CliResult r = run_cli({"sweep", quarter(), "--vary", "R_B=1e9,2e9", "--resume", "--quiet"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--resume: give --json, --csv or --checkpoint")) << r.err;
}

// merge and select of files that are not sweep results, and merge of different sweeps.
TEST(SweepCli, MergeRejectsForeignFiles) {
  const std::string dir = fresh_dir("sweep_cli/merge_bad");
  const std::string notes = dir + "/notes.json";
  { std::ofstream(notes) << R"({"format": "something-else", "points": []})"; }
  const CliResult a = run_cli({"merge", notes, "--json", dir + "/m.json"});
  EXPECT_EQ(a.exit_code, 2);
  EXPECT_TRUE(has(a.err, notes + ": /format: not a hydronet sweep result")) << a.err;
  const CliResult b = run_cli({"merge", quarter(), "--json", dir + "/m.json"});
  EXPECT_EQ(b.exit_code, 2);
  EXPECT_TRUE(has(b.err, quarter() + ": /format")) << b.err;
  const CliResult c = run_cli({"select", notes, "--json", dir + "/m.json"});
  EXPECT_EQ(c.exit_code, 2);
  EXPECT_TRUE(has(c.err, "/format")) << c.err;
  // Shards of two sweeps that differ in a --set.
  ASSERT_EQ(run_cli(cat(kQuarterGrid, {"--shard", "0/2", "--json", dir + "/a0.json"})).exit_code, 0);
  ASSERT_EQ(run_cli(cat(kQuarterGrid, {"--shard", "1/2", "--set", "R_V=2e9", "--json", dir + "/b1.json"}))
                .exit_code,
            0);
  const CliResult d = run_cli({"merge", dir + "/a0.json", dir + "/b1.json", "--json", dir + "/m.json"});
  EXPECT_EQ(d.exit_code, 2);
  EXPECT_TRUE(has(d.err, dir + "/b1.json: not a shard of the same sweep")) << d.err;
  EXPECT_FALSE(fs::exists(dir + "/m.json"));
}

}  // namespace
}  // namespace hydronet::test

namespace hydronet::test {
namespace {

// Second-review findings: damaged checkpoints, changed road tables, bad bands,
// plot directories, thread counts, none of which may give a wrong result,
// a crash or exit 1.
TEST(SweepCliRobustness, DamagedCheckpointIsRefused) {
  const std::string dir = fresh_dir("sweep_cli/damaged");
  const std::string out = dir + "/d.json";
  const CliResult a = run_cli(cat(kQuarterGrid, {"--json", out, "--budget", "1"}));
  ASSERT_EQ(a.exit_code, 4) << a.err;
  // Append points that do not exist (index 6 of a 6-point sweep, and -1).
  std::string text = slurp(out + ".checkpoint");
  text += "{\"index\":6,\"metrics\":[1,1,1]}\n{\"index\":-1,\"metrics\":[1,1,1]}\n";
  std::ofstream(out + ".checkpoint", std::ios::binary | std::ios::trunc) << text;
  const CliResult b = run_cli(cat(kQuarterGrid, {"--json", out, "--resume"}));
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_TRUE(has(b.err, "point 6 is not a point of this sweep")) << b.err;
  EXPECT_FALSE(fs::exists(out));
  // A header whose fields have the wrong types is an input error, not a crash.
  std::ofstream(out + ".checkpoint", std::ios::binary | std::ios::trunc)
      << "{\"checkpoint\":\"hydronet-sweep/1\",\"fingerprint\":5,\"shard\":5}\n";
  const CliResult c = run_cli(cat(kQuarterGrid, {"--json", out, "--resume"}));
  EXPECT_EQ(c.exit_code, 2) << c.err;
  EXPECT_TRUE(has(c.err, "different sweep")) << c.err;
}

TEST(SweepCliRobustness, ChangedRoadTableIsAnotherSweep) {
  const std::string dir = fresh_dir("sweep_cli/road_table");
  const std::string table = dir + "/road.csv", out = dir + "/r.json";
  std::ofstream(table) << "n_cycle_per_m,psd_m3\n0.01,1e-3\n10,1e-9\n";
  const std::vector<std::string> args = cat(kQuarterGrid, {"--road", "table:" + table, "--json", out});
  ASSERT_EQ(run_cli(cat(args, {"--budget", "2"})).exit_code, 4);
  std::ofstream(table, std::ios::trunc) << "n_cycle_per_m,psd_m3\n0.01,2e-3\n10,1e-9\n";
  const CliResult r = run_cli(cat(args, {"--resume"}));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "different sweep")) << r.err;
}

TEST(SweepCliRobustness, BadBandsThreadsAndPlotDirectories) {
  const std::string dir = fresh_dir("sweep_cli/bands");
  for (const char* cmd : {"sweep", "response"}) {
    std::vector<std::string> args = {cmd, quarter(), "--band-max-hz", "inf"};
    if (std::string(cmd) == "sweep") args = cat(args, {"--vary", "R_B=1e9,2e9", "--quiet"});
    const CliResult r = run_cli(args);
    EXPECT_EQ(r.exit_code, 2) << cmd << ": " << r.err;
    EXPECT_TRUE(has(r.err, "both finite")) << r.err;
  }
  const CliResult j = run_cli(cat(kQuarterGrid, {"--jobs", "1000"}));
  EXPECT_EQ(j.exit_code, 2) << j.err;
  EXPECT_TRUE(has(j.err, "--jobs: 1000: need 1 to 256")) << j.err;
  // A plot directory that cannot be created: exit 2 with the option named, not exit 1.
  const std::string file = dir + "/plain_file";
  std::ofstream(file) << "x";
  const CliResult p = run_cli(cat(kQuarterGrid, {"--plot", file + "/sub"}));
  EXPECT_EQ(p.exit_code, 2) << p.err;
  EXPECT_TRUE(has(p.err, "--plot " + file + "/sub: cannot create the directory")) << p.err;
}

TEST(SweepCliRobustness, PlotAloneKeepsACheckpointAndQuotesAreSafe) {
  const std::string dir = fresh_dir("sweep_cli/plot_quote");
  const std::string plot = dir + "/it's here";  // a quote and a space in the name
  const CliResult a = run_cli(cat(kQuarterGrid, {"--plot", plot, "--budget", "2"}));
  EXPECT_EQ(a.exit_code, 4) << a.err;
  EXPECT_TRUE(fs::exists(plot + "/sweep.json.checkpoint"));
  const CliResult b = run_cli(cat(kQuarterGrid, {"--plot", plot, "--resume"}));
  EXPECT_EQ(b.exit_code, 0) << b.err;
  EXPECT_TRUE(fs::exists(plot + "/sweep.json"));
  EXPECT_FALSE(fs::exists(plot + "/sweep.json.checkpoint"));
  bool png = false;
  for (const auto& f : files_in(plot)) png = png || (f.size() > 4 && f.substr(f.size() - 4) == ".png");
  EXPECT_TRUE(png) << "the plotting script ran on a directory name with a quote";
}

}  // namespace
}  // namespace hydronet::test
