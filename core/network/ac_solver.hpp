// Frequency-domain solves of a Network: the per-frequency loop.
//
//   AcSolver ac(network);            // pattern analysed once
//   for (double f : freqs_hz) {
//     ac.factor(cplx(0, 2*pi*f));    // restamp values, refactor; no allocation
//     ac.solve(rhs, nrhs);
//   }
//
// PortImpedance reduces the network to the ports' impedance matrix: p = Z q,
// with q the flow injected INTO the network at each port [m^3 s^-1] and p the
// port pressure [Pa] (sources zeroed: flow sources open, pressure sources
// shorted). Z is the inverse of the Schur complement of Y(s) onto the ports.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/network/linear_solver.hpp>
#include <hydronet/network/network.hpp>
#include <hydronet/network/series_parallel.hpp>

namespace hydronet {

// The network cannot be solved at this s (floating part, ideal loop, ...).
class SingularError : public InputError {
 public:
  using InputError::InputError;
};

// The backstop of every solve: a result that is not finite (parameters or a
// frequency beyond what double arithmetic holds) is refused, never printed.
// Throws SingularError "the result is not finite at f = ... Hz: <what> = ...".
[[noreturn]] void throw_non_finite(double f_hz, const std::string& what, cplx value);
// Checks values[0 .. count) and names the first bad one by name_of(i)
// (called only on failure, so the loop allocates nothing).
template <class NameOf>
void require_finite(const cplx* values, std::size_t count, double f_hz, NameOf&& name_of) {
  for (std::size_t i = 0; i < count; ++i)
    if (!std::isfinite(values[i].real()) || !std::isfinite(values[i].imag()))
      throw_non_finite(f_hz, name_of(i), values[i]);
}

// Runs the solves of `solve`; a SingularError is reported as an InputError
// against the input file (the netlist or system it came from).
template <class F>
void solve_all(const std::string& file, F&& solve) {
  try {
    solve();
  } catch (const SingularError& e) {
    throw InputError(file + ": " + e.what());
  }
}

class AcSolver {
 public:
  explicit AcSolver(const Network& network, SolverKind kind = SolverKind::Auto);
  SolverKind kind() const { return kind_; }
  const Network& network() const { return network_; }
  int size() const { return network_.size(); }
  // Assembles Y(s) and factorises it. Throws SingularError naming the unknown
  // KLU found singular and the frequency.
  void factor(cplx s);
  // In place: b (nrhs columns of length size(), column-major) <- Y(s)^-1 b.
  void solve(cplx* b, int nrhs);
  int full_factorizations() const;

 private:
  const Network& network_;
  SolverKind kind_;
  std::unique_ptr<LinearSolver> solver_;
  std::vector<cplx> values_;
};

// Resolves node names for a port list. Throws InputError naming the bad entry:
// unknown node (with a suggestion), the reference 'tank', a duplicate, or a
// mechanical node.
// Pressure transfer ratios p_to / p_from when a flow is injected at `from`
// (all other nodes unexcited, sources zeroed): H_k = Z(to_k, from) / Z(from, from).
// With SolverKind::Auto, a network of two-terminal elements is reduced
// series-parallel from `from`, the node pressures recovered by the dividers
// back from it; the sparse solve as for PortImpedance otherwise.
class TransferRatio {
 public:
  TransferRatio(const Network& network, const std::string& from, const std::vector<std::string>& to,
                SolverKind kind = SolverKind::Auto);
  // h is resized once to to.size().
  void compute(cplx s, Eigen::VectorXcd& h);
  // Whether h comes from the series-parallel reduction.
  bool reduced() const { return reduction_.has_value(); }

 private:
  AcSolver& solver();
  const Network& network_;
  SolverKind kind_;
  int from_;
  std::vector<int> to_;
  std::optional<SeriesParallelImpedance> reduction_;
  std::unique_ptr<AcSolver> ac_;
  std::vector<cplx> rhs_;
};

// Unknown indices of hydraulic nodes given by name; InputError for `field`
// (the call argument that named them) listing every bad name, one per line.
std::vector<int> resolve_hydraulic_nodes(const Network& network, const std::vector<std::string>& names,
                                         const std::string& field = "ports");

// With SolverKind::Auto and one port, a network of two-terminal elements is
// reduced series-parallel (network/series_parallel.hpp) instead of solved;
// the sparse solve is the fallback (built afresh at each frequency the
// reduction cannot give, which then allocates) and what every other case uses.
class PortImpedance {
 public:
  PortImpedance(const Network& network, const std::vector<std::string>& ports,
                SolverKind kind = SolverKind::Auto);
  int num_ports() const { return static_cast<int>(ports_.size()); }
  // Z is resized once to num_ports x num_ports; afterwards no allocation.
  void compute(cplx s, Eigen::MatrixXcd& z);
  // The sparse solver (built on first use).
  AcSolver& solver();
  // Whether Z comes from the series-parallel reduction.
  bool reduced() const { return reduction_.has_value(); }

 private:
  const Network& network_;
  SolverKind kind_;
  std::vector<int> ports_;
  std::optional<SeriesParallelImpedance> reduction_;
  std::unique_ptr<AcSolver> ac_;
  std::vector<cplx> rhs_;
};

}  // namespace hydronet
