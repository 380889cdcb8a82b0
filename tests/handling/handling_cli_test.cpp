// hydronet handling: TUCS vs THIS in one run (table, JSON, CSV), the refusal of
// a vehicle without a lateral block (exit 2, the file and the rule), and the
// transient's --lift-off outputs.
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

using test::run_cli;
using test::source_path;

std::string tucs() { return source_path("netlists/systems/tri_axle_tucs.json"); }
std::string his() { return source_path("netlists/systems/tri_axle_his.json"); }

TEST(HandlingCli, ComparesTwoTrucksInTableJsonAndCsv) {
  const std::string dir = test::fresh_dir("handling_cli");
  const auto r = run_cli({"handling", tucs(), "--compare", his(), "--json", dir + "/h.json", "--csv",
                          dir + "/h.csv", "--points", "11"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("roll gradient"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("static rollover threshold"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("tri_axle_his"), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(test::slurp(dir + "/h.json"));
  ASSERT_EQ(j["systems"].size(), 2u);
  // The HIS stiffens roll: a smaller roll gradient.
  EXPECT_GT(j["systems"][0]["roll_gradient"].get<double>(), j["systems"][1]["roll_gradient"].get<double>());
  EXPECT_EQ(j["systems"][0]["table"]["ay"].size(), 11u);
  const std::string csv = test::slurp(dir + "/h.csv");
  EXPECT_EQ(csv.substr(0, 8), "ay_m_s2,");
  EXPECT_NE(csv.find("tri_axle_his:lltr.front_axle"), std::string::npos);
}

TEST(HandlingCli, VehicleWithoutLateralBlockExitsTwoNamingTheFile) {
  const auto r = run_cli({"handling", source_path("netlists/systems/quarter_car_strut.json")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("quarter_car.json: the vehicle has no \"lateral\" block"), std::string::npos) << r.err;
}

TEST(HandlingCli, TransientLiftOffReportsLiftFlags) {
  const auto r = run_cli({"transient", tucs(), "--input", "step_steer:ay=6.5,rise=0.3", "--t-end", "1",
                          "--lift-off", "--outputs", "lift.tyre_rl,tyre_load.tyre_rl,lltr.rear_axle"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("lift.tyre_rl"), std::string::npos) << r.out;
  const auto bad = run_cli({"transient", tucs(), "--input", "fishhook:ay=1,dwel=2", "--t-end", "1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("unknown key 'dwel' (keys: ay, t0, ramp, hold, dwell)"), std::string::npos)
      << bad.err;
}

}  // namespace
}  // namespace hydronet
