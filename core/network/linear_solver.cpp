#include <hydronet/network/linear_solver.hpp>

#include <klu.h>

#include <Eigen/Dense>
#include <stdexcept>

namespace hydronet {

struct KluSolver::Impl {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  klu_numeric* numeric = nullptr;
  const SparsePattern* pattern = nullptr;
  std::vector<int> col_ptr, row_idx;  // KLU takes non-const int*
  double rcond_at_factor = 0.0;
  int n = 0;

  void free_numeric() {
    if (numeric) klu_z_free_numeric(&numeric, &common);
  }
  ~Impl() {
    free_numeric();
    if (symbolic) klu_free_symbolic(&symbolic, &common);
  }
};

KluSolver::KluSolver() : impl_(std::make_unique<Impl>()) { klu_defaults(&impl_->common); }
KluSolver::~KluSolver() = default;

void KluSolver::analyze(const SparsePattern& pattern) {
  Impl& m = *impl_;
  m.free_numeric();
  if (m.symbolic) klu_free_symbolic(&m.symbolic, &m.common);
  m.n = pattern.n;
  m.col_ptr = pattern.col_ptr;
  m.row_idx = pattern.row_idx;
  if (m.n == 0) return;
  m.symbolic = klu_analyze(m.n, m.col_ptr.data(), m.row_idx.data(), &m.common);
  if (!m.symbolic)
    throw std::runtime_error("KLU symbolic analysis failed (status " + std::to_string(m.common.status) + ")");
}

FactorStatus KluSolver::factor(const cplx* values) {
  Impl& m = *impl_;
  FactorStatus st;
  if (m.n == 0) return st;
  // std::complex<double> is layout-compatible with KLU's interleaved (re, im).
  double* ax = const_cast<double*>(reinterpret_cast<const double*>(values));
  auto singular = [&] {
    st.ok = false;
    st.singular_unknown = (m.common.singular_col >= 0 && m.common.singular_col < m.n)
                              ? static_cast<int>(m.common.singular_col)
                              : -1;
    st.message = "the system matrix is singular";
    return st;
  };
  if (m.numeric) {
    const int ok = klu_z_refactor(m.col_ptr.data(), m.row_idx.data(), ax, m.symbolic, m.numeric, &m.common);
    if (ok && m.common.status == KLU_OK && klu_z_rcond(m.symbolic, m.numeric, &m.common) &&
        m.common.rcond >= 1e-3 * m.rcond_at_factor)
      return st;
    m.free_numeric();
  }
  m.numeric = klu_z_factor(m.col_ptr.data(), m.row_idx.data(), ax, m.symbolic, &m.common);
  ++full_factorizations_;
  if (!m.numeric || m.common.status != KLU_OK) {
    m.free_numeric();
    return singular();
  }
  klu_z_rcond(m.symbolic, m.numeric, &m.common);
  m.rcond_at_factor = m.common.rcond;
  return st;
}

void KluSolver::solve(cplx* rhs, int nrhs) {
  Impl& m = *impl_;
  if (m.n == 0) return;
  if (!m.numeric) throw std::logic_error("KluSolver::solve before a successful factor");
  klu_z_solve(m.symbolic, m.numeric, m.n, nrhs, reinterpret_cast<double*>(rhs), &m.common);
}

struct DenseSolver::Impl {
  const SparsePattern* pattern = nullptr;
  Eigen::MatrixXcd a;
  Eigen::PartialPivLU<Eigen::MatrixXcd> lu;
};

DenseSolver::DenseSolver() : impl_(std::make_unique<Impl>()) {}
DenseSolver::~DenseSolver() = default;

void DenseSolver::analyze(const SparsePattern& pattern) {
  impl_->pattern = &pattern;
  impl_->a.resize(pattern.n, pattern.n);
}

FactorStatus DenseSolver::factor(const cplx* values) {
  Impl& m = *impl_;
  const SparsePattern& p = *m.pattern;
  m.a.setZero();
  for (int c = 0; c < p.n; ++c)
    for (int k = p.col_ptr[c]; k < p.col_ptr[c + 1]; ++k) m.a(p.row_idx[k], c) += values[k];
  FactorStatus st;
  if (p.n == 0) return st;
  m.lu.compute(m.a);
  // Partial-pivoting LU does not flag singularity; test the pivots.
  const auto& u = m.lu.matrixLU();
  for (int i = 0; i < p.n; ++i) {
    if (u(i, i) == cplx(0.0)) {
      st.ok = false;
      // PA = LU permutes rows only: the first zero pivot means column i depends
      // on columns 0..i-1, so unknown i is the one to name (as KLU's singular_col).
      st.singular_unknown = i;
      st.message = "the system matrix is singular";
      return st;
    }
  }
  return st;
}

void DenseSolver::solve(cplx* rhs, int nrhs) {
  const int n = impl_->pattern->n;
  if (n == 0) return;
  Eigen::Map<Eigen::MatrixXcd> b(rhs, n, nrhs);
  b = impl_->lu.solve(b);
}

}  // namespace hydronet
