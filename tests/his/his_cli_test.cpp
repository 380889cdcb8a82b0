// The HIS commands of the hydronet command line, run as a process:
// `stiffness` (JSON layout, values equal to the library's
// added_mode_stiffness, the closed-form table) and `design accumulator |
// areas | roll-frequency` (text, JSON, exit codes and messages).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <hydronet/analysis/design.hpp>
#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/system.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

using nlohmann::json;

std::string his_system() { return source_path("netlists/systems/tri_axle_his.json"); }
std::string tucs_system() { return source_path("netlists/systems/tri_axle_tucs.json"); }

std::string fresh_output(const std::string& name) {
  const std::string p = write_temp("his_cli_out/" + name, "");
  std::filesystem::remove(p);
  return p;
}

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

bool has(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

void expect_input_error(const CliResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, message)) << "expected: " << message << "\nstderr:\n" << r.err;
  EXPECT_FALSE(has(r.err, "internal error")) << r.err;
}

// max |json - m| / max |m| over the n x n matrix.
double matrix_diff(const json& j, const Eigen::MatrixXd& m) {
  EXPECT_EQ(j.size(), static_cast<std::size_t>(m.rows()));
  double worst = 0;
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    EXPECT_EQ(j[static_cast<std::size_t>(i)].size(), static_cast<std::size_t>(m.cols()));
    for (Eigen::Index k = 0; k < m.cols(); ++k)
      worst = std::max(
          worst,
          std::abs(j[static_cast<std::size_t>(i)][static_cast<std::size_t>(k)].get<double>() - m(i, k)));
  }
  return worst / m.cwiseAbs().maxCoeff();
}

TEST(HisCli, StiffnessJsonLayoutAndValuesEqualTheLibrary) {
  const std::string out = fresh_output("stiffness.json");
  const CliResult r = run_cli({"stiffness", his_system(), "--freq-hz", "0.5,1,2", "--json", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  const json j = read_json(out);
  const std::vector<double> freqs{0.5, 1.0, 2.0};
  EXPECT_EQ(j["frequencies_hz"], json(freqs));
  ASSERT_TRUE(j["results"].is_array());
  ASSERT_EQ(j["results"].size(), freqs.size());
  EXPECT_EQ(j["order"]["body"], json({"bounce", "pitch", "roll"}));
  EXPECT_EQ(j["order"]["wheel_station"], json({"bounce", "pitch", "roll", "warp"}));

  const System sys = System::load(his_system());
  const auto lib = added_mode_stiffness(sys.build(default_registry()), freqs);
  BuildOptions o;
  o.rigid_fluid = true;
  const auto lim = added_mode_stiffness(sys.build(default_registry(), o), freqs);
  for (std::size_t k = 0; k < freqs.size(); ++k) {
    const json& e = j["results"][k];
    ASSERT_TRUE(e.contains("body")) << e.dump();
    ASSERT_TRUE(e.contains("wheel_station")) << e.dump();
    ASSERT_EQ(e["body"]["stiffness"].size(), 3u);
    ASSERT_EQ(e["body"]["damping"].size(), 3u);
    ASSERT_EQ(e["wheel_station"]["stiffness"].size(), 4u);
    ASSERT_EQ(e["wheel_station"]["damping"].size(), 4u);
    EXPECT_LT(matrix_diff(e["body"]["stiffness"], lib[k].body_stiffness), 1e-14) << k;
    EXPECT_LT(matrix_diff(e["body"]["damping"], lib[k].body_damping), 1e-14) << k;
    EXPECT_LT(matrix_diff(e["wheel_station"]["stiffness"], lib[k].wheel_station_stiffness), 1e-14) << k;
    EXPECT_LT(matrix_diff(e["wheel_station"]["damping"], lib[k].wheel_station_damping), 1e-14) << k;
    // The incompressible limit beside it, and the closed forms.
    const json& l = j["incompressible_limit"][k];
    EXPECT_LT(matrix_diff(l["body"]["stiffness"], lim[k].body_stiffness), 1e-14) << k;
    EXPECT_LT(matrix_diff(j["paper_closed_form"]["body"]["stiffness"], lim[k].body_stiffness), 1e-9) << k;
    EXPECT_LT(matrix_diff(j["paper_closed_form"]["body"]["damping"], lim[k].body_damping), 1e-9) << k;
  }
  EXPECT_NEAR(j["paper_closed_form"]["capacity"].get<double>(), 2e6 * 3e-3 / (1.4 * 3.5e6 * 3.5e6), 1e-24);
}

TEST(HisCli, StiffnessTextShowsTheClosedFormTable) {
  const CliResult r = run_cli({"stiffness", his_system(), "--freq-hz", "0.5,1,2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "f = 0.5 Hz")) << r.out;
  EXPECT_TRUE(has(r.out, "wheel-station stiffness")) << r.out;
  const std::size_t table = r.out.find("# lumped incompressible limit");
  ASSERT_NE(table, std::string::npos) << r.out;
  std::istringstream in(r.out.substr(table));
  std::string line;
  int rows = 0;
  double worst = 0;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::string kind, term;
    double num = 0, ref = 0, rel = 1;
    if (!(ls >> kind >> term) || (kind != "K" && kind != "C")) continue;
    ASSERT_TRUE(ls >> num >> ref >> rel) << line;
    ++rows;
    worst = std::max(worst, rel);
    EXPECT_LT(rel, 1e-9) << line;
  }
  EXPECT_EQ(rows, 3 * 8);  // K and C of bounce, pitch, roll, bounce-pitch per frequency
  std::printf("[ measured ] largest relative difference in the CLI's closed-form table: %.3e\n", worst);
}

TEST(HisCli, StiffnessOfTheConventionalTruckIsAnInputError) {
  const std::string out = fresh_output("tucs_stiffness.json");
  const CliResult r = run_cli({"stiffness", tucs_system(), "--json", out});
  expect_input_error(r, "the system has no netlist: nothing adds stiffness");
  EXPECT_FALSE(std::filesystem::exists(out));
  expect_input_error(run_cli({"stiffness", his_system(), "--freq-hz", "0,1"}), "--freq-hz");
}

TEST(HisCli, DesignAccumulator) {
  const std::string out = fresh_output("acc.json");
  const CliResult r = run_cli({"design", "accumulator", "--precharge-pressure", "1e6", "--precharge-volume",
                               "3e-3", "--working-pressure", "2e6", "--json", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "capacity C            = 5.357143e-10 m^3 Pa^-1")) << r.out;
  EXPECT_TRUE(has(r.out, "volume-change ratio   = 50.00 %")) << r.out;
  EXPECT_TRUE(has(r.out, "capacity-change ratio = 75.00 %")) << r.out;
  const json j = read_json(out);
  EXPECT_DOUBLE_EQ(j["capacity"].get<double>(), 1e6 * 3e-3 / (1.4 * 4e12));
  EXPECT_DOUBLE_EQ(j["gas_volume"].get<double>(), 1.5e-3);
  EXPECT_DOUBLE_EQ(j["volume_change_ratio"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["capacity_change_ratio"].get<double>(), 0.75);
  EXPECT_DOUBLE_EQ(j["gamma"].get<double>(), 1.4);
  EXPECT_FALSE(j.contains("gas_volume_rule"));

  // From a system: its P_P, V_P, P_W and the gas-volume rule.
  const std::string out2 = fresh_output("acc_sys.json");
  const CliResult s =
      run_cli({"design", "accumulator", his_system(), "--roll-angle-deg", "3", "--json", out2, "--table"});
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_TRUE(has(s.out, "gas-volume rule at 3 deg body roll")) << s.out;
  EXPECT_TRUE(has(s.out, "(Fig. 7)")) << s.out;
  const json g = read_json(out2);
  EXPECT_DOUBLE_EQ(g["capacity"].get<double>(), accumulator_design(2e6, 3e-3, 3.5e6).capacity);
  const GasVolumeCheck lib =
      gas_volume_check(System::load(his_system()), default_registry(), 3.0 * M_PI / 180);
  EXPECT_DOUBLE_EQ(g["gas_volume_rule"]["displaced_volume"].get<double>(), lib.displaced_volume);
  EXPECT_NEAR(g["gas_volume_rule"]["max_roll_angle_deg"].get<double>(), lib.max_roll_angle * 180 / M_PI,
              1e-12);
  EXPECT_EQ(g["gas_volume_rule"]["ok"], true);
  EXPECT_EQ(g["gas_volume_rule"]["roll_angle_deg"], 3.0);

  // --set reaches the system's netlist.
  const std::string out3 = fresh_output("acc_set.json");
  ASSERT_EQ(run_cli({"design", "accumulator", his_system(), "--set", "P_W=2e6", "--json", out3}).exit_code,
            0);
  EXPECT_DOUBLE_EQ(read_json(out3)["capacity"].get<double>(), 2e6 * 3e-3 / (1.4 * 4e12));

  expect_input_error(run_cli({"design", "accumulator", "--precharge-pressure", "2e6", "--precharge-volume",
                              "3e-3", "--working-pressure", "1e6"}),
                     "violates working_pressure >= precharge_pressure");
  expect_input_error(run_cli({"design", "accumulator", "--precharge-pressure", "2e6"}),
                     "give --precharge-volume");
  // A value given is checked even when the system could supply it (these
  // used to exit 0 with the system's values), and a bad value is named as bad.
  expect_input_error(run_cli({"design", "accumulator", his_system(), "--precharge-volume", "-1"}),
                     "--precharge-volume: accumulator: precharge_volume = -1 violates precharge_volume > 0");
  expect_input_error(run_cli({"design", "accumulator", his_system(), "--working-pressure", "nan"}),
                     "--working-pressure: accumulator: working_pressure = nan violates working_pressure > 0");
  expect_input_error(run_cli({"design", "accumulator", his_system(), "--gamma", "0"}),
                     "--gamma: accumulator: gamma = 0 violates 1 <= gamma <= 2");
  expect_input_error(
      run_cli({"design", "accumulator", "--precharge-pressure", "-5"}),
      "--precharge-pressure: accumulator: precharge_pressure = -5 violates precharge_pressure > 0");
}

TEST(HisCli, DesignAreas) {
  const std::string out = fresh_output("areas.json");
  const CliResult r =
      run_cli({"design", "areas", his_system(), "--lambda", "0.6", "--mu", "0.7", "--json", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "lambda_f = 1 + 2 mu (1 - lambda) = 1.56")) << r.out;
  EXPECT_TRUE(has(r.out, "a_f 3.4, b_m 0.625, b_r 1.975, l_f 0.9, l_m 0.85, l_r 0.85 m")) << r.out;
  const json j = read_json(out);
  const AreaRatioDesign d = area_ratio_design(0.6, 0.7, 3.4, 0.625, 1.975, 0.9, 0.85, 0.85);
  EXPECT_DOUBLE_EQ(j["lambda_f"].get<double>(), d.lambda_f);
  EXPECT_DOUBLE_EQ(j["pitch_factor"].get<double>(), d.pitch_factor);
  EXPECT_DOUBLE_EQ(j["roll_factor"].get<double>(), d.roll_factor);
  // The same with the geometry given on the command line, and the table.
  const CliResult g =
      run_cli({"design", "areas", "--lambda", "0.6", "--mu", "0.7", "--a-f", "3.4", "--b-m", "0.625", "--b-r",
               "1.975", "--l-f", "0.9", "--l-m", "0.85", "--l-r", "0.85", "--table"});
  ASSERT_EQ(g.exit_code, 0) << g.err;
  EXPECT_TRUE(has(g.out, "pitch factor K_pitch C/(2 S_fT^2) = 6.92742 m^2")) << g.out;
  EXPECT_TRUE(has(g.out, "roll factor  K_roll  C/(2 S_fT^2) = 17.7073 m^2")) << g.out;
  EXPECT_TRUE(has(g.out, "   1.000     1.0000")) << g.out;  // lambda = 1 row of the table: lambda_f = 1
  expect_input_error(run_cli({"design", "areas", "--lambda", "0.6", "--mu", "0.7"}), "give the geometry");
  expect_input_error(run_cli({"design", "areas", tucs_system(), "--lambda", "0.6"}), "--mu");
}

// --csv, --quiet and "-" on every design rule: the CSV holds the JSON's values
// bit for bit with the JSON's units; lambda_f against its closed form
// 1 + 2 mu (1 - lambda); "-" sends one output alone to standard output.
TEST(HisCli, DesignCsvQuietAndStandardOutput) {
  const std::vector<std::string> areas = {"design", "areas", his_system(), "--lambda", "0.6", "--mu", "0.7"};
  auto with = [](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  };
  const std::string out = fresh_output("areas_q.json");
  const CliResult q = run_cli(with(areas, {"--json", out, "--quiet"}));
  ASSERT_EQ(q.exit_code, 0) << q.err;
  EXPECT_EQ(q.out, "");
  const json j = read_json(out);
  EXPECT_EQ(j["units"]["pitch_factor"], "m^2");
  EXPECT_EQ(j["units"]["lambda_f"], "1");
  EXPECT_DOUBLE_EQ(j["lambda_f"].get<double>(), 1 + 2 * 0.7 * (1 - 0.6));

  const CliResult c = run_cli(with(areas, {"--csv", "-"}));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  std::istringstream in(c.out);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "quantity,value,unit");
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string key, value, unit;
    std::getline(row, key, ',');
    std::getline(row, value, ',');
    std::getline(row, unit, ',');
    ASSERT_TRUE(j.contains(key)) << line;
    EXPECT_EQ(std::strtod(value.c_str(), nullptr), j[key].get<double>()) << line;
    EXPECT_EQ(unit, j["units"][key].get<std::string>()) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 5);  // lambda, lambda_f, mu, pitch_factor, roll_factor: nothing but the CSV on stdout

  const CliResult dash = run_cli({"design", "accumulator", his_system(), "--json", "-"});
  ASSERT_EQ(dash.exit_code, 0) << dash.err;
  const json a = json::parse(dash.out);  // the JSON alone
  EXPECT_EQ(a["units"]["capacity"], "m^3 Pa^-1");
  EXPECT_EQ(a["units"]["gas_volume_rule.max_roll_angle_deg"], "deg");
  EXPECT_DOUBLE_EQ(a["capacity"].get<double>(), accumulator_design(2e6, 3e-3, 3.5e6).capacity);

  const std::string csv = fresh_output("roll.csv");
  const CliResult r =
      run_cli({"design", "roll-frequency", his_system(), "--range", "2e-3:5e-3", "--csv", csv, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(has(slurp(csv), "\nvalue,")) << slurp(csv);
  EXPECT_TRUE(has(slurp(csv), "\nrange.1,0.0050000000000000001,m^3\n")) << slurp(csv);  // V_P's doc: [m^3]
  EXPECT_TRUE(has(slurp(csv), "\nparameter,V_P,\n")) << slurp(csv);

  const CliResult nothing = run_cli(with(areas, {"--quiet"}));
  ASSERT_EQ(nothing.exit_code, 0) << nothing.err;
  EXPECT_TRUE(has(nothing.err, "hydronet: note: --quiet without --json FILE or --csv FILE")) << nothing.err;
  expect_input_error(run_cli(with(areas, {"--json", "-", "--csv", "-"})), "only one output may be \"-\"");
}

TEST(HisCli, DesignRollFrequency) {
  // A target the search meets at its first midpoint: the frequency at
  // sqrt(lower upper), computed here with the library.
  const double lower = 2e-3, upper = 5e-3, mid = std::sqrt(lower * upper);
  System at_mid = System::load(his_system());
  at_mid.set("V_P", mid);
  const double target = body_roll_frequency_hz(at_mid, default_registry());
  char target_text[40];
  std::snprintf(target_text, sizeof target_text, "%.17g", target);
  const std::string out = fresh_output("roll.json");
  const CliResult r = run_cli({"design", "roll-frequency", his_system(), "--target-hz", target_text,
                               "--range", "2e-3:5e-3", "--json", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "reached: V_P = ")) << r.out;
  EXPECT_TRUE(has(r.out, "gas-volume rule at 2 deg body roll")) << r.out;
  const json j = read_json(out);
  EXPECT_EQ(j["parameter"], "V_P");
  EXPECT_EQ(j["reached"], true);
  EXPECT_NEAR(j["value"].get<double>(), mid, 1e-15);
  EXPECT_NEAR(j["roll_frequency_hz"].get<double>(), target, 1e-6 * target);
  EXPECT_EQ(j["range"], json({lower, upper}));
  ASSERT_EQ(j["range_frequencies_hz"].size(), 2u);
  EXPECT_GT(j["range_frequencies_hz"][0].get<double>(), target);
  EXPECT_LT(j["range_frequencies_hz"][1].get<double>(), target);
  EXPECT_EQ(j["gas_volume_rule"]["ok"], true);
  EXPECT_NEAR(j["gas_volume_rule"]["gas_volume"].get<double>(), 2e6 * mid / 3.5e6, 1e-15);

  // Unreachable: the nearest bound, reached false.
  const std::string out2 = fresh_output("roll_far.json");
  const CliResult far = run_cli(
      {"design", "roll-frequency", his_system(), "--target-hz", "5", "--range", "2e-3:5e-3", "--json", out2});
  ASSERT_EQ(far.exit_code, 0) << far.err;
  EXPECT_TRUE(has(far.out, "NOT reachable in the range; nearest: V_P = 0.002")) << far.out;
  const json f = read_json(out2);
  EXPECT_EQ(f["reached"], false);
  EXPECT_EQ(f["value"], 2e-3);
  EXPECT_EQ(f["roll_frequency_hz"], f["range_frequencies_hz"][0]);
}

TEST(HisCli, DesignRollFrequencyBadArguments) {
  for (const char* range : {"abc", "1e-3", "1e-3:x", "1e-3;5e-3", "1e-3:", ":1e-3", "1e-3:5e-3:1"})
    expect_input_error(run_cli({"design", "roll-frequency", his_system(), "--range", range}),
                       "expected LOWER:UPPER");
  for (const char* range : {"5e-3:2e-3", "0:1e-3", "-1e-3:1e-3", "1e-3:1e-3"})
    expect_input_error(run_cli({"design", "roll-frequency", his_system(), "--range", range}),
                       "need 0 < LOWER < UPPER");
  expect_input_error(run_cli({"design", "roll-frequency", his_system(), "--vary", "V_Q"}),
                     "--vary V_Q: the netlist defines no such parameter");
  expect_input_error(run_cli({"design", "roll-frequency", tucs_system()}),
                     "--vary V_P: the netlist defines no such parameter");
  expect_input_error(run_cli({"design", "roll-frequency"}), "SYSTEM");
  expect_input_error(run_cli({"design"}), "subcommand");
}

}  // namespace
}  // namespace hydronet::test
