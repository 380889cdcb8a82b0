// `--plot DIR` of impedance, transfer, frf and stiffness (Bode / Nyquist / K(f),
// C(f) figures drawn by tools/plot_frequency.py), the all-or-nothing rule when
// the plotting fails, and `stiffness` on the roll-plane half car: --sweep-hz,
// the body modes it has, K_roll(f) against a dense Schur complement of the
// network's matrix, written here from Network::assemble.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <hydronet/components/register.hpp>
#include <hydronet/network/netlist.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

std::string fresh_file(const std::string& name) {
  const std::string p = write_temp("frequency_plot_cli/" + name, "");
  fs::remove(p);
  return p;
}

// A PNG: the 8-byte signature, an IHDR chunk, and more than a blank image's bytes.
void expect_png(const std::string& path) {
  const std::string bytes = slurp(path);
  ASSERT_GT(bytes.size(), 8000u) << path;
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << path;
  EXPECT_EQ(bytes.substr(12, 4), "IHDR") << path;
  EXPECT_TRUE(fs::exists(path.substr(0, path.size() - 3) + "svg")) << path;
}

// Every axis of every figure the script lists carries a unit in brackets,
// written as the tables and JSON write units (no '/', docs/cli.md).
void expect_units(const std::string& dir, size_t figures) {
  const json m = read_json(dir + "/plots.json");
  ASSERT_EQ(m["figures"].size(), figures) << m.dump(1);
  for (const json& f : m["figures"]) {
    expect_png(dir + "/" + f["files"][0].get<std::string>());
    EXPECT_FALSE(f["title"].get<std::string>().empty());
    for (const json& a : f["axes"]) {
      const bool nyquist = has(f["stem"], "_nyquist");
      if (nyquist)
        EXPECT_TRUE(has(a["xlabel"], "Re ") && has(a["xlabel"], "]")) << f.dump();
      else
        EXPECT_EQ(a["xlabel"], "f [Hz]") << f.dump();
      const std::string y = a["ylabel"];
      EXPECT_TRUE(has(y, "[") && has(y, "]")) << f.dump();
      EXPECT_FALSE(has(y.substr(y.rfind('[') + 1), "/")) << y;
      EXPECT_FALSE(a["legend"].empty()) << f.dump();
    }
  }
}

const char* kHalfCarCircuit = "netlists/circuits/half_car_roll_his.json";

TEST(FrequencyPlotCli, ImpedanceBodePerPortPairWithUnits) {
  const std::string dir = fresh_dir("frequency_plot_cli/impedance");
  const CliResult r = run_cli({"impedance", source_path(kHalfCarCircuit), "--ports", "I_acc,II_acc",
                               "--sweep-hz", "0.5:20:30:log", "--quiet", "--plot", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "");
  // Pairs (I, I), (I, II), (II, II): the network is reciprocal, so Z(II, I) is not drawn apart.
  expect_units(dir, 3);
  EXPECT_TRUE(fs::exists(dir + "/impedance_I_acc_II_acc.png"));
  const json m = read_json(dir + "/plots.json");
  EXPECT_EQ(m["figures"][0]["axes"][0]["ylabel"], "|Z| [Pa s m$^{-3}$]");
  EXPECT_EQ(m["figures"][0]["axes"][1]["ylabel"], "phase [deg]");
  EXPECT_TRUE(has(m["figures"][0]["title"], "half_car_roll_his.json")) << m["figures"][0]["title"];
}

TEST(FrequencyPlotCli, TransferNyquistCsvAndJsonAgree) {
  const std::string dir = fresh_dir("frequency_plot_cli/transfer");
  const std::string csv = fresh_file("transfer.csv"), js = fresh_file("transfer.json");
  const CliResult r =
      run_cli({"transfer", source_path(kHalfCarCircuit), "--from", "l_top", "--to", "I_acc,II_acc",
               "--freq-hz", "1,2,5", "--plot", dir, "--nyquist", "--csv", csv, "--json", js, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_units(dir, 4);  // two Bode, two Nyquist figures
  const json m = read_json(dir + "/plots.json");
  const json& nyq = m["figures"][1];
  EXPECT_EQ(nyq["stem"], "transfer_l_top_to_I_acc_nyquist");
  EXPECT_EQ(nyq["axes"][0]["xlabel"], "Re H [1]");
  EXPECT_EQ(nyq["axes"][0]["ylabel"], "Im H [1]");
  // The CSV holds the JSON's numbers (17 digits): 3 frequencies x 2 nodes.
  const json j = read_json(js);
  EXPECT_EQ(j["units"]["transfer"], "1");
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frequency_hz,from,to,re,im");
  int rows = 0;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string f, from, to, re, im;
    std::getline(ss, f, ',');
    std::getline(ss, from, ',');
    std::getline(ss, to, ',');
    std::getline(ss, re, ',');
    std::getline(ss, im, ',');
    const json& h = j["transfer"][rows / 2][rows % 2];
    EXPECT_EQ(std::stod(re), h[0].get<double>()) << line;
    EXPECT_EQ(std::stod(im), h[1].get<double>()) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 6);
}

TEST(FrequencyPlotCli, FrfBodePerOutput) {
  const std::string dir = fresh_dir("frequency_plot_cli/frf");
  const CliResult r =
      run_cli({"frf", source_path("netlists/systems/quarter_car_strut.json"), "--outputs",
               "heave_acceleration", "--sweep-hz", "0.5:30:40:log", "--plot", dir, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_units(dir, 1);
  const json m = read_json(dir + "/plots.json");
  EXPECT_EQ(m["figures"][0]["axes"][0]["ylabel"], "|H| [m s$^{-2}$ m$^{-1}$]");
}

// A plotting failure: exit 2 naming --plot, and nothing written (no figure, no
// plot data, no --json), the directory it created removed again.
TEST(FrequencyPlotCli, FailedPlotLeavesNothing) {
  const std::string dir = fresh_dir("frequency_plot_cli/failed") + "/plots";
  const std::string js = fresh_file("failed.json");
  ::setenv("HYDRONET_PYTHON", "/bin/false", 1);
  const CliResult r = run_cli({"impedance", source_path(kHalfCarCircuit), "--ports", "I_acc", "--freq-hz",
                               "1", "--plot", dir, "--json", js, "--quiet"});
  ::unsetenv("HYDRONET_PYTHON");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, "hydronet: error: --plot " + dir + ": the plotting script failed")) << r.err;
  EXPECT_FALSE(fs::exists(dir)) << dir;
  EXPECT_FALSE(fs::exists(js)) << js;
}

TEST(FrequencyPlotCli, NyquistNeedsPlot) {
  const CliResult r =
      run_cli({"impedance", source_path(kHalfCarCircuit), "--ports", "I_acc", "--freq-hz", "1", "--nyquist"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(has(r.err, "--nyquist requires --plot")) << r.err;
}

// K_H(s) of the half car's circuit seen from its two struts, by a dense
// Schur complement of Y(s) onto the strut unknowns: K = Y_SS - Y_SN Y_NN^-1 Y_NS.
Eigen::Matrix2cd dense_strut_stiffness(const Network& net, double f_hz) {
  const SparsePattern& p = net.pattern();
  std::vector<cplx> values(static_cast<std::size_t>(p.nnz()));
  net.assemble(cplx(0.0, 2.0 * M_PI * f_hz), values.data());
  Eigen::MatrixXcd y = Eigen::MatrixXcd::Zero(p.n, p.n);
  for (int c = 0; c < p.n; ++c)
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k)
      y(p.row_idx[k], c) = values[static_cast<std::size_t>(k)];
  const int s[2] = {net.node_index("strut_l"), net.node_index("strut_r")};
  std::vector<int> rest;
  for (int i = 0; i < p.n; ++i)
    if (i != s[0] && i != s[1]) rest.push_back(i);
  const auto nr = static_cast<Eigen::Index>(rest.size());
  Eigen::MatrixXcd ynn(nr, nr), yns(nr, 2), ysn(2, nr);
  Eigen::Matrix2cd yss;
  for (Eigen::Index a = 0; a < nr; ++a) {
    for (Eigen::Index b = 0; b < nr; ++b) ynn(a, b) = y(rest[a], rest[b]);
    for (int b = 0; b < 2; ++b) {
      yns(a, b) = y(rest[a], s[b]);
      ysn(b, a) = y(s[b], rest[a]);
    }
  }
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b) yss(a, b) = y(s[a], s[b]);
  return yss - ysn * ynn.partialPivLu().solve(yns);
}

// The key HIS curves on the roll-plane half car: the circuit's added bounce
// and roll stiffness K(f) are positive at low frequency and turn negative
// (line inertia: the fluid's mass) at higher frequencies, bounce between 1
// and 1.5 Hz, roll between 7 and 11 Hz (the issue's "K_roll changes sign
// between 1 and 5 Hz" is the bounce term). The CLI's sweep against the dense
// oracle: struts at y = +-l_s compress by 1 per metre of heave and by -+l_s
// per radian of roll, so K_bounce = sum K_ij, K_roll = l_s^2 (K_ll + K_rr -
// K_lr - K_rl).
TEST(FrequencyPlotCli, HalfCarStiffnessChangesSignAsTheDenseOracle) {
  const std::string js = fresh_file("half_car_stiffness.json"),
                    dir = fresh_dir("frequency_plot_cli/stiffness");
  const CliResult r = run_cli({"stiffness", source_path("netlists/systems/half_car_his.json"), "--sweep-hz",
                               "0.5:20:60:log", "--json", js, "--plot", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(has(r.out, "body modes absent (the vehicle has no DOF for them): pitch")) << r.out;
  EXPECT_TRUE(has(r.out, "no wheel-station modes")) << r.out;
  const json j = read_json(js);
  ASSERT_EQ(j["order"]["body"], json::array({"bounce", "roll"}));
  EXPECT_EQ(j["absent_body_modes"], json::array({"pitch"}));
  // K(f), C(f) of bounce and roll.
  expect_units(dir, 2);
  const json m = read_json(dir + "/plots.json");
  EXPECT_EQ(m["figures"][1]["stem"], "stiffness_body_roll");
  EXPECT_EQ(m["figures"][1]["axes"][0]["ylabel"], "K [N m rad$^{-1}$]");
  EXPECT_EQ(m["figures"][1]["axes"][1]["ylabel"], "C [N m s rad$^{-1}$]");

  const Network net = Netlist::load(source_path(kHalfCarCircuit)).build(default_registry());
  const double l_s = 0.7;  // netlists/vehicles/half_car_roll.json
  const json& freqs = j["frequencies_hz"];
  ASSERT_EQ(freqs.size(), 60u);
  // Per mode (bounce, roll): where K changes sign, linearly interpolated.
  std::vector<double> cli_cross[2], oracle_cross[2];
  double prev_cli[2] = {0, 0}, prev_oracle[2] = {0, 0}, prev_f = 0;
  for (std::size_t k = 0; k < freqs.size(); ++k) {
    const double f = freqs[k].get<double>();
    const Eigen::Matrix2cd kh = dense_strut_stiffness(net, f);
    const double oracle[2] = {(kh(0, 0) + kh(1, 1) + kh(0, 1) + kh(1, 0)).real(),
                              l_s * l_s * (kh(0, 0) + kh(1, 1) - kh(0, 1) - kh(1, 0)).real()};
    for (int mode = 0; mode < 2; ++mode) {
      const double cli = j["results"][k]["body"]["stiffness"][mode][mode].get<double>();
      EXPECT_NEAR(cli, oracle[mode], 1e-8 * std::abs(oracle[mode])) << f << " mode " << mode;
      if (k == 0) {
        EXPECT_GT(cli, 0.0) << mode;  // 0.5 Hz: the circuit stiffens both modes
      } else {
        auto cross = [&](double a, double b) { return prev_f + (f - prev_f) * a / (a - b); };
        if ((cli > 0) != (prev_cli[mode] > 0)) cli_cross[mode].push_back(cross(prev_cli[mode], cli));
        if ((oracle[mode] > 0) != (prev_oracle[mode] > 0))
          oracle_cross[mode].push_back(cross(prev_oracle[mode], oracle[mode]));
      }
      prev_cli[mode] = cli;
      prev_oracle[mode] = oracle[mode];
    }
    prev_f = f;
  }
  const double bracket[2][2] = {{1.0, 1.5}, {7.0, 11.0}};
  for (int mode = 0; mode < 2; ++mode) {
    ASSERT_EQ(oracle_cross[mode].size(), 1u) << mode;
    ASSERT_EQ(cli_cross[mode].size(), 1u) << mode;
    EXPECT_NEAR(cli_cross[mode][0], oracle_cross[mode][0], 1e-6 * oracle_cross[mode][0]) << mode;
    EXPECT_GT(oracle_cross[mode][0], bracket[mode][0]) << mode;
    EXPECT_LT(oracle_cross[mode][0], bracket[mode][1]) << mode;
  }
}

// Zero by symmetry (the tri-axle circuits are left/right symmetric: no
// bounce-roll coupling) is printed as 0; the JSON keeps the raw values.
TEST(FrequencyPlotCli, StiffnessTablePrintsSymmetryZerosAsZero) {
  const std::string js = fresh_file("tri_axle_stiffness.json"), csv = fresh_file("tri_axle_stiffness.csv");
  const CliResult r = run_cli({"stiffness", source_path("netlists/systems/tri_axle_his.json"), "--freq-hz",
                               "1", "--json", js, "--csv", csv});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = read_json(js);
  const json& k = j["results"][0]["body"]["stiffness"];
  double scale = 0;
  for (const json& row : k)
    for (const json& x : row) scale = std::max(scale, std::abs(x.get<double>()));
  const double bounce_roll = k[0][2].get<double>();
  EXPECT_LE(std::abs(bounce_roll), 1e-12 * scale);
  // The row "bounce" of the body stiffness: its roll entry is a bare 0.
  const std::size_t at = r.out.find("body stiffness");
  ASSERT_NE(at, std::string::npos) << r.out;
  std::stringstream table(r.out.substr(at));
  std::string header, row;
  std::getline(table, header);
  std::getline(table, row);
  std::stringstream cells(row);
  std::string name, bounce, pitch, roll;
  cells >> name >> bounce >> pitch >> roll;
  EXPECT_EQ(name, "bounce") << row;
  EXPECT_EQ(roll, "0") << row;
  EXPECT_NE(bounce, "0") << row;
  // The CSV: every entry of the 3 x 3 body and 4 x 4 wheel-station matrices, raw.
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "frequency_hz,modes,mode_i,mode_j,stiffness,damping");
  int rows = 0;
  bool found = false;
  while (std::getline(in, line)) {
    ++rows;
    if (line.rfind("1,body,bounce,roll,", 0) == 0) {
      found = true;
      const std::string rest = line.substr(std::string("1,body,bounce,roll,").size());
      EXPECT_EQ(std::stod(rest.substr(0, rest.find(','))), bounce_roll) << line;
    }
  }
  EXPECT_EQ(rows, 9 + 16);
  EXPECT_TRUE(found);
}

}  // namespace
}  // namespace hydronet::test
