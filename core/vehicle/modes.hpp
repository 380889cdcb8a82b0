// Modes of a vehicle, alone or coupled to a lumped hydraulic network.
//
// The coupled lumped system is a linear DAE  E z' = A z  with
//   z = [x; v; h]: vehicle DOFs x [m, rad], their rates v, and the network's
//   unknowns h (pressures, branch flows) except the strut nodes, which are
//   replaced by delta = G x.
// Massless DOFs make rows of E vanish; so do junction pressures without
// compliance and resistive branch flows. Those algebraic variables are
// eliminated exactly (Schur complement, index-1 DAE); a massless DOF without
// any damping is condensed statically. What remains is a standard
// eigenproblem, balanced before solving. No fictitious mass is added.
// Eigenvalue lambda: natural frequency |lambda|/2 pi [Hz], damping ratio
// -Re(lambda)/|lambda|. Oscillatory modes (Im lambda > 0) are reported, sorted
// by frequency; the dominant DOF is the one holding most of the mode's
// kinetic energy (M_ii |x_i|^2), or "hydraulic" when the vehicle barely moves.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/vehicle/system.hpp>

namespace hydronet {

struct Mode {
  double frequency_hz = 0;
  double damping_ratio = 0;
  std::complex<double> eigenvalue;
  std::string dominant_dof;
  std::vector<std::complex<double>> shape;  // vehicle DOFs, dominant entry = 1
};

struct ModeOptions {
  bool undamped = false;           // drop C (vehicle) and use a lossless network (build it so)
  double min_frequency_hz = 1e-3;  // ignore rigid/near-zero roots
};

// `network` may be null (vehicle alone); it must be lumped (every component
// stamps G + sC); attachments map its mechanical nodes to vehicle struts.
std::vector<Mode> compute_modes(const VehicleModel& vehicle, const Network* network,
                                const std::vector<Attachment>& attachments, const ModeOptions& options = {});

// Convenience: modes of a built system (its lumped network).
std::vector<Mode> compute_modes(const SystemModel& system, const ModeOptions& options = {});

}  // namespace hydronet
