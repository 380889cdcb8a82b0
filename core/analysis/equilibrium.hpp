// Static equilibrium of a system: the vehicle under gravity with its circuit.
//
// Reference state: x = 0 is the vehicle with every spring and tyre unloaded
// (vehicle.hpp), and the circuit is charged there: each hydraulically
// connected part of it (an "island": nodes joined through lines, valves,
// orifices, leakage) holds the working pressure its accumulators declare
// (working_pressure, absolute). Islands without an accumulator are at
// atmospheric pressure.
//
// The equilibrium solves  K x + G^T f(x) = F_g  with
//   F_g   the generalised gravity load (VehicleModel::gravity_force),
//   f(x)  the strut forces: the preload of the charged chambers (sum over a
//         strut's chambers of area * (p - p_atm), area signed as PistonArea)
//         plus the circuit's static response to the strut compressions G x;
// nonlinearly: the gas of every accumulator follows p V^gamma = const from
// its charge, exactly (a secant iteration on the accumulators' capacities,
// each pass a linear static solve of the whole system), and every other
// compliance is linear. The circuit's static stiffness is its strut
// stiffness K_H at s = j 2 pi 1e-6 Hz (the limit s -> 0: closed islands keep
// their fluid, islands with a path to tank lose it).
//
// The frequency-domain analyses can then be linearised about it
// (at_equilibrium): each accumulator's working_pressure becomes its pressure
// at equilibrium, so a bore, a mass or a charge pressure moves the working
// pressure and with it the capacity.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/network/registry.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

// Atmospheric pressure [Pa] (ISO 2533 standard atmosphere at sea level): the
// outside of the cylinders, to which the absolute gas pressures are referred.
inline constexpr double atmospheric_pressure = 101325.0;

struct EquilibriumOptions {
  int max_iterations = 60;   // secant passes on the gas law
  double tolerance = 1e-12;  // relative change of every island pressure
};

struct Equilibrium {
  struct Dof {
    std::string name;
    double value = 0;  // [m or rad] from the reference state
  };
  struct Strut {
    std::string name, node;  // vehicle strut, netlist mechanical node ("" when none)
    double compression = 0;  // delta [m], positive when it shortens
    double force = 0;        // f [N] of the circuit, positive pushing body and axle apart
    double preload = 0;      // the part of f from the charge pressures [N]
  };
  struct Tyre {
    std::string name;
    double load = 0;  // static vertical load [N], positive in compression
  };
  struct Node {
    std::string name;
    int island = -1;
    double pressure = 0;  // absolute [Pa]
    double charge = 0;    // at the reference state, absolute [Pa]
  };
  struct Accumulator {
    std::string name, node;
    int island = -1;
    double charge_pressure = 0;    // P_W as declared, at the reference state [Pa]
    double pressure = 0;           // at equilibrium [Pa]
    double gas_volume = 0;         // at equilibrium [m^3]
    double charge_gas_volume = 0;  // at the reference state [m^3]
  };
  std::vector<Dof> dofs;
  std::vector<Strut> struts;
  std::vector<Tyre> tyres;
  std::vector<Node> nodes;  // the hydraulic nodes of the netlist
  std::vector<Accumulator> accumulators;
  double weight = 0;   // total weight m g [N] (the sum of the tyre loads)
  int iterations = 0;  // secant passes
  bool converged = false;
};

// The equilibrium of a system (its netlist's accumulators with their
// declared working pressures as the charge). Throws InputError naming the
// culprit when it has none (the vehicle has a DOF without stiffness, an
// accumulator's gas would empty or reach its precharge, two accumulators on
// one island declare different pressures).
Equilibrium static_equilibrium(const System& system, const Registry& registry,
                               const EquilibriumOptions& options = {});

// A copy of `system` linearised about `eq`: each accumulator's
// working_pressure set to its pressure at equilibrium.
System at_equilibrium(const System& system, const Equilibrium& eq);

}  // namespace hydronet
