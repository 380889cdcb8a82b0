#include <hydronet/analysis/equilibrium.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include <Eigen/LU>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/network/fluid.hpp>
#include <hydronet/network/strut_stiffness.hpp>

namespace hydronet {

namespace {

// The static limit s -> 0 of the circuit: K_H(j omega) at the lowest
// frequency the analyses accept. Its real part differs from the limit by
// O(omega^2 tau^2), tau the circuit's slowest time constant.
constexpr double kStaticHz = 1e-6;

// Union-find over unknowns.
struct Islands {
  std::vector<int> parent;
  explicit Islands(int n) : parent(static_cast<std::size_t>(n)) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  int find(int i) {
    while (parent[static_cast<std::size_t>(i)] != i)
      i = parent[static_cast<std::size_t>(i)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
    return i;
  }
  void join(int a, int b) { parent[static_cast<std::size_t>(find(a))] = find(b); }
};

// Island of every hydraulic node of the frequency-domain network: the parts
// of the lumped realisation joined by its conductances and branch flows (the
// exact G, so that a cylinder without leakage keeps its chambers apart).
std::vector<int> island_of_nodes(const Network& net, const Network& lumped) {
  const SparsePattern& p = lumped.pattern();
  std::vector<double> g(static_cast<std::size_t>(p.nnz())), c(g.size());
  std::string culprit;
  if (!lumped.assemble_gc(g.data(), c.data(), &culprit))
    throw std::logic_error("equilibrium: the lumped network has a distributed component: " + culprit);
  const auto& us = lumped.unknowns();
  Islands isl(p.n);
  for (int j = 0; j < p.n; ++j)
    for (int k = p.col_ptr[j]; k < p.col_ptr[j + 1]; ++k) {
      const int i = p.row_idx[static_cast<std::size_t>(k)];
      if (g[static_cast<std::size_t>(k)] == 0.0 || i == j) continue;
      if (us[static_cast<std::size_t>(i)].domain != Domain::Hydraulic ||
          us[static_cast<std::size_t>(j)].domain != Domain::Hydraulic)
        continue;
      isl.join(i, j);
    }
  std::vector<int> out(static_cast<std::size_t>(net.size()), -1);
  std::map<int, int> number;  // root -> island number, in node order
  for (int i = 0; i < net.size(); ++i) {
    const UnknownInfo& u = net.unknowns()[static_cast<std::size_t>(i)];
    if (!u.is_node || u.domain != Domain::Hydraulic) continue;
    const int li = lumped.node_index(u.name);
    if (li < 0) throw std::logic_error("equilibrium: node '" + u.name + "' not in the lumped network");
    const int root = isl.find(li);
    out[static_cast<std::size_t>(i)] = number.emplace(root, static_cast<int>(number.size())).first->second;
  }
  return out;
}

// Gas volume [m^3] at absolute pressure p from the charge (p V^gamma = const).
double gas_volume(const GasCharge& g, double charge_volume, double p) {
  return charge_volume * std::pow(g.working_pressure / p, 1.0 / g.polytropic_index);
}

struct Accum {
  std::string name, node;
  int unknown = -1, island = -1;
  GasCharge charge;     // as declared
  double v_charge = 0;  // mean gas volume at the charge [m^3]
};

}  // namespace

Equilibrium static_equilibrium(const System& system, const Registry& registry,
                               const EquilibriumOptions& options) {
  SystemModel m = system.build(registry);
  const VehicleModel& v = m.vehicle;
  const int nd = v.num_dofs();
  Equilibrium eq;

  // What does not change between passes: islands, charges, preloads.
  std::vector<int> island;
  std::vector<Accum> accs;
  std::vector<double> island_charge;  // absolute [Pa]
  std::vector<double> preload(m.attachments.size(), 0.0);
  if (m.network) {
    const Network& net = *m.network;
    island = island_of_nodes(net, *m.lumped_network);
    const int n_islands = island.empty() ? 0 : *std::max_element(island.begin(), island.end()) + 1;
    island_charge.assign(static_cast<std::size_t>(n_islands), atmospheric_pressure);
    std::vector<const Accum*> first(static_cast<std::size_t>(n_islands), nullptr);
    for (std::size_t c = 0; c < net.components().size(); ++c) {
      const auto g = net.components()[c]->gas_charge();
      if (!g) continue;
      Accum a;
      a.name = net.components()[c]->name();
      a.unknown = net.component_ports(c)[g->port];
      a.node = a.unknown >= 0 ? net.unknowns()[static_cast<std::size_t>(a.unknown)].name : kTankNode;
      a.island = a.unknown >= 0 ? island[static_cast<std::size_t>(a.unknown)] : -1;
      a.charge = *g;
      a.v_charge = accumulator_mean_gas_volume(g->precharge_pressure, g->precharge_volume,
                                               g->working_pressure, g->polytropic_index, g->polytropic_law);
      accs.push_back(a);
    }
    for (const Accum& a : accs) {
      if (a.island < 0) continue;
      const Accum*& f = first[static_cast<std::size_t>(a.island)];
      if (!f) {
        f = &a;
        island_charge[static_cast<std::size_t>(a.island)] = a.charge.working_pressure;
      } else if (std::fabs(f->charge.working_pressure - a.charge.working_pressure) >
                 1e-9 * f->charge.working_pressure) {
        throw InputError(m.file + ": Accumulator '" + a.name + "' (working_pressure = " +
                         format_number(a.charge.working_pressure) + " Pa) and Accumulator '" + f->name +
                         "' (" + format_number(f->charge.working_pressure) +
                         " Pa) are joined through the circuit (nodes '" + a.node + "' and '" + f->node +
                         "'), so they are charged to one pressure: give them the same working_pressure");
      }
    }
    // Preload: area * (p - p_atm) over the chambers of each strut.
    std::map<int, std::size_t> attachment_of;  // strut node unknown -> attachment
    for (std::size_t k = 0; k < m.attachments.size(); ++k)
      attachment_of[net.node_index(m.attachments[k].node)] = k;
    for (std::size_t c = 0; c < net.components().size(); ++c) {
      const auto& ports = net.component_ports(c);
      for (std::size_t p = 0; p < ports.size(); ++p) {
        const auto areas = net.components()[c]->piston_areas(p);
        auto it = attachment_of.find(ports[p]);
        if (areas.empty() || it == attachment_of.end()) continue;
        for (const PistonArea& pa : areas) {
          const int u = ports[pa.hydraulic_port];
          const double pc = u >= 0
                                ? island_charge[static_cast<std::size_t>(island[static_cast<std::size_t>(u)])]
                                : atmospheric_pressure;
          preload[it->second] += pa.area * (pc - atmospheric_pressure);
        }
      }
    }
  }

  // Secant passes: each accumulator enters the linear solve with the capacity
  // that carries it exactly from its charge to its current pressure.
  std::vector<double> p_acc(accs.size()), p_empty(accs.size());
  std::vector<bool> clamped(accs.size(), false);
  for (std::size_t a = 0; a < accs.size(); ++a) {
    const GasCharge& g = accs[a].charge;
    p_acc[a] = g.working_pressure;
    // V(p) = V_P at p = P_c (V_c / V_P)^gamma.
    p_empty[a] = g.working_pressure * std::pow(accs[a].v_charge / g.precharge_volume, g.polytropic_index);
  }
  Eigen::VectorXd x;
  Eigen::MatrixXd kh;
  std::vector<Eigen::VectorXd> dp_unit;  // per strut: node pressure rise per unit compression [Pa m^-1]
  System work = system;
  for (int pass = 0;; ++pass) {
    if (pass > 0) m = work.build(registry);
    const VehicleModel& vm = m.vehicle;
    Eigen::MatrixXd ks = vm.stiffness;
    Eigen::VectorXd rhs = vm.gravity_force;
    const auto ns = static_cast<Eigen::Index>(m.attachments.size());
    kh = Eigen::MatrixXd::Zero(ns, ns);
    dp_unit.assign(static_cast<std::size_t>(ns), {});
    if (m.network) {
      StrutStiffness sk(*m.network, m.strut_nodes());
      Eigen::MatrixXcd khc;
      sk.compute(cplx(0.0, 2.0 * M_PI * kStaticHz), khc);
      kh = khc.real();
      for (Eigen::Index j = 0; j < ns; ++j) {
        const cplx* sol = sk.solution(static_cast<int>(j));
        Eigen::VectorXd d(m.network->size());
        for (int i = 0; i < m.network->size(); ++i) d[i] = sol[i].real();
        dp_unit[static_cast<std::size_t>(j)] = d;
      }
    }
    Eigen::MatrixXd ga(ns, nd);
    for (Eigen::Index a = 0; a < ns; ++a)
      ga.row(a) = vm.struts.at(static_cast<std::size_t>(m.attachments[static_cast<std::size_t>(a)].strut))
                      .g.transpose();
    Eigen::VectorXd f0(ns);
    for (Eigen::Index a = 0; a < ns; ++a) f0[a] = preload[static_cast<std::size_t>(a)];
    ks += ga.transpose() * kh * ga;
    rhs -= ga.transpose() * f0;
    Eigen::FullPivLU<Eigen::MatrixXd> lu(ks);
    if (lu.rank() < nd) {
      // The DOF with the least stiffness: a kernel vector's largest entry.
      const Eigen::MatrixXd ker = lu.kernel();
      Eigen::Index worst = 0;
      ker.col(0).cwiseAbs().maxCoeff(&worst);
      throw InputError(vm.file + ": the vehicle has no static equilibrium: DOF '" +
                       vm.dofs[static_cast<std::size_t>(worst)] +
                       "' is held by no spring, tyre or circuit stiffness (the static stiffness matrix is "
                       "singular)");
    }
    x = lu.solve(rhs);
    eq.iterations = pass + 1;
    if (accs.empty()) {
      eq.converged = true;
      break;
    }
    // Pressure of each accumulator from the compressions. A pass that would
    // take one to or below where its gas fills the precharge volume (the
    // tangent of the first pass overshoots on a falling pressure) is halved
    // towards that limit; an accumulator held there to the last pass has no
    // equilibrium with gas.
    const Eigen::VectorXd delta = ga * x;
    double change = 0;
    std::vector<double> p_new(accs.size());
    clamped.assign(accs.size(), false);
    for (std::size_t a = 0; a < accs.size(); ++a) {
      double dp = 0;
      if (accs[a].unknown >= 0)
        for (Eigen::Index j = 0; j < ns; ++j)
          dp += dp_unit[static_cast<std::size_t>(j)][accs[a].unknown] * delta[j];
      p_new[a] = accs[a].charge.working_pressure + dp;
      if (p_new[a] <= p_empty[a]) {
        p_new[a] = p_empty[a] + 0.5 * (p_acc[a] - p_empty[a]);
        clamped[a] = true;
      }
      change = std::max(change, std::fabs(p_new[a] - p_acc[a]) / accs[a].charge.working_pressure);
    }
    p_acc = p_new;
    if (change <= options.tolerance &&
        std::none_of(clamped.begin(), clamped.end(), [](bool c) { return c; })) {
      eq.converged = true;
      break;
    }
    if (pass + 1 >= options.max_iterations) break;
    // The next pass's capacities: the secant of the gas law from the charge.
    work = system;
    for (std::size_t a = 0; a < accs.size(); ++a) {
      const Accum& ac = accs[a];
      const GasCharge& g = ac.charge;
      const double p = p_acc[a];
      const double dp = p - g.working_pressure;
      const double c_sec =
          std::fabs(dp) > 1e-12 * g.working_pressure
              ? (ac.v_charge - gas_volume(g, ac.v_charge, p)) / dp
              : accumulator_capacity(g.precharge_pressure, g.precharge_volume, g.working_pressure,
                                     g.polytropic_index, g.polytropic_law);
      // Its own capacity formula reaches c_sec at p_star (never below its precharge).
      const double p_star = std::max(g.precharge_pressure, accumulator_pressure_for_capacity(
                                                               g.precharge_pressure, g.precharge_volume,
                                                               c_sec, g.polytropic_index, g.polytropic_law));
      work.set_from_string(ac.name + ".working_pressure=" + format_number(p_star));
    }
  }
  for (std::size_t a = 0; a < clamped.size(); ++a)
    if (clamped[a])
      throw InputError(
          m.file + ": Accumulator '" + accs[a].name + "' has no equilibrium with gas: under the " +
          "load its circuit carries, its pressure falls to " + format_number(p_empty[a]) +
          " Pa (from its charge " + format_number(accs[a].charge.working_pressure) +
          " Pa), where the gas fills the whole precharge volume (" +
          format_number(accs[a].charge.precharge_volume) +
          " m^3): the fluid side is empty, the diaphragm on its stop; raise its working_pressure "
          "or lower its precharge_pressure");
  if (!eq.converged)
    throw InputError(m.file + ": the static equilibrium did not converge in " +
                     std::to_string(options.max_iterations) +
                     " passes on the accumulators' gas law (the circuit's pressures keep changing)");

  // Report.
  const VehicleModel& vm = m.vehicle;
  for (int j = 0; j < nd; ++j) eq.dofs.push_back({vm.dofs[static_cast<std::size_t>(j)], x[j]});
  // Compressions of the attached struts, then each strut's circuit force f = preload + K_H delta.
  std::vector<double> delta_att(m.attachments.size());
  for (std::size_t a = 0; a < m.attachments.size(); ++a)
    delta_att[a] = vm.struts[static_cast<std::size_t>(m.attachments[a].strut)].g.dot(x);
  for (std::size_t s = 0; s < vm.struts.size(); ++s) {
    Equilibrium::Strut st;
    st.name = vm.struts[s].name;
    st.compression = vm.struts[s].g.dot(x);
    for (std::size_t a = 0; a < m.attachments.size(); ++a)
      if (m.attachments[a].strut == static_cast<int>(s)) {
        st.node = m.attachments[a].node;
        st.preload = preload[a];
        st.force = preload[a];
        for (std::size_t b = 0; b < m.attachments.size(); ++b)
          st.force += kh(static_cast<Eigen::Index>(a), static_cast<Eigen::Index>(b)) * delta_att[b];
      }
    eq.struts.push_back(st);
  }
  for (const VehicleTyre& t : vm.tyres) eq.tyres.push_back({t.name, -t.stiffness * t.g.dot(x)});
  if (m.network) {
    const Network& net = *m.network;
    for (int i = 0; i < net.size(); ++i) {
      const UnknownInfo& u = net.unknowns()[static_cast<std::size_t>(i)];
      if (!u.is_node || u.domain != Domain::Hydraulic) continue;
      Equilibrium::Node nd_out;
      nd_out.name = u.name;
      nd_out.island = island[static_cast<std::size_t>(i)];
      nd_out.charge = island_charge[static_cast<std::size_t>(nd_out.island)];
      double dp = 0;
      for (std::size_t j = 0; j < delta_att.size(); ++j) dp += dp_unit[j][i] * delta_att[j];
      nd_out.pressure = nd_out.charge + dp;
      eq.nodes.push_back(nd_out);
    }
    for (std::size_t a = 0; a < accs.size(); ++a) {
      const Accum& ac = accs[a];
      eq.accumulators.push_back({ac.name, ac.node, ac.island, ac.charge.working_pressure, p_acc[a],
                                 gas_volume(ac.charge, ac.v_charge, p_acc[a]), ac.v_charge});
    }
  }
  return eq;
}

System at_equilibrium(const System& system, const Equilibrium& eq) {
  System s = system;
  for (const auto& a : eq.accumulators)
    s.set_from_string(a.name + ".working_pressure=" + format_number(a.pressure));
  return s;
}

}  // namespace hydronet
