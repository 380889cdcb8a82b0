// Wheel-station transforms (core/vehicle/wheel_stations.cpp, Ding et al. 2016
// eqs. 12-14). Oracles: F_TCM written out by hand from the header, the
// identity DV_TCM = (F_TCM^-1)^T (power F_M^T z_M = F^T z), and corner
// patterns whose mode coordinates are unit vectors.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Dense>

#include <hydronet/vehicle/wheel_stations.hpp>

namespace hydronet {
namespace {

constexpr double kA = 1.9, kB = 3.1, kWm = 0.65, kWr = 0.7;
const double kLateral[6] = {0.95, 0.96, 0.9, 0.91, 0.88, 0.89};  // deliberately unequal

TEST(WheelStations, ForceTransformMatchesTheHeaderByHand) {
  Eigen::MatrixXd f, dv;
  wheel_station_transforms(kA, kB, kWm, kWr, kLateral, f, dv);
  const double* l = kLateral;
  Eigen::MatrixXd expected(6, 6);
  expected << 1, 1, 1, 1, 1, 1,                                             //
      kA, kA, -kB, -kB, -kB, -kB,                                           //
      l[0], -l[1], l[2], -l[3], l[4], -l[5],                                //
      l[0] * kA, -l[1] * kA, -l[2] * kB, l[3] * kB, -l[4] * kB, l[5] * kB,  //
      0, 0, kWm, 0, -kWr, 0,                                                //
      0, 0, 0, kWm, 0, -kWr;
  EXPECT_EQ(f, expected);
  EXPECT_EQ(WheelStations::mode_names().size(), 6u);
  EXPECT_EQ(WheelStations::mode_names()[2], "roll");
}

TEST(WheelStations, DisplacementTransformConservesPower) {
  Eigen::MatrixXd f, dv;
  wheel_station_transforms(kA, kB, kWm, kWr, kLateral, f, dv);
  EXPECT_LT((dv.transpose() * f - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-12);
  Eigen::VectorXd force(6), z(6);
  force << 30e3, 31e3, 20e3, 21e3, 19e3, 22e3;
  z << 0.01, -0.02, 0.005, 0.0, -0.003, 0.004;
  const double corner_power = force.dot(z), mode_power = (f * force).dot(dv * z);
  EXPECT_NEAR(mode_power, corner_power, 1e-12 * force.cwiseAbs().maxCoeff() * z.cwiseAbs().maxCoeff());
}

TEST(WheelStations, ModeShapesOfCornerPatterns) {
  Eigen::MatrixXd f, dv;
  wheel_station_transforms(kA, kB, kWm, kWr, kLateral, f, dv);
  // z = F_TCM^T e_m is pure mode m: DV_TCM z = e_m. Row 0 of F is all ones, so
  // every corner up by 1 is pure bounce; row 2 (+-l) is pure roll.
  const Eigen::VectorXd bounce = dv * Eigen::VectorXd::Ones(6);
  Eigen::VectorXd e0 = Eigen::VectorXd::Zero(6);
  e0[0] = 1.0;
  EXPECT_LT((bounce - e0).norm(), 1e-12);
  for (int m = 0; m < 6; ++m) {
    const Eigen::VectorXd zm = dv * f.row(m).transpose();
    EXPECT_LT((zm - Eigen::VectorXd::Unit(6, m)).norm(), 1e-12) << WheelStations::mode_names()[m];
  }
}

}  // namespace
}  // namespace hydronet
