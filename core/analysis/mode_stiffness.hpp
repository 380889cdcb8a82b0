// Added mode stiffness and damping of a hydraulic network attached to a
// vehicle (Ding et al. 2016 eqs. 10-11 for the body, 15-19 for the wheel
// stations), computed numerically from K_H(s) for any netlist + vehicle.
//
// Body modes [bounce, pitch, roll]: the struts deflect as delta = T_B q_B for
// a body motion q_B = [heave, pitch, roll] with the axles held (T_B: the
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
  Eigen::Matrix3d body_stiffness, body_damping;
  bool has_wheel_stations = false;
  Eigen::Matrix4d wheel_station_stiffness, wheel_station_damping;
};

// Numeric projection of the network's K_H at each frequency. Throws
// InputError when the system has no network or the vehicle lacks a DOF named
// heave, pitch or roll.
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
// Returns nullopt with `why` set when the system does not fit the pattern.
std::optional<PaperClosedForm> paper_closed_form(const SystemModel& system, const Netlist& netlist,
                                                 std::string* why);

}  // namespace hydronet
