// Strut dynamic stiffness K_H(s) of a network seen from its mechanical ports.
//
// f = K_H(s) delta: f [N] the strut forces (positive pushing body and axle
// apart), delta [m] the strut compressions. K_H is the Schur complement of the
// network's system onto the strut unknowns, evaluated without forming it:
// each strut's row is replaced by the constraint delta_j = 1 (others 0), the
// network is solved, and the forces are the original strut rows applied to
// the solution. One factorisation per frequency, one solve per strut; nothing
// is allocated in compute().
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/linear_solver.hpp>
#include <hydronet/network/network.hpp>

namespace hydronet {

class StrutStiffness {
 public:
  // `struts`: names of mechanical nodes. Throws InputError for unknown or
  // hydraulic nodes, duplicates, or mechanical nodes left out of the list.
  StrutStiffness(const Network& network, const std::vector<std::string>& struts,
                 SolverKind kind = SolverKind::Klu);
  int num_struts() const { return static_cast<int>(struts_.size()); }
  // k is resized once to num_struts x num_struts [N m^-1].
  void compute(cplx s, Eigen::MatrixXcd& k);
  // Pressure/flow solution of the last compute() for a unit compression of
  // strut j (column j), size network.size().
  const cplx* solution(int j) const { return rhs_.data() + static_cast<std::size_t>(j) * network_.size(); }

 private:
  const Network& network_;
  std::unique_ptr<LinearSolver> solver_;
  std::vector<int> struts_;
  std::vector<int> row_of_strut_;     // unknown -> strut index or -1
  std::vector<int> strut_positions_;  // pattern positions in strut rows
  std::vector<int> diag_position_;    // per strut
  struct StrutTerm {
    int position, column, strut;  // an entry of a strut row: pattern position, its column, the strut
  };
  std::vector<StrutTerm> strut_terms_;  // in pattern (column) order
  std::vector<cplx> values_, saved_, rhs_;
};

// Mechanical node indices of a network, in index order.
std::vector<std::string> mechanical_nodes(const Network& network);

}  // namespace hydronet
