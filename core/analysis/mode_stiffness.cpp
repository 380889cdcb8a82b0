#include <hydronet/analysis/mode_stiffness.hpp>

#include <cmath>

#include <hydronet/network/fluid.hpp>
#include <hydronet/network/strut_stiffness.hpp>

namespace hydronet {

namespace {

// The body modes and the vehicle DOF each one moves.
struct BodyMode {
  const char* mode;
  const char* dof;
};
constexpr BodyMode kBodyModes[] = {{"bounce", "heave"}, {"pitch", "pitch"}, {"roll", "roll"}};

// T_B over the body modes the vehicle has (their names in `modes`).
Eigen::MatrixXd body_map(const SystemModel& sys, std::vector<std::string>& modes) {
  const VehicleModel& v = sys.vehicle;
  std::vector<int> dofs;
  for (const BodyMode& m : kBodyModes)
    if (const int dof = v.dof_index(m.dof); dof >= 0) {
      modes.emplace_back(m.mode);
      dofs.push_back(dof);
    }
  Eigen::MatrixXd t(static_cast<Eigen::Index>(sys.attachments.size()),
                    static_cast<Eigen::Index>(dofs.size()));
  for (std::size_t j = 0; j < dofs.size(); ++j)
    for (std::size_t k = 0; k < sys.attachments.size(); ++k)
      t(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(j)) =
          v.struts[sys.attachments[k].strut].g[dofs[j]];
  return t;
}

// Corner c -> attachment row of K_H.
std::vector<int> corner_rows(const SystemModel& sys) {
  std::vector<int> rows;
  for (int strut : sys.vehicle.wheel_stations.struts) {
    int row = -1;
    for (std::size_t k = 0; k < sys.attachments.size(); ++k)
      if (sys.attachments[k].strut == strut) row = static_cast<int>(k);
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

std::vector<ModeStiffnessResult> added_mode_stiffness(const SystemModel& sys,
                                                      const std::vector<double>& freqs_hz) {
  if (!sys.network) throw InputError(sys.file + ": the system has no netlist, so no added stiffness");
  std::vector<std::string> modes;
  const Eigen::MatrixXd tb = body_map(sys, modes);
  const WheelStations& ws = sys.vehicle.wheel_stations;
  if (modes.empty() && !ws.defined)
    throw InputError(
        sys.vehicle.file +
        ": the vehicle has no DOF named heave, pitch or roll (body modes) and no wheel_stations: "
        "no mode to give the added stiffness of");
  const std::vector<int> rows = ws.defined ? corner_rows(sys) : std::vector<int>{};
  StrutStiffness kh_of(*sys.network, sys.strut_nodes());
  Eigen::MatrixXcd kh;
  std::vector<ModeStiffnessResult> out;
  for (double f : freqs_hz) {
    const double w = 2.0 * M_PI * f;
    kh_of.compute(cplx(0.0, w), kh);
    ModeStiffnessResult r;
    r.frequency_hz = f;
    r.body_modes = modes;
    const Eigen::MatrixXcd kb = tb.transpose().cast<cplx>() * kh * tb.cast<cplx>();
    r.body_stiffness = kb.real();
    r.body_damping = kb.imag() / w;
    if (ws.defined) {
      Eigen::MatrixXcd kc = Eigen::MatrixXcd::Zero(6, 6);  // corners with no attachment add nothing
      for (int i = 0; i < 6; ++i)
        for (int j = 0; j < 6; ++j)
          if (rows[i] >= 0 && rows[j] >= 0) kc(i, j) = kh(rows[i], rows[j]);
      const Eigen::MatrixXcd kw = ws.f_tcm.cast<cplx>() * kc * ws.f_tcm.transpose().cast<cplx>();
      r.has_wheel_stations = true;
      r.wheel_station_stiffness = kw.topLeftCorner(4, 4).real();
      r.wheel_station_damping = kw.topLeftCorner(4, 4).imag() / w;
    }
    out.push_back(r);
  }
  return out;
}

std::optional<PaperClosedForm> paper_closed_form(const SystemModel& sys, const Netlist& netlist,
                                                 std::string* why) {
  auto fail = [why](const std::string& m) -> std::optional<PaperClosedForm> {
    if (why) *why = m;
    return std::nullopt;
  };
  const WheelStations& ws = sys.vehicle.wheel_stations;
  if (!sys.network || !ws.defined) return fail("needs a netlist and a vehicle with wheel_stations");
  for (const BodyMode& m : kBodyModes)
    if (sys.vehicle.dof_index(m.dof) < 0)
      return fail(std::string("needs a vehicle with the DOFs heave, pitch and roll (no '") + m.dof + "')");
  const ParameterTable& p = netlist.parameters();
  for (const char* n : {"R_T", "R_B", "R_A", "P_P", "V_P", "P_W"})
    if (!p.count(n)) return fail(std::string("the netlist defines no parameter '") + n + "'");
  const double gamma = p.count("gamma") ? p.at("gamma").value : 1.4;
  const double cap = accumulator_capacity(p.at("P_P").value, p.at("V_P").value, p.at("P_W").value, gamma);
  // Areas of the cylinder on each corner's strut.
  double st[6], sb[6], x[6], l[6];
  const Network& net = *sys.network;
  for (int c = 0; c < 6; ++c) {
    const int strut = ws.struts[c];
    int node = -1;
    for (const auto& a : sys.attachments)
      if (a.strut == strut) node = net.node_index(a.node);
    // The transducer on the strut's node: chambers with area > 0 shrink on
    // compression (top), area < 0 grow (bottom); see PistonArea.
    bool found = false;
    st[c] = sb[c] = 0.0;
    for (std::size_t i = 0; i < net.components().size() && node >= 0; ++i) {
      const std::vector<int>& ports = net.component_ports(i);
      for (std::size_t k = 0; k < ports.size(); ++k) {
        if (ports[k] != node) continue;
        for (const PistonArea& a : net.components()[i]->piston_areas(k)) {
          found = true;
          (a.area > 0.0 ? st[c] : sb[c]) += std::abs(a.area);
        }
      }
    }
    if (!found) return fail("no cylinder acts on the strut '" + sys.vehicle.struts[strut].name + "'");
    x[c] = sys.vehicle.struts[strut].x;
    l[c] = std::abs(sys.vehicle.struts[strut].y);
  }
  // Axles f, m, r from the left corners (the circuits are left/right symmetric).
  const double s_t[3] = {st[0], st[2], st[4]}, s_b[3] = {sb[0], sb[2], sb[4]};
  const double lever[3] = {x[0], x[2], x[4]};  // a_f, -b_m, -b_r
  const double half[3] = {l[0], l[2], l[4]};
  double sum_hat = 0, pitch_hat = 0, roll = 0;
  for (int i = 0; i < 3; ++i) {
    sum_hat += s_b[i] - s_t[i];
    pitch_hat += (s_b[i] - s_t[i]) * lever[i];
    roll += (s_b[i] + s_t[i]) * half[i];
  }
  Eigen::Matrix3d kma = Eigen::Matrix3d::Zero();
  kma(0, 0) = sum_hat * sum_hat;
  kma(0, 1) = kma(1, 0) = sum_hat * pitch_hat;  // the paper's sign differs with its pitch convention
  kma(1, 1) = pitch_hat * pitch_hat;
  kma(2, 2) = roll * roll;
  auto cma = [&](const double s[3]) {
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 3; ++i) {
      const double s2 = s[i] * s[i];
      m(0, 0) += s2;
      m(0, 1) += s2 * lever[i];
      m(1, 1) += s2 * lever[i] * lever[i];
      m(2, 2) += s2 * half[i] * half[i];
    }
    m(1, 0) = m(0, 1);
    return m;
  };
  PaperClosedForm out;
  out.capacity = cap;
  out.sum_s_hat = sum_hat;
  out.roll_term = roll;
  out.stiffness = 2.0 * kma / cap;
  out.damping =
      2.0 * (p.at("R_T").value * cma(s_t) + p.at("R_B").value * cma(s_b)) + 2.0 * p.at("R_A").value * kma;
  return out;
}

}  // namespace hydronet
