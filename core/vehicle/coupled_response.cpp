#include <hydronet/vehicle/coupled_response.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include <hydronet/base/constants.hpp>

namespace hydronet {

CoupledResponse::CoupledResponse(const SystemModel& system) : sys_(system) {
  const VehicleModel& v = system.vehicle;
  ga_ = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(system.attachments.size()), v.num_dofs());
  for (std::size_t k = 0; k < system.attachments.size(); ++k)
    ga_.row(k) = v.struts.at(system.attachments[k].strut).g.transpose();
  ga_nz_.resize(system.attachments.size());
  for (Eigen::Index k = 0; k < ga_.rows(); ++k)
    for (Eigen::Index i = 0; i < ga_.cols(); ++i)
      if (ga_(k, i) != 0.0) ga_nz_[k].emplace_back(static_cast<int>(i), ga_(k, i));
  if (system.network) strut_ = std::make_unique<StrutStiffness>(*system.network, system.strut_nodes());
  const Eigen::Index nd = v.num_dofs(), na = ga_.rows(), ldk = strut_ ? strut_->num_struts() : 0;
  // In the order (and with the products) of the sum it replaces: the same bits.
  for (Eigen::Index i = 0; i < na; ++i)
    for (Eigen::Index j = 0; j < na; ++j)
      for (const auto& p : ga_nz_[i])
        for (const auto& q : ga_nz_[j])
          coupling_.push_back(
              {static_cast<int>(q.first * nd + p.first), static_cast<int>(j * ldk + i), p.second, q.second});
  a_.resize(v.num_dofs(), v.num_dofs());
  b_.resize(v.num_dofs(), static_cast<Eigen::Index>(v.road_inputs.size()));
  row_swaps_.resize(v.num_dofs());
}

void CoupledResponse::factor(cplx s) {
  const VehicleModel& v = sys_.vehicle;
  // s^2 M + s C + K in real arithmetic: M, C, K are real, so the complex
  // products would multiply by zeros (for s = j w the same values, 4x fewer
  // operations).
  const double sr = s.real(), si = s.imag();
  const double s2r = sr * sr - si * si, s2i = 2.0 * sr * si;
  const Eigen::Index size = a_.size();
  const double* m = v.mass.data();
  const double* c = v.damping.data();
  const double* k = v.stiffness.data();
  cplx* a = a_.data();
  for (Eigen::Index e = 0; e < size; ++e) a[e] = cplx(s2r * m[e] + sr * c[e] + k[e], s2i * m[e] + si * c[e]);
  if (strut_) {
    strut_->compute(s, kh_);
    // A += G_a^T K_H G_a over the few non-zeros of G_a (no temporaries).
    const cplx* kh = kh_.data();
    for (const CouplingTerm& t : coupling_) a[t.a_index] += t.g_left * kh[t.kh_index] * t.g_right;
  }
  const Eigen::Index bsize = b_.size();
  const double* kw = v.road_stiffness.data();
  const double* cw = v.road_damping.data();
  cplx* b = b_.data();
  for (Eigen::Index e = 0; e < bsize; ++e) b[e] = cplx(kw[e] + sr * cw[e], si * cw[e]);
  int swaps = 0;
  Eigen::internal::partial_lu_inplace(a_, row_swaps_, swaps);
}

// x <- A^-1 x with the factors of factor(): the steps of PartialPivLU::solve.
void CoupledResponse::solve_in_place(Eigen::MatrixXcd& x) const {
  x = row_swaps_ * x;
  a_.triangularView<Eigen::UnitLower>().solveInPlace(x);
  a_.triangularView<Eigen::Upper>().solveInPlace(x);
}

namespace {
// Partial-pivoting LU does not report singularity; a DOF nothing restrains
// shows up as non-finite values, and so do numbers beyond double range. The
// response of DOF i to excitation column c, named for the message.
void check_finite(const Eigen::MatrixXcd& x, cplx s, const VehicleModel& v, bool road_columns) {
  require_finite(x.data(), static_cast<std::size_t>(x.size()), std::abs(s) / two_pi, [&](std::size_t k) {
    const std::size_t rows = static_cast<std::size_t>(x.rows()), c = k / rows;
    return "the response of DOF '" + v.dofs[k % rows] + "' to " +
           (road_columns && c < v.road_inputs.size() ? "road input '" + v.road_inputs[c].name + "'"
                                                     : "excitation " + std::to_string(c)) +
           " (a DOF that no spring, damper, mass or strut acts on, or numbers out of range?)";
  });
}
}  // namespace

void CoupledResponse::compute(cplx s, Eigen::MatrixXcd& x) {
  factor(s);
  x = b_;
  solve_in_place(x);
  check_finite(x, s, sys_.vehicle, true);
}

void CoupledResponse::compute(cplx s, const Eigen::MatrixXcd& p, Eigen::MatrixXcd& x) {
  factor(s);
  if (bp_.rows() != a_.rows() || bp_.cols() != p.cols()) bp_.resize(a_.rows(), p.cols());
  bp_.noalias() = b_.lazyProduct(p);
  x = bp_;
  solve_in_place(x);
  check_finite(x, s, sys_.vehicle, false);
}

MonolithicResponse::MonolithicResponse(const SystemModel& system, SolverKind kind) : sys_(system) {
  const VehicleModel& v = system.vehicle;
  n_ = v.num_dofs();
  const Network* net = system.network.get();
  nh_ = net ? net->size() : 0;
  na_ = static_cast<int>(system.attachments.size());
  const int nt = n_ + nh_ + na_;
  // Entries (row, col); constants carry their value.
  std::vector<std::pair<int, int>> entries;
  std::vector<double> entry_const;  // NaN: not a constant
  const double nan = std::nan("");
  for (int j = 0; j < n_; ++j)
    for (int i = 0; i < n_; ++i)
      if (i == j || v.mass(i, j) != 0 || v.damping(i, j) != 0 || v.stiffness(i, j) != 0) {
        entries.emplace_back(i, j);
        entry_const.push_back(nan);
        veh_.push_back({i, j});
      }
  const std::size_t n_veh = entries.size();
  if (net) {
    const SparsePattern& p = net->pattern();
    for (int c = 0; c < p.n; ++c)
      for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
        entries.emplace_back(n_ + p.row_idx[k], n_ + c);
        entry_const.push_back(nan);
      }
    for (int k = 0; k < na_; ++k) {
      const int node = n_ + net->node_index(system.attachments[k].node);
      const int f = n_ + nh_ + k;
      const Eigen::VectorXd& g = v.struts.at(system.attachments[k].strut).g;
      for (int i = 0; i < n_; ++i)
        if (g[i] != 0) {
          entries.emplace_back(i, f);  // G_a^T f in the vehicle rows
          entry_const.push_back(g[i]);
          entries.emplace_back(f, i);  // -G_a x in the constraint row
          entry_const.push_back(-g[i]);
        }
      entries.emplace_back(node, f);  // -f in the strut node's row
      entry_const.push_back(-1.0);
      entries.emplace_back(f, node);  // +delta in the constraint row
      entry_const.push_back(1.0);
    }
  }
  // CSC (entries are unique by construction).
  std::vector<std::vector<std::pair<int, int>>> cols(nt);
  for (std::size_t e = 0; e < entries.size(); ++e)
    cols[entries[e].second].emplace_back(entries[e].first, static_cast<int>(e));
  pattern_.n = nt;
  pattern_.col_ptr.assign(nt + 1, 0);
  std::vector<int> pos_of_entry(entries.size());
  for (int c = 0; c < nt; ++c) {
    std::sort(cols[c].begin(), cols[c].end());
    for (const auto& re : cols[c]) {
      pos_of_entry[re.second] = static_cast<int>(pattern_.row_idx.size());
      pattern_.row_idx.push_back(re.first);
    }
    pattern_.col_ptr[c + 1] = static_cast<int>(pattern_.row_idx.size());
  }
  for (std::size_t e = 0; e < n_veh; ++e) veh_pos_.push_back(pos_of_entry[e]);
  if (net) {
    net_to_big_.resize(net->pattern().nnz());
    for (int k = 0; k < net->pattern().nnz(); ++k) net_to_big_[k] = pos_of_entry[n_veh + k];
  }
  for (std::size_t e = n_veh + net_to_big_.size(); e < entries.size(); ++e)
    constant_.emplace_back(pos_of_entry[e], entry_const[e]);
  solver_ = make_linear_solver(kind, pattern_);
  net_values_.resize(net ? net->pattern().nnz() : 0);
  values_.resize(pattern_.nnz());
  rhs_.resize(static_cast<std::size_t>(nt) * v.road_inputs.size());
}

void MonolithicResponse::compute(cplx s, Eigen::MatrixXcd& x) {
  const VehicleModel& v = sys_.vehicle;
  std::fill(values_.begin(), values_.end(), cplx(0.0));
  for (std::size_t e = 0; e < veh_.size(); ++e) {
    const int i = veh_[e][0], j = veh_[e][1];
    values_[veh_pos_[e]] = s * s * v.mass(i, j) + s * v.damping(i, j) + v.stiffness(i, j);
  }
  if (sys_.network) {
    sys_.network->assemble(s, net_values_.data());
    for (std::size_t k = 0; k < net_values_.size(); ++k) values_[net_to_big_[k]] += net_values_[k];
  }
  for (const auto& c : constant_) values_[c.first] += c.second;
  const FactorStatus st = solver_->factor(values_.data());
  if (!st.ok)
    throw SingularError("the coupled vehicle-network system is singular at f = " +
                        format_number(std::abs(s) / two_pi) + " Hz");
  const int nt = pattern_.n;
  const int nr = static_cast<int>(v.road_inputs.size());
  std::fill(rhs_.begin(), rhs_.end(), cplx(0.0));
  for (int r = 0; r < nr; ++r)
    for (int i = 0; i < n_; ++i)
      rhs_[static_cast<std::size_t>(r) * nt + i] = v.road_stiffness(i, r) + s * v.road_damping(i, r);
  solver_->solve(rhs_.data(), nr);
  if (x.rows() != n_ || x.cols() != nr) x.resize(n_, nr);
  for (int r = 0; r < nr; ++r)
    for (int i = 0; i < n_; ++i) x(i, r) = rhs_[static_cast<std::size_t>(r) * nt + i];
  check_finite(x, s, v, true);
}

}  // namespace hydronet
