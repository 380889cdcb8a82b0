// hydronet equilibrium, and --operating-point equilibrium on the frequency-domain
// commands: the JSON holds what the table shows; linearising about the
// equilibrium moves each accumulator to its equilibrium pressure, and the
// analysis sees that capacity (the modes of the linearised system equal the
// modes with that working pressure set by hand); bad input exits 2.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

using test::run_cli;
using test::source_path;

std::string quarter() { return source_path("netlists/systems/quarter_car_strut.json"); }

TEST(EquilibriumCli, JsonHoldsTheEquilibrium) {
  const std::string dir = test::fresh_dir("equilibrium_cli");
  const auto r = run_cli({"equilibrium", source_path("netlists/systems/tri_axle_his.json"), "--json",
                          dir + "/e.json", "--csv", dir + "/e.csv"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(sum: the weight)"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(test::slurp(dir + "/e.json"));
  EXPECT_TRUE(j["converged"].get<bool>());
  EXPECT_EQ(j["struts"].size(), 6u);
  EXPECT_EQ(j["accumulators"].size(), 2u);
  EXPECT_EQ(j["tyre_loads"].size(), 6u);
  const std::string csv = test::slurp(dir + "/e.csv");
  EXPECT_EQ(csv.substr(0, 26), "kind,name,quantity,value,u");
  EXPECT_NE(csv.find("accumulator,I/accumulator,pressure,"), std::string::npos) << csv;
}

TEST(EquilibriumCli, OperatingPointEquilibriumLinearisesAboutIt) {
  const std::string dir = test::fresh_dir("equilibrium_cli_op");
  ASSERT_EQ(run_cli({"equilibrium", quarter(), "--json", dir + "/e.json", "--quiet"}).exit_code, 0);
  const nlohmann::json e = nlohmann::json::parse(test::slurp(dir + "/e.json"));
  const double p = e["accumulators"][0]["pressure"].get<double>();
  auto modes = [&](const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> args{"modes", quarter(), "--json", dir + "/" + name, "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(test::slurp(dir + "/" + name))["modes"][0]["frequency_hz"].get<double>();
  };
  const double given = modes({}, "given.json");
  const double at_eq = modes({"--operating-point", "equilibrium"}, "eq.json");
  const double by_hand = modes({"--set", "acc.working_pressure=" + test::num(p)}, "hand.json");
  EXPECT_NE(given, at_eq);
  EXPECT_EQ(at_eq, by_hand);
}

TEST(EquilibriumCli, BadInputExits2) {
  const auto bad_op = run_cli({"modes", quarter(), "--operating-point", "rest"});
  EXPECT_EQ(bad_op.exit_code, 2);
  EXPECT_NE(bad_op.err.find("--operating-point"), std::string::npos) << bad_op.err;
  const auto empty =
      run_cli({"equilibrium", quarter(), "--set", "cyl.installation=rod_up", "--set", "k_s=2000"});
  EXPECT_EQ(empty.exit_code, 2);
  EXPECT_NE(empty.err.find("Accumulator 'acc'"), std::string::npos) << empty.err;
  EXPECT_EQ(empty.out, "");
}

}  // namespace
}  // namespace hydronet
