// Steady-state handling of a vehicle with its circuit: how a lateral
// acceleration a_y [m s^-2] (positive to the LEFT, a left turn) loads the
// DOFs, the roll gradient, the roll moment each axle reacts, the lateral load
// transfer ratio per axle against a_y, the first wheel lift and the static
// rollover threshold (docs/handling.md).
//
// Lateral load (docs/vehicle-format.md, Lateral load; the vehicle's "lateral"
// block): the sprung mass m_s with its CG at height h_s is carried laterally
// by the axles at their roll centres (heights h_i) in the shares s_i of its
// static load (which keeps the yaw moment zero); each axle rolls about its
// tyre contacts, its own mass m_u,i at height r_i. By virtual work the
// generalised force per unit a_y is
//   q = m_s (h_s - h_ra) e_s + sum_i (s_i m_s h_i + m_u,i r_i) rho_i,
// h_ra = sum_i s_i h_i the roll axis height under the CG, e_s the body's roll
// map and rho_i axle i's roll map (phi = e^T x). Positive a_y rolls the body
// left side up (outward) and loads the right tyres. The gravity of the rolled
// masses (P-delta) adds the stiffness  K_g = -g [m_s (h_s - h_ra) e_s e_s^T +
// sum_i (s_i m_s h_i + m_u,i r_i) rho_i rho_i^T]  (the same heights: the CG
// moves sideways by the same lever arms that carry q).
//
// Static state: K_0 = K + G_a^T Re K_H(j 2 pi f_0) G_a with f_0 tiny (1e-6 Hz):
// the circuit's static stiffness, checked against f_0 / 10. It is the one
// place to switch to the static equilibrium (core/analysis/equilibrium.hpp)
// once it exists: static_state() below.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/vehicle/system.hpp>

namespace hydronet {

struct StaticState {
  Eigen::MatrixXd stiffness;   // K_0 = K + G_a^T K_H(0) G_a (n x n) [N m^-1, N m rad^-1, ...]
  Eigen::VectorXd x;           // static deflection under gravity (K_0 x = gravity_force)
  Eigen::VectorXd tyre_loads;  // per tyre, compression positive [N]
  // max |K_H(f_0) - K_H(f_0 / 10)| / max |K_H(f_0)|: how far the circuit's
  // stiffness at f_0 is from its static limit (0 without a circuit).
  double circuit_convergence = 0;
};

// Static deflections and tyre loads under gravity. The switch point to the
// static equilibrium: every lateral analysis takes its static loads from here.
StaticState static_state(const SystemModel& system, double f0_hz = 1e-6);

struct LateralLoad {
  Eigen::VectorXd force;        // q, generalised force per unit a_y [N s^2 m^-1 ...]
  Eigen::MatrixXd p_delta;      // K_g, the gravity stiffness of the rolled masses (n x n)
  std::vector<double> share;    // s_i per lateral axle (sum 1)
  double roll_axis_height = 0;  // h_ra [m]
};

// Throws InputError when the vehicle has no "lateral" block.
LateralLoad lateral_load(const VehicleModel& vehicle, const Eigen::VectorXd& static_tyre_loads);

struct HandlingOptions {
  bool p_delta = true;      // include the gravity stiffness K_g
  double ay_max = 9.80665;  // the a_y table's end [m s^-2]
  int table_points = 21;    // rows of the LLTR table, 2..10001
  double f0_hz = 1e-6;      // frequency of the circuit's static stiffness
};

struct HandlingLift {
  std::string tyre;
  double ay = 0;  // [m s^-2]
};

struct HandlingResult {
  std::string file;
  double weight = 0;                           // sum of static tyre loads [N]
  double roll_gradient = 0;                    // body roll per a_y before any lift [rad per m s^-2]
  std::vector<std::string> axles;              // lateral axles (body names)
  std::vector<double> roll_share;              // share of the roll moment each axle reacts (sum 1)
  std::vector<double> ay;                      // table [m s^-2]
  std::vector<std::vector<double>> lltr;       // [axle][row]: (N_right - N_left) / (N_right + N_left)
  std::vector<double> roll;                    // body roll [rad] per row
  std::vector<std::string> tyres;              // every tyre of the vehicle
  std::vector<std::vector<double>> tyre_load;  // [tyre][row] total load [N] (0 once lifted)
  std::vector<HandlingLift> lifts;             // tyres in the order they lift, up to the threshold
  double first_lift_ay = 0;                    // [m s^-2]
  double rollover_ay = 0;                      // static rollover threshold [m s^-2]
  double circuit_convergence = 0;              // StaticState::circuit_convergence
};

// Piecewise-linear static solve: a_y grows, a tyre whose load reaches zero
// leaves the ground (its stiffness removed, its load 0 after), until the
// stiffness left is no longer positive definite (the vehicle rolls over).
// InputError::for_field for bad options.
HandlingResult handling(const SystemModel& system, const HandlingOptions& options = {});

}  // namespace hydronet
