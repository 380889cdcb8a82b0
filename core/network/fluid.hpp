// Working fluid properties (the netlist's "fluid" object).
//
// Effective bulk modulus with entrained air (small-signal, volume-weighted
// compliances; air compressed polytropically at the absolute operating pressure):
//   1/beta_e = (1 - x)/beta_oil + x/(n p_abs)
// Hose-wall compliance is a property of each line, not of the fluid (Pipe).
#pragma once

#include <vector>

#include <hydronet/base/parameter.hpp>

namespace hydronet {

struct Fluid {
  double density = 870.0;               // rho [kg m^-3]
  double kinematic_viscosity = 3.2e-5;  // nu [m^2 s^-1]
  double bulk_modulus = 1.5e9;          // beta_oil [Pa], air-free liquid
  double entrained_air_fraction = 0.0;  // x [1], volume fraction at operating_pressure
  double air_polytropic_index = 1.4;    // n [1]
  double operating_pressure = 0.0;      // p_abs [Pa], absolute; needed only when x > 0

  double dynamic_viscosity() const { return density * kinematic_viscosity; }  // mu [Pa s]
  double effective_bulk_modulus() const;                                      // beta_e [Pa]

  static const std::vector<ParamSpec>& specs();
  // Reads the fluid object; problems go to diags.
  static Fluid read(const nlohmann::json& obj, const Where& where, const ParameterTable& table,
                    Diagnostics& diags);
};

// Capacity C [m^3 Pa^-1] (positive) of a gas-charged accumulator, the one
// formula used by the Accumulator component and by the analyses. Pressures are
// gas pressures [Pa]. polytropic_law false: the isothermal mean gas volume of
// Ding et al. (2016) sec. 5.2 (the paper prints -C),
//   C = P_P V_P / (gamma P_W^2);
// true: V_W = V_P (P_P/P_W)^(1/gamma), C = V_W / (gamma P_W).
double accumulator_capacity(double precharge_pressure, double precharge_volume, double working_pressure,
                            double polytropic_index, bool polytropic_law = false);

// The mean gas volume V_W [m^3] behind that capacity (C = V_W / (gamma P_W)):
// P_P V_P / P_W (the paper), or V_P (P_P/P_W)^(1/gamma) (polytropic_law).
double accumulator_mean_gas_volume(double precharge_pressure, double precharge_volume,
                                   double working_pressure, double polytropic_index,
                                   bool polytropic_law = false);

// The inverse of accumulator_capacity in the working pressure: the P_W [Pa]
// at which the capacity is `capacity` [m^3 Pa^-1] (> 0).
double accumulator_pressure_for_capacity(double precharge_pressure, double precharge_volume, double capacity,
                                         double polytropic_index, bool polytropic_law = false);

}  // namespace hydronet
