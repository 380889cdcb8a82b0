#include <hydronet/network/linear_solver.hpp>

#include <klu.h>

#include <Eigen/Dense>
#include <stdexcept>

namespace hydronet {

struct KluSolver::Impl {
  klu_common common{};
  klu_symbolic* symbolic = nullptr;
  // The first factorisation: its pivot sequence is refactored at every
  // frequency. `fallback` is a fresh pivoting factorisation for one frequency
  // where that degrades; the next frequency goes back to `numeric`. So a
  // frequency's result depends only on the first factorisation and itself,
  // never on which frequencies came between (threads give identical results).
  klu_numeric* numeric = nullptr;
  klu_numeric* fallback = nullptr;
  klu_numeric* active = nullptr;  // the factorisation solve() uses
  const SparsePattern* pattern = nullptr;
  std::vector<int> col_ptr, row_idx;  // KLU takes non-const int*
  double rcond_at_factor = 0.0;
  int n = 0;

  void free_numeric() {
    if (numeric) klu_z_free_numeric(&numeric, &common);
    if (fallback) klu_z_free_numeric(&fallback, &common);
    active = nullptr;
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
    m.active = nullptr;
    const int ok = klu_z_refactor(m.col_ptr.data(), m.row_idx.data(), ax, m.symbolic, m.numeric, &m.common);
    if (ok && m.common.status == KLU_OK && klu_z_rcond(m.symbolic, m.numeric, &m.common) &&
        m.common.rcond >= 1e-3 * m.rcond_at_factor) {
      m.active = m.numeric;
      return st;
    }
    // This frequency only: a fresh pivoting factorisation (allocates; rare).
    if (m.fallback) klu_z_free_numeric(&m.fallback, &m.common);
    m.fallback = klu_z_factor(m.col_ptr.data(), m.row_idx.data(), ax, m.symbolic, &m.common);
    ++full_factorizations_;
    if (!m.fallback || m.common.status != KLU_OK) {
      if (m.fallback) klu_z_free_numeric(&m.fallback, &m.common);
      return singular();
    }
    m.active = m.fallback;
    return st;
  }
  m.numeric = klu_z_factor(m.col_ptr.data(), m.row_idx.data(), ax, m.symbolic, &m.common);
  ++full_factorizations_;
  if (!m.numeric || m.common.status != KLU_OK) {
    m.free_numeric();
    return singular();
  }
  klu_z_rcond(m.symbolic, m.numeric, &m.common);
  m.rcond_at_factor = m.common.rcond;
  m.active = m.numeric;
  return st;
}

void KluSolver::solve(cplx* rhs, int nrhs) {
  Impl& m = *impl_;
  if (m.n == 0) return;
  if (!m.active) throw std::logic_error("KluSolver::solve before a successful factor");
  klu_z_solve(m.symbolic, m.active, m.n, nrhs, reinterpret_cast<double*>(rhs), &m.common);
}

SolverKind choose_solver(const SparsePattern& pattern) {
  if (pattern.n == 0) return SolverKind::Klu;
  std::vector<int> position(static_cast<std::size_t>(pattern.n));
  const std::vector<int> order = reverse_cuthill_mckee(pattern);
  for (int k = 0; k < pattern.n; ++k) position[order[k]] = k;
  const Bandwidth b = bandwidth(pattern, position);
  const double band_entries = static_cast<double>(pattern.n) * (2.0 * b.lower + b.upper + 1.0);
  return band_entries <= kBandedFillRatio * static_cast<double>(pattern.nnz()) ? SolverKind::Banded
                                                                               : SolverKind::Klu;
}

std::unique_ptr<LinearSolver> make_linear_solver(SolverKind kind, const SparsePattern& pattern) {
  if (kind == SolverKind::Auto) kind = choose_solver(pattern);
  std::unique_ptr<LinearSolver> s;
  switch (kind) {
    case SolverKind::Klu:
      s = std::make_unique<KluSolver>();
      break;
    case SolverKind::Banded:
      s = std::make_unique<BandedSolver>();
      break;
    default:
      s = std::make_unique<DenseSolver>();
  }
  s->analyze(pattern);
  return s;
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
