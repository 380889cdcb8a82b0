// Added mode stiffness and damping of a hydraulic network attached to a
// vehicle (Ding et al. 2016 eqs. 10-11 for the body, 15-19 for the wheel
// stations), computed numerically from K_H(s) for any netlist + vehicle.
//
// Body modes, of [bounce, pitch, roll] those whose DOF (heave, pitch, roll) the
// vehicle has (a roll-plane half car: bounce, roll): the struts deflect as
// delta = T_B q_B for a body motion q_B with the axles held (T_B: the
// vehicle's strut maps restricted to those DOFs); K_B(s) = T_B^T K_H(s) T_B.
// Wheel-station modes [bounce, pitch, roll, warp] (vehicles declaring
// wheel_stations): corner deflections delta = F_TCM^T z_M with the body held;
// K_W(s) = F_TCM K_H F_TCM^T, first 4 x 4 block.
// Stiffness = Re K, damping = Im K / omega. Positive numbers mean the circuit
// stiffens / damps the mode (the paper prints them negative).
// Units: bounce N/m and N s/m; pitch and roll N m/rad and N m s/rad;
// off-diagonal terms the mixed units; warp N m^2 per (1/m) (F_TCM's scaling).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/vehicle/system.hpp>

namespace hydronet {

struct ModeStiffnessResult {
  double frequency_hz = 0;
  std::vector<std::string> body_modes;           // the modes present, in the order above
  Eigen::MatrixXd body_stiffness, body_damping;  // body_modes.size() square
  bool has_wheel_stations = false;
  Eigen::Matrix4d wheel_station_stiffness, wheel_station_damping;
};

// Numeric projection of the network's K_H at each frequency. Throws
// InputError when the system has no network, or when the vehicle has neither
// a DOF named heave, pitch or roll nor wheel_stations (no mode to project on).
std::vector<ModeStiffnessResult> added_mode_stiffness(const SystemModel& system,
                                                      const std::vector<double>& freqs_hz);

// The paper's closed forms for a roll-resistant HIS in the lumped
// incompressible limit (eqs. 10-11): incompressible chambers, no line losses,
// a damper valve R_T / R_B at every top / bottom port and one accumulator
// (capacity C, roll damper valve R_A) per circuit:
//   K_B = 2 K_MA / C,   C_B = 2 (R_T C_MAT + R_B C_MAB) + 2 R_A K_MA
// with S^_i = S_iB - S_iT, S~_i = S_iB + S_iT, a_f, b_m, b_r the strut x
// distances from the CG and l_i the strut half spacings. Needs the netlist
// parameters R_T, R_B, R_A, P_P, V_P, P_W (gamma optional, 1.4) and a vehicle
// with wheel_stations (corners fl..rr) whose struts carry Cylinders.
struct PaperClosedForm {
  Eigen::Matrix3d stiffness, damping;  // body [bounce, pitch, roll]
  double capacity = 0;                 // C [m^3 Pa^-1]
  double sum_s_hat = 0;                // sum of S^_i [m^2]
  double roll_term = 0;                // sum S~_i l_i [m^3]
};
// Returns nullopt with `why` set when the system does not fit the pattern
// (among others: a vehicle without all of heave, pitch and roll).
std::optional<PaperClosedForm> paper_closed_form(const SystemModel& system, const Netlist& netlist,
                                                 std::string* why);

}  // namespace hydronet
