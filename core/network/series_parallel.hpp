// Port impedance by series-parallel reduction: for a network whose every
// component is a set of two-terminal elements (Component::two_terminal_elements:
// valves, orifices, inertances, volumes, accumulators, lumped pipe sections,
// linearised pressure valves, zeroed sources), seen from one node against the
// reference.
//
// The order of reduction comes from the topology, once: an unobserved node
// joining two elements merges them in series (impedances add), two elements
// between the same nodes merge in parallel (admittances add), an element to a
// dead end is dropped (it carries no flow). Per frequency it evaluates the
// elements and runs the recorded sums. Only sums of passive impedances or
// admittances are formed, never the nodal form's difference y - y^2/(y + sC),
// so it is as exact as the LU of the branch form: for the explicit ladder it is
// the continued fraction Z_k = z_k + 1/(y_k + 1/Z_(k+1)), a few flops a section
// against the band LU's ~40 per unknown (docs/performance.md). A network that
// does not reduce (a bridge, a cylinder, a distributed line) has no plan and
// keeps the sparse solve.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include <hydronet/network/network.hpp>

namespace hydronet {

class SeriesParallelImpedance {
 public:
  // The reduction seen from network unknown `port` (a hydraulic node), or
  // nullopt when a component is not made of two-terminal elements, the elements
  // do not reduce to one between `port` and the reference, or an ideal
  // connection joins `port` to the reference.
  // With `pressures`, the plan also keeps what recovers every node's pressure
  // (pressure()), for transfer ratios: each eliminated node's pressure is the
  // divider between the two it joined, p_x = (z_w p_u + z_u p_w)/(z_u + z_w),
  // run back from the port after the sums.
  static std::optional<SeriesParallelImpedance> plan(const Network& network, int port,
                                                     bool pressures = false);

  // Z(port, port) at s [Pa s m^-3], p = Z q with q injected into the network.
  // Not finite when a sum that is then inverted vanished (a resonance of
  // lossless elements; a vanishing series sum stays finite and is right): the
  // caller then solves the sparse system, which names the cause. No allocation.
  cplx evaluate(cplx s);

  // After evaluate(s), on a plan with pressures: the pressure [Pa] of hydraulic
  // node `node` (a network unknown) per unit flow [m^3 s^-1] injected at the
  // port (the port's own is evaluate(s)).
  cplx pressure(int node) const { return node_pressure_[root_[node]]; }

  std::size_t elements() const { return constant_.size(); }
  std::size_t operations() const { return ops_.size(); }

 private:
  SeriesParallelImpedance() = default;
  // values[dst] <- f(values[dst]) + f(values[src]), f the reciprocal where the
  // flag says the operand is held in the other form (impedance vs admittance).
  // An operand read for the first time is its element's own value, computed
  // in place (leaf_dst, leaf_src) instead of in a pass of its own.
  struct Op {
    std::int32_t dst, src;
    bool invert_dst, invert_src, leaf_dst, leaf_src;
  };
  std::vector<double> constant_, per_s_;  // element k's value constant + s per_s
  std::vector<Op> ops_;
  int result_ = 0;                  // the value slot holding the port's element at the end
  bool result_admittance_ = false;  // it is held as an admittance
  bool result_leaf_ = false;        // it is an element no sum has touched
  // Pressure recovery (plan with pressures): the eliminated nodes in order,
  // each with the op that summed its two elements (to u and to w), or op -1
  // for a dead end (its pressure is u's).
  struct Elimination {
    std::int32_t node, op, u, w;
  };
  bool pressures_ = false;
  int port_node_ = 0;
  std::vector<Elimination> eliminated_;
  std::vector<int> root_;                    // network unknown (the reference: size()) -> graph node
  std::vector<cplx> summand_a_, summand_b_;  // each op's two summands at the last evaluate
  std::vector<cplx> node_pressure_;          // per graph node; 0 where no flow reaches
  std::vector<cplx> values_;                 // workspace, one per element
};

}  // namespace hydronet
