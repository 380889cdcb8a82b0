// The hydraulic component library: one type declaration per file.
#pragma once

#include <hydronet/network/registry.hpp>

namespace hydronet {

ComponentType valve_type();
ComponentType orifice_type();
ComponentType inertance_type();
ComponentType volume_type();
ComponentType accumulator_type();
ComponentType pipe_type();
ComponentType flow_source_type();
ComponentType pressure_source_type();

// Accumulator capacity C [m^3 Pa^-1] (positive). polytropic_law false: the
// paper's C = P_P V_P/(gamma P_W^2); true: V_W = V_P (P_P/P_W)^(1/gamma), C = V_W/(gamma P_W).
double accumulator_capacity(double precharge_pressure, double precharge_volume, double working_pressure,
                            double polytropic_index, bool polytropic_law);

}  // namespace hydronet
