// Frequency response of a vehicle coupled to a hydraulic network.
//
// Reduced form: the network seen from its struts is K_H(s) (StrutStiffness),
//   (s^2 M + s C + K + G_a^T K_H(s) G_a) X = (K_w + s C_w) W,
// G_a the rows of the attached struts (delta = G_a x). Monolithic form: one
// sparse system over [x; network unknowns; strut forces f]:
//   (s^2 M + s C + K) x + G_a^T f = (K_w + s C_w) w
//   network rows (strut rows carry -f):   Y(s) u - E f = 0
//   strut constraints:                    delta - G_a x = 0
// Both give X (n_dof x n_road): the DOF response to a unit road displacement
// at each road input. They agree to rounding (a test).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include <hydronet/network/linear_solver.hpp>
#include <hydronet/network/strut_stiffness.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

class CoupledResponse {
 public:
  explicit CoupledResponse(const SystemModel& system);
  // x is resized once to n_dof x n_road. No allocation afterwards.
  void compute(cplx s, Eigen::MatrixXcd& x);
  // x = A(s)^-1 B(s) P (n_dof x m): the response to m combinations P
  // (n_road x m) of the road inputs, e.g. the road's track factor.
  void compute(cplx s, const Eigen::MatrixXcd& p, Eigen::MatrixXcd& x);
  // The strut dynamic stiffness of the last compute() (n_attach x n_attach).
  const Eigen::MatrixXcd& strut_stiffness() const { return kh_; }

 private:
  const SystemModel& sys_;
  std::unique_ptr<StrutStiffness> strut_;
  void factor(cplx s);
  Eigen::MatrixXd ga_;  // n_attach x n_dof
  // Non-zeros of each attached strut's row of G_a: (dof, coefficient).
  std::vector<std::vector<std::pair<int, double>>> ga_nz_;
  // G_a^T K_H G_a as flat terms: A(p, q) += g_ip K_H(i, j) g_jq.
  struct CouplingTerm {
    int a_index, kh_index;
    double g_left, g_right;
  };
  std::vector<CouplingTerm> coupling_;
  Eigen::MatrixXcd kh_, a_, b_, bp_;
  // a_ holds its own partial-pivoting LU after factor(); row_swaps_ its row
  // interchanges (PartialPivLU's factorisation without its L1 norm, which
  // costs n^2 complex moduli per frequency and is never used here).
  Eigen::Transpositions<Eigen::Dynamic, Eigen::Dynamic, int> row_swaps_;
  void solve_in_place(Eigen::MatrixXcd& x) const;
};

class MonolithicResponse {
 public:
  explicit MonolithicResponse(const SystemModel& system, SolverKind kind = SolverKind::Klu);
  void compute(cplx s, Eigen::MatrixXcd& x);
  int size() const { return pattern_.n; }

 private:
  const SystemModel& sys_;
  int n_ = 0, nh_ = 0, na_ = 0;
  SparsePattern pattern_;
  std::vector<int> net_to_big_;          // network value position -> big position
  std::vector<std::array<int, 2>> veh_;  // (i, j) -> position in veh_pos_
  std::vector<int> veh_pos_;
  std::vector<std::pair<int, double>> constant_;  // position, value (coupling terms)
  std::unique_ptr<LinearSolver> solver_;
  std::vector<cplx> net_values_, values_, rhs_;
};

}  // namespace hydronet
