// Vehicle models. Oracles: the quarter-car closed form (modelling-notes 6.8)
// and its characteristic polynomial; the truck's matrices assembled here by
// hand from its geometry; its undamped modes from a static condensation of
// the massless beams plus Eigen's generalised symmetric eigensolver; the
// left/right mirror symmetry; the massless-beam limit of small beam inertia;
// the paper's body roll frequency 1.687 Hz (Ding et al. 2016).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/system.hpp>
#include <hydronet/vehicle/vehicle.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using cplx = std::complex<double>;
using Eigen::MatrixXd;
using Eigen::VectorXd;

const char* kTruck = "netlists/vehicles/tri_axle_truck.json";
const char* kQuarter = "netlists/vehicles/quarter_car.json";

double param(const Vehicle& v, const std::string& name) { return v.parameters().at(name).value; }
// A parameter the file may not define (tyre damping), else `fallback`.
double param_or(const Vehicle& v, const std::string& name, double fallback) {
  return v.parameters().count(name) ? v.parameters().at(name).value : fallback;
}

double rel_diff(const MatrixXd& a, const MatrixXd& b) { return (a - b).norm() / std::max(b.norm(), 1e-300); }

// Hand-assembled truck (DOF order heave, pitch, roll, hop_fl, hop_fr, hop_ml,
// hop_mr, hop_rl, hop_rr, beam_pitch_left, beam_pitch_right).
struct Truck {
  MatrixXd m, c, k, kw, cw, g;  // g: strut rows fl, fr, ml, mr, rl, rr
};

Truck hand_truck(const Vehicle& veh) {
  auto p = [&](const char* n) { return param(veh, n); };
  const int n = 11;
  auto e = [&](int i) {
    VectorXd v = VectorXd::Zero(n);
    v[i] = 1.0;
    return v;
  };
  // z of a body point: z + x theta + y phi (reference point at the CG).
  auto body = [&](double x, double y) -> VectorXd { return e(0) + x * e(1) + y * e(2); };
  // z at lateral position y of an axle with hops (l, r) at +-half_track.
  auto axle = [&](int l, int r, double half_track, double y) -> VectorXd {
    return 0.5 * (e(l) + e(r)) + y * (e(l) - e(r)) / (2.0 * half_track);
  };
  // z at x on a walking beam pivoted on the body at (x_pivot, y).
  auto beam = [&](int dof, double y, double x) -> VectorXd {
    return body(p("x_pivot"), y) + (x - p("x_pivot")) * e(dof);
  };
  Truck t;
  t.m = MatrixXd::Zero(n, n);
  t.c = MatrixXd::Zero(n, n);
  t.k = MatrixXd::Zero(n, n);
  t.kw = MatrixXd::Zero(n, 6);
  t.cw = MatrixXd::Zero(n, 6);
  t.g = MatrixXd::Zero(6, n);
  t.m(0, 0) = p("m_s");
  t.m(1, 1) = p("I_P");
  t.m(2, 2) = p("I_R");
  const double ltf = p("l_tf"), ltr = p("l_tr");
  const int hops[3][2] = {{3, 4}, {5, 6}, {7, 8}};
  const double half[3] = {ltf, ltr, ltr};
  const double mass[3] = {p("m_uf"), p("m_um"), p("m_ur")};
  const double roll_i[3] = {p("I_fR"), p("I_mR"), p("I_rR")};
  for (int a = 0; a < 3; ++a) {
    const VectorXd h = 0.5 * (e(hops[a][0]) + e(hops[a][1]));
    const VectorXd r = (e(hops[a][0]) - e(hops[a][1])) / (2.0 * half[a]);
    t.m += mass[a] * h * h.transpose() + roll_i[a] * r * r.transpose();
  }
  t.m(9, 9) = p("J_beam");
  t.m(10, 10) = p("J_beam");
  auto add = [&](MatrixXd& mat, double coeff, const VectorXd& g) { mat += coeff * g * g.transpose(); };
  // Front springs and dampers at the wheel stations.
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? ltf : -ltf;
    const VectorXd g = body(p("x_f"), y) - axle(3, 4, ltf, y);
    add(t.k, p("k_sf"), g);
    add(t.c, p("c_sf"), g);
  }
  // Bogie springs and dampers between beam ends and axles.
  for (int side = 0; side < 2; ++side) {
    const double y = side == 0 ? ltr : -ltr;
    const int dof = side == 0 ? 9 : 10;
    const VectorXd gm = beam(dof, y, p("x_pivot") + p("b_wm")) - axle(5, 6, ltr, y);
    const VectorXd gr = beam(dof, y, p("x_pivot") - p("b_wr")) - axle(7, 8, ltr, y);
    for (const VectorXd* g : {&gm, &gr}) {
      add(t.k, p("k_sb"), *g);
      add(t.c, p("c_sb"), *g);
    }
  }
  // Tyres under the wheel stations: road column i pushes hop i.
  const double kt[6] = {p("k_tf"), p("k_tf"), p("k_tr"), p("k_tr"), p("k_tr"), p("k_tr")};
  const double ctf = param_or(veh, "c_tf", 0.0), ctr = param_or(veh, "c_tr", 0.0);
  const double ct[6] = {ctf, ctf, ctr, ctr, ctr, ctr};
  for (int i = 0; i < 6; ++i) {
    add(t.k, kt[i], e(3 + i));
    add(t.c, ct[i], e(3 + i));
    t.kw(3 + i, i) = kt[i];
    t.cw(3 + i, i) = ct[i];
  }
  // Struts: axle point minus body point.
  const double xs[3] = {p("x_f"), p("x_pivot") + p("b_wm"), p("x_pivot") - p("b_wr")};
  const double ls[3] = {p("l_sf"), p("l_sr"), p("l_sr")};
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side < 2; ++side) {
      const double y = side == 0 ? ls[a] : -ls[a];
      t.g.row(2 * a + side) = (axle(hops[a][0], hops[a][1], half[a], y) - body(xs[a], y)).transpose();
    }
  return t;
}

// Undamped natural frequencies [Hz], massless DOFs condensed statically.
std::vector<double> condensed_frequencies(const MatrixXd& m, const MatrixXd& k,
                                          const std::vector<int>& massless) {
  const int n = static_cast<int>(m.rows());
  std::vector<int> keep;
  for (int i = 0; i < n; ++i)
    if (std::find(massless.begin(), massless.end(), i) == massless.end()) keep.push_back(i);
  auto sub = [](const MatrixXd& a, const std::vector<int>& r, const std::vector<int>& c) {
    MatrixXd out(r.size(), c.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      for (std::size_t j = 0; j < c.size(); ++j) out(i, j) = a(r[i], c[j]);
    return out;
  };
  MatrixXd kc = sub(k, keep, keep);
  if (!massless.empty())
    kc -= sub(k, keep, massless) * sub(k, massless, massless).ldlt().solve(sub(k, massless, keep));
  kc = 0.5 * (kc + kc.transpose());
  const MatrixXd mc = sub(m, keep, keep);
  Eigen::GeneralizedSelfAdjointEigenSolver<MatrixXd> es(kc, mc);
  EXPECT_EQ(es.info(), Eigen::Success);
  std::vector<double> f;
  for (Eigen::Index i = 0; i < es.eigenvalues().size(); ++i)
    f.push_back(std::sqrt(es.eigenvalues()[i]) / (2.0 * M_PI));
  std::sort(f.begin(), f.end());
  return f;
}

::testing::AssertionResult vehicle_fails_with(const std::string& text, const std::string& message) {
  try {
    Vehicle::parse(text, "bad.json").build();
  } catch (const InputError& e) {
    if (std::string(e.what()).find(message) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "expected\n  " << message << "\ngot\n  " << e.what();
  }
  return ::testing::AssertionFailure() << "no InputError; expected\n  " << message;
}

}  // namespace

// Undamped quarter car: omega^2 = 1/2 [(ks/ms + (ks+kt)/mu) -/+ sqrt(...^2 - 4 ks kt/(ms mu))].
TEST(Vehicle, QuarterCarClosedForm) {
  const Vehicle veh = Vehicle::load(test::source_path(kQuarter));
  const double ms = param(veh, "m_s"), mu = param(veh, "m_u"), ks = param(veh, "k_s"), kt = param(veh, "k_t"),
               cs = param(veh, "c_s");
  const VehicleModel v = veh.build();
  ASSERT_EQ(v.dofs, (std::vector<std::string>{"heave", "hop"}));
  ModeOptions undamped;
  undamped.undamped = true;
  const std::vector<Mode> modes = compute_modes(v, nullptr, {}, undamped);
  ASSERT_EQ(modes.size(), 2u);
  const double b = ks / ms + (ks + kt) / mu;
  const double disc = std::sqrt(b * b - 4.0 * ks * kt / (ms * mu));
  const double w[2] = {std::sqrt(0.5 * (b - disc)), std::sqrt(0.5 * (b + disc))};
  for (int i = 0; i < 2; ++i) {
    const double wi = 2.0 * M_PI * modes[i].frequency_hz;
    EXPECT_LE(std::abs(wi - w[i]) / w[i], 1e-9) << i;
    EXPECT_LE(std::abs(modes[i].damping_ratio), 1e-12) << i;
  }
  EXPECT_EQ(modes[0].dominant_dof, "heave");
  EXPECT_EQ(modes[1].dominant_dof, "hop");
  // Body mode shape: hop/heave = 1 - ms w1^2/ks (from the body's equation).
  EXPECT_LE(std::abs(modes[0].shape[1] - (1.0 - ms * w[0] * w[0] / ks)), 1e-9);

  // Damped: each eigenvalue is a root of
  //   det = (ms l^2 + c l + ks)(mu l^2 + c l + ks + kt) - (c l + ks)^2.
  const std::vector<Mode> damped = compute_modes(v, nullptr, {});
  ASSERT_EQ(damped.size(), 2u);
  for (const Mode& m : damped) {
    const cplx l = m.eigenvalue;
    const cplx a = ms * l * l + cs * l + ks, d = mu * l * l + cs * l + ks + kt, o = cs * l + ks;
    const cplx det = a * d - o * o;
    const double scale = std::abs(a * d) + std::abs(o * o);
    EXPECT_LE(std::abs(det) / scale, 1e-12) << m.frequency_hz;
    EXPECT_GT(m.damping_ratio, 0.0);
  }
}

// The reader's truck: DOF names, M, C, K, K_w and strut rows equal the matrices
// assembled by hand from the geometry of the parameter table.
TEST(Vehicle, TruckMatricesFromGeometry) {
  const Vehicle veh = Vehicle::load(test::source_path(kTruck));
  const VehicleModel v = veh.build();
  ASSERT_EQ(v.dofs,
            (std::vector<std::string>{"heave", "pitch", "roll", "hop_fl", "hop_fr", "hop_ml", "hop_mr",
                                      "hop_rl", "hop_rr", "beam_pitch_left", "beam_pitch_right"}));
  EXPECT_EQ(v.num_dofs(), 11);
  const Truck t = hand_truck(veh);
  EXPECT_LE(rel_diff(v.mass, t.m), 1e-14);
  EXPECT_LE(rel_diff(v.stiffness, t.k), 1e-14);
  EXPECT_LE(rel_diff(v.damping, t.c), 1e-14);
  EXPECT_LE(rel_diff(v.road_stiffness, t.kw), 1e-14);
  EXPECT_LE((v.road_damping - t.cw).norm(), 1e-14 * std::max(1.0, t.cw.norm()));
  EXPECT_LE(rel_diff(v.strut_matrix(), t.g), 1e-14);
  // With tyre damping (when the file has the parameters) C and C_w follow.
  if (veh.parameters().count("c_tf") && veh.parameters().count("c_tr")) {
    Vehicle damped = veh;
    damped.set("c_tf", 1500.0);
    damped.set("c_tr", 2500.0);
    const VehicleModel vd = damped.build();
    const Truck td = hand_truck(damped);
    EXPECT_LE(rel_diff(vd.damping, td.c), 1e-14);
    EXPECT_LE(rel_diff(vd.road_damping, td.cw), 1e-14);
    EXPECT_EQ(td.cw(v.dof_index("hop_rr"), 5), 2500.0);
  }
  ASSERT_EQ(v.struts.size(), 6u);
  const char* names[6] = {"fl", "fr", "ml", "mr", "rl", "rr"};
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(v.struts[i].name, names[i]);
    EXPECT_EQ(v.road_inputs[i].name, names[i]);
  }
}

// M is symmetric positive semidefinite with exactly two massless DOFs (the beams).
TEST(Vehicle, TruckMassMatrix) {
  const VehicleModel v = Vehicle::load(test::source_path(kTruck)).build();
  EXPECT_LE((v.mass - v.mass.transpose()).norm(), 0.0);
  EXPECT_LE((v.stiffness - v.stiffness.transpose()).norm(), 0.0);
  EXPECT_LE((v.damping - v.damping.transpose()).norm(), 0.0);
  Eigen::SelfAdjointEigenSolver<MatrixXd> es(v.mass);
  const VectorXd ev = es.eigenvalues();
  const double tol = 1e-12 * ev.cwiseAbs().maxCoeff();
  int zero = 0;
  for (Eigen::Index i = 0; i < ev.size(); ++i) {
    EXPECT_GE(ev[i], -tol);
    if (std::abs(ev[i]) <= tol) ++zero;
  }
  EXPECT_EQ(zero, 2);
  EXPECT_EQ(v.massless_dofs(),
            (std::vector<int>{v.dof_index("beam_pitch_left"), v.dof_index("beam_pitch_right")}));
  // K is positive definite (the tyres hold every DOF).
  Eigen::LLT<MatrixXd> llt(v.stiffness);
  EXPECT_EQ(llt.info(), Eigen::Success);
}

// Left/right mirror: P swaps left and right DOFs and negates roll, Q swaps the
// road inputs. P^T M P = M, P^T C P = C, P^T K P = K, P^T K_w Q = K_w, and the
// FRF of heave and pitch to an antisymmetric road (w_l = -w_r at every axle)
// vanishes, as does roll under a symmetric road.
TEST(Vehicle, TruckMirrorSymmetry) {
  const SystemModel sys =
      System::load(test::source_path("netlists/systems/tri_axle_tucs.json")).build(default_registry());
  const VehicleModel& v = sys.vehicle;
  const int n = v.num_dofs();
  MatrixXd p = MatrixXd::Zero(n, n);
  auto map = [&](const char* a, const char* b, double sign) { p(v.dof_index(a), v.dof_index(b)) = sign; };
  map("heave", "heave", 1);
  map("pitch", "pitch", 1);
  map("roll", "roll", -1);
  const char* pairs[4][2] = {{"hop_fl", "hop_fr"},
                             {"hop_ml", "hop_mr"},
                             {"hop_rl", "hop_rr"},
                             {"beam_pitch_left", "beam_pitch_right"}};
  for (const auto& pr : pairs) {
    map(pr[0], pr[1], 1);
    map(pr[1], pr[0], 1);
  }
  MatrixXd q = MatrixXd::Zero(6, 6);
  for (int a = 0; a < 3; ++a) {
    q(2 * a, 2 * a + 1) = 1;
    q(2 * a + 1, 2 * a) = 1;
  }
  EXPECT_LE(rel_diff(p.transpose() * v.mass * p, v.mass), 1e-15);
  EXPECT_LE(rel_diff(p.transpose() * v.damping * p, v.damping), 1e-15);
  EXPECT_LE(rel_diff(p.transpose() * v.stiffness * p, v.stiffness), 1e-15);
  EXPECT_LE(rel_diff(p.transpose() * v.road_stiffness * q, v.road_stiffness), 1e-15);
  EXPECT_LE((p.transpose() * v.road_damping * q - v.road_damping).norm(),
            1e-15 * std::max(1.0, v.road_damping.norm()));

  CoupledResponse resp(sys);
  Eigen::MatrixXcd x;
  const int heave = v.dof_index("heave"), pitch = v.dof_index("pitch"), roll = v.dof_index("roll");
  const double amp[3] = {1.0, -0.37, 0.81};  // different per axle
  Eigen::VectorXcd anti(6), sym(6);
  for (int a = 0; a < 3; ++a) {
    anti[2 * a] = amp[a];
    anti[2 * a + 1] = -amp[a];
    sym[2 * a] = sym[2 * a + 1] = amp[a];
  }
  for (double f : {0.3, 1.7, 8.0, 40.0}) {
    resp.compute(cplx(0.0, 2.0 * M_PI * f), x);
    const Eigen::VectorXcd ya = x * anti, ys = x * sym;
    const double scale_a = ya.norm(), scale_s = ys.norm();
    ASSERT_GT(scale_a, 0.0);
    EXPECT_LE(std::abs(ya[heave]) / scale_a, 1e-12) << f;
    EXPECT_LE(std::abs(ya[pitch]) / scale_a, 1e-12) << f;
    EXPECT_GT(std::abs(ya[roll]) / scale_a, 1e-6) << f;
    EXPECT_LE(std::abs(ys[roll]) / scale_s, 1e-12) << f;
    EXPECT_GT(std::abs(ys[heave]) / scale_s, 1e-6) << f;
  }
}

// Undamped truck modes = static condensation of the beams (from the hand-built
// K and M) + the generalised symmetric eigenproblem; the body roll mode within
// 2 % of the paper's 1.687 Hz.
TEST(Vehicle, TruckUndampedModesIndependent) {
  const Vehicle veh = Vehicle::load(test::source_path(kTruck));
  const VehicleModel v = veh.build();
  const Truck t = hand_truck(veh);
  const std::vector<double> expected = condensed_frequencies(t.m, t.k, {9, 10});
  ModeOptions undamped;
  undamped.undamped = true;
  const std::vector<Mode> modes = compute_modes(v, nullptr, {}, undamped);
  ASSERT_EQ(modes.size(), expected.size());
  ASSERT_EQ(modes.size(), 9u);
  for (std::size_t i = 0; i < modes.size(); ++i) {
    EXPECT_LE(std::abs(modes[i].frequency_hz - expected[i]) / expected[i], 1e-8) << i;
    EXPECT_LE(std::abs(modes[i].damping_ratio), 1e-10) << i;
  }
  int roll_modes = 0;
  for (const Mode& m : modes)
    if (m.dominant_dof == "roll") {
      ++roll_modes;
      EXPECT_LE(std::abs(m.frequency_hz - 1.687) / 1.687, 0.02) << m.frequency_hz;
      // Beams follow the static condensation: x_b = -K_bb^-1 K_b. x.
      const int bl = v.dof_index("beam_pitch_left");
      cplx acc = 0.0;
      for (int j = 0; j < v.num_dofs(); ++j)
        if (j != bl) acc += v.stiffness(bl, j) * m.shape[j];
      EXPECT_LE(std::abs(m.shape[bl] + acc / v.stiffness(bl, bl)), 1e-9);
    }
  EXPECT_EQ(roll_modes, 1);
}

// Small beam inertia J -> 0 approaches the massless result (undamped and
// damped): the matched modes' eigenvalues converge, < 1e-4 relative at J = 1e-4.
TEST(Vehicle, TruckSmallBeamInertiaLimit) {
  for (bool undamped : {true, false}) {
    ModeOptions opts;
    opts.undamped = undamped;
    const std::vector<Mode> ref =
        compute_modes(Vehicle::load(test::source_path(kTruck)).build(), nullptr, {}, opts);
    ASSERT_EQ(ref.size(), 9u);
    double previous = 1.0;
    for (double j : {1e-2, 1e-3, 1e-4}) {
      Vehicle veh = Vehicle::load(test::source_path(kTruck));
      veh.set("J_beam", j);
      const VehicleModel v = veh.build();
      EXPECT_TRUE(v.massless_dofs().empty());
      const std::vector<Mode> modes = compute_modes(v, nullptr, {}, opts);
      ASSERT_GE(modes.size(), ref.size());
      double worst = 0.0;
      for (const Mode& r : ref) {
        double best = 1e300;
        for (const Mode& m : modes)
          best = std::min(best, std::abs(m.eigenvalue - r.eigenvalue) / std::abs(r.eigenvalue));
        worst = std::max(worst, best);
      }
      EXPECT_LT(worst, previous) << "J = " << j << (undamped ? " undamped" : " damped");
      previous = worst;
      if (j == 1e-4) {
        EXPECT_LT(worst, 1e-4) << (undamped ? "undamped" : "damped");
      }
    }
  }
}

// Without tyre damping the truck has two undamped "tandem see-saw" modes: the
// middle and rear axles move in anti-phase and the massless beams follow, so no
// suspension damper deflects (C x = 0). Tyre damping damps them.
TEST(Vehicle, TruckTandemSeeSawModes) {
  Vehicle veh = Vehicle::load(test::source_path(kTruck));
  const bool has_tyre_damping = veh.parameters().count("c_tf") && veh.parameters().count("c_tr");
  if (has_tyre_damping) {
    veh.set("c_tf", 0.0);
    veh.set("c_tr", 0.0);
  }
  const VehicleModel v = veh.build();
  const std::vector<Mode> modes = compute_modes(v, nullptr, {});
  ASSERT_EQ(modes.size(), 9u);
  const double b_wm = param(veh, "b_wm"), b_wr = param(veh, "b_wr");
  int see_saw = 0;
  for (const Mode& m : modes) {
    if (std::abs(m.damping_ratio) > 1e-9) continue;
    ++see_saw;
    Eigen::VectorXcd x(v.num_dofs());
    for (int j = 0; j < v.num_dofs(); ++j) x[j] = m.shape[j];
    EXPECT_LE((v.damping.cast<cplx>() * x).norm() / (v.damping.norm() * x.norm()), 1e-7) << m.frequency_hz;
    // Beam angle = (hop_m - hop_r)/(b_wm + b_wr) on each side, body still.
    const cplx left = (x[v.dof_index("hop_ml")] - x[v.dof_index("hop_rl")]) / (b_wm + b_wr);
    EXPECT_LE(std::abs(x[v.dof_index("beam_pitch_left")] - left), 1e-7 * std::abs(left)) << m.frequency_hz;
    EXPECT_LE(std::abs(x[v.dof_index("heave")]) + std::abs(x[v.dof_index("pitch")]) +
                  std::abs(x[v.dof_index("roll")]),
              1e-9 * x.norm());
  }
  EXPECT_EQ(see_saw, 2);
  // Closed forms with hops +-1 (body and front axle still, beams follow):
  //   heave see-saw (ml = mr = 1, rl = rr = -1): T = (m_um + m_ur) w^2/2, V = 4 k_tr/2;
  //   roll see-saw (ml = rr = 1, mr = rl = -1): axle rolls +-1/l_tr,
  //   T = (I_mR + I_rR)/l_tr^2 w^2/2, V = 4 k_tr/2.
  const double ltr = param(veh, "l_tr"), ktr = param(veh, "k_tr");
  const double w2[2] = {4.0 * ktr / (param(veh, "m_um") + param(veh, "m_ur")),
                        4.0 * ktr * ltr * ltr / (param(veh, "I_mR") + param(veh, "I_rR"))};
  for (double w2k : w2) {
    bool found = false;
    for (const Mode& m : modes)
      found = found || (std::abs(m.damping_ratio) < 1e-9 &&
                        std::abs(std::pow(2.0 * M_PI * m.frequency_hz, 2) - w2k) / w2k < 1e-10);
    EXPECT_TRUE(found) << std::sqrt(w2k) / (2.0 * M_PI) << " Hz";
  }
  if (has_tyre_damping) {
    veh.set("c_tf", 2000.0);
    veh.set("c_tr", 2000.0);
    for (const Mode& m : compute_modes(veh.build(), nullptr, {}))
      EXPECT_GT(m.damping_ratio, 1e-4) << m.frequency_hz;
  }
}

// Kinematics by hand: a rigid body with its reference point off the origin,
// an axle with unequal left/right y, a beam pivoted on the body (its mass moves
// with the pivot), a damper to the ground and a tyre; DOF order
// [z, theta, phi, hl, hr, beta].
TEST(Vehicle, KinematicsByHand) {
  const std::string text = R"({
    "bodies": [
      {"name": "body", "kind": "rigid", "mass": 500, "pitch_inertia": 300, "roll_inertia": 120, "x": 1.0, "y": 0.2,
       "dofs": {"heave": "z", "pitch": "theta", "roll": "phi"}},
      {"name": "axle", "kind": "axle", "mass": 60, "roll_inertia": 9, "left": {"dof": "hl", "y": 0.9},
       "right": {"dof": "hr", "y": -0.6}},
      {"name": "beam", "kind": "beam", "mass": 10, "pitch_inertia": 3, "pivot": {"body": "body", "x": -1.0, "y": 0.2},
       "dof": "beta"}],
    "elements": [
      {"name": "k1", "type": "spring", "a": {"body": "body", "x": 3.0, "y": 0.5}, "b": {"body": "axle", "y": 0.5},
       "stiffness": 1000},
      {"name": "k2", "type": "spring", "a": {"body": "beam", "x": 0.5}, "b": {"body": "axle", "y": -0.6}, "stiffness": 2000},
      {"name": "c1", "type": "damper", "a": {"body": "body", "x": -2.0, "y": -0.4}, "b": {"body": "ground"}, "damping": 70},
      {"name": "t", "type": "tyre", "point": {"body": "axle", "y": 0.9}, "road": "w", "stiffness": 5000, "damping": 11}],
    "road_inputs": [{"name": "w", "x": 0.0, "y": 0.9}],
    "struts": [{"name": "s", "body_point": {"body": "body", "x": 3.0, "y": 0.5}, "axle_point": {"body": "axle", "y": 0.5}}]
  })";
  const VehicleModel v = Vehicle::parse(text, "hand.json").build();
  ASSERT_EQ(v.dofs, (std::vector<std::string>{"z", "theta", "phi", "hl", "hr", "beta"}));
  auto e = [](int i) {
    VectorXd u = VectorXd::Zero(6);
    u[i] = 1.0;
    return u;
  };
  auto body = [&](double x, double y) -> VectorXd { return e(0) + (x - 1.0) * e(1) + (y - 0.2) * e(2); };
  const double l = 0.9, r = -0.6, yc = 0.5 * (l + r);
  auto axle = [&](double y) -> VectorXd { return 0.5 * (e(3) + e(4)) + (y - yc) * (e(3) - e(4)) / (l - r); };
  const VectorXd pivot = body(-1.0, 0.2);
  auto beam = [&](double x) -> VectorXd { return pivot + (x + 1.0) * e(5); };
  MatrixXd m = MatrixXd::Zero(6, 6);
  m(0, 0) = 500;
  m(1, 1) = 300;
  m(2, 2) = 120;
  const VectorXd ah = 0.5 * (e(3) + e(4)), ar = (e(3) - e(4)) / (l - r);
  m += 60 * ah * ah.transpose() + 9 * ar * ar.transpose();
  m += 10 * pivot * pivot.transpose() + 3 * e(5) * e(5).transpose();
  const VectorXd g1 = body(3.0, 0.5) - axle(0.5), g2 = beam(0.5) - axle(-0.6), gc = body(-2.0, -0.4),
                 gt = axle(0.9);
  const MatrixXd k = 1000 * g1 * g1.transpose() + 2000 * g2 * g2.transpose() + 5000 * gt * gt.transpose();
  const MatrixXd c = 70 * gc * gc.transpose() + 11 * gt * gt.transpose();
  EXPECT_LE(rel_diff(v.mass, m), 1e-15);
  EXPECT_LE(rel_diff(v.stiffness, k), 1e-15);
  EXPECT_LE(rel_diff(v.damping, c), 1e-15);
  EXPECT_LE(rel_diff(v.road_stiffness, 5000 * gt), 1e-15);
  EXPECT_LE(rel_diff(v.road_damping, 11 * gt), 1e-15);
  EXPECT_LE((v.struts[0].g - (axle(0.5) - body(3.0, 0.5))).norm(), 1e-15);
  EXPECT_EQ(v.struts[0].x, 3.0);
  EXPECT_EQ(v.struts[0].y, 0.5);
  // The tyre point at the left wheel station is the left hop itself.
  EXPECT_LE((gt - e(3)).norm(), 1e-15);
}

// Vehicle file errors: each bad file gives the expected message.
TEST(Vehicle, FileErrors) {
  auto vehicle = [](const std::string& bodies, const std::string& rest = "") {
    return R"({"bodies":[)" + bodies + "]" + rest + "}";
  };
  const std::string body = R"({"name":"body","kind":"rigid","mass":100,"dofs":{"heave":"z"}})";
  const std::string wheel = R"({"name":"wheel","kind":"wheel","mass":10,"dof":"h"})";
  // Valid baseline.
  EXPECT_NO_THROW(Vehicle::parse(vehicle(body + "," + wheel), "ok.json").build());
  EXPECT_TRUE(vehicle_fails_with(
      vehicle(R"({"name":"body","kind":"rigd","mass":1,"dofs":{"heave":"z"}})"),
      "bad.json: /bodies/0/kind: body 'body': kind = \"rigd\" must be one of: rigid, axle, "
      "wheel, beam"));
  EXPECT_TRUE(vehicle_fails_with(
      vehicle(body + R"(,{"name":"wheel","kind":"wheel","mass":10,"dof":"z"})"),
      "bad.json: /bodies/1/dof: body 'wheel': DOF 'z' is already declared by another body"));
  EXPECT_TRUE(vehicle_fails_with(
      vehicle(
          body + "," + wheel,
          R"(,"elements":[{"name":"k","type":"spring","a":{"body":"bdy"},"b":{"body":"wheel"},"stiffness":1}])"),
      "bad.json: /elements/0/a/body: spring 'k': no body named 'bdy'"));
  EXPECT_TRUE(vehicle_fails_with(
      vehicle(body + "," + wheel,
              R"(,"road_inputs":[{"name":"w","x":0,"y":0}],)"
              R"("elements":[{"name":"t","type":"tyre","point":{"body":"wheel"},"road":"v","stiffness":1}])"),
      "bad.json: /elements/0/road: tyre 't': road = \"v\" names no road input"));
  EXPECT_TRUE(
      vehicle_fails_with(vehicle(body + R"(,{"name":"b","kind":"beam","pitch_inertia":0,"dof":"beta"})"),
                         "bad.json: /bodies/1: body 'b': a beam needs \"pivot\""));
  EXPECT_TRUE(vehicle_fails_with(vehicle(R"({"name":"body","kind":"rigid","mass":-5,"dofs":{"heave":"z"}})"),
                                 "mass = -5 violates 0 <= mass <= 1e+08"));
  EXPECT_TRUE(vehicle_fails_with(vehicle(R"({"name":"body","kind":"rigid","mas":5,"dofs":{"heave":"z"}})"),
                                 "bad.json: /bodies/0/mas: body 'body': unknown key 'mas'"));
  EXPECT_TRUE(vehicle_fails_with(vehicle(body, R"(,"struts":[])"
                                               R"(,"colour":"red")"),
                                 "bad.json: /colour: unknown key 'colour'"));
  EXPECT_TRUE(vehicle_fails_with(
      vehicle(
          R"({"name":"axle","kind":"axle","mass":50,"left":{"dof":"l","y":-0.8},"right":{"dof":"r","y":0.8}})"),
      "bad.json: /bodies/0/left/y: body 'axle': left y = -0.8 must exceed right y = 0.8 (y points left)"));
  EXPECT_TRUE(vehicle_fails_with(
      vehicle(
          R"({"name":"axle","kind":"axle","mass":50,"left":{"dof":"l","y":0.8},"right":{"dof":"r","y":0.8}})"),
      "left y = 0.8 must exceed right y = 0.8"));
  EXPECT_TRUE(vehicle_fails_with(vehicle(body + "," + body), "duplicate body name 'body'"));
  EXPECT_TRUE(vehicle_fails_with(vehicle(R"({"name":"ground","kind":"wheel","mass":1,"dof":"h"})"),
                                 "duplicate body name 'ground' ('ground' is reserved)"));
  EXPECT_TRUE(vehicle_fails_with(
      vehicle(body, R"(,"struts":[{"name":"s","body_point":{"body":"body"},"axle_point":{"body":"body"}}])"),
      "the strut's two points move together"));
  EXPECT_TRUE(
      vehicle_fails_with(vehicle(R"({"name":"w","kind":"wheel","mass":1,"dof":"h","pitch_inertia":3})"),
                         "unknown key 'pitch_inertia'"));
  EXPECT_TRUE(vehicle_fails_with(R"({"bodies":[]})", "bodies must be a non-empty array"));
  EXPECT_TRUE(vehicle_fails_with(
      vehicle(R"({"name":"body","kind":"rigid","mass":"$m_s","dofs":{"heave":"z"}})"), "m_s"));
}

}  // namespace hydronet
