#include <hydronet/vehicle/modes.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <hydronet/base/diagnostics.hpp>

namespace hydronet {

using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

// Parlett-Reinsch balancing by powers of two: D^-1 A D with comparable row and
// column norms; returns D. Hydraulic and mechanical unknowns differ by ~20
// orders of magnitude before this.
VectorXd balance(MatrixXd& a) {
  const Eigen::Index n = a.rows();
  VectorXd d = VectorXd::Ones(n);
  bool converged = false;
  for (int iter = 0; iter < 200 && !converged; ++iter) {
    converged = true;
    for (Eigen::Index i = 0; i < n; ++i) {
      double c = 0, r = 0;
      for (Eigen::Index j = 0; j < n; ++j) {
        if (j == i) continue;
        c += std::abs(a(j, i));
        r += std::abs(a(i, j));
      }
      if (c == 0.0 || r == 0.0) continue;
      double f = 1.0;
      const double s = c + r;
      while (c < r / 2.0) {
        c *= 2.0;
        r /= 2.0;
        f *= 2.0;
      }
      while (c >= r * 2.0) {
        c /= 2.0;
        r *= 2.0;
        f /= 2.0;
      }
      if ((c + r) < 0.95 * s) {
        converged = false;
        d[i] *= f;
        a.row(i) /= f;
        a.col(i) *= f;
      }
    }
  }
  return d;
}

}  // namespace

std::vector<Mode> compute_modes(const SystemModel& system, const ModeOptions& options) {
  if (system.network && !system.lumped_network)
    throw std::logic_error("compute_modes: the system was built with skip_lumped_network");
  return compute_modes(system.vehicle, system.lumped_network.get(), system.attachments, options);
}

std::vector<Mode> compute_modes(const VehicleModel& vehicle, const Network* network,
                                const std::vector<Attachment>& attachments, const ModeOptions& options) {
  const int n = vehicle.num_dofs();
  MatrixXd mass = vehicle.mass;
  MatrixXd damp = options.undamped ? MatrixXd::Zero(n, n) : vehicle.damping;
  MatrixXd stiff = vehicle.stiffness;

  // Network blocks: G_h, C_h dense over all unknowns.
  int nh_all = 0;
  std::vector<int> hyd;          // network unknowns kept as h
  std::vector<int> strut_of(0);  // network unknown -> attachment index or -1
  MatrixXd gh, ch, gmap;         // gmap: attachment k -> row g_k^T
  if (network) {
    nh_all = network->size();
    const SparsePattern& p = network->pattern();
    std::vector<double> gv(p.nnz()), cv(p.nnz());
    std::string culprit;
    if (!network->assemble_gc(gv.data(), cv.data(), &culprit))
      throw InputError(culprit + " is not lumped: build the network with lumped segments for modal analysis");
    gh = MatrixXd::Zero(nh_all, nh_all);
    ch = MatrixXd::Zero(nh_all, nh_all);
    for (int c = 0; c < p.n; ++c)
      for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
        gh(p.row_idx[k], c) += gv[k];
        ch(p.row_idx[k], c) += cv[k];
      }
    strut_of.assign(nh_all, -1);
    gmap = MatrixXd::Zero(static_cast<Eigen::Index>(attachments.size()), n);
    for (std::size_t k = 0; k < attachments.size(); ++k) {
      const int idx = network->node_index(attachments[k].node);
      if (idx < 0) throw InputError("attachment node '" + attachments[k].node + "' is not in the network");
      strut_of[idx] = static_cast<int>(k);
      gmap.row(k) = vehicle.struts.at(attachments[k].strut).g.transpose();
    }
    for (int i = 0; i < nh_all; ++i)
      if (strut_of[i] < 0) {
        if (network->unknowns()[i].domain == Domain::Mechanical)
          throw InputError("mechanical node '" + network->unknowns()[i].name +
                           "' is not attached to the vehicle");
        hyd.push_back(i);
      }
    // Strut rows: force f_k = sum_c (G + sC)[k, c] u_c acts on the vehicle as -g_k f_k.
    for (int r = 0; r < nh_all; ++r) {
      const int kr = strut_of[r];
      if (kr < 0) continue;
      for (int c = 0; c < nh_all; ++c) {
        const int kc = strut_of[c];
        if (kc < 0) continue;
        stiff += gmap.row(kr).transpose() * gh(r, c) * gmap.row(kc);
        if (!options.undamped) damp += gmap.row(kr).transpose() * ch(r, c) * gmap.row(kc);
      }
    }
  }
  const int nh = static_cast<int>(hyd.size());
  const int nz = 2 * n + nh;
  MatrixXd e = MatrixXd::Zero(nz, nz), a = MatrixXd::Zero(nz, nz);
  e.topLeftCorner(n, n).setIdentity();
  a.block(0, n, n, n).setIdentity();
  e.block(n, n, n, n) = mass;
  a.block(n, 0, n, n) = -stiff;
  a.block(n, n, n, n) = -damp;
  for (int jr = 0; jr < nh; ++jr) {
    const int r = hyd[jr];
    for (int jc = 0; jc < nh; ++jc) {
      const int c = hyd[jc];
      e(2 * n + jr, 2 * n + jc) = ch(r, c);
      a(2 * n + jr, 2 * n + jc) = -gh(r, c);
    }
    for (int c = 0; c < nh_all; ++c) {
      const int kc = strut_of[c];
      if (kc < 0) continue;
      // hydraulic row, strut column: G delta = G g^T x; s C delta = C g^T v
      a.block(2 * n + jr, 0, 1, n) -= gh(r, c) * gmap.row(kc);
      a.block(2 * n + jr, n, 1, n) -= ch(r, c) * gmap.row(kc);
    }
  }
  for (int r = 0; r < nh_all; ++r) {
    const int kr = strut_of.empty() ? -1 : strut_of[r];
    if (kr < 0) continue;
    for (int jc = 0; jc < nh; ++jc) {
      const int c = hyd[jc];
      // strut row, hydraulic column: force from pressures (G) and their rates (C)
      a.block(n, 2 * n + jc, n, 1) -= gmap.row(kr).transpose() * gh(r, c);
      e.block(n, 2 * n + jc, n, 1) += gmap.row(kr).transpose() * ch(r, c);
    }
  }

  // Massless DOFs without damping: condense statically (x_j and v_j go).
  std::vector<bool> keep(nz, true);
  std::vector<int> condensed;
  for (int j = 0; j < n; ++j) {
    const bool massless = mass.row(j).isZero(0.0) && e.row(n + j).isZero(0.0);
    if (!massless) continue;
    if (a.row(n + j).segment(n, n).isZero(0.0)) {
      // A strut on the DOF couples it to the network (forces from pressures,
      // flows from its rate): no static condensation; the DAE reduction below
      // treats v_j as the multiplier of the constraint 0 = -K_j. x + forces.
      if (!a.row(n + j).segment(2 * n, nh).isZero(0.0) || !a.col(n + j).segment(2 * n, nh).isZero(0.0))
        continue;
      if (stiff(j, j) == 0.0)
        throw InputError("massless DOF '" + vehicle.dofs[j] +
                         "' has neither damping nor a stiffness of its own");
      condensed.push_back(j);
      keep[j] = false;
      keep[n + j] = false;
    }
  }
  // Static condensation of x_j: row n+j reads 0 = -K_j. x (with v absent).
  // Substitute x_j = -(K_jj)^-1 K_j,rest x_rest in every other row.
  for (int j : condensed) {
    const VectorXd row = a.row(n + j);  // -K_j. on x columns
    const double piv = row[j];
    for (int i = 0; i < nz; ++i) {
      if (i == n + j || a(i, j) == 0.0) continue;
      a.row(i) -= (a(i, j) / piv) * row.transpose();
    }
  }
  // Algebraic variables: zero E column among the kept; algebraic equations:
  // zero E row.
  std::vector<int> dif_var, alg_var, dif_eq, alg_eq;
  for (int i = 0; i < nz; ++i) {
    if (!keep[i]) continue;
    bool col_zero = true, row_zero = true;
    for (int k = 0; k < nz; ++k) {
      if (!keep[k]) continue;
      col_zero = col_zero && e(k, i) == 0.0;
      row_zero = row_zero && e(i, k) == 0.0;
    }
    (col_zero ? alg_var : dif_var).push_back(i);
    (row_zero ? alg_eq : dif_eq).push_back(i);
  }
  if (alg_var.size() != alg_eq.size())
    throw InputError("the coupled system is not an index-1 DAE (" + std::to_string(alg_var.size()) +
                     " algebraic variables, " + std::to_string(alg_eq.size()) + " algebraic equations)");
  auto sub = [](const MatrixXd& m, const std::vector<int>& r, const std::vector<int>& c) {
    MatrixXd out(r.size(), c.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t j = 0; j < c.size(); ++j) out(i, j) = m(r[i], c[j]);
    return out;
  };
  // Each equation may be scaled freely (E z' = A z row by row): bring every
  // row to unit size so the rank decisions below are scale-free (hydraulic
  // compliances ~1e-13 sit next to masses ~1e4).
  for (int i = 0; i < nz; ++i) {
    const double scale = std::max(e.row(i).cwiseAbs().maxCoeff(), a.row(i).cwiseAbs().maxCoeff());
    if (scale > 0) {
      const double r = std::max(e.row(i).cwiseAbs().maxCoeff(), 0.0);
      const double f = 1.0 / (r > 0 ? r : scale);
      e.row(i) *= f;
      a.row(i) *= f;
    }
  }
  // So may each variable (z_i = s_i z~_i): pressures [Pa] sit next to
  // displacements [m] and flows [m^3/s]. Without this the eliminations below
  // (multipliers of ideal connections in particular) lose up to 9 digits: a
  // lossless HIS got roll damping ratios of -3e-7. Alternate column and row
  // equilibration by powers of two (exact): a differential variable's column
  // to the geometric mean of its largest E and A entries (when A dominates),
  // an algebraic variable's to unit A. s is undone on the mode shapes.
  VectorXd var_scale = VectorXd::Ones(nz);
  {
    std::vector<bool> algebraic(nz, false);
    for (int i : alg_var) algebraic[i] = true;
    auto pow2 = [](double m) { return std::ldexp(1.0, -static_cast<int>(std::lround(std::log2(m)))); };
    for (int pass = 0; pass < 6; ++pass) {
      for (int i = 0; i < nz; ++i) {
        if (!keep[i]) continue;
        double me = 0, ma = 0;
        for (int k = 0; k < nz; ++k)
          if (keep[k]) {
            me = std::max(me, std::abs(e(k, i)));
            ma = std::max(ma, std::abs(a(k, i)));
          }
        const double m = algebraic[i] || me == 0.0 ? ma : std::sqrt(me * std::max(ma, me));
        if (m > 0) {
          const double f = pow2(m);
          e.col(i) *= f;
          a.col(i) *= f;
          var_scale[i] *= f;
        }
      }
      for (int i = 0; i < nz; ++i) {
        const double r = e.row(i).cwiseAbs().maxCoeff();
        const double m = r > 0 ? r : a.row(i).cwiseAbs().maxCoeff();
        if (m > 0) {
          const double f = pow2(m);
          e.row(i) *= f;
          a.row(i) *= f;
        }
      }
    }
  }
  MatrixXd a_dd = sub(a, dif_eq, dif_var);
  const MatrixXd e_dd = sub(e, dif_eq, dif_var);
  Eigen::FullPivLU<MatrixXd> elu(e_dd);
  elu.setThreshold(1e-13);
  if (!elu.isInvertible()) throw InputError("the coupled system's mass/compliance matrix is singular");
  MatrixXd recover;  // z_alg = recover * z_dif
  if (!alg_var.empty()) {
    // Algebraic equations A_ed z_d + A_ea z_a = 0. With A_ea = U S V^T, the
    // part of z_a in range(V1) is determined; the rest (V2 mu) are Lagrange
    // multipliers of the constraints U2^T A_ed z_d = 0 (ideal connections of a
    // lossless network make such index-2 constraints). Differentiating them
    // once gives mu; the constrained directions become zero eigenvalues,
    // which are discarded with the rigid roots.
    MatrixXd a_ea = sub(a, alg_eq, alg_var);
    VectorXd cs(a_ea.cols());
    for (Eigen::Index j = 0; j < a_ea.cols(); ++j) {
      const double m = a_ea.col(j).cwiseAbs().maxCoeff();
      cs[j] = m > 0 ? 1.0 / m : 1.0;
    }
    a_ea = a_ea * cs.asDiagonal();
    Eigen::BDCSVD<MatrixXd> svd(a_ea, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const VectorXd& sv = svd.singularValues();
    Eigen::Index rank = 0;
    while (rank < sv.size() && sv[rank] > 1e-11 * sv[0]) ++rank;
    const Eigen::Index m = a_ea.rows();
    const MatrixXd u1 = svd.matrixU().leftCols(rank), u2 = svd.matrixU().rightCols(m - rank);
    const MatrixXd v1 = svd.matrixV().leftCols(rank), v2 = svd.matrixV().rightCols(m - rank);
    const MatrixXd a_ed = sub(a, alg_eq, dif_var);
    const MatrixXd a_da = sub(a, dif_eq, alg_var) * cs.asDiagonal();
    const MatrixXd w_map = -(sv.head(rank).cwiseInverse().asDiagonal() * (u1.transpose() * a_ed));
    recover = v1 * w_map;  // z_a (scaled) from z_d, before the multipliers
    a_dd += a_da * recover;
    if (m > rank) {
      const MatrixXd c = u2.transpose() * a_ed;  // constraints C z_d = 0
      const MatrixXd b = a_da * v2;              // multipliers enter as B mu
      const MatrixXd einv_a = elu.solve(a_dd), einv_b = elu.solve(b);
      Eigen::FullPivLU<MatrixXd> klu(c * einv_b);
      klu.setThreshold(1e-11);
      if (!klu.isInvertible())
        throw InputError(
            "the algebraic part of the coupled system is singular (a floating part, or a loop of "
            "ideal connections?)");
      const MatrixXd mu_map = -klu.solve(c * einv_a);
      a_dd += b * mu_map;
      recover += v2 * mu_map;
    }
    recover = cs.asDiagonal() * recover;
  }
  MatrixXd sys = elu.solve(a_dd);
  const VectorXd d = balance(sys);
  Eigen::EigenSolver<MatrixXd> es(sys);
  if (es.info() != Eigen::Success) throw std::runtime_error("eigenvalue computation did not converge");

  // Position of each vehicle DOF x_j among the differential / algebraic variables.
  std::vector<int> pos_dif(nz, -1), pos_alg(nz, -1);
  for (std::size_t i = 0; i < dif_var.size(); ++i) pos_dif[dif_var[i]] = static_cast<int>(i);
  for (std::size_t i = 0; i < alg_var.size(); ++i) pos_alg[alg_var[i]] = static_cast<int>(i);

  std::vector<Mode> modes;
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
    const std::complex<double> lam = es.eigenvalues()[k];
    const double f_hz = std::abs(lam) / (2.0 * M_PI);
    if (lam.imag() <= 1e-9 * std::abs(lam) || f_hz < options.min_frequency_hz) continue;
    Eigen::VectorXcd zd = d.cast<std::complex<double>>().cwiseProduct(es.eigenvectors().col(k));
    Eigen::VectorXcd za;
    if (recover.size()) za = recover.cast<std::complex<double>>() * zd;
    // Back to physical variables.
    for (std::size_t i = 0; i < dif_var.size(); ++i)
      zd[static_cast<Eigen::Index>(i)] *= var_scale[dif_var[i]];
    for (std::size_t i = 0; i < alg_var.size() && za.size() > 0; ++i)
      za[static_cast<Eigen::Index>(i)] *= var_scale[alg_var[i]];
    Eigen::VectorXcd x(n);
    for (int j = 0; j < n; ++j)
      x[j] = pos_dif[j] >= 0 ? zd[pos_dif[j]] : (pos_alg[j] >= 0 ? za[pos_alg[j]] : 0.0);
    if (!condensed.empty()) {
      // K_cc x_c = -K_c,rest x_rest, all condensed DOFs together.
      const int nc = static_cast<int>(condensed.size());
      Eigen::MatrixXcd kcc(nc, nc);
      Eigen::VectorXcd rhs = Eigen::VectorXcd::Zero(nc);
      std::vector<bool> is_c(n, false);
      for (int j : condensed) is_c[j] = true;
      for (int a2 = 0; a2 < nc; ++a2) {
        for (int b2 = 0; b2 < nc; ++b2) kcc(a2, b2) = stiff(condensed[a2], condensed[b2]);
        for (int i = 0; i < n; ++i)
          if (!is_c[i]) rhs[a2] -= stiff(condensed[a2], i) * x[i];
      }
      const Eigen::VectorXcd xc = kcc.fullPivLu().solve(rhs);
      for (int a2 = 0; a2 < nc; ++a2) x[condensed[a2]] = xc[a2];
    }
    Mode m;
    m.eigenvalue = lam;
    m.frequency_hz = f_hz;
    m.damping_ratio = -lam.real() / std::abs(lam);
    int dom = -1;
    double best = 0, total = 0;
    for (int j = 0; j < n; ++j) {
      const double ke = mass(j, j) * std::norm(x[j]);
      total += ke;
      if (ke > best) {
        best = ke;
        dom = j;
      }
    }
    // Symmetric vehicles have modes shared equally by mirror DOFs (hop_ml and
    // hop_mr): take the first of those within rounding of the largest, so the
    // label does not depend on the last bits of the eigenvector.
    for (int j = 0; j < n && dom >= 0; ++j)
      if (mass(j, j) * std::norm(x[j]) >= (1.0 - 1e-6) * best) {
        dom = j;
        break;
      }
    // Hydraulic energy scale for comparison: none is easy to define in
    // general, so "hydraulic" means the vehicle does not move at all.
    if (dom < 0 || total == 0.0) {
      m.dominant_dof = "hydraulic";
      dom = 0;
      for (int j = 1; j < n; ++j)
        if (std::abs(x[j]) > std::abs(x[dom])) dom = j;
    } else {
      m.dominant_dof = vehicle.dofs[dom];
    }
    const std::complex<double> ref = x[dom] == 0.0 ? 1.0 : x[dom];
    for (int j = 0; j < n; ++j) m.shape.push_back(x[j] / ref);
    modes.push_back(m);
  }
  std::sort(modes.begin(), modes.end(),
            [](const Mode& l, const Mode& r) { return l.frequency_hz < r.frequency_hz; });
  return modes;
}

}  // namespace hydronet
