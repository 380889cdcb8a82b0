// `hydronet response`, run as a process: the truck comparison with JSON, PSD
// CSV and plots (Tables 1-2, Figs. 5-6), a single-system JSON with the same
// keys, and bad --road / --coherence / --speed-kmh values (exit 2, a clear
// message, no output file). Two full runs only (each takes a few seconds).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string fresh_path(const std::string& name) {
  const std::string p = write_temp("response_cli/" + name, "");
  fs::remove_all(p);
  return p;
}

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

const char* const kCorners[6] = {"fl", "fr", "ml", "mr", "rl", "rr"};
const char* const kModes[6] = {"bounce", "pitch", "roll", "warp", "pitch_left", "pitch_right"};

// The keys every truck result carries.
void expect_truck_keys(const json& j) {
  ASSERT_TRUE(j.contains("rms")) << j.dump(1);
  const json& rms = j["rms"];
  for (const char* k : {"roll_angle", "suspension_roll_angle", "pitch_angle", "heave_acceleration", "a_w"}) {
    ASSERT_TRUE(rms.contains(k)) << k;
    EXPECT_TRUE(rms[k].is_number()) << k;
    EXPECT_GT(rms[k].get<double>(), 0.0) << k;
  }
  for (const char* group : {"sws", "dlc", "tyre_force"})
    for (const char* c : kCorners) {
      ASSERT_TRUE(rms.contains(group) && rms[group].contains(c)) << group << "." << c;
      EXPECT_GT(rms[group][c].get<double>(), 0.0) << group << "." << c;
    }
  for (const char* group : {"wheel_station_mode_displacement", "wheel_station_mode_force"})
    for (const char* m : kModes) {
      ASSERT_TRUE(rms.contains(group) && rms[group].contains(m)) << group << "." << m;
      EXPECT_GE(rms[group][m].get<double>(), 0.0) << group << "." << m;
    }
  ASSERT_TRUE(j.contains("modes") && j["modes"].contains("body_roll_frequency_hz"));
  EXPECT_GT(j["modes"]["body_roll_frequency_hz"].get<double>(), 1.0);
  EXPECT_LT(j["modes"]["body_roll_frequency_hz"].get<double>(), 3.0);
}

void expect_inputs(const json& j, double speed, const std::string& road, const std::string& coherence) {
  ASSERT_TRUE(j.contains("inputs"));
  const json& in = j["inputs"];
  EXPECT_EQ(in["speed_kmh"].get<double>(), speed);
  EXPECT_EQ(in["road"], road);
  EXPECT_EQ(in["coherence"], coherence);
  EXPECT_EQ(in["band_hz"], json::array({0.5, 80.0}));
}

TEST(ResponseCli, TruckComparisonWritesTablesJsonCsvAndPlots) {
  const std::string out = fresh_path("cmp.json"), csv = fresh_path("cmp_psd.csv"), dir = fresh_path("plots");
  const CliResult r = run_cli({"response", source_path("netlists/systems/tri_axle_tucs.json"), "--compare",
                               source_path("netlists/systems/tri_axle_his.json"), "--json", out, "--csv-psd",
                               csv, "--plot", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_TRUE(has(r.out, "Table 1")) << r.out;
  EXPECT_TRUE(has(r.out, "Table 2")) << r.out;
  EXPECT_TRUE(has(r.out, "tri_axle_tucs")) << r.out;
  EXPECT_TRUE(has(r.out, "tri_axle_his")) << r.out;
  EXPECT_TRUE(has(r.out, "change")) << r.out;
  EXPECT_FALSE(has(r.out, "NOT converged")) << r.out;

  const json j = read_json(out);
  expect_truck_keys(j);  // the first system's keys at the top level
  expect_inputs(j, 72.0, "gravel", "isotropic");
  ASSERT_TRUE(j.contains("systems"));
  ASSERT_EQ(j["systems"].size(), 2u);
  for (const json& s : j["systems"]) {
    expect_truck_keys(s);
    EXPECT_TRUE(s["grid"]["converged"].get<bool>());
    EXPECT_LT(s["grid"]["last_change"].get<double>(), 1e-3);
  }
  EXPECT_EQ(j["rms"], j["systems"][0]["rms"]);
  // The HIS is the second system: less suspension roll, a stiffer roll mode.
  const json &tucs = j["systems"][0], &his = j["systems"][1];
  EXPECT_LT(his["rms"]["suspension_roll_angle"].get<double>(),
            tucs["rms"]["suspension_roll_angle"].get<double>());
  EXPECT_GT(his["modes"]["body_roll_frequency_hz"].get<double>(),
            tucs["modes"]["body_roll_frequency_hz"].get<double>());

  // CSV: one row per system and frequency.
  std::ifstream in(csv);
  ASSERT_TRUE(in.good()) << csv;
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("system,frequency_hz,", 0), 0u) << header;
  for (const char* col : {"roll_angle", "suspension_roll_angle", "wheel_station_displacement.roll",
                          "wheel_station_displacement.warp"})
    EXPECT_TRUE(has(header, col)) << header;
  int rows_tucs = 0, rows_his = 0;
  while (std::getline(in, line)) {
    if (line.rfind("tri_axle_tucs,", 0) == 0) ++rows_tucs;
    if (line.rfind("tri_axle_his,", 0) == 0) ++rows_his;
  }
  EXPECT_GT(rows_tucs, 100);
  EXPECT_GT(rows_his, 100);

  for (const char* stem : {"psd_roll_angle", "psd_wheel_station_modes", "psd_suspension_roll_angle"})
    for (const char* ext : {".png", ".svg"}) {
      const fs::path p = fs::path(dir) / (std::string(stem) + ext);
      EXPECT_TRUE(fs::exists(p)) << p;
      if (fs::exists(p)) {
        EXPECT_GT(fs::file_size(p), 1000u) << p;
      }
    }
}

TEST(ResponseCli, SingleSystemJsonHasTheSameKeys) {
  const std::string out = fresh_path("one.json");
  const CliResult r = run_cli({"response", source_path("netlists/systems/tri_axle_tucs.json"), "--coherence",
                               "none", "--road", "iso8608:C", "--speed-kmh", "54", "--json", out});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  EXPECT_TRUE(has(r.out, "Table 1")) << r.out;
  EXPECT_TRUE(has(r.out, "Table 2")) << r.out;
  const json j = read_json(out);
  expect_truck_keys(j);
  expect_inputs(j, 54.0, "iso8608:C", "none");
  EXPECT_FALSE(j.contains("systems"));
  EXPECT_TRUE(j["grid"]["converged"].get<bool>());
}

TEST(ResponseCli, BadInputsExitTwoAndWriteNothing) {
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"--road", "iso8608:Z"}, "--road: iso8608:Z: expected gravel, iso8608:A..H or table:FILE"},
      {{"--road", "table:/nonexistent/road.csv"}, "cannot open road PSD table"},
      {{"--coherence", "partial"}, "--coherence: partial: expected isotropic, full or none"},
      {{"--speed-kmh", "0"}, "--speed-kmh: 0: the speed must be 0.1 .. 1500 km/h"},
      {{"--speed-kmh", "-10"}, "--speed-kmh: -10: the speed must be 0.1 .. 1500 km/h"},
      {{"--band-hz", "90"}, "--band-hz / --band-max-hz: need 1e-06 <= LOW < HIGH <= 1e+09 Hz"},
      // Numbers beyond the physical range used to print NaN with exit 0.
      {{"--speed-kmh", "1e308"}, "--speed-kmh: 1e+308: the speed must be 0.1 .. 1500 km/h"},
      {{"--road", "table:" + write_temp("huge_road.csv", "n_cycle_per_m,psd_m3\n0.01,1e308\n1,1e308\n")},
       "huge_road.csv:2: psd_m3 = 1e+308 violates 0 <= psd_m3 <= 1e+10"},
      {{"--road", "table:" + write_temp("far_road.csv", "0.01,1e-3\n1e308,1e-3\n")},
       "far_road.csv:2: n_cycle_per_m = 1e+308 violates 1e-05 <= n_cycle_per_m <= 10000"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string tag = "bad" + std::to_string(i++);
    const std::string out = fresh_path(tag + ".json"), csv = fresh_path(tag + ".csv"),
                      dir = fresh_path(tag + "_plots");
    std::vector<std::string> args = {"response",  source_path("netlists/systems/tri_axle_tucs.json"),
                                     "--json",    out,
                                     "--csv-psd", csv,
                                     "--plot",    dir};
    args.insert(args.end(), c.args.begin(), c.args.end());
    const CliResult r = run_cli(args);
    SCOPED_TRACE(c.args[0] + " " + c.args[1]);
    EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
    EXPECT_TRUE(has(r.err, "hydronet: error: ")) << r.err;
    EXPECT_TRUE(has(r.err, c.message)) << "expected: " << c.message << "\nstderr:\n" << r.err;
    EXPECT_FALSE(has(r.err, "internal error")) << r.err;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(csv));
    EXPECT_FALSE(fs::exists(dir));
  }
}

// A system's operating point is bounded like the flag: 1e308 km/h used to
// give NaN RMS values with exit 0.
TEST(ResponseCli, SystemSpeedBeyondThePhysicalRangeIsRefused) {
  const std::string sys = write_temp(
      "fast_system.json", R"({"vehicle": ")" + source_path("netlists/vehicles/tri_axle_truck.json") +
                              R"(", "operating_point": {"speed_kmh": 1e308}})");
  const CliResult r = run_cli({"response", sys});
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_TRUE(has(r.err,
                  "fast_system.json: /operating_point/speed_kmh: speed_kmh = 1e+308 violates 0.1 <= "
                  "speed_kmh <= 1500 [km/h]"))
      << r.err;
}

}  // namespace
}  // namespace hydronet::test
