// Added mode stiffness and damping of the roll-resistant HIS (Ding et al.
// 2016 eqs. 10-11), numeric (added_mode_stiffness) against oracles written
// here from first principles:
//  * lumped incompressible limit: every circuit is diag(R_port) + (R_A +
//    1/(sC)) 11^T seen from its chamber ports (modelling-notes 1.9), the
//    chambers inject q = s a delta (a = S_top for a top port, -S_bottom for a
//    bottom port) and push f = sum a p, so K_H = s sum_c B_c^T Z_c B_c. The
//    body and wheel-station projections are built here from the strut
//    geometry (a_f 3.4, b_m 0.625, b_r 1.975, l 0.90 / 0.85 / 0.85 m) and the
//    paper's F_TCM (notes sec. 6.10), the areas from the bore/rod diameters.
//  * with sum S^ = 0 no added bounce stiffness, in the limit and statically
//    in the full distributed model, whose low-frequency bounce term is the
//    fluid inertia of the bounce flows (-omega^2 m, m from the line flows);
//  * full model, statically: the volume is shared with the line and chamber
//    compliances, K = 2 K_MA / (C + C_lines + C_chambers);
//  * symmetric circuits: no bounce/pitch - roll/warp coupling;
//  * an asymmetric area set: bounce stiffness 2 (sum S^)^2 / C.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/system.hpp>
#include "his/his_fixture.hpp"
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

// Body geometry of netlists/vehicles/tri_axle_truck.json, written out.
const double kAf = 3.4, kBm = 0.625, kBr = 1.975;  // CG to the front, middle, rear struts [m]
const double kLf = 0.90, kLm = 0.85, kLr = 0.85;   // strut half spacings [m]
const double kB = 1.3;                             // CG to the bogie pivot (wheel stations) [m]
const std::vector<double> kLimitFreqs = {0.5, 2.0, 10.0};

System his() { return System::load(source_path("netlists/systems/tri_axle_his.json")); }

SystemModel limit_model(const System& sys) {
  BuildOptions o;
  o.rigid_fluid = true;
  return sys.build(default_registry(), o);
}

double param(const System& sys, const char* name) { return sys.netlist()->parameters().at(name).value; }

// Everything the closed forms need, from the netlist's parameters.
struct HisData {
  double st[3], sb[3];  // top / bottom piston areas of the f, m, r cylinders [m^2]
  double l[3] = {kLf, kLm, kLr};
  double c = 0, r_t = 0, r_b = 0, r_a = 0;
};

HisData his_data(const System& sys) {
  HisData h;
  const double full_f = M_PI * std::pow(param(sys, "bore_f"), 2) / 4;
  const double ann_f = M_PI * (std::pow(param(sys, "bore_f"), 2) - std::pow(param(sys, "rod_f"), 2)) / 4;
  const double full_r = M_PI * std::pow(param(sys, "bore_r"), 2) / 4;
  const double ann_r = M_PI * (std::pow(param(sys, "bore_r"), 2) - std::pow(param(sys, "rod_r"), 2)) / 4;
  // Front rod_down: the top chamber is the full bore. Middle/rear rod_up: the annulus.
  h.st[0] = full_f;
  h.sb[0] = ann_f;
  for (int i = 1; i < 3; ++i) {
    h.st[i] = ann_r;
    h.sb[i] = full_r;
  }
  h.c = param(sys, "P_P") * param(sys, "V_P") / (param(sys, "gamma") * std::pow(param(sys, "P_W"), 2));
  h.r_t = param(sys, "R_T");
  h.r_b = param(sys, "R_B");
  h.r_a = param(sys, "R_A");
  return h;
}

double sum_s_hat(const HisData& h) { return (h.sb[0] - h.st[0]) + (h.sb[1] - h.st[1]) + (h.sb[2] - h.st[2]); }
double roll_term(const HisData& h) {
  return (h.sb[0] + h.st[0]) * h.l[0] + (h.sb[1] + h.st[1]) * h.l[1] + (h.sb[2] + h.st[2]) * h.l[2];
}

// Eq. 10 / 11 written out: K_B = 2 K_MA / C, C_B = 2 sum_j R_j C_MAj + 2 R_A K_MA
// (body DOFs heave, pitch nose-up, roll left-up).
void eq10_11(const HisData& h, Eigen::Matrix3d& k, Eigen::Matrix3d& c) {
  const double sh = sum_s_hat(h);
  const double pitch = (h.sb[0] - h.st[0]) * kAf - (h.sb[1] - h.st[1]) * kBm - (h.sb[2] - h.st[2]) * kBr;
  const double roll = roll_term(h);
  Eigen::Matrix3d kma;
  kma << sh * sh, sh * pitch, 0,     //
      sh * pitch, pitch * pitch, 0,  //
      0, 0, roll * roll;
  auto cma = [](const double s[3]) {
    const double f2 = s[0] * s[0], m2 = s[1] * s[1], r2 = s[2] * s[2];
    Eigen::Matrix3d m;
    m << f2 + m2 + r2, f2 * kAf - m2 * kBm - r2 * kBr, 0,                                     //
        f2 * kAf - m2 * kBm - r2 * kBr, f2 * kAf * kAf + m2 * kBm * kBm + r2 * kBr * kBr, 0,  //
        0, 0, f2 * kLf * kLf + m2 * kLm * kLm + r2 * kLr * kLr;
    return m;
  };
  k = 2.0 * kma / h.c;
  c = 2.0 * h.r_t * cma(h.st) + 2.0 * h.r_b * cma(h.sb) + 2.0 * h.r_a * kma;
}

// K_H(s) of the two lumped circuits, corners [fl, fr, ml, mr, rl, rr].
Eigen::MatrixXcd lumped_kh(const HisData& h, cplx s) {
  // Port k of a circuit: (corner, chamber area with sign, valve).
  struct Port {
    int corner;
    double a, r;
  };
  const auto circuit = [&](int left, int right) {
    // Left tops and right bottoms of each axle (circuit I: left = 0).
    std::vector<Port> p;
    for (int i = 0; i < 3; ++i) {
      p.push_back({2 * i + left, h.st[i], h.r_t});
      p.push_back({2 * i + right, -h.sb[i], h.r_b});
    }
    return p;
  };
  const cplx z_a = h.r_a + 1.0 / (s * h.c);
  Eigen::MatrixXcd kh = Eigen::MatrixXcd::Zero(6, 6);
  for (const auto& ports : {circuit(0, 1), circuit(1, 0)}) {
    Eigen::MatrixXcd b = Eigen::MatrixXcd::Zero(6, 6);  // port x corner
    Eigen::MatrixXcd z = Eigen::MatrixXcd::Constant(6, 6, z_a);
    for (int k = 0; k < 6; ++k) {
      b(k, ports[k].corner) = ports[k].a;
      z(k, k) += ports[k].r;
    }
    kh += s * b.transpose() * z * b;
  }
  return kh;
}

// F_TCM of the paper (modelling-notes 6.10), first four rows.
Eigen::MatrixXd f_tcm4() {
  const double l[6] = {kLf, kLf, kLm, kLm, kLr, kLr};
  Eigen::MatrixXd f(4, 6);
  f << 1, 1, 1, 1, 1, 1,                      //
      kAf, kAf, -kB, -kB, -kB, -kB,           //
      l[0], -l[1], l[2], -l[3], l[4], -l[5],  //
      l[0] * kAf, -l[1] * kAf, -l[2] * kB, l[3] * kB, -l[4] * kB, l[5] * kB;
  return f;
}

double rel(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

// Largest |entry| of the bounce/pitch - roll/warp coupling blocks over the
// smallest nonzero diagonal entry.
double coupling(const Eigen::MatrixXd& m) {
  double off = 0, diag = m.cwiseAbs().maxCoeff();
  for (int i = 0; i < m.rows(); ++i) {
    if (std::abs(m(i, i)) > 1e-12 * m.cwiseAbs().maxCoeff()) diag = std::min(diag, std::abs(m(i, i)));
    for (int j = 0; j < m.cols(); ++j)
      if ((i < 2) != (j < 2)) off = std::max(off, std::abs(m(i, j)));
  }
  return off / diag;
}

TEST(Stiffness, IncompressibleLimitEqualsEq10And11WrittenOut) {
  for (double r_a : {0.0, 1.6e9}) {
    System sys = his();
    sys.set("R_A", r_a);
    const HisData h = his_data(sys);
    Eigen::Matrix3d k_ref, c_ref;
    eq10_11(h, k_ref, c_ref);
    const SystemModel model = limit_model(sys);
    const auto res = added_mode_stiffness(model, kLimitFreqs);
    ASSERT_EQ(res.size(), kLimitFreqs.size());
    double worst_roll = 0, worst_k = 0, worst_c = 0, worst_ws = 0;
    for (const auto& r : res) {
      // Roll: 2 (sum S~ l)^2 / C.
      const double k_roll = 2.0 * std::pow(roll_term(h), 2) / h.c;
      worst_roll = std::max(worst_roll, std::abs(r.body_stiffness(2, 2) - k_roll) / k_roll);
      worst_k = std::max(worst_k, rel(r.body_stiffness, k_ref));
      worst_c = std::max(worst_c, rel(r.body_damping, c_ref));
      // Every damping entry, including the small ones, to 1e-9 of itself.
      for (int i = 0; i < 3; ++i)
        EXPECT_LT(std::abs(r.body_damping(i, i) - c_ref(i, i)) / c_ref(i, i), 1e-9) << i << " R_A " << r_a;
      // Wheel stations: F_TCM K_H F_TCM^T of the lumped circuits.
      ASSERT_TRUE(r.has_wheel_stations);
      const Eigen::MatrixXcd kh = lumped_kh(h, cplx(0.0, 2.0 * M_PI * r.frequency_hz));
      const Eigen::MatrixXcd kw = f_tcm4().cast<cplx>() * kh * f_tcm4().transpose().cast<cplx>();
      const double w = 2.0 * M_PI * r.frequency_hz;
      worst_ws = std::max(worst_ws, rel(r.wheel_station_stiffness, kw.real()));
      worst_ws = std::max(worst_ws, rel(r.wheel_station_damping, kw.imag() / w));
    }
    EXPECT_LT(worst_roll, 1e-9) << "R_A " << r_a;
    EXPECT_LT(worst_k, 1e-9) << "R_A " << r_a;
    EXPECT_LT(worst_c, 1e-9) << "R_A " << r_a;
    EXPECT_LT(worst_ws, 1e-9) << "R_A " << r_a;
    std::printf("[ measured ] R_A = %g: K_roll %.2e, K_B %.2e, C_B %.2e, wheel stations %.2e (relative)\n",
                r_a, worst_roll, worst_k, worst_c, worst_ws);
  }
}

TEST(Stiffness, RoleOfTheRollDamperValve) {
  // R_A adds 2 R_A K_MA to the damping and nothing to the stiffness.
  System sys = his();
  const auto k0 = added_mode_stiffness(limit_model(sys), {1.0})[0];
  sys.set("R_A", 1.6e9);
  const HisData h = his_data(sys);
  const auto k1 = added_mode_stiffness(limit_model(sys), {1.0})[0];
  EXPECT_LT(rel(k1.body_stiffness, k0.body_stiffness), 1e-12);
  const double added_roll = k1.body_damping(2, 2) - k0.body_damping(2, 2);
  const double expected = 2.0 * 1.6e9 * std::pow(roll_term(h), 2);
  EXPECT_LT(std::abs(added_roll - expected) / expected, 1e-9);
}

// Unit bounce velocity (body up, axles held): each chamber injects
// q = -S_top (top) or +S_bottom (bottom) into its circuit. The circuit is a
// tree, so with no net injection (sum S^ = 0) the line flows follow from
// continuity alone; their kinetic energy gives the fluid mass
//   m_fluid = sum_circuits sum_lines (rho l / A) q_line^2.
// The direction damper valves in front of compressible chambers (C_k =
// V_dead/beta) remove sum R_k^2 C_k q_k^2 (the real part of s R/(1 + s R C)),
// and the accumulator adds X^2/C_acc, X = sum_k R_k C_k q_k (the chambers'
// compression flows, supplied by the accumulator). With lossless lines:
//   K_bounce -> -omega^2 (m_fluid - sum R_k^2 C_k q_k^2 + sum_c X_c^2/C_acc).
struct BounceInertia {
  double m_fluid = 0, valve_term = 0, acc_term = 0;
};

BounceInertia bounce_inertia(const System& sys) {
  const HisData h = his_data(sys);
  const Fluid fl = sys.netlist()->fluid();
  const auto area = [](double d) { return M_PI * d * d / 4; };
  const double dm = param(sys, "D_main"), db = param(sys, "D_branch");
  const double sh_f = h.sb[0] - h.st[0];
  struct Line {
    double length, diameter, q;
  };
  const Line lines[] = {{param(sys, "L_front_cross"), dm, h.st[0]},    // st7-A: the front top chamber's flow
                        {param(sys, "L_front_cross"), dm, h.sb[0]},    // A-st10: the front bottom chamber's
                        {param(sys, "L_A_B"), dm, sh_f},               // A-B: the front pair's net
                        {param(sys, "L_B_C"), dm, sh_f},               // B-C (no accumulator flow)
                        {param(sys, "L_branch"), db, h.st[1]},         // st20-D
                        {param(sys, "L_branch"), db, h.st[2]},         // st22-D
                        {param(sys, "L_D_C"), dm, h.st[1] + h.st[2]},  // D-C
                        {param(sys, "L_C_E"), dm, h.sb[1] + h.sb[2]},  // C-E (= S^_f - S_mT - S_rT)
                        {param(sys, "L_branch"), db, h.sb[1]},         // E-st26
                        {param(sys, "L_branch"), db, h.sb[2]},         // E-st28
                        {param(sys, "L_acc"), dm, 0.0}};               // st14-accumulator
  BounceInertia b;
  for (const Line& l : lines) b.m_fluid += 2.0 * fl.density * l.length / area(l.diameter) * l.q * l.q;
  const double c_f = param(sys, "V_dead_f") / fl.bulk_modulus, c_r = param(sys, "V_dead_r") / fl.bulk_modulus;
  // Per circuit: (q, R, C) of its six ports.
  const double ports[6][3] = {{-h.st[0], h.r_t, c_f}, {h.sb[0], h.r_b, c_f},  {-h.st[1], h.r_t, c_r},
                              {h.sb[1], h.r_b, c_r},  {-h.st[2], h.r_t, c_r}, {h.sb[2], h.r_b, c_r}};
  double x = 0;
  for (const auto& p : ports) {
    b.valve_term += 2.0 * p[1] * p[1] * p[2] * p[0] * p[0];
    x += p[1] * p[2] * p[0];
  }
  b.acc_term = 2.0 * x * x / h.c;
  return b;
}

// The shipped netlist with lossless lines (friction "lossless").
std::string lossless_lines_system() {
  return his_variant_system("his_lossless_lines", [](nlohmann::json& nl) {
    for (auto& c : nl["subcircuits"]["his_circuit"]["components"])
      if (c["type"] == "Pipe") c["params"]["friction"] = "lossless";
  });
}

TEST(Stiffness, ZeroSumOfAreaDifferencesGivesNoAddedBounceStiffness) {
  const System sys = his();
  const HisData h = his_data(sys);
  // The shipped rods: rod_f = sqrt(2) rod_r to 7 digits, so |sum S^| ~ 2e-7 S_fT.
  EXPECT_LT(std::abs(sum_s_hat(h)), 1e-6 * h.st[0]);

  // Lumped incompressible limit: bounce stiffness 2 (sum S^)^2 / C ~ 3e-15 of
  // the roll term, i.e. zero to rounding.
  for (const auto& r : added_mode_stiffness(limit_model(sys), kLimitFreqs)) {
    EXPECT_LT(std::abs(r.body_stiffness(0, 0)), 1e-12 * r.body_stiffness(2, 2)) << r.frequency_hz;
    EXPECT_LT(std::abs(r.wheel_station_stiffness(0, 0)), 1e-12 * r.wheel_station_stiffness(2, 2));
  }

  // Full model (distributed lines with friction, compressible chambers and
  // lines). No net volume enters a circuit in bounce, so there is no static
  // stiffness; but the bounce flows between the branches of each circuit
  // carry fluid mass: K_bounce = -omega^2 m_eff + O(omega^4), with m_eff of
  // a few hundred kg (bounce_inertia; FullModelBounceIsTheInertiaOfTheBounceFlows).
  // At 0.05 Hz that is ~2e-5 of the roll term: physics, not error. So the
  // tolerance at 0.05 Hz is the fluid-inertia bound omega^2 m_fluid (~5e-5 of
  // K_roll), and the static part, extrapolated from 0.05 and 0.1 Hz
  // (Richardson, omega^2 law), must vanish to 1e-6 of the roll term.
  const SystemModel full = sys.build(default_registry());
  const auto low = added_mode_stiffness(full, {0.05, 0.1});
  const double k_roll = low[0].body_stiffness(2, 2);
  const double ratio = std::abs(low[0].body_stiffness(0, 0)) / k_roll;
  const double w = 2.0 * M_PI * 0.05;
  const double bound = w * w * bounce_inertia(sys).m_fluid / k_roll;
  const double k_static = (4.0 * low[0].body_stiffness(0, 0) - low[1].body_stiffness(0, 0)) / 3.0;
  std::printf(
      "[ measured ] full model at 0.05 Hz: K_bounce/K_roll = %.3e (bound omega^2 m_fluid/K_roll = %.3e); "
      "static part %.3e of K_roll\n",
      ratio, bound, std::abs(k_static) / k_roll);
  EXPECT_LT(ratio, bound);
  EXPECT_LT(low[0].body_stiffness(0, 0), 0.0);  // mass-like
  EXPECT_LT(std::abs(k_static), 1e-6 * k_roll);
  EXPECT_NEAR(low[1].body_stiffness(0, 0) / low[0].body_stiffness(0, 0), 4.0, 1e-3);
}

TEST(Stiffness, FullModelBounceIsTheInertiaOfTheBounceFlows) {
  const double f = 0.02, w = 2.0 * M_PI * f;
  const System shipped = his();
  const BounceInertia b = bounce_inertia(shipped);
  // Lossless build (no valves, no friction): only the fluid mass.
  BuildOptions lossless;
  lossless.lossless = true;
  const double m_lossless =
      -added_mode_stiffness(shipped.build(default_registry(), lossless), {f})[0].body_stiffness(0, 0) /
      (w * w);
  EXPECT_LT(std::abs(m_lossless / b.m_fluid - 1), 1e-5) << m_lossless << " vs " << b.m_fluid;

  // Valves and compressible chambers, lossless lines.
  const System lines = System::load(lossless_lines_system());
  const double m_valves =
      -added_mode_stiffness(lines.build(default_registry()), {f})[0].body_stiffness(0, 0) / (w * w);
  const double m_ref = b.m_fluid - b.valve_term + b.acc_term;
  EXPECT_LT(std::abs(m_valves / m_ref - 1), 1e-4) << m_valves << " vs " << m_ref;

  // The shipped lines add friction cross terms (R_line R_valve C_k, of
  // relative order R_line / R_valve ~ 1e-2); 3 % covers them.
  const double m_full =
      -added_mode_stiffness(shipped.build(default_registry()), {f})[0].body_stiffness(0, 0) / (w * w);
  EXPECT_LT(std::abs(m_full / m_ref - 1), 0.03) << m_full << " vs " << m_ref;
  std::printf(
      "[ measured ] bounce fluid mass: lossless %.4f vs %.4f kg; valves %.4f vs %.4f kg; shipped %.4f kg "
      "(valve term %.2f, accumulator term %.3f kg)\n",
      m_lossless, b.m_fluid, m_valves, m_ref, m_full, b.valve_term, b.acc_term);
}

TEST(Stiffness, SymmetricCircuitsDoNotCoupleBouncePitchWithRollWarp) {
  const System sys = his();
  for (const SystemModel& m : {limit_model(sys), sys.build(default_registry())}) {
    for (const auto& r : added_mode_stiffness(m, {0.5, 1.0, 2.735, 8.0})) {
      EXPECT_LT(coupling(r.body_stiffness), 1e-9) << r.frequency_hz;
      EXPECT_LT(coupling(r.body_damping), 1e-9) << r.frequency_hz;
      EXPECT_LT(coupling(r.wheel_station_stiffness), 1e-9) << r.frequency_hz;
      EXPECT_LT(coupling(r.wheel_station_damping), 1e-9) << r.frequency_hz;
      // The roll term is present, in both views (the full model's turns
      // negative above the line-inertia resonance near 4 Hz).
      if (r.frequency_hz < 3.0) {
        EXPECT_GT(r.body_stiffness(2, 2), 0.0);
        EXPECT_GT(r.wheel_station_stiffness(2, 2), 0.0);
      }
    }
  }
}

TEST(Stiffness, NumericLimitMatchesPaperClosedForm) {
  for (double r_a : {0.0, 1.6e9}) {
    System sys = his();
    sys.set("R_A", r_a);
    const SystemModel model = limit_model(sys);
    std::string why;
    const auto cf = paper_closed_form(model, *sys.netlist(), &why);
    ASSERT_TRUE(cf.has_value()) << why;
    const HisData h = his_data(sys);
    EXPECT_LT(std::abs(cf->capacity - h.c) / h.c, 1e-14);
    EXPECT_LT(std::abs(cf->roll_term - roll_term(h)) / roll_term(h), 1e-14);
    EXPECT_LT(std::abs(cf->sum_s_hat - sum_s_hat(h)), 1e-15 * h.st[0]);
    const auto r = added_mode_stiffness(model, {1.0})[0];
    EXPECT_LT(rel(r.body_stiffness, cf->stiffness), 1e-9);
    EXPECT_LT(rel(r.body_damping, cf->damping), 1e-9);
    for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(r.body_damping(i, i) / cf->damping(i, i) - 1), 1e-9);
  }
  // A system without wheel stations / HIS pattern: nullopt with a reason.
  const System conv = System::load(source_path("netlists/systems/tri_axle_tucs.json"));
  std::string why;
  EXPECT_FALSE(paper_closed_form(conv.build(default_registry()),
                                 Netlist::parse(R"({"fluid": {"density": 870,
      "kinematic_viscosity": 3.2e-5, "bulk_modulus": 1.1e9}, "components": [{"name": "v", "type": "Valve",
      "ports": {"a": "n", "b": "tank"}, "params": {"loss_coefficient": 1}}]})",
                                                "x.json"),
                                 &why));
  EXPECT_FALSE(why.empty());
}

// Statically (omega -> 0) every pressure of a circuit is one pressure, so the
// volume a body motion pushes into it is shared by the accumulator and the
// compliances of the lines (A l / beta) and chambers (V_dead / beta):
// K_static = 2 K_MA / C_total with C_total = C + C_lines + C_chambers.
double c_total(const System& sys) {
  const HisData h = his_data(sys);
  const Fluid fl = sys.netlist()->fluid();
  const auto area = [](double d) { return M_PI * d * d / 4; };
  const double main_length = 2 * param(sys, "L_front_cross") + param(sys, "L_A_B") + param(sys, "L_B_C") +
                             param(sys, "L_D_C") + param(sys, "L_C_E") + param(sys, "L_acc");
  const double lines =
      (main_length * area(param(sys, "D_main")) + 4 * param(sys, "L_branch") * area(param(sys, "D_branch"))) /
      fl.bulk_modulus;
  const double chambers = (2 * param(sys, "V_dead_f") + 4 * param(sys, "V_dead_r")) / fl.bulk_modulus;
  return h.c + lines + chambers;
}

// Richardson extrapolation to omega = 0 of K(f) = K0 + a f^2 + O(f^4).
Eigen::Matrix3d static_body_stiffness(const SystemModel& m) {
  const auto r = added_mode_stiffness(m, {0.05, 0.1});
  return (4.0 * r[0].body_stiffness - r[1].body_stiffness) / 3.0;
}

TEST(Stiffness, FullModelStaticStiffnessSharesTheVolumeWithLineAndChamberCompliance) {
  const System sys = his();
  const HisData h = his_data(sys);
  Eigen::Matrix3d k_ref, c_ref;
  eq10_11(h, k_ref, c_ref);
  const Eigen::Matrix3d k_static = static_body_stiffness(sys.build(default_registry()));
  const Eigen::Matrix3d expected = k_ref * h.c / c_total(sys);
  const double roll = std::abs(k_static(2, 2) / expected(2, 2) - 1);
  const double pitch = std::abs(k_static(1, 1) / expected(1, 1) - 1);
  std::printf(
      "[ measured ] full model static roll / pitch stiffness vs 2 K_MA/C_total: %.3e / %.3e "
      "(C_total/C - 1 = %.3e)\n",
      roll, pitch, c_total(sys) / h.c - 1);
  EXPECT_LT(roll, 1e-6);
  EXPECT_LT(pitch, 1e-6);
  EXPECT_LT(rel(k_static, expected), 1e-6);
}

TEST(Stiffness, AsymmetricAreasGiveTheBounceStiffnessOfTheirNetVolume) {
  System sys = his();
  sys.set("rod_r", 0.030);  // sum S^ != 0: pi/4 (2 rod_r^2 - rod_f^2) < 0
  const HisData h = his_data(sys);
  const double sh = sum_s_hat(h);
  ASSERT_GT(std::abs(sh), 1e-4);
  const double k_bounce = 2.0 * sh * sh / h.c;
  Eigen::Matrix3d k_ref, c_ref;
  eq10_11(h, k_ref, c_ref);
  for (const auto& r : added_mode_stiffness(limit_model(sys), kLimitFreqs)) {
    EXPECT_LT(std::abs(r.body_stiffness(0, 0) - k_bounce) / k_bounce, 1e-9) << r.frequency_hz;
    EXPECT_LT(rel(r.body_stiffness, k_ref), 1e-9);
    EXPECT_LT(rel(r.body_damping, c_ref), 1e-9);
    // Bounce and pitch now couple (sum S^ (S^_f a_f - S^_m b_m - S^_r b_r) != 0),
    // the circuits stay mirror images: still no coupling to roll.
    EXPECT_GT(std::abs(r.body_stiffness(0, 1)), 1e-3 * r.body_stiffness(0, 0));
    EXPECT_LT(coupling(r.body_stiffness), 1e-9);
    // Wheel-station bounce: the same net volume per unit bounce, 2 (sum S^)^2 / C.
    EXPECT_LT(std::abs(r.wheel_station_stiffness(0, 0) - k_bounce) / k_bounce, 1e-9);
  }
  // Full model: statically 2 (sum S^)^2 / C_total (see c_total).
  const double k_static_ref = 2.0 * sh * sh / c_total(sys);
  const SystemModel model = sys.build(default_registry());
  const auto full = added_mode_stiffness(model, {0.05});
  const double k_static = static_body_stiffness(model)(0, 0);
  std::printf(
      "[ measured ] asymmetric areas, full model: K_bounce(0.05 Hz) / (2 (sum S^)^2/C) - 1 = %.3e; static "
      "K_bounce / (2 (sum S^)^2/C_total) - 1 = %.3e\n",
      full[0].body_stiffness(0, 0) / k_bounce - 1, k_static / k_static_ref - 1);
  EXPECT_LT(std::abs(k_static / k_static_ref - 1), 1e-6);
  EXPECT_NEAR(full[0].body_stiffness(0, 0) / k_bounce, 1.0, 0.05);
}

}  // namespace
}  // namespace hydronet::test
