// `hydronet modes` and `hydronet frf` on systems, run as a process. Oracles:
// the JSON layout documented in cli/system_commands.cpp, the paper's body roll
// frequency of the conventional truck (1.687 Hz), the HIS adding roll
// stiffness, the library's own solves (CoupledResponse, compute_modes) for the
// values written, and exit code 2 with a clear message for bad system files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/outputs.hpp>
#include <hydronet/vehicle/system.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using cplx = std::complex<double>;
using nlohmann::json;
using test::run_cli;
using test::source_path;

std::string fresh_output(const std::string& name) {
  const std::string p = test::write_temp("mech_cli/" + name, "");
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

json run_modes(const std::string& system, bool undamped) {
  const std::string out = fresh_output(std::string("modes_") + (undamped ? "u_" : "d_") +
                                       std::filesystem::path(system).filename().string());
  std::vector<std::string> args{"modes", system, "--json", out, "--quiet"};
  if (undamped) args.push_back("--undamped");
  const test::CliResult r = run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return json();
  return read_json(out);
}

// Frequency of the (single) mode whose dominant DOF is `dof`; NaN if none.
double mode_frequency(const json& doc, const std::string& dof) {
  double f = std::nan("");
  int count = 0;
  for (const auto& m : doc["modes"])
    if (m["dominant_dof"] == dof) {
      f = m["frequency_hz"].get<double>();
      ++count;
    }
  EXPECT_EQ(count, 1) << dof;
  return f;
}

void expect_input_error(const test::CliResult& r, const std::string& message) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(has(r.err, message)) << "expected: " << message << "\nstderr:\n" << r.err;
  EXPECT_FALSE(has(r.err, "internal error")) << r.err;
}

}  // namespace

// modes --json: {"modes": [{"frequency_hz", "damping_ratio", "dominant_dof",
// "shape": {dof: [re, im]}}]} sorted by frequency; pitch, roll and heave modes;
// the body roll mode near the paper's 1.687 Hz; values as compute_modes.
TEST(SystemCli, ModesJsonTruck) {
  const std::string system = source_path("netlists/systems/tri_axle_tucs.json");
  const json doc = run_modes(system, false);
  ASSERT_TRUE(doc.contains("modes")) << doc.dump();
  ASSERT_TRUE(doc["modes"].is_array());
  const std::vector<std::string> dofs{"heave",           "pitch",  "roll",   "hop_fl", "hop_fr",
                                      "hop_ml",          "hop_mr", "hop_rl", "hop_rr", "beam_pitch_left",
                                      "beam_pitch_right"};
  EXPECT_EQ(doc["dofs"].get<std::vector<std::string>>(), dofs);
  double previous = 0.0;
  for (const auto& m : doc["modes"]) {
    ASSERT_TRUE(m["frequency_hz"].is_number());
    ASSERT_TRUE(m["damping_ratio"].is_number());
    ASSERT_TRUE(m["dominant_dof"].is_string());
    ASSERT_TRUE(m["shape"].is_object());
    const double f = m["frequency_hz"].get<double>();
    EXPECT_GE(f, previous);
    previous = f;
    EXPECT_GE(m["damping_ratio"].get<double>(), -1e-12);
    EXPECT_LT(m["damping_ratio"].get<double>(), 1.0);
    EXPECT_EQ(m["shape"].size(), dofs.size());
    for (const auto& d : dofs) {
      ASSERT_TRUE(m["shape"].contains(d)) << d;
      const json& c = m["shape"][d];
      ASSERT_TRUE(c.is_array() && c.size() == 2 && c[0].is_number() && c[1].is_number()) << c.dump();
    }
    // The dominant entry is the normalisation: 1 + 0i.
    const json& dom = m["shape"][m["dominant_dof"].get<std::string>()];
    EXPECT_NEAR(dom[0].get<double>(), 1.0, 1e-12);
    EXPECT_NEAR(dom[1].get<double>(), 0.0, 1e-12);
  }
  const double roll = mode_frequency(doc, "roll");
  EXPECT_LE(std::abs(roll - 1.687) / 1.687, 0.02) << roll;
  EXPECT_GT(mode_frequency(doc, "pitch"), 0.0);
  EXPECT_GT(mode_frequency(doc, "heave"), 0.0);

  const SystemModel model = System::load(system).build(default_registry());
  const std::vector<Mode> lib = compute_modes(model);
  ASSERT_EQ(doc["modes"].size(), lib.size());
  for (std::size_t i = 0; i < lib.size(); ++i) {
    EXPECT_DOUBLE_EQ(doc["modes"][i]["frequency_hz"].get<double>(), lib[i].frequency_hz);
    EXPECT_DOUBLE_EQ(doc["modes"][i]["damping_ratio"].get<double>(), lib[i].damping_ratio);
    EXPECT_EQ(doc["modes"][i]["dominant_dof"], lib[i].dominant_dof);
  }
}

// --undamped: every damping ratio is zero; the body roll mode is still near 1.687 Hz.
TEST(SystemCli, ModesUndamped) {
  const json doc = run_modes(source_path("netlists/systems/tri_axle_tucs.json"), true);
  ASSERT_TRUE(doc.contains("modes"));
  EXPECT_EQ(doc["undamped"], true);
  EXPECT_EQ(doc["modes"].size(), 9u);
  for (const auto& m : doc["modes"]) EXPECT_LE(std::abs(m["damping_ratio"].get<double>()), 1e-10) << m.dump();
  const double roll = mode_frequency(doc, "roll");
  EXPECT_LE(std::abs(roll - 1.687) / 1.687, 0.02) << roll;
}

// The roll-resistant HIS raises the half car's (undamped) body roll frequency
// and leaves its heave frequency nearly unchanged (small rod-area stiffness).
TEST(SystemCli, HisRaisesRollFrequency) {
  const json conv = run_modes(source_path("netlists/systems/half_car.json"), true);
  const json his = run_modes(source_path("netlists/systems/half_car_his.json"), true);
  ASSERT_TRUE(conv.contains("modes") && his.contains("modes"));
  const double roll_conv = mode_frequency(conv, "roll"), roll_his = mode_frequency(his, "roll");
  EXPECT_GT(roll_his, 1.1 * roll_conv) << roll_conv << " -> " << roll_his;
  // Lossless network: every damping ratio zero (was -3.4e-7 for the roll mode
  // before the variable scaling in compute_modes).
  for (const json* doc : {&conv, &his})
    for (const auto& m : (*doc)["modes"])
      EXPECT_LE(std::abs(m["damping_ratio"].get<double>()), 1e-10) << m.dump();
  EXPECT_EQ(his["lumped_segments"], 4);
  // Conventional half car: the roll-dominant root of det(K - w^2 M) = 0 (Eigen).
  const VehicleModel v =
      System::load(source_path("netlists/systems/half_car.json")).build(default_registry()).vehicle;
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(v.stiffness, v.mass);
  const int roll = v.dof_index("roll");
  double f_roll = 0.0, best = -1.0;
  for (int k = 0; k < v.num_dofs(); ++k) {
    const Eigen::VectorXd x = es.eigenvectors().col(k);
    const Eigen::VectorXd ke = v.mass.diagonal().cwiseProduct(x.cwiseAbs2());
    Eigen::Index dom = 0;
    ke.maxCoeff(&dom);
    if (dom == roll && ke[roll] > best) {
      best = ke[roll];
      f_roll = std::sqrt(es.eigenvalues()[k]) / (2.0 * M_PI);
    }
  }
  EXPECT_LE(std::abs(roll_conv - f_roll) / f_roll, 1e-9) << roll_conv << " vs " << f_roll;
}

// frf --json layout and one value against CoupledResponse + evaluate_output.
TEST(SystemCli, FrfJson) {
  const std::string system = source_path("netlists/systems/half_car_his.json");
  const std::string out = fresh_output("frf_his.json");
  const test::CliResult r = run_cli({"frf", system, "--freq-hz", "0.5,2,10", "--json", out, "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = read_json(out);
  EXPECT_EQ(doc["frequencies_hz"].get<std::vector<double>>(), (std::vector<double>{0.5, 2.0, 10.0}));
  EXPECT_EQ(doc["roads"].get<std::vector<std::string>>(), (std::vector<std::string>{"l", "r"}));
  const SystemModel model = System::load(system).build(default_registry());
  const std::vector<OutputDef> defs = standard_outputs(model.vehicle);
  ASSERT_EQ(doc["outputs"].size(), defs.size());
  for (const auto& d : defs) {
    ASSERT_TRUE(doc["outputs"].contains(d.name)) << d.name;
    const json& o = doc["outputs"][d.name];
    EXPECT_EQ(o["unit"], d.unit + " m^-1");
    ASSERT_EQ(o["response"].size(), 3u);
    for (const auto& row : o["response"]) {
      ASSERT_EQ(row.size(), 2u);
      for (const auto& c : row) ASSERT_TRUE(c.is_array() && c.size() == 2);
    }
  }
  for (const char* name : {"heave_acceleration", "roll_angle", "sws.l", "sws.r", "tyre_force.tyre_l"})
    EXPECT_TRUE(doc["outputs"].contains(name)) << name;
  // roll_angle at 2 Hz for road r.
  CoupledResponse resp(model);
  Eigen::MatrixXcd x;
  const cplx s(0.0, 2.0 * M_PI * 2.0);
  resp.compute(s, x);
  const OutputDef* roll = nullptr;
  for (const auto& d : defs)
    if (d.name == "roll_angle") roll = &d;
  ASSERT_NE(roll, nullptr);
  const cplx expected = evaluate_output(*roll, s, x)[1];
  const json& v = doc["outputs"]["roll_angle"]["response"][1][1];
  const cplx got(v[0].get<double>(), v[1].get<double>());
  EXPECT_LE(std::abs(got - expected) / std::abs(expected), 1e-14);
  EXPECT_GT(std::abs(expected), 0.0);

  // --outputs / --road select.
  const std::string out2 = fresh_output("frf_his_roll.json");
  const test::CliResult r2 = run_cli(
      {"frf", system, "--freq-hz", "2", "--outputs", "roll_angle", "--road", "r", "--json", out2, "--quiet"});
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const json doc2 = read_json(out2);
  EXPECT_EQ(doc2["roads"].get<std::vector<std::string>>(), (std::vector<std::string>{"r"}));
  ASSERT_EQ(doc2["outputs"].size(), 1u);
  const json& v2 = doc2["outputs"]["roll_angle"]["response"][0][0];
  EXPECT_LE(std::abs(cplx(v2[0].get<double>(), v2[1].get<double>()) - expected) / std::abs(expected), 1e-14);
}

// Bad system files: exit 2 with a message naming the problem.
TEST(SystemCli, BadSystemFiles) {
  const std::string vehicle = source_path("netlists/vehicles/half_car_roll.json");
  const std::string netlist = source_path("netlists/circuits/half_car_roll_his.json");
  auto system = [&](const std::string& name, const json& doc) {
    return test::write_temp("mech_cli/" + name, doc.dump(1));
  };
  // Runs `cmd` (modes or frf, the latter at 1 Hz) on a system file.
  auto run = [](const std::string& cmd, const std::string& path) {
    if (cmd == "frf") return run_cli({cmd, path, "--freq-hz", "1", "--quiet"});
    return run_cli({cmd, path, "--quiet"});
  };
  const json ok = {
      {"vehicle", vehicle}, {"netlist", netlist}, {"attach", {{"strut_l", "l"}, {"strut_r", "r"}}}};
  {
    const test::CliResult r = run_cli({"modes", system("ok.json", ok), "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  json unknown = ok;
  unknown["colour"] = "red";
  const std::string unknown_path = system("unknown_key.json", unknown);
  for (const char* cmd : {"modes", "frf"})
    expect_input_error(run(cmd, unknown_path), unknown_path + ": /colour: unknown key 'colour'");
  expect_input_error(run_cli({"modes", system("missing_vehicle.json", {{"description", "no vehicle"}})}),
                     "missing key 'vehicle'");
  json bad_strut = ok;
  bad_strut["attach"]["strut_r"] = "rear";
  const std::string bad_strut_path = system("bad_strut.json", bad_strut);
  for (const char* cmd : {"modes", "frf"})
    expect_input_error(run(cmd, bad_strut_path),
                       bad_strut_path + ": /attach/strut_r: 'rear' is not a strut of " + vehicle);
  json bad_node = ok;
  bad_node["attach"]["strut_x"] = "l";
  expect_input_error(run_cli({"modes", system("bad_node.json", bad_node)}),
                     "/attach/strut_x: 'strut_x' is not a mechanical node of");
  json unattached = ok;
  unattached["attach"].erase("strut_r");
  const std::string unattached_path = system("unattached.json", unattached);
  for (const char* cmd : {"modes", "frf"})
    expect_input_error(run(cmd, unattached_path), "mechanical node 'strut_r' of the netlist is not attached");
  json bad_param = ok;
  bad_param["parameters"] = {{"R_Q", 1e9}};
  expect_input_error(run_cli({"modes", system("bad_param.json", bad_param)}),
                     "neither the netlist nor the vehicle defines 'R_Q'");
  expect_input_error(run_cli({"modes", system("attach_no_netlist.json",
                                              {{"vehicle", vehicle}, {"attach", {{"strut_l", "l"}}}})}),
                     "attach given without a netlist");
  json no_attach = ok;
  no_attach.erase("attach");
  expect_input_error(run_cli({"modes", system("no_attach.json", no_attach)}), "needs \"attach\"");
  expect_input_error(
      run_cli({"modes", system("missing_vehicle_file.json", {{"vehicle", "no_such_vehicle.json"}})}),
      "no_such_vehicle.json");
}

namespace {

// Numbers beyond the physical range: refused naming the parameter (k_s =
// 1e308 used to print NaN shapes with exit 0, or fail with "internal error:
// eigenvalue computation did not converge").
TEST(SystemCli, OutOfRangeVehicleNumbersAreRefused) {
  for (const char* sys : {"netlists/systems/quarter_car_strut.json", "netlists/systems/half_car_his.json"}) {
    const test::CliResult r = run_cli({"modes", source_path(sys), "--set", "k_s=1e308"});
    EXPECT_EQ(r.exit_code, 2) << sys << r.err << r.out;
    EXPECT_NE(r.err.find("stiffness = $k_s = 1e+308 violates 0 <= stiffness <= 1e+13"), std::string::npos)
        << sys << r.err;
    EXPECT_EQ(r.out.find("nan"), std::string::npos) << r.out;
  }
}

// A DOF without inertia is named with the body fields that should give it one.
TEST(SystemCli, SingularMassMatrixNamesTheDofAndItsBody) {
  const test::CliResult r =
      run_cli({"modes", source_path("netlists/systems/half_car_his.json"), "--set", "I_u=0"});
  EXPECT_EQ(r.exit_code, 2) << r.err << r.out;
  EXPECT_NE(
      r.err.find("the coupled system's mass/compliance matrix is singular: no mass or inertia resists a "
                 "motion of DOF 'hop_l', 'hop_r' (body 'axle': mass = $m_u = "),
      std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("roll_inertia = $I_u = 0)"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace hydronet
