// Sparse complex linear solves for the per-frequency loop.
//
// KluSolver wraps SuiteSparse KLU: symbolic analysis once per pattern
// (analyze), numeric factorisation at the first frequency, then refactorisation
// with the same pivot sequence at every further frequency (klu_z_refactor
// allocates nothing). If refactorisation fails or its pivots degrade (the
// reciprocal condition estimate drops by more than 1e3 against the last full
// factorisation) it falls back to a fresh pivoting factorisation; that rare
// path allocates. A zero pivot is reported with the unknown KLU names in
// Common.singular_col, so a floating node can be named.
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
