#include <hydronet/analysis/handling.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <hydronet/base/constants.hpp>
#include <hydronet/base/diagnostics.hpp>
#include <hydronet/network/strut_stiffness.hpp>

namespace hydronet {

StaticState static_state(const SystemModel& sys, double f0_hz) {
  const VehicleModel& v = sys.vehicle;
  const auto n = static_cast<Eigen::Index>(v.num_dofs());
  StaticState st;
  st.stiffness = v.stiffness;
  if (sys.network && !sys.attachments.empty()) {
    StrutStiffness kh(*sys.network, sys.strut_nodes());
    Eigen::MatrixXcd k0, k1;
    kh.compute(cplx(0.0, two_pi * f0_hz), k0);
    kh.compute(cplx(0.0, two_pi * f0_hz / 10.0), k1);
    Eigen::MatrixXd ga(static_cast<Eigen::Index>(sys.attachments.size()), n);
    for (std::size_t k = 0; k < sys.attachments.size(); ++k)
      ga.row(static_cast<Eigen::Index>(k)) = v.struts.at(sys.attachments[k].strut).g.transpose();
    st.stiffness += ga.transpose() * k0.real() * ga;
    const double big = k0.cwiseAbs().maxCoeff();
    st.circuit_convergence = big > 0 ? (k0 - k1).cwiseAbs().maxCoeff() / big : 0.0;
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(st.stiffness);
  if (!lu.isInvertible())
    throw InputError(
        sys.file +
        ": the static stiffness (vehicle plus the circuit at a tiny frequency) is singular: a DOF "
        "has no static support, so there are no static tyre loads");
  st.x = lu.solve(v.gravity_force);
  st.tyre_loads.resize(static_cast<Eigen::Index>(v.tyres.size()));
  for (std::size_t t = 0; t < v.tyres.size(); ++t)
    st.tyre_loads[static_cast<Eigen::Index>(t)] = -v.tyres[t].stiffness * v.tyres[t].g.dot(st.x);
  return st;
}

LateralLoad lateral_load(const VehicleModel& v, const Eigen::VectorXd& n0) {
  const VehicleLateral& lat = v.lateral;
  if (!lat.defined)
    throw InputError(
        v.file +
        ": the vehicle has no \"lateral\" block (docs/vehicle-format.md, Lateral load): no CG and "
        "roll-centre heights to load it with a lateral acceleration");
  LateralLoad out;
  // Sprung load each axle carries: its static tyre loads less its own weight [kg].
  std::vector<double> sprung;
  double total = 0;
  for (const auto& ax : lat.axles) {
    double w = 0;
    for (const auto* side : {&ax.left, &ax.right})
      for (int t : *side) w += n0[t];
    sprung.push_back(std::max(w / standard_gravity - ax.mass, 0.0));
    total += sprung.back();
  }
  if (!(total > 0))
    throw InputError(v.file + ": lateral: the listed axles carry none of the sprung mass statically");
  for (std::size_t i = 0; i < lat.axles.size(); ++i) {
    out.share.push_back(sprung[i] / total);
    out.roll_axis_height += out.share[i] * lat.axles[i].roll_centre_height;
  }
  const double cs = lat.sprung_mass * (lat.sprung_cg_height - out.roll_axis_height);
  out.force = cs * lat.sprung_roll;
  out.p_delta = cs * lat.sprung_roll * lat.sprung_roll.transpose();
  for (std::size_t i = 0; i < lat.axles.size(); ++i) {
    const VehicleLateralAxle& ax = lat.axles[i];
    const double c = out.share[i] * lat.sprung_mass * ax.roll_centre_height + ax.mass * ax.cg_height;
    out.force += c * ax.roll;
    out.p_delta += c * ax.roll * ax.roll.transpose();
  }
  out.p_delta *= -standard_gravity;
  return out;
}

namespace {

// One straight piece of the static solve: from a_y = ay0 on, x = x0 + (a_y -
// ay0) dx and N = n0 + (a_y - ay0) dn.
struct Piece {
  double ay0;
  Eigen::VectorXd x0, dx, n0, dn;
};

// True while the stiffness left can carry more load: its symmetric part is
// positive definite (smallest eigenvalue above rounding of the largest).
bool carries(const Eigen::MatrixXd& k) {
  const Eigen::MatrixXd sym = 0.5 * (k + k.transpose());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(sym, Eigen::EigenvaluesOnly);
  if (es.info() != Eigen::Success) return false;
  const Eigen::VectorXd& ev = es.eigenvalues();
  return ev.minCoeff() > 1e-9 * ev.cwiseAbs().maxCoeff();
}

}  // namespace

HandlingResult handling(const SystemModel& sys, const HandlingOptions& o) {
  if (!(o.ay_max > 0 && o.ay_max <= 100 * standard_gravity))
    throw InputError::for_field(
        "ay_max", "ay_max = " + format_number(o.ay_max) + " violates 0 < ay_max <= 981 [m s^-2]");
  if (!(o.table_points >= 2 && o.table_points <= 10001))
    throw InputError::for_field("table_points", "table_points = " + std::to_string(o.table_points) +
                                                    " violates 2 <= table_points <= 10001");
  if (!(o.f0_hz > 0 && o.f0_hz <= 1e-2))
    throw InputError::for_field("f0_hz",
                                "f0_hz = " + format_number(o.f0_hz) + " violates 0 < f0_hz <= 1e-2 [Hz]");
  const VehicleModel& v = sys.vehicle;
  const StaticState st = static_state(sys, o.f0_hz);
  const LateralLoad lat = lateral_load(v, st.tyre_loads);
  HandlingResult r;
  r.file = sys.file;
  r.weight = st.tyre_loads.sum();
  r.circuit_convergence = st.circuit_convergence;
  for (const auto& ax : v.lateral.axles) r.axles.push_back(ax.body);

  Eigen::MatrixXd k = st.stiffness;
  if (o.p_delta) k += lat.p_delta;
  const auto nt = static_cast<Eigen::Index>(v.tyres.size());
  std::vector<bool> lifted(v.tyres.size(), false);
  std::vector<Piece> pieces;
  Piece p{0.0, Eigen::VectorXd::Zero(v.num_dofs()), {}, st.tyre_loads, {}};
  r.rollover_ay = std::numeric_limits<double>::infinity();
  // Each tyre lifts at most once (nothing adds load back while a_y grows on a
  // straight piece), so at most nt + 1 pieces.
  for (Eigen::Index pass = 0; pass <= nt; ++pass) {
    if (!carries(k)) {
      r.rollover_ay = p.ay0;
      break;
    }
    p.dx = k.fullPivLu().solve(lat.force);
    p.dn = Eigen::VectorXd::Zero(nt);
    for (Eigen::Index t = 0; t < nt; ++t)
      if (!lifted[static_cast<std::size_t>(t)])
        p.dn[t] = -v.tyres[static_cast<std::size_t>(t)].stiffness *
                  v.tyres[static_cast<std::size_t>(t)].g.dot(p.dx);
    // The next tyre to reach zero load.
    Eigen::Index next = -1;
    double step = std::numeric_limits<double>::infinity();
    for (Eigen::Index t = 0; t < nt; ++t)
      if (!lifted[static_cast<std::size_t>(t)] && p.dn[t] < 0 && -p.n0[t] / p.dn[t] < step)
        step = -p.n0[t] / p.dn[t], next = t;
    pieces.push_back(p);
    if (next < 0) break;  // no tyre unloads: no threshold
    const VehicleTyre& tyre = v.tyres[static_cast<std::size_t>(next)];
    Piece q{p.ay0 + step, p.x0 + step * p.dx, {}, p.n0 + step * p.dn, {}};
    q.n0[next] = 0.0;
    lifted[static_cast<std::size_t>(next)] = true;
    r.lifts.push_back({tyre.name, q.ay0});
    k -= tyre.stiffness * tyre.g * tyre.g.transpose();
    p = q;
  }
  r.first_lift_ay = r.lifts.empty() ? std::numeric_limits<double>::infinity() : r.lifts.front().ay;

  // Before any lift: the roll gradient and the roll moment each axle reacts at
  // the ground (sum over its tyres of -y dN: the right tyres gain load).
  const Piece& first = pieces.front();
  r.roll_gradient = v.lateral.sprung_roll.dot(first.dx);
  std::vector<double> moment;
  double total = 0;
  for (const auto& ax : v.lateral.axles) {
    double m = 0;
    for (const auto* side : {&ax.left, &ax.right})
      for (int t : *side)
        m -= v.road_inputs[static_cast<std::size_t>(v.tyres[static_cast<std::size_t>(t)].road)].y *
             first.dn[t];
    moment.push_back(m);
    total += m;
  }
  for (double m : moment) r.roll_share.push_back(total != 0 ? m / total : 0.0);

  // The table: a_y from 0 to ay_max; past the threshold NaN.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.lltr.assign(v.lateral.axles.size(), {});
  for (const auto& t : v.tyres) r.tyres.push_back(t.name);
  r.tyre_load.assign(v.tyres.size(), {});
  for (int row = 0; row < o.table_points; ++row) {
    const double ay = o.ay_max * row / (o.table_points - 1);
    r.ay.push_back(ay);
    const Piece* at = nullptr;
    for (const auto& pc : pieces)
      if (pc.ay0 <= ay) at = &pc;
    const bool beyond = ay > r.rollover_ay;
    const Eigen::VectorXd n = at->n0 + (ay - at->ay0) * at->dn;
    r.roll.push_back(beyond ? nan : v.lateral.sprung_roll.dot(at->x0 + (ay - at->ay0) * at->dx));
    for (Eigen::Index t = 0; t < nt; ++t)
      r.tyre_load[static_cast<std::size_t>(t)].push_back(beyond ? nan : n[t]);
    for (std::size_t i = 0; i < v.lateral.axles.size(); ++i) {
      double left = 0, right = 0;
      for (int t : v.lateral.axles[i].left) left += n[t];
      for (int t : v.lateral.axles[i].right) right += n[t];
      r.lltr[i].push_back(beyond ? nan : (right - left) / (right + left));
    }
  }
  return r;
}

}  // namespace hydronet
