// Named frequency-response outputs of a vehicle model: linear functionals of
// the DOF response X(s) (n_dof x n_road) and the road input,
//   y(s) = (c0 + s c1 + s^2 c2)^T X + (w0 + s w1)^T,
// so H_y(s) (1 x n_road) follows from one coupled solve. Outputs:
//   heave_acceleration [m s^-2 per m], pitch_angle, roll_angle [rad per m]
//   (when the vehicle has DOFs named heave, pitch, roll),
//   sws.<strut>         strut deflection (compression) [m per m],
//   tyre_force.<tyre>   dynamic tyre load k (w - z) + c s (w - z) [N per m],
//   wheel_station_displacement.<mode>, wheel_station_force.<mode> when the
//   vehicle declares "wheel_stations" (modes bounce, pitch, roll, warp,
//   pitch_left, pitch_right; Ding et al. 2016 eqs. 12-14, see wheel_stations.hpp).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/vehicle/vehicle.hpp>

namespace hydronet {

struct OutputDef {
  std::string name;
  std::string unit;            // of the output per metre of road input
  Eigen::VectorXd c0, c1, c2;  // on X, for s^0, s^1, s^2
  Eigen::VectorXd w0, w1;      // on the road input
};

std::vector<OutputDef> standard_outputs(const VehicleModel& vehicle);

// h (1 x n_road) for one output at s from X.
Eigen::RowVectorXcd evaluate_output(const OutputDef& def, std::complex<double> s, const Eigen::MatrixXcd& x);

}  // namespace hydronet
