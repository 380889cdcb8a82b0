// Sparse complex linear solves for the per-frequency loop.
//
// KluSolver wraps SuiteSparse KLU: symbolic analysis once per pattern
// (analyze), numeric factorisation at the first frequency, then refactorisation
// with the same pivot sequence at every further frequency (klu_z_refactor
// allocates nothing). If refactorisation fails or its pivots degrade (the
// reciprocal condition estimate drops by more than 1e3 against the first
// factorisation) that frequency gets a fresh pivoting factorisation of its own
// (the rare path that allocates), and the next goes back to the first pivot
// sequence: a result depends only on its own frequency and the first one, so
// frequencies can be split over threads with identical results. A zero pivot
// is reported with the unknown KLU names in Common.singular_col, so a floating
// node can be named.
//
// BandedSolver orders the unknowns once by reverse Cuthill-McKee and factorises
// the band of the permuted matrix at every frequency with row equilibration and
// partial pivoting (as LAPACK's zgbtrf). A line or ladder written out as
// hundreds of thousands of components is tridiagonal after the ordering: there
// the band LU costs a few complex operations per unknown, as fast as LAPACK's
// zgbtrf on the same band (docs/design-notes.md, "Per-frequency solve"). Every
// frequency is factorised afresh, so a result does not depend on which
// frequencies were solved before it. A zero pivot is handed to a fresh KLU
// factorisation of that frequency (the band LU's row equilibration can
// underflow where entries span more than double's range): KLU then solves it
// or names the singular unknown.
//
// DenseSolver does the same with Eigen's dense partial-pivoting LU: a second,
// independent path used by the tests.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <hydronet/network/component.hpp>
#include <hydronet/network/network.hpp>

namespace hydronet {

struct FactorStatus {
  bool ok = true;
  int singular_unknown = -1;  // column of the first zero pivot, when known
  std::string message;
};

class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  virtual void analyze(const SparsePattern& pattern) = 0;
  // values: one complex value per pattern position.
  virtual FactorStatus factor(const cplx* values) = 0;
  // Solves in place; rhs holds nrhs columns of length n, column-major.
  virtual void solve(cplx* rhs, int nrhs) = 0;
};

class KluSolver final : public LinearSolver {
 public:
  KluSolver();
  ~KluSolver() override;
  KluSolver(const KluSolver&) = delete;
  KluSolver& operator=(const KluSolver&) = delete;
  void analyze(const SparsePattern& pattern) override;
  FactorStatus factor(const cplx* values) override;
  void solve(cplx* rhs, int nrhs) override;
  int full_factorizations() const { return full_factorizations_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int full_factorizations_ = 0;
};

// The reverse Cuthill-McKee order of the symmetrised pattern: order[k] is the
// unknown placed k-th. Deterministic (ties broken by index).
std::vector<int> reverse_cuthill_mckee(const SparsePattern& pattern);

// Lower and upper bandwidth of the pattern with rows and columns renumbered by
// `position` (position[old] = new).
struct Bandwidth {
  int lower = 0, upper = 0;
};
Bandwidth bandwidth(const SparsePattern& pattern, const std::vector<int>& position);

class BandedSolver final : public LinearSolver {
 public:
  BandedSolver();
  ~BandedSolver() override;
  void analyze(const SparsePattern& pattern) override;
  FactorStatus factor(const cplx* values) override;
  void solve(cplx* rhs, int nrhs) override;
  // After analyze: the bandwidth of the reordered matrix.
  Bandwidth band() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Auto: the band LU when the reordered matrix is narrow (its band holds at most
// kBandedFillRatio times the matrix's non-zeros: lines and ladders), else KLU.
enum class SolverKind { Klu, Dense, Banded, Auto };
inline constexpr int kBandedFillRatio = 4;
// The solver Auto takes for this pattern.
SolverKind choose_solver(const SparsePattern& pattern);
// A solver of `kind` (Auto resolved by choose_solver), analysed for `pattern`
// (which must outlive it).
std::unique_ptr<LinearSolver> make_linear_solver(SolverKind kind, const SparsePattern& pattern);

class DenseSolver final : public LinearSolver {
 public:
  DenseSolver();
  ~DenseSolver() override;
  void analyze(const SparsePattern& pattern) override;
  FactorStatus factor(const cplx* values) override;
  void solve(cplx* rhs, int nrhs) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hydronet
