// Vehicle + network coupling. Oracles: the reduced (K_H Schur complement) and
// monolithic (one sparse system, KLU and dense LU) forms must agree; Maxwell-
// Betti reciprocity K_H = K_H^T; closed-volume cylinders are springs
// k = beta (S_t^2/V_t + S_b^2/V_b) between the strut points (FRF and modes);
// the wheel-station transform conserves power; a system without a netlist is
// the vehicle's own dense (s^2 M + s C + K) X = K_w + s C_w solve.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <hydronet/components/register.hpp>
#include <hydronet/network/strut_stiffness.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/outputs.hpp>
#include <hydronet/vehicle/system.hpp>
#include <hydronet/vehicle/vehicle.hpp>
#include <hydronet/vehicle/wheel_stations.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using cplx = std::complex<double>;
using nlohmann::json;

const double kFreqsHz[] = {0.3, 1.7, 8.0, 40.0};
const double kBeta = 1.1e9;
const char* kCorners[6] = {"fl", "fr", "ml", "mr", "rl", "rr"};

cplx s_at(double f) { return {0.0, 2.0 * M_PI * f}; }

// Worst column-wise relative difference.
double col_rel(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b) {
  double worst = 0.0;
  for (Eigen::Index c = 0; c < b.cols(); ++c)
    worst = std::max(worst, (a.col(c) - b.col(c)).norm() / b.col(c).norm());
  return worst;
}

SystemModel load_model(const std::string& rel) {
  return System::load(test::source_path(rel)).build(default_registry());
}

// Six closed-volume cylinders for the truck: front rod-down 80/50.9 mm
// areas, middle/rear rod-up 63/36 mm (modelling-notes 2.2), distinct volumes.
struct CylinderData {
  double st, sb, vt, vb;
  double k() const { return kBeta * (st * st / vt + sb * sb / vb); }
};
CylinderData cylinder(int corner) {
  const bool front = corner < 2;
  return {front ? 5.027e-3 : 2.099e-3, front ? 2.992e-3 : 3.117e-3, 4e-4 + 0.5e-4 * corner,
          7e-4 - 0.4e-4 * corner};
}

// The truck vehicle file as JSON; with struts_on_beams the four bogie struts
// run from the body to the walking-beam ends (massless DOFs) instead of the axles.
json truck_json(bool struts_on_beams) {
  json v = json::parse(test::slurp(test::source_path("netlists/vehicles/tri_axle_truck.json")));
  if (struts_on_beams)
    for (int c = 2; c < 6; ++c) {
      json& s = v["struts"][c];
      EXPECT_EQ(s["name"], kCorners[c]);
      const bool left = c % 2 == 0, middle = c < 4;
      s["axle_point"] = {{"body", left ? "beam_left" : "beam_right"},
                         {"x", middle ? "$x_pivot + $b_wm" : "$x_pivot - $b_wr"},
                         {"y", left ? "$l_sr" : "-$l_sr"}};
    }
  return v;
}

std::string write_vehicle(const json& v, const std::string& name) {
  return test::write_temp("mech/" + name + ".json", v.dump(1));
}

// The vehicle at vehicle_path with a netlist of six closed cylinders on its struts.
std::string truck_cylinder_system(const std::string& vehicle_path, const std::string& name) {
  json comps = json::array();
  json attach = json::object();
  for (int c = 0; c < 6; ++c) {
    const CylinderData d = cylinder(c);
    const std::string k = kCorners[c];
    comps.push_back({{"name", "cyl_" + k},
                     {"type", "Cylinder"},
                     {"ports", {{"top", k + "_top"}, {"bottom", k + "_bot"}, {"strut", "s_" + k}}},
                     {"params",
                      {{"area_top", d.st},
                       {"area_bottom", d.sb},
                       {"dead_volume_top", d.vt},
                       {"dead_volume_bottom", d.vb}}}});
    attach["s_" + k] = k;
  }
  const json netlist = {
      {"fluid", {{"density", 870.0}, {"kinematic_viscosity", 3.2e-5}, {"bulk_modulus", kBeta}}},
      {"components", comps}};
  const std::string nl_path = test::write_temp("mech/" + name + "_cylinders.json", netlist.dump(1));
  const json sys = {{"vehicle", vehicle_path}, {"netlist", nl_path}, {"attach", attach}};
  return test::write_temp("mech/" + name + "_system.json", sys.dump(1));
}

std::string truck_cylinder_system() {
  return truck_cylinder_system(test::source_path("netlists/vehicles/tri_axle_truck.json"), "truck");
}

// The vehicle with a spring k_i between the body and axle points of strut i.
std::string spring_vehicle(json v, const std::string& name) {
  for (int c = 0; c < 6; ++c) {
    const json& s = v["struts"][c];
    EXPECT_EQ(s["name"], kCorners[c]);
    v["elements"].push_back({{"name", std::string("hyd_spring_") + kCorners[c]},
                             {"type", "spring"},
                             {"a", s["body_point"]},
                             {"b", s["axle_point"]},
                             {"stiffness", cylinder(c).k()}});
  }
  return write_vehicle(v, name);
}

void expect_reduced_equals_monolithic(const SystemModel& sys, const std::string& label) {
  CoupledResponse red(sys);
  MonolithicResponse klu(sys, SolverKind::Klu), dense(sys, SolverKind::Dense);
  Eigen::MatrixXcd xr, xk, xd;
  for (double f : kFreqsHz) {
    red.compute(s_at(f), xr);
    klu.compute(s_at(f), xk);
    dense.compute(s_at(f), xd);
    ASSERT_EQ(xr.rows(), sys.vehicle.num_dofs());
    ASSERT_EQ(xr.cols(), static_cast<Eigen::Index>(sys.vehicle.road_inputs.size()));
    EXPECT_LE(col_rel(xr, xk), 1e-10) << label << " " << f << " Hz (KLU)";
    EXPECT_LE(col_rel(xr, xd), 1e-10) << label << " " << f << " Hz (dense)";
    EXPECT_LE(col_rel(xk, xd), 1e-10) << label << " " << f << " Hz (KLU vs dense)";
  }
}

// Dense oracle: X = (s^2 M + s C + K)^-1 (K_w + s C_w).
Eigen::MatrixXcd dense_frf(const VehicleModel& v, cplx s) {
  const Eigen::MatrixXcd a =
      (s * s) * v.mass.cast<cplx>() + s * v.damping.cast<cplx>() + v.stiffness.cast<cplx>();
  const Eigen::MatrixXcd b = v.road_stiffness.cast<cplx>() + s * v.road_damping.cast<cplx>();
  return a.fullPivLu().solve(b);
}

}  // namespace

TEST(Coupled, ReducedEqualsMonolithicHalfCarHis) {
  expect_reduced_equals_monolithic(load_model("netlists/systems/half_car_his.json"), "half_car_his");
}

TEST(Coupled, ReducedEqualsMonolithicQuarterCarStrut) {
  expect_reduced_equals_monolithic(load_model("netlists/systems/quarter_car_strut.json"),
                                   "quarter_car_strut");
}

TEST(Coupled, ReducedEqualsMonolithicTruckCylinders) {
  const SystemModel sys = System::load(truck_cylinder_system()).build(default_registry());
  ASSERT_EQ(sys.attachments.size(), 6u);
  expect_reduced_equals_monolithic(sys, "truck + 6 cylinders");
}

// Maxwell-Betti: the strut dynamic stiffness of a passive reciprocal network
// is symmetric; the HIS couples the two struts (off-diagonal non-zero).
TEST(Coupled, HalfCarHisReciprocity) {
  const SystemModel sys = load_model("netlists/systems/half_car_his.json");
  CoupledResponse resp(sys);
  Eigen::MatrixXcd x;
  for (double f : kFreqsHz) {
    resp.compute(s_at(f), x);
    const Eigen::MatrixXcd& k = resp.strut_stiffness();
    ASSERT_EQ(k.rows(), 2);
    EXPECT_LE((k - k.transpose()).norm() / k.norm(), 1e-12) << f;
    EXPECT_GT(std::abs(k(0, 1)) / std::abs(k(0, 0)), 1e-3) << f;
    // Passive: the dissipated power Re(v^H K s^-1 ... ) >= 0, i.e. Im(K) is
    // positive semidefinite for s = j omega (damping c = Im K / omega).
    const Eigen::Matrix2cd herm = (k - k.adjoint()) / cplx(0.0, 2.0);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2cd> es(herm);
    EXPECT_GE(es.eigenvalues().minCoeff(), -1e-9 * k.norm()) << f;
  }
}

// Closed-volume cylinders on the truck = springs k = beta (S_t^2/V_t + S_b^2/V_b)
// between the same strut points: FRFs (1e-10) and modes (1e-8), damped and undamped.
TEST(Coupled, ClosedCylindersAreSprings) {
  const System cyl_sys = System::load(truck_cylinder_system());
  const SystemModel cyl = cyl_sys.build(default_registry());
  const SystemModel spr =
      System::load(spring_vehicle(truck_json(false), "truck_springs")).build(default_registry());
  ASSERT_FALSE(spr.has_network());
  ASSERT_EQ(spr.vehicle.num_dofs(), 11);
  CoupledResponse rc(cyl), rs(spr);
  Eigen::MatrixXcd xc, xs;
  for (double f : kFreqsHz) {
    rc.compute(s_at(f), xc);
    rs.compute(s_at(f), xs);
    EXPECT_LE(col_rel(xc, xs), 1e-10) << f;
    EXPECT_LE(col_rel(xs, dense_frf(spr.vehicle, s_at(f))), 1e-10) << f;
    // K_H is diagonal with the closed-form stiffnesses.
    const Eigen::MatrixXcd& k = rc.strut_stiffness();
    for (int i = 0; i < 6; ++i) {
      const int a = cyl.vehicle.strut_index(kCorners[i]);
      int row = -1;
      for (std::size_t j = 0; j < cyl.attachments.size(); ++j)
        if (cyl.attachments[j].strut == a) row = static_cast<int>(j);
      ASSERT_GE(row, 0);
      EXPECT_LE(std::abs(k(row, row) - cylinder(i).k()) / cylinder(i).k(), 1e-12) << i;
    }
  }
  for (bool undamped : {false, true}) {
    ModeOptions opts;
    opts.undamped = undamped;
    const SystemModel cyl_u = cyl_sys.build(default_registry(), undamped);
    const std::vector<Mode> mc = compute_modes(cyl_u, opts);
    const std::vector<Mode> ms = compute_modes(spr, opts);
    ASSERT_EQ(mc.size(), ms.size()) << undamped;
    ASSERT_EQ(ms.size(), 9u);
    for (std::size_t i = 0; i < ms.size(); ++i) {
      EXPECT_LE(std::abs(mc[i].eigenvalue - ms[i].eigenvalue) / std::abs(ms[i].eigenvalue), 1e-8)
          << i << (undamped ? " undamped" : " damped");
      EXPECT_EQ(mc[i].dominant_dof, ms[i].dominant_dof) << i;
    }
  }
}

// The same with the bogie struts on the massless walking-beam ends: the network
// then acts on massless DOFs (no static condensation possible in the coupled
// DAE). FRFs (1e-10) and modes (1e-8), damped and undamped, equal the springs.
TEST(Coupled, ClosedCylindersOnMasslessBeamsAreSprings) {
  const json v = truck_json(true);
  const System cyl_sys = System::load(truck_cylinder_system(write_vehicle(v, "truck_beam_struts"), "beam"));
  const SystemModel cyl = cyl_sys.build(default_registry());
  const SystemModel spr = System::load(spring_vehicle(v, "truck_beam_springs")).build(default_registry());
  // The bogie struts do move the beams.
  const int bl = cyl.vehicle.dof_index("beam_pitch_left");
  EXPECT_NE(cyl.vehicle.struts[cyl.vehicle.strut_index("ml")].g[bl], 0.0);
  CoupledResponse rc(cyl), rs(spr);
  MonolithicResponse mono(cyl);
  Eigen::MatrixXcd xc, xs, xm;
  for (double f : kFreqsHz) {
    rc.compute(s_at(f), xc);
    rs.compute(s_at(f), xs);
    mono.compute(s_at(f), xm);
    EXPECT_LE(col_rel(xc, xs), 1e-10) << f;
    EXPECT_LE(col_rel(xm, xs), 1e-10) << f;
  }
  for (bool undamped : {false, true}) {
    ModeOptions opts;
    opts.undamped = undamped;
    std::vector<Mode> mc;
    ASSERT_NO_THROW(mc = compute_modes(cyl_sys.build(default_registry(), undamped), opts)) << undamped;
    const std::vector<Mode> ms = compute_modes(spr, opts);
    ASSERT_EQ(mc.size(), ms.size()) << undamped;
    ASSERT_EQ(ms.size(), 9u);
    for (std::size_t i = 0; i < ms.size(); ++i)
      EXPECT_LE(std::abs(mc[i].eigenvalue - ms[i].eigenvalue) / std::abs(ms[i].eigenvalue), 1e-8)
          << i << (undamped ? " undamped" : " damped");
  }
}

// Every coupled eigenvalue lambda (state-space DAE of the lumped network,
// compute_modes) is a root of the reduced dynamic stiffness
//   A(s) = s^2 M + s C + K + G_a^T K_H(s) G_a,  K_H from StrutStiffness on the
// same lumped network: Newton on det A(s) from the reported lambda moves it by
// < 1e-10 relative, and lossless networks give purely imaginary roots.
TEST(Coupled, ModesAreRootsOfTheDynamicStiffness) {
  for (const char* file : {"netlists/systems/half_car_his.json", "netlists/systems/quarter_car_strut.json"})
    for (bool undamped : {true, false}) {
      const SystemModel sys = System::load(test::source_path(file)).build(default_registry(), undamped);
      ModeOptions opts;
      opts.undamped = undamped;
      const std::vector<Mode> modes = compute_modes(sys, opts);
      ASSERT_GE(modes.size(), 2u) << file;
      const VehicleModel& v = sys.vehicle;
      StrutStiffness kh(*sys.lumped_network, sys.strut_nodes());
      Eigen::MatrixXd ga(static_cast<Eigen::Index>(sys.attachments.size()), v.num_dofs());
      for (std::size_t k = 0; k < sys.attachments.size(); ++k)
        ga.row(static_cast<Eigen::Index>(k)) = v.struts[sys.attachments[k].strut].g.transpose();
      const double c_on = undamped ? 0.0 : 1.0;
      Eigen::MatrixXcd k_h;
      auto det = [&](cplx s) {
        kh.compute(s, k_h);
        const Eigen::MatrixXcd a = (s * s) * v.mass.cast<cplx>() + (c_on * s) * v.damping.cast<cplx>() +
                                   v.stiffness.cast<cplx>() +
                                   ga.transpose().cast<cplx>() * k_h * ga.cast<cplx>();
        return a.determinant();
      };
      for (std::size_t i = 0; i < std::min<std::size_t>(modes.size(), 6); ++i) {
        const cplx l0 = modes[i].eigenvalue;
        cplx l = l0;
        for (int it = 0; it < 40; ++it) {
          const cplx h = 1e-7 * std::abs(l);
          const cplx d0 = det(l), step = d0 * h / (det(l + h) - d0);
          l -= step;
          if (std::abs(step) < 1e-15 * std::abs(l)) break;
        }
        EXPECT_LE(std::abs(l - l0) / std::abs(l), 1e-10)
            << file << (undamped ? " undamped " : " damped ") << i;
        if (undamped) {
          EXPECT_LE(std::abs(l.real()) / std::abs(l), 1e-12) << file << " " << i;
          EXPECT_LE(std::abs(modes[i].damping_ratio), 1e-10) << file << " " << i;
        }
      }
    }
}

// Wheel-station transform (modelling-notes 6.10): F_TCM as printed, F^T DV = I,
// and (F_TCM F).(DV_TCM z) = F.z for random F, z; the named outputs use it.
TEST(Coupled, WheelStationEnergyConsistency) {
  const SystemModel sys = load_model("netlists/systems/tri_axle_tucs.json");
  const VehicleModel& v = sys.vehicle;
  const WheelStations& ws = v.wheel_stations;
  ASSERT_TRUE(ws.defined);
  const double a = 3.4, b = 1.3, bwm = 0.675, bwr = 0.675, lf = 0.9, lr = 0.85;
  Eigen::MatrixXd f(6, 6);
  f << 1, 1, 1, 1, 1, 1,                                  //
      a, a, -b, -b, -b, -b,                               //
      lf, -lf, lr, -lr, lr, -lr,                          //
      lf * a, -lf * a, -lr * b, lr * b, -lr * b, lr * b,  //
      0, 0, bwm, 0, -bwr, 0,                              //
      0, 0, 0, bwm, 0, -bwr;
  EXPECT_LE((ws.f_tcm - f).norm() / f.norm(), 1e-15);
  EXPECT_LE((ws.f_tcm.transpose() * ws.dv_tcm - Eigen::MatrixXd::Identity(6, 6)).norm(), 1e-12);
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd force(6), z(6);
    for (int i = 0; i < 6; ++i) {
      force[i] = 1e4 * nd(rng);
      z[i] = 1e-2 * nd(rng);
    }
    const double lhs = (ws.f_tcm * force).dot(ws.dv_tcm * z), rhs = force.dot(z);
    EXPECT_LE(std::abs(lhs - rhs), 1e-12 * force.norm() * z.norm()) << trial;
  }
  // wheel_station_displacement.<mode> = DV_TCM applied to the corner strut deflections.
  const std::vector<OutputDef> outs = standard_outputs(v);
  auto find = [&](const std::string& name) -> const OutputDef& {
    for (const auto& o : outs)
      if (o.name == name) return o;
    ADD_FAILURE() << "no output " << name;
    return outs.front();
  };
  CoupledResponse resp(sys);
  Eigen::MatrixXcd x;
  const cplx s = s_at(1.7);
  resp.compute(s, x);
  Eigen::MatrixXcd sws(6, x.cols());
  for (int c = 0; c < 6; ++c) sws.row(c) = evaluate_output(find(std::string("sws.") + kCorners[c]), s, x);
  const std::vector<std::string>& names = WheelStations::mode_names();
  for (int m = 0; m < 6; ++m) {
    const Eigen::RowVectorXcd h = evaluate_output(find("wheel_station_displacement." + names[m]), s, x);
    const Eigen::RowVectorXcd expected = ws.dv_tcm.row(m).cast<cplx>() * sws;
    EXPECT_LE((h - expected).norm() / sws.norm(), 1e-13) << names[m];
  }
}

// A system without a netlist is the vehicle alone: reduced and monolithic
// responses equal the dense solve; the quarter car also equals Cramer's rule.
TEST(Coupled, ConventionalVehicleEqualsDenseSolve) {
  const SystemModel sys = load_model("netlists/systems/tri_axle_tucs.json");
  ASSERT_FALSE(sys.has_network());
  CoupledResponse red(sys);
  MonolithicResponse mono(sys);
  Eigen::MatrixXcd xr, xm;
  for (double f : kFreqsHz) {
    const Eigen::MatrixXcd ref = dense_frf(sys.vehicle, s_at(f));
    red.compute(s_at(f), xr);
    mono.compute(s_at(f), xm);
    EXPECT_LE(col_rel(xr, ref), 1e-12) << f;
    EXPECT_LE(col_rel(xm, ref), 1e-10) << f;
  }
  // Quarter car (vehicle file used as a system), 2x2 by hand.
  const System qs = System::load(test::source_path("netlists/vehicles/quarter_car.json"));
  const SystemModel q = qs.build(default_registry());
  const ParameterTable& p = qs.vehicle().parameters();
  const double ms = p.at("m_s").value, mu = p.at("m_u").value, ks = p.at("k_s").value, cs = p.at("c_s").value,
               kt = p.at("k_t").value;
  CoupledResponse rq(q);
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    const cplx a11 = ms * s * s + cs * s + ks, a12 = -(cs * s + ks), a22 = mu * s * s + cs * s + ks + kt;
    const cplx det = a11 * a22 - a12 * a12;
    const cplx heave = -a12 * kt / det, hop = a11 * kt / det;
    rq.compute(s, xr);
    EXPECT_LE(std::abs(xr(0, 0) - heave) / std::abs(heave), 1e-12) << f;
    EXPECT_LE(std::abs(xr(1, 0) - hop) / std::abs(hop), 1e-12) << f;
    // Named outputs: strut compression hop - heave, dynamic tyre load
    // k_t (w - hop), heave acceleration s^2 heave.
    const cplx expected[3] = {hop - heave, kt * (1.0 - hop), s * s * heave};
    const char* names[3] = {"sws.s", "tyre_force.tyre", "heave_acceleration"};
    const std::vector<OutputDef> outs = standard_outputs(q.vehicle);
    for (int o = 0; o < 3; ++o) {
      const OutputDef* def = nullptr;
      for (const auto& d : outs)
        if (d.name == names[o]) def = &d;
      ASSERT_NE(def, nullptr) << names[o];
      EXPECT_LE(std::abs(evaluate_output(*def, s, xr)[0] - expected[o]) / std::abs(expected[o]), 1e-12)
          << names[o] << " " << f;
    }
  }
}

// The reduced solve assembles A = s^2 M + s C + K + G_a^T K_H G_a in real
// arithmetic over G_a's non-zeros and factorises it without PartialPivLU's
// unused L1 norm: the same bits as the dense expression solved by
// PartialPivLU (any change of the sum's order or of the LU would show here).
TEST(Coupled, ReducedSolveIsBitwiseTheDenseExpression) {
  const SystemModel sys = load_model("netlists/systems/tri_axle_his.json");
  ASSERT_EQ(sys.attachments.size(), 6u);
  const VehicleModel& v = sys.vehicle;
  Eigen::MatrixXd ga(6, v.num_dofs());
  for (int k = 0; k < 6; ++k) ga.row(k) = v.struts.at(sys.attachments[k].strut).g.transpose();
  CoupledResponse red(sys);
  Eigen::MatrixXcd x;
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    red.compute(s, x);
    const Eigen::MatrixXcd& kh = red.strut_stiffness();
    Eigen::MatrixXcd a =
        (s * s) * v.mass.cast<cplx>() + s * v.damping.cast<cplx>() + v.stiffness.cast<cplx>();
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j < 6; ++j)
        for (Eigen::Index p = 0; p < ga.cols(); ++p)
          for (Eigen::Index q = 0; q < ga.cols(); ++q)
            if (ga(i, p) != 0.0 && ga(j, q) != 0.0) a(p, q) += ga(i, p) * kh(i, j) * ga(j, q);
    const Eigen::MatrixXcd b = v.road_stiffness.cast<cplx>() + s * v.road_damping.cast<cplx>();
    const Eigen::MatrixXcd ref = a.partialPivLu().solve(b);
    ASSERT_EQ(x.rows(), ref.rows());
    ASSERT_EQ(x.cols(), ref.cols());
    for (Eigen::Index e = 0; e < ref.size(); ++e) {
      EXPECT_EQ(x.data()[e].real(), ref.data()[e].real()) << f << " Hz, entry " << e;
      EXPECT_EQ(x.data()[e].imag(), ref.data()[e].imag()) << f << " Hz, entry " << e;
    }
  }
}

}  // namespace hydronet
