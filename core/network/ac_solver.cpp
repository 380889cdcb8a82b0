#include <hydronet/network/ac_solver.hpp>

#include <cmath>
#include <set>

namespace hydronet {

void throw_non_finite(double f_hz, const std::string& what, cplx value) {
  throw SingularError("the result is not finite at f = " + format_number(f_hz) + " Hz: " + what + " = " +
                      format_number(value.real()) + (value.imag() < 0 ? " - " : " + ") +
                      format_number(std::abs(value.imag())) +
                      "j (the parameters or the frequency are beyond the range the model computes in)");
}

AcSolver::AcSolver(const Network& network, SolverKind kind)
    : network_(network),
      kind_(kind == SolverKind::Auto ? choose_solver(network.pattern()) : kind),
      values_(network.pattern().nnz()) {
  solver_ = make_linear_solver(kind_, network.pattern());
}

void AcSolver::factor(cplx s) {
  network_.assemble(s, values_.data());
  const FactorStatus st = solver_->factor(values_.data());
  if (!st.ok) {
    const double f_hz = std::abs(s) / (2.0 * M_PI);
    std::string where;
    if (st.singular_unknown >= 0) {
      const UnknownInfo& u = network_.unknowns()[st.singular_unknown];
      where = u.is_node ? " at node '" + u.name + "'" : " at unknown '" + u.name + "'";
    }
    throw SingularError("the network is singular at f = " + format_number(f_hz) + " Hz" + where +
                        ": a part of it has no defined pressure or flow (a floating sub-network, "
                        "a loop of ideal connections, or a resonance of lossless elements)");
  }
}

void AcSolver::solve(cplx* b, int nrhs) { solver_->solve(b, nrhs); }

int AcSolver::full_factorizations() const {
  auto* klu = dynamic_cast<const KluSolver*>(solver_.get());
  return klu ? klu->full_factorizations() : 0;
}

std::vector<int> resolve_hydraulic_nodes(const Network& network, const std::vector<std::string>& names,
                                         const std::string& field) {
  Diagnostics d;
  std::vector<int> out;
  std::set<std::string> seen;
  const std::vector<std::string> known = network.node_names();
  for (const auto& name : names) {
    const int idx = network.node_index(name);
    if (name == kTankNode) {
      d.error("", "", "", "'" + name + "' is the pressure reference; a port must be another node");
    } else if (idx < 0) {
      // "Tank": the candidates hold no tank, so name it (the reference is lower case).
      std::vector<std::string> with_tank = known;
      with_tank.push_back(kTankNode);
      d.error("", "", "",
              "no node named '" + name + "'" + did_you_mean(name, with_tank) + "; nodes: " + join(known));
    } else if (network.unknowns()[idx].domain != Domain::Hydraulic) {
      d.error("", "", "", "node '" + name + "' is mechanical, not hydraulic");
    } else if (!seen.insert(name).second) {
      d.error("", "", "", "node '" + name + "' is listed twice");
    }
    out.push_back(idx);
  }
  if (names.empty()) d.error("", "", "", "give at least one node");
  // One diagnostic per line, all about the same call argument.
  if (!d.empty()) throw InputError::for_field(field, d.str());
  return out;
}

PortImpedance::PortImpedance(const Network& network, const std::vector<std::string>& ports, SolverKind kind)
    : network_(network), kind_(kind), ports_(resolve_hydraulic_nodes(network, ports)) {
  if (kind_ == SolverKind::Auto && ports_.size() == 1)
    reduction_ = SeriesParallelImpedance::plan(network, ports_.front());
  if (!reduction_) solver();
}

AcSolver& PortImpedance::solver() {
  if (!ac_) {
    ac_ = std::make_unique<AcSolver>(network_, kind_);
    rhs_.assign(static_cast<std::size_t>(network_.size()) * ports_.size(), cplx(0.0));
  }
  return *ac_;
}

void PortImpedance::compute(cplx s, Eigen::MatrixXcd& z) {
  const int np = num_ports();
  if (z.rows() != np || z.cols() != np) z.resize(np, np);
  if (reduction_) {
    const cplx zr = reduction_->evaluate(s);
    if (std::isfinite(zr.real()) && std::isfinite(zr.imag())) {
      z(0, 0) = zr;
      return;
    }
    // A fresh factorisation at each such frequency: no pivots carried over from
    // another, so the numbers do not depend on which thread met which first.
    ac_.reset();
  }
  AcSolver& ac = solver();
  const int n = ac.size();
  ac.factor(s);
  std::fill(rhs_.begin(), rhs_.end(), cplx(0.0));
  for (int j = 0; j < np; ++j) rhs_[static_cast<std::size_t>(j) * n + ports_[j]] = 1.0;
  ac.solve(rhs_.data(), np);
  for (int j = 0; j < np; ++j)
    for (int i = 0; i < np; ++i) z(i, j) = rhs_[static_cast<std::size_t>(j) * n + ports_[i]];
  require_finite(z.data(), static_cast<std::size_t>(z.size()), std::abs(s) / (2.0 * M_PI),
                 [&](std::size_t k) {
                   const auto& u = network_.unknowns();
                   return "impedance Z(" + u[ports_[k % np]].name + ", " + u[ports_[k / np]].name + ")";
                 });
}

TransferRatio::TransferRatio(const Network& network, const std::string& from,
                             const std::vector<std::string>& to, SolverKind kind)
    : network_(network),
      kind_(kind),
      from_(resolve_hydraulic_nodes(network, {from}, "from").front()),
      to_(resolve_hydraulic_nodes(network, to, "to")) {
  if (kind_ == SolverKind::Auto) reduction_ = SeriesParallelImpedance::plan(network, from_, true);
  if (!reduction_) solver();
}

AcSolver& TransferRatio::solver() {
  if (!ac_) {
    ac_ = std::make_unique<AcSolver>(network_, kind_);
    rhs_.assign(static_cast<std::size_t>(network_.size()), cplx(0.0));
  }
  return *ac_;
}

void TransferRatio::compute(cplx s, Eigen::VectorXcd& h) {
  if (h.size() != static_cast<Eigen::Index>(to_.size())) h.resize(to_.size());
  auto finite = [](cplx v) { return std::isfinite(v.real()) && std::isfinite(v.imag()); };
  if (reduction_) {
    const cplx z = reduction_->evaluate(s);  // p_from for a unit flow injected there
    bool ok = finite(z) && z != cplx(0.0);
    for (std::size_t k = 0; ok && k < to_.size(); ++k) {
      h[k] = reduction_->pressure(to_[k]) / z;
      ok = finite(h[k]);
    }
    if (ok) return;
    ac_.reset();  // a fresh factorisation, as in PortImpedance::compute
  }
  AcSolver& ac = solver();
  ac.factor(s);
  std::fill(rhs_.begin(), rhs_.end(), cplx(0.0));
  rhs_[from_] = 1.0;
  ac.solve(rhs_.data(), 1);
  for (std::size_t k = 0; k < to_.size(); ++k) h[k] = rhs_[to_[k]] / rhs_[from_];
  require_finite(h.data(), to_.size(), std::abs(s) / (2.0 * M_PI), [&](std::size_t k) {
    const auto& u = network_.unknowns();
    return "transfer ratio p(" + u[to_[k]].name + ")/p(" + u[from_].name + ")";
  });
}

}  // namespace hydronet
