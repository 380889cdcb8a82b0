// Design rules of a roll-resistant HIS (Ding et al. 2016 sec. 5.2-5.3).
//
// Accumulator (Fig. 7-8): C = P_P V_P/(gamma P_W^2) [m^3 Pa^-1]; mean gas
// volume V_W = P_P V_P / P_W (isothermal); volume-change ratio
// eta_V = 1 - V_W/V_P; capacity-change ratio eta_C = 1 - C_W/C_P = 1 - (V_W/V_P)^2
// where C_P is the capacity at P_W = P_P.
// Gas-volume rule: a body roll phi [rad] (axles held) pushes
// dV = (sum_i S~_i l_i) phi [m^3] into one circuit's accumulator and draws it
// from the other's; the gas must keep a positive volume: V_W - dV > 0 (the
// compressed side) within the polytropic small-signal model.
// Piston-area ratios (sec. 5.3): lambda_f = S_fB/S_fT, lambda = S_iB/S_iT and
// mu = S_iT/S_fT (i = m, r). No added bounce stiffness (sum S^_i = 0):
//   lambda_f = 1 + 2 mu (1 - lambda).
// With it, K_pitch/(S_fT^2) = (2/C) (lambda_f - 1)^2 (a_f + (b_m + b_r)/2)^2 and
//   K_roll/(S_fT^2) = (2/C) ((1 + lambda_f) l_f + mu (1 + lambda)(l_m + l_r))^2;
// the functions return the bracketed factors (without 2/C).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

struct AccumulatorDesign {
  double capacity = 0;               // C [m^3 Pa^-1]
  double gas_volume = 0;             // V_W [m^3]
  double volume_change_ratio = 0;    // eta_V [1]
  double capacity_change_ratio = 0;  // eta_C [1]
};
// Throws InputError::for_field("precharge_pressure" | "precharge_volume" |
// "working_pressure" | "gamma") when a value is not a finite number > 0
// (gamma: in 1..2) or P_W < P_P; InputError when the results overflow.
// One input of accumulator_design by its field: the same rule and message.
void check_accumulator_input(const std::string& field, double value);
AccumulatorDesign accumulator_design(double precharge_pressure, double precharge_volume,
                                     double working_pressure, double polytropic_index = 1.4);

// eta_C = 1 - (1 - eta_V)^2 [1] for a volume-change ratio eta_V [1] (Fig. 8).
double capacity_change_ratio(double volume_change_ratio);

// Strut geometry of the area-ratio rules [m]: CG to the front, middle and rear
// struts (positive), and their lateral half spacings.
struct StrutGeometry {
  double a_f = 0, b_m = 0, b_r = 0, l_f = 0, l_m = 0, l_r = 0;
};
// From the vehicle's wheel stations (corners fl..rr); InputError without them.
StrutGeometry strut_geometry(const System& system, const Registry& registry);

struct AreaRatioDesign {
  double lambda_f = 0;      // no added bounce stiffness
  double pitch_factor = 0;  // (lambda_f - 1)^2 (a_f + (b_m + b_r)/2)^2 [m^2]
  double roll_factor = 0;   // ((1 + lambda_f) l_f + mu (1 + lambda)(l_m + l_r))^2 [m^2]
};
AreaRatioDesign area_ratio_design(double lambda, double mu, double a_f, double b_m, double b_r, double l_f,
                                  double l_m, double l_r);

struct GasVolumeCheck {
  double displaced_volume = 0;  // dV [m^3] at the given roll angle
  double gas_volume = 0;        // V_W [m^3]
  double max_roll_angle = 0;    // V_W / sum S~ l [rad]
  bool ok = false;              // V_W - dV > 0
};
// From the system's cylinders and geometry (the HIS pattern of
// paper_closed_form) and the netlist's P_P, V_P, P_W, gamma.
GasVolumeCheck gas_volume_check(const System& system, const Registry& registry, double roll_angle_rad);

struct RollFrequencyDesign {
  std::string parameter;
  double value = 0;              // the parameter value found
  double roll_frequency_hz = 0;  // undamped body roll frequency reached
  bool reached = false;          // within 1e-4 of the target
  double lower = 0, upper = 0;   // search bounds
  double lower_frequency_hz = 0, upper_frequency_hz = 0;
  GasVolumeCheck gas;  // at the value found
};
// Undamped body roll frequency (the lowest mode whose dominant DOF is "roll");
// nullopt when no mode is dominated by roll.
std::optional<double> undamped_roll_frequency_hz(const System& system, const Registry& registry);
// The same; InputError when no mode is dominated by roll.
double body_roll_frequency_hz(const System& system, const Registry& registry);
// Finds `parameter` in [lower, upper] (log-bisection) so that the undamped
// body roll frequency equals target_hz; when the target lies outside what the
// bounds reach, returns the nearest bound with reached = false.
RollFrequencyDesign design_for_roll_frequency(System system, const Registry& registry,
                                              const std::string& parameter, double target_hz, double lower,
                                              double upper, double roll_angle_rad);

// The added body stiffness and damping in the paper's lumped incompressible
// limit (ideal lines, incompressible chambers), numeric beside the closed
// forms of eqs. 10-11 when the system fits their HIS pattern.
struct ClosedFormTerm {
  std::string term;  // "K roll", "C bounce-pitch"
  double numeric = 0, closed_form = 0;
  double relative_difference = 0;
  // A term that vanishes in the closed form (bounce with sum S^ = 0), or is so
  // small against the largest term of its matrix that rounding (~1e-16 of
  // that term) decides its digits, is compared against the largest term.
  bool relative_to_largest = false;
};
struct IncompressibleLimitCheck {
  std::vector<ModeStiffnessResult> numeric;  // per frequency
  std::optional<PaperClosedForm> closed_form;
  std::string why_no_closed_form;
  std::vector<std::vector<ClosedFormTerm>> terms;  // per frequency; empty without closed forms
};
// The body mode names of the stiffness matrices, in order.
const std::vector<std::string>& body_mode_names();  // bounce, pitch, roll
IncompressibleLimitCheck incompressible_limit_check(const System& system, const Registry& registry,
                                                    const std::vector<double>& frequencies_hz);

}  // namespace hydronet
