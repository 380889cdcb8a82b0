#include <hydronet/network/strut_stiffness.hpp>

#include <algorithm>
#include <cmath>
#include <set>

namespace hydronet {

std::vector<std::string> mechanical_nodes(const Network& network) {
  std::vector<std::string> out;
  for (const auto& u : network.unknowns())
    if (u.is_node && u.domain == Domain::Mechanical) out.push_back(u.name);
  return out;
}

StrutStiffness::StrutStiffness(const Network& network, const std::vector<std::string>& struts,
                               SolverKind kind)
    : network_(network) {
  Diagnostics d;
  const std::vector<std::string> mech = mechanical_nodes(network);
  std::set<std::string> seen;
  for (const auto& name : struts) {
    const int idx = network.node_index(name);
    if (idx < 0) {
      d.error("", "", "",
              "strut '" + name + "': no such node" + did_you_mean(name, mech) +
                  "; mechanical nodes: " + join(mech));
    } else if (network.unknowns()[idx].domain != Domain::Mechanical) {
      d.error("", "", "", "strut '" + name + "' is a hydraulic node, not a mechanical port");
    } else if (!seen.insert(name).second) {
      d.error("", "", "", "strut '" + name + "' is listed twice");
    } else {
      struts_.push_back(idx);
    }
  }
  for (const auto& m : mech)
    if (!seen.count(m))
      d.error("", "", "", "mechanical node '" + m + "' is not attached to anything (list it as a strut)");
  d.throw_if_any();

  const SparsePattern& p = network.pattern();
  row_of_strut_.assign(p.n, -1);
  for (std::size_t j = 0; j < struts_.size(); ++j) row_of_strut_[struts_[j]] = static_cast<int>(j);
  diag_position_.assign(struts_.size(), -1);
  for (int c = 0; c < p.n; ++c)
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
      const int r = p.row_idx[k];
      if (row_of_strut_[r] < 0) continue;
      strut_positions_.push_back(k);
      strut_terms_.push_back({k, c, row_of_strut_[r]});
      if (r == c) diag_position_[row_of_strut_[r]] = k;
    }
  values_.resize(p.nnz());
  saved_.resize(p.nnz());
  rhs_.resize(static_cast<std::size_t>(p.n) * struts_.size());
  solver_ = make_linear_solver(kind, p);
}

void StrutStiffness::compute(cplx s, Eigen::MatrixXcd& k) {
  const int ns = num_struts();
  const int n = network_.size();
  if (k.rows() != ns || k.cols() != ns) k.resize(ns, ns);
  network_.assemble(s, values_.data());
  for (int pos : strut_positions_) {
    saved_[pos] = values_[pos];
    values_[pos] = 0.0;
  }
  for (int pos : diag_position_) values_[pos] = 1.0;
  const FactorStatus st = solver_->factor(values_.data());
  if (!st.ok) {
    std::string where;
    if (st.singular_unknown >= 0) where = " at '" + network_.unknowns()[st.singular_unknown].name + "'";
    throw SingularError(
        "with its struts held, the network is singular at f = " + format_number(std::abs(s) / (2.0 * M_PI)) +
        " Hz" + where + ": a part of it has no defined pressure or flow");
  }
  std::fill(rhs_.begin(), rhs_.end(), cplx(0.0));
  for (int j = 0; j < ns; ++j) rhs_[static_cast<std::size_t>(j) * n + struts_[j]] = 1.0;
  solver_->solve(rhs_.data(), ns);
  // f_i = (original row of strut i) . x_j
  // Over the strut rows' entries only, in pattern order (the order of the sum).
  k.setZero();
  for (const StrutTerm& t : strut_terms_)
    for (int j = 0; j < ns; ++j)
      k(t.strut, j) += saved_[t.position] * rhs_[static_cast<std::size_t>(j) * n + t.column];
  require_finite(k.data(), static_cast<std::size_t>(k.size()), std::abs(s) / (2.0 * M_PI),
                 [&](std::size_t e) {
                   return "strut stiffness K_H(" + network_.unknowns()[struts_[e % ns]].name + ", " +
                          network_.unknowns()[struts_[e / ns]].name + ")";
                 });
}

}  // namespace hydronet
