#include <hydronet/vehicle/modes.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <hydronet/base/constants.hpp>
#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/limits.hpp>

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

// The lumped network as dense real matrices G and C over all its unknowns
// ((G + sC) u = injected flows and forces), and how its mechanical nodes map to
// the vehicle's struts (delta_k = g_k^T x).
struct NetworkBlocks {
  int size = 0;               // all network unknowns
  std::vector<int> hyd;       // unknowns kept as h: all but the strut nodes
  std::vector<int> strut_of;  // network unknown -> attachment index or -1
  MatrixXd gh, ch;            // G, C
  MatrixXd gmap;              // attachment k -> row g_k^T
};

NetworkBlocks network_blocks(const VehicleModel& vehicle, const Network& network,
                             const std::vector<Attachment>& attachments) {
  NetworkBlocks nb;
  const int n = vehicle.num_dofs();
  nb.size = network.size();
  const SparsePattern& p = network.pattern();
  std::vector<double> gv(p.nnz()), cv(p.nnz());
  std::string culprit;
  if (!network.assemble_gc(gv.data(), cv.data(), &culprit))
    throw InputError(culprit + " is not lumped: build the network with lumped segments for modal analysis");
  nb.gh = MatrixXd::Zero(nb.size, nb.size);
  nb.ch = MatrixXd::Zero(nb.size, nb.size);
  for (int c = 0; c < p.n; ++c)
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) {
      nb.gh(p.row_idx[k], c) += gv[k];
      nb.ch(p.row_idx[k], c) += cv[k];
    }
  nb.strut_of.assign(nb.size, -1);
  nb.gmap = MatrixXd::Zero(static_cast<Eigen::Index>(attachments.size()), n);
  for (std::size_t k = 0; k < attachments.size(); ++k) {
    const int idx = network.node_index(attachments[k].node);
    if (idx < 0) throw InputError("attachment node '" + attachments[k].node + "' is not in the network");
    nb.strut_of[idx] = static_cast<int>(k);
    nb.gmap.row(k) = vehicle.struts.at(attachments[k].strut).g.transpose();
  }
  for (int i = 0; i < nb.size; ++i)
    if (nb.strut_of[i] < 0) {
      if (network.unknowns()[i].domain == Domain::Mechanical)
        throw InputError("mechanical node '" + network.unknowns()[i].name +
                         "' is not attached to the vehicle");
      nb.hyd.push_back(i);
    }
  return nb;
}

// Strut-strut block: the force f_k = sum_c (G + sC)[k, c] u_c acts on the
// vehicle as -g_k f_k, so g_k G g_c^T adds to K and g_k C g_c^T to the damping.
void add_strut_blocks(const NetworkBlocks& nb, bool undamped, MatrixXd& stiff, MatrixXd& damp) {
  for (int r = 0; r < nb.size; ++r) {
    const int kr = nb.strut_of[r];
    if (kr < 0) continue;
    for (int c = 0; c < nb.size; ++c) {
      const int kc = nb.strut_of[c];
      if (kc < 0) continue;
      stiff += nb.gmap.row(kr).transpose() * nb.gh(r, c) * nb.gmap.row(kc);
      if (!undamped) damp += nb.gmap.row(kr).transpose() * nb.ch(r, c) * nb.gmap.row(kc);
    }
  }
}

// The coupled DAE E z' = A z, z = [x; v; h].
struct Pencil {
  MatrixXd e, a;
};

Pencil assemble_pencil(const MatrixXd& mass, const MatrixXd& stiff, const MatrixXd& damp,
                       const NetworkBlocks& nb) {
  const int n = static_cast<int>(mass.rows());
  const int nh = static_cast<int>(nb.hyd.size());
  const int nz = 2 * n + nh;
  Pencil p{MatrixXd::Zero(nz, nz), MatrixXd::Zero(nz, nz)};
  MatrixXd &e = p.e, &a = p.a;
  e.topLeftCorner(n, n).setIdentity();
  a.block(0, n, n, n).setIdentity();
  e.block(n, n, n, n) = mass;
  a.block(n, 0, n, n) = -stiff;
  a.block(n, n, n, n) = -damp;
  for (int jr = 0; jr < nh; ++jr) {
    const int r = nb.hyd[jr];
    for (int jc = 0; jc < nh; ++jc) {
      const int c = nb.hyd[jc];
      e(2 * n + jr, 2 * n + jc) = nb.ch(r, c);
      a(2 * n + jr, 2 * n + jc) = -nb.gh(r, c);
    }
    for (int c = 0; c < nb.size; ++c) {
      const int kc = nb.strut_of[c];
      if (kc < 0) continue;
      // hydraulic row, strut column: G delta = G g^T x; s C delta = C g^T v
      a.block(2 * n + jr, 0, 1, n) -= nb.gh(r, c) * nb.gmap.row(kc);
      a.block(2 * n + jr, n, 1, n) -= nb.ch(r, c) * nb.gmap.row(kc);
    }
  }
  for (int r = 0; r < nb.size; ++r) {
    const int kr = nb.strut_of[r];
    if (kr < 0) continue;
    for (int jc = 0; jc < nh; ++jc) {
      const int c = nb.hyd[jc];
      // strut row, hydraulic column: force from pressures (G) and their rates (C)
      a.block(n, 2 * n + jc, n, 1) -= nb.gmap.row(kr).transpose() * nb.gh(r, c);
      e.block(n, 2 * n + jc, n, 1) += nb.gmap.row(kr).transpose() * nb.ch(r, c);
    }
  }
  return p;
}

// How z is reduced to the standard eigenproblem's variables.
struct Reduction {
  std::vector<bool> keep;                             // z_i still in the problem
  std::vector<int> condensed;                         // massless DOFs condensed statically
  std::vector<int> dif_var, alg_var, dif_eq, alg_eq;  // differential / algebraic split
  VectorXd var_scale;                                 // z_i = var_scale_i z~_i
};

// Massless DOFs without damping and without a strut: condense statically (x_j
// and v_j leave the problem; row n+j reads 0 = -K_j. x). Returns those DOFs.
std::vector<int> condense_massless_dofs(const VehicleModel& vehicle, const MatrixXd& stiff, int nh, Pencil& p,
                                        std::vector<bool>& keep) {
  const int n = vehicle.num_dofs();
  const int nz = static_cast<int>(p.a.rows());
  MatrixXd &e = p.e, &a = p.a;
  std::vector<int> condensed;
  for (int j = 0; j < n; ++j) {
    const bool massless = vehicle.mass.row(j).isZero(0.0) && e.row(n + j).isZero(0.0);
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
  // Substitute x_j = -(K_jj)^-1 K_j,rest x_rest in every other row.
  for (int j : condensed) {
    const VectorXd row = a.row(n + j);  // -K_j. on x columns
    const double piv = row[j];
    for (int i = 0; i < nz; ++i) {
      if (i == n + j || a(i, j) == 0.0) continue;
      a.row(i) -= (a(i, j) / piv) * row.transpose();
    }
  }
  return condensed;
}

// Among the kept variables, algebraic variables have a zero E column and
// algebraic equations a zero E row; index 1 needs as many of each.
void split_algebraic(const Pencil& p, Reduction& r) {
  const int nz = static_cast<int>(p.e.rows());
  for (int i = 0; i < nz; ++i) {
    if (!r.keep[i]) continue;
    bool col_zero = true, row_zero = true;
    for (int k = 0; k < nz; ++k) {
      if (!r.keep[k]) continue;
      col_zero = col_zero && p.e(k, i) == 0.0;
      row_zero = row_zero && p.e(i, k) == 0.0;
    }
    (col_zero ? r.alg_var : r.dif_var).push_back(i);
    (row_zero ? r.alg_eq : r.dif_eq).push_back(i);
  }
  if (r.alg_var.size() != r.alg_eq.size())
    throw InputError("the coupled system is not an index-1 DAE (" + std::to_string(r.alg_var.size()) +
                     " algebraic variables, " + std::to_string(r.alg_eq.size()) + " algebraic equations)");
}

MatrixXd submatrix(const MatrixXd& m, const std::vector<int>& r, const std::vector<int>& c) {
  MatrixXd out(r.size(), c.size());
  for (std::size_t i = 0; i < r.size(); ++i)
    for (std::size_t j = 0; j < c.size(); ++j) out(i, j) = m(r[i], c[j]);
  return out;
}

// Each equation may be scaled freely (E z' = A z row by row): bring every row
// to unit size so the rank decisions below are scale-free (hydraulic
// compliances ~1e-13 sit next to masses ~1e4).
void normalise_rows(Pencil& p) {
  for (Eigen::Index i = 0; i < p.e.rows(); ++i) {
    const double scale = std::max(p.e.row(i).cwiseAbs().maxCoeff(), p.a.row(i).cwiseAbs().maxCoeff());
    if (scale > 0) {
      const double r = std::max(p.e.row(i).cwiseAbs().maxCoeff(), 0.0);
      const double f = 1.0 / (r > 0 ? r : scale);
      p.e.row(i) *= f;
      p.a.row(i) *= f;
    }
  }
}

// So may each variable (z_i = s_i z~_i): pressures [Pa] sit next to
// displacements [m] and flows [m^3/s]. Without this the eliminations below
// (multipliers of ideal connections in particular) lose up to 9 digits: a
// lossless HIS got roll damping ratios of -3e-7. Alternate column and row
// equilibration by powers of two (exact): a differential variable's column to
// the geometric mean of its largest E and A entries (when A dominates), an
// algebraic variable's to unit A. Returns s, undone on the mode shapes.
VectorXd equilibrate_variables(Pencil& p, const Reduction& r) {
  const int nz = static_cast<int>(p.e.rows());
  MatrixXd &e = p.e, &a = p.a;
  VectorXd var_scale = VectorXd::Ones(nz);
  std::vector<bool> algebraic(nz, false);
  for (int i : r.alg_var) algebraic[i] = true;
  auto pow2 = [](double m) { return std::ldexp(1.0, -static_cast<int>(std::lround(std::log2(m)))); };
  for (int pass = 0; pass < 6; ++pass) {
    for (int i = 0; i < nz; ++i) {
      if (!r.keep[i]) continue;
      double me = 0, ma = 0;
      for (int k = 0; k < nz; ++k)
        if (r.keep[k]) {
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
      const double rmax = e.row(i).cwiseAbs().maxCoeff();
      const double m = rmax > 0 ? rmax : a.row(i).cwiseAbs().maxCoeff();
      if (m > 0) {
        const double f = pow2(m);
        e.row(i) *= f;
        a.row(i) *= f;
      }
    }
  }
  return var_scale;
}

// Eliminates the algebraic variables into a_dd (the differential rows'
// A restricted to z_d) and returns `recover`: z_a (scaled) = recover z_d.
// Algebraic equations A_ed z_d + A_ea z_a = 0. With A_ea = U S V^T, the part
// of z_a in range(V1) is determined; the rest (V2 mu) are Lagrange multipliers
// of the constraints U2^T A_ed z_d = 0 (ideal connections of a lossless
// network make such index-2 constraints). Differentiating them once gives mu;
// the constrained directions become zero eigenvalues, which are discarded with
// the rigid roots.
MatrixXd eliminate_algebraic(const Pencil& p, const Reduction& r, const Eigen::FullPivLU<MatrixXd>& elu,
                             MatrixXd& a_dd) {
  MatrixXd a_ea = submatrix(p.a, r.alg_eq, r.alg_var);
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
  const MatrixXd a_ed = submatrix(p.a, r.alg_eq, r.dif_var);
  const MatrixXd a_da = submatrix(p.a, r.dif_eq, r.alg_var) * cs.asDiagonal();
  const MatrixXd w_map = -(sv.head(rank).cwiseInverse().asDiagonal() * (u1.transpose() * a_ed));
  MatrixXd recover = v1 * w_map;  // z_a (scaled) from z_d, before the multipliers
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
  return cs.asDiagonal() * recover;
}

// What variable z_i is, for messages: DOF names for displacements and
// velocities (a velocity's E column is the DOF's mass), network unknown names
// for the hydraulic part.
struct VariableNames {
  std::vector<std::string> dof_of;      // z_i -> DOF name ("" for hydraulic)
  std::vector<std::string> unknown_of;  // z_i -> network unknown ("" for vehicle)
  std::vector<std::string> inertia_of;  // z_i -> the body fields giving the DOF its inertia
};

// The variables of one direction in which E_dd gives nothing (its kernel):
// "DOF 'hop_l' (body 'axle': mass = 40, roll_inertia = $I_u = 0)", "node 'acc'".
std::string singular_directions(const Eigen::FullPivLU<MatrixXd>& elu, const Reduction& r,
                                const VariableNames& names) {
  const MatrixXd ker = elu.kernel();
  if (ker.cols() == 0) return "";
  const VectorXd k = ker.col(0).cwiseAbs();
  const double big = k.maxCoeff();
  std::vector<std::string> dofs, inertia, unknowns;
  auto add = [](std::vector<std::string>& to, const std::string& s) {
    if (!s.empty() && std::find(to.begin(), to.end(), s) == to.end()) to.push_back(s);
  };
  for (Eigen::Index i = 0; i < k.size(); ++i) {
    if (!(k[i] > 1e-6 * big)) continue;
    const int z = r.dif_var[static_cast<std::size_t>(i)];
    add(dofs, names.dof_of[z].empty() ? "" : "'" + names.dof_of[z] + "'");
    add(inertia, names.inertia_of[z]);
    add(unknowns, names.unknown_of[z].empty() ? "" : "'" + names.unknown_of[z] + "'");
  }
  std::string out;
  if (!dofs.empty())
    out += ": no mass or inertia resists a motion of DOF " + join(dofs) +
           (inertia.empty() ? "" : " (" + join(inertia, "; ") + ")");
  if (!unknowns.empty())
    out += std::string(out.empty() ? ":" : ";") + " no compliance acts on network unknown " + join(unknowns);
  return out;
}

// The standard eigenproblem z_d' = E_dd^-1 A_dd z_d of the reduced pencil;
// `recover` (empty without algebraic variables) gives z_a from z_d.
MatrixXd standard_form(const Pencil& p, const Reduction& r, const VariableNames& names, MatrixXd& recover) {
  MatrixXd a_dd = submatrix(p.a, r.dif_eq, r.dif_var);
  const MatrixXd e_dd = submatrix(p.e, r.dif_eq, r.dif_var);
  Eigen::FullPivLU<MatrixXd> elu(e_dd);
  elu.setThreshold(1e-13);
  if (!elu.isInvertible())
    throw InputError("the coupled system's mass/compliance matrix is singular" +
                     singular_directions(elu, r, names));
  if (!r.alg_var.empty()) recover = eliminate_algebraic(p, r, elu, a_dd);
  return elu.solve(a_dd);
}

// The condensed DOFs from the others: K_cc x_c = -K_c,rest x_rest, all together.
void recover_condensed(const MatrixXd& stiff, const std::vector<int>& condensed, Eigen::VectorXcd& x) {
  const int n = static_cast<int>(x.size());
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

// A mode from its eigenvalue and vehicle shape x: the dominant DOF holds most
// kinetic energy M_jj |x_j|^2 ("hydraulic" when the vehicle does not move); the
// shape is normalised to 1 there.
Mode make_mode(std::complex<double> lam, double f_hz, const Eigen::VectorXcd& x,
               const VehicleModel& vehicle) {
  const int n = static_cast<int>(x.size());
  const MatrixXd& mass = vehicle.mass;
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
  return m;
}

// Oscillatory modes (Im lambda > 0, above the frequency floor) of the balanced
// standard problem (sys = D^-1 S D), in physical variables, sorted by frequency.
std::vector<Mode> extract_modes(const Eigen::EigenSolver<MatrixXd>& es, const VectorXd& d,
                                const MatrixXd& recover, const Reduction& r, const MatrixXd& stiff,
                                const VehicleModel& vehicle, double min_frequency_hz) {
  const int n = vehicle.num_dofs();
  const int nz = static_cast<int>(r.keep.size());
  // Position of each vehicle DOF x_j among the differential / algebraic variables.
  std::vector<int> pos_dif(nz, -1), pos_alg(nz, -1);
  for (std::size_t i = 0; i < r.dif_var.size(); ++i) pos_dif[r.dif_var[i]] = static_cast<int>(i);
  for (std::size_t i = 0; i < r.alg_var.size(); ++i) pos_alg[r.alg_var[i]] = static_cast<int>(i);

  std::vector<Mode> modes;
  for (Eigen::Index k = 0; k < es.eigenvalues().size(); ++k) {
    const std::complex<double> lam = es.eigenvalues()[k];
    const double f_hz = std::abs(lam) / two_pi;
    if (lam.imag() <= 1e-9 * std::abs(lam) || f_hz < min_frequency_hz) continue;
    Eigen::VectorXcd zd = d.cast<std::complex<double>>().cwiseProduct(es.eigenvectors().col(k));
    Eigen::VectorXcd za;
    if (recover.size()) za = recover.cast<std::complex<double>>() * zd;
    // Back to physical variables.
    for (std::size_t i = 0; i < r.dif_var.size(); ++i)
      zd[static_cast<Eigen::Index>(i)] *= r.var_scale[r.dif_var[i]];
    for (std::size_t i = 0; i < r.alg_var.size() && za.size() > 0; ++i)
      za[static_cast<Eigen::Index>(i)] *= r.var_scale[r.alg_var[i]];
    Eigen::VectorXcd x(n);
    for (int j = 0; j < n; ++j)
      x[j] = pos_dif[j] >= 0 ? zd[pos_dif[j]] : (pos_alg[j] >= 0 ? za[pos_alg[j]] : 0.0);
    if (!r.condensed.empty()) recover_condensed(stiff, r.condensed, x);
    modes.push_back(make_mode(lam, f_hz, x, vehicle));
  }
  std::sort(modes.begin(), modes.end(),
            [](const Mode& l, const Mode& rr) { return l.frequency_hz < rr.frequency_hz; });
  return modes;
}

}  // namespace

std::vector<Mode> compute_modes(const SystemModel& system, const ModeOptions& options) {
  if (system.network && !system.lumped_network)
    throw std::logic_error("compute_modes: the system was built with skip_lumped_network");
  // The modal problem is dense (memory ~ n^2, time ~ n^3 in its unknowns n).
  const long unknowns =
      2L * system.vehicle.num_dofs() + (system.lumped_network ? system.lumped_network->size() : 0);
  if (unknowns > kMaxModalUnknowns)
    throw InputError(system.file + ": with " + std::to_string(system.lumped_segments) +
                     " lumped segments per line the modal problem has " + std::to_string(unknowns) +
                     " unknowns, more than the limit of " + std::to_string(kMaxModalUnknowns) +
                     " (a dense eigenproblem); use fewer lumped segments (modes.lumped_segments)");
  return compute_modes(system.vehicle, system.lumped_network.get(), system.attachments, options);
}

// The stages: network blocks -> DAE pencil -> static condensation of massless
// DOFs -> differential/algebraic split -> row and variable scaling ->
// elimination of the algebraic variables -> balanced eigenproblem -> modes.
std::vector<Mode> compute_modes(const VehicleModel& vehicle, const Network* network,
                                const std::vector<Attachment>& attachments, const ModeOptions& options) {
  const int n = vehicle.num_dofs();
  MatrixXd damp = options.undamped ? MatrixXd::Zero(n, n) : vehicle.damping;
  MatrixXd stiff = vehicle.stiffness;
  NetworkBlocks nb;
  if (network) {
    nb = network_blocks(vehicle, *network, attachments);
    add_strut_blocks(nb, options.undamped, stiff, damp);
  }
  Pencil pencil = assemble_pencil(vehicle.mass, stiff, damp, nb);

  Reduction r;
  r.keep.assign(pencil.e.rows(), true);
  r.condensed = condense_massless_dofs(vehicle, stiff, static_cast<int>(nb.hyd.size()), pencil, r.keep);
  split_algebraic(pencil, r);
  normalise_rows(pencil);
  r.var_scale = equilibrate_variables(pencil, r);

  VariableNames names;
  const std::size_t nz = r.keep.size();
  names.dof_of.assign(nz, "");
  names.unknown_of.assign(nz, "");
  names.inertia_of.assign(nz, "");
  for (int j = 0; j < n; ++j)
    for (int z : {j, n + j}) {
      names.dof_of[z] = vehicle.dofs[j];
      if (static_cast<std::size_t>(j) < vehicle.dof_inertia.size())
        names.inertia_of[z] = vehicle.dof_inertia[j];
    }
  for (std::size_t h = 0; h < nb.hyd.size(); ++h)
    names.unknown_of[2 * static_cast<std::size_t>(n) + h] = network->unknowns()[nb.hyd[h]].name;

  MatrixXd recover;  // z_alg = recover * z_dif
  MatrixXd sys = standard_form(pencil, r, names, recover);
  if (!sys.allFinite())
    throw InputError(
        "the coupled system's matrices overflow (an entry is not finite): the vehicle's or "
        "the network's numbers are out of the range the modes can be computed in");
  const VectorXd d = balance(sys);
  Eigen::EigenSolver<MatrixXd> es(sys);
  if (es.info() != Eigen::Success)
    throw InputError(
        "the eigenvalues of the coupled system did not converge: its masses, stiffnesses and "
        "compliances span too wide a range (" +
        std::to_string(sys.rows()) + " states, largest |entry| " + format_number(sys.cwiseAbs().maxCoeff()) +
        " s^-1)");
  std::vector<Mode> modes = extract_modes(es, d, recover, r, stiff, vehicle, options.min_frequency_hz);
  for (const Mode& m : modes) {
    bool finite = std::isfinite(m.frequency_hz) && std::isfinite(m.damping_ratio);
    for (const auto& x : m.shape) finite = finite && std::isfinite(x.real()) && std::isfinite(x.imag());
    if (!finite)
      throw InputError("a mode of the coupled system is not finite (f = " + format_number(m.frequency_hz) +
                       " Hz, dominant DOF '" + m.dominant_dof +
                       "'): its masses, stiffnesses and compliances span too wide a range");
  }
  return modes;
}

}  // namespace hydronet
