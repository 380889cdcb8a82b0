// Oracles of the nonlinear transient (TransientOptions::model "nonlinear"):
// closed forms of a tank draining through the turbulent Orifice and of the
// adiabatic compression of an Accumulator, the limit of zero amplitude (the
// linear model), the energy balance with the orifice's loss, the laws'
// Jacobians against finite differences of their residuals, and a law's
// failure (the gas fully compressed) ending the run with its samples kept.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <hydronet/analysis/transient.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/system.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

using test::num;

constexpr double kRho = 900.0, kCd = 0.61;

std::string netlist(const std::string& components) {
  return R"({"fluid":{"density":900,"kinematic_viscosity":3.2e-5,"bulk_modulus":1e9},"components":[)" +
         components + "]}";
}

std::map<std::string, std::vector<double>> series(const TransientResult& r) {
  std::map<std::string, std::vector<double>> out;
  for (std::size_t i = 0; i < r.names.size(); ++i) out[r.names[i]] = r.values[i];
  return out;
}

// A Volume V = 1e-3 m^3 (C = V/beta = 1e-12 m^3/Pa) charged to p0 = 1e7 Pa
// drains through an orifice (A = 1e-6 m^2) to tank: C p' = -C_d A sqrt(2 p/rho),
// so sqrt(p) = sqrt(p0) - k t, k = C_d A sqrt(2/rho) / (2 C). The laminar
// region (dp_t = 1e3 Pa) is below p = 1e5 Pa, where the run stops: the law is
// the pure square law all the way, and the closed form exact.
TEST(TransientNonlinear, TankDrainingThroughTheOrificeFollowsTheClosedForm) {
  const double c = 1e-12, area = 1e-6, p0 = 1e7;
  const Network net = test::build_text(netlist(
      R"({"name":"v","type":"Volume","ports":{"a":"n"},"params":{"volume":1e-3}},)"
      R"({"name":"o","type":"Orifice","ports":{"a":"n","b":"tank"},"params":{"area":1e-6,"operating_flow":0,)"
      R"("transition_pressure_drop":1e3}})"));
  const double k = kCd * area * std::sqrt(2.0 / kRho) / (2.0 * c);
  const double t_end = (std::sqrt(p0) - std::sqrt(1e5)) / k;  // p falls to 1e5 Pa
  TransientOptions opt;
  opt.t_end = t_end;
  opt.dt_output = t_end / 200;
  opt.rtol = 1e-10;
  opt.outputs = {"pressure.n", "flow.o.q"};
  // The flow as a first guess of the consistent start (an algebraic state).
  opt.initial = {"pressure.n=" + num(p0), "flow.o.q=" + num(kCd * area * std::sqrt(2 * p0 / kRho))};
  const TransientResult r = transient(net, {}, opt);
  ASSERT_TRUE(r.complete) << r.failure;
  const auto s = series(r);
  double worst = 0;
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    const double root = std::sqrt(p0) - k * r.time[i];
    const double exact = root * root;
    worst = std::max(worst, std::fabs(s.at("pressure.n")[i] - exact) / exact);
    EXPECT_NEAR(s.at("flow.o.q")[i], kCd * area * std::sqrt(2 * exact / kRho), 1e-6 * kCd * area * root);
  }
  EXPECT_LT(worst, 1e-6) << "largest relative error of p(t)";
  EXPECT_NEAR(s.at("pressure.n").back(), 1e5, 1e-6 * 1e5 * 100);
  // The linear model of the same circuit (R = h'(0), the laminar slope, so
  // R C = 0.55 ms) is empty long before: the law is what the oracle checks.
  opt.model = "linear";
  const TransientResult lin = transient(net, {}, opt);
  ASSERT_TRUE(lin.complete) << lin.failure;
  EXPECT_LT(std::fabs(series(lin).at("pressure.n").back()), 1e-3 * 1e5);
}

// An accumulator (P_P = 1 MPa, V_P = 1 L, P_W = 2 MPa, gamma = 1.4, gas_law
// polytropic: V_W = V_P (P_P/P_W)^(1/gamma)) alone at node n, filled by a
// FlowSource q = 1e-3 m^3/s (a step with a 1 ms ramp): V(t) = V_W - q (t - 0.5 ms),
// p V^gamma = P_W V_W^gamma, so p(t) = P_W (V_W / V(t))^gamma.
constexpr double kPp = 1e6, kVp = 1e-3, kPw = 2e6, kGamma = 1.4, kQ = 1e-3;

std::string compressed_accumulator() {
  return netlist(R"({"name":"src","type":"FlowSource","ports":{"a":"tank","b":"n"},"params":{"flow":1e-3}},)"
                 R"({"name":"acc","type":"Accumulator","ports":{"a":"n"},"params":{"precharge_pressure":1e6,)"
                 R"("precharge_volume":1e-3,"working_pressure":2e6,"gas_law":"polytropic"}})");
}

TEST(TransientNonlinear, AdiabaticCompressionOfTheAccumulatorKeepsPVGammaConstant) {
  const Network net = test::build_text(compressed_accumulator());
  const double vw = kVp * std::pow(kPp / kPw, 1.0 / kGamma);
  TransientInputs in;
  in.sources.emplace_back("src", Waveform::parse("step:t0=0,rise=1e-3"));
  TransientOptions opt;
  opt.t_end = 0.4;  // V falls to about V_W / 3, p to 4.6 P_W
  opt.dt_output = 0.01;
  opt.rtol = 1e-10;
  opt.max_order = 5;  // a smooth solution: the high orders keep the global error at the tolerance
  const TransientResult r = transient(net, in, opt);
  ASSERT_TRUE(r.complete) << r.failure;
  const std::vector<double> p = series(r).at("pressure.n");
  for (std::size_t i = 1; i < r.time.size(); ++i) {
    const double v = vw - kQ * (r.time[i] - 0.5e-3);
    const double exact = kPw * std::pow(vw / v, kGamma);
    EXPECT_NEAR(kPw + p[i], exact, 1e-7 * exact) << "t = " << r.time[i];
  }
  EXPECT_GT(kPw + p.back(), 4.0 * kPw);
}

// Compressed further, the gas volume falls below V_P/20 near t = 0.56 s: the
// law refuses it, the run ends there with its samples kept and a message
// naming the time, the accumulator and the gas volume.
TEST(TransientNonlinear, FullyCompressedGasEndsTheRunNamingTheAccumulator) {
  const Network net = test::build_text(compressed_accumulator());
  TransientInputs in;
  in.sources.emplace_back("src", Waveform::parse("step:t0=0,rise=1e-3"));
  TransientOptions opt;
  opt.t_end = 1.0;
  opt.dt_output = 0.01;
  const TransientResult r = transient(net, in, opt);
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.failure.find("the integration failed at t = 0.5"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("Accumulator 'acc' at t = 0.5"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("gas volume"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("the gas is fully compressed (below V_P/20 = 5"), std::string::npos) << r.failure;
  ASSERT_GT(r.time.size(), 50u);
  EXPECT_LT(r.time.back(), 0.57);
  // The linear model has no stop: it runs to the end.
  opt.model = "linear";
  EXPECT_TRUE(transient(net, in, opt).complete);
}

// Drawn out of an accumulator with a Volume beside it, the pressure falls
// through P_P: the diaphragm rests on its stop, the gas leaves the circuit,
// and below P_P (1 - 1%) the pressure falls at q / C_volume.
TEST(TransientNonlinear, EmptyAccumulatorRestsOnItsStop) {
  const Network net = test::build_text(
      netlist(R"({"name":"src","type":"FlowSource","ports":{"a":"n","b":"tank"},"params":{"flow":1e-4}},)"
              R"({"name":"v","type":"Volume","ports":{"a":"n"},"params":{"volume":1e-1}},)"
              R"({"name":"acc","type":"Accumulator","ports":{"a":"n"},"params":{"precharge_pressure":1e6,)"
              R"("precharge_volume":1e-3,"working_pressure":1.05e6,"gas_law":"polytropic"}})"));
  TransientInputs in;
  in.sources.emplace_back("src", Waveform::parse("step:t0=0,rise=1e-3"));
  TransientOptions opt;
  opt.t_end = 0.8;  // the stop near 0.34 s; p stays above 0.5 MPa
  opt.dt_output = 0.005;
  opt.rtol = 1e-9;
  const TransientResult r = transient(net, in, opt);
  ASSERT_TRUE(r.complete) << r.failure;
  const std::vector<double> p = series(r).at("pressure.n");
  const double c_volume = 1e-1 / 1e9;
  // Past the stop (p below 0.99 P_P) only the Volume is compliant.
  int checked = 0;
  for (std::size_t i = 1; i < r.time.size(); ++i) {
    if (1.05e6 + p[i - 1] > 0.98e6) continue;
    const double slope = (p[i] - p[i - 1]) / (r.time[i] - r.time[i - 1]);
    EXPECT_NEAR(slope, -1e-4 / c_volume, 1e-6 * 1e-4 / c_volume) << "t = " << r.time[i];
    ++checked;
  }
  EXPECT_GT(checked, 10);
  // Above the stop the gas takes most of the flow: p has fallen by 50 kPa
  // (to P_P) at about t = 0.34 s, where the Volume alone would have fallen
  // by q t / C_volume = 340 kPa.
  const auto at = static_cast<std::size_t>(0.3 / opt.dt_output);
  EXPECT_GT(1.05e6 + p[at], 1e6);
}

// The zero-amplitude limit: a FlowSource step of amplitude a into an
// Accumulator (P_W = 2 MPa) drained by an Orifice at its operating flow
// q0 = 1e-4 m^3/s. The nonlinear response minus the linear one, over the
// linear peak, falls like a: the ratio between successive amplitudes (10x
// apart) is near 10.
TEST(TransientNonlinear, SmallAmplitudesConvergeToTheLinearModel) {
  std::vector<double> rel;
  for (double a : {2e-5, 2e-6, 2e-7}) {
    const Network net = test::build_text(netlist(
        R"({"name":"src","type":"FlowSource","ports":{"a":"tank","b":"n"},"params":{"flow":)" + num(a) +
        R"(}},{"name":"acc","type":"Accumulator","ports":{"a":"n"},"params":{"precharge_pressure":1e6,)"
        R"("precharge_volume":1e-3,"working_pressure":2e6}},)"
        R"({"name":"o","type":"Orifice","ports":{"a":"n","b":"tank"},"params":{"area":1e-5,)"
        R"("operating_flow":1e-4}})"));
    TransientInputs in;
    in.sources.emplace_back("src", Waveform::parse("step:t0=0.01,rise=0.01"));
    TransientOptions opt;
    opt.t_end = 2.0;
    opt.dt_output = 0.01;
    opt.rtol = 1e-11;
    const auto nl = series(transient(net, in, opt)).at("pressure.n");
    opt.model = "linear";
    const auto lin = series(transient(net, in, opt)).at("pressure.n");
    double diff = 0, peak = 0;
    for (std::size_t i = 0; i < lin.size(); ++i) {
      diff = std::max(diff, std::fabs(nl[i] - lin[i]));
      peak = std::max(peak, std::fabs(lin[i]));
    }
    rel.push_back(diff / peak);
  }
  std::printf("difference / peak at the three amplitudes: %.3e %.3e %.3e (ratios %.3f, %.3f)\n", rel[0],
              rel[1], rel[2], rel[0] / rel[1], rel[1] / rel[2]);
  for (std::size_t i = 0; i + 1 < rel.size(); ++i) {
    const double ratio = rel[i] / rel[i + 1];
    EXPECT_GT(ratio, 9.0) << "amplitudes " << i << ", " << i + 1 << ": " << rel[i] << " / " << rel[i + 1];
    EXPECT_LT(ratio, 11.0) << "amplitudes " << i << ", " << i + 1 << ": " << rel[i] << " / " << rel[i + 1];
  }
  EXPECT_GT(rel[0], 1e-3);  // the largest amplitude is visibly nonlinear
  EXPECT_LT(rel[2], 1e-3);
}

// Simpson's rule over samples at spacing h (an even number of intervals).
double simpson(const std::vector<double>& f, double h) {
  double s = f.front() + f.back();
  for (std::size_t k = 1; k + 1 < f.size(); ++k) s += (k % 2 ? 4.0 : 2.0) * f[k];
  return s * h / 3.0;
}

// Energy: a flow pulse into n1 (Volume C1), through the turbulent orifice to
// n2 (Volume C2) and a Valve R to tank. The work of the source int q p1 dt
// equals the energy stored (C1 p1^2 + C2 p2^2)/2 at the end plus the
// dissipation int ((p1 - p2) q_o + p2^2 / R) dt, to 1e-6 of the work.
TEST(TransientNonlinear, EnergyBalanceWithTheOrificeLoss) {
  const double q = 1e-4, c = 1e-11, r_valve = 1e10, t_end = 0.02, dt = 2e-6;
  const Network net = test::build_text(netlist(
      R"({"name":"src","type":"FlowSource","ports":{"a":"tank","b":"n1"},"params":{"flow":1e-4}},)"
      R"({"name":"v1","type":"Volume","ports":{"a":"n1"},"params":{"volume":1e-2}},)"
      R"({"name":"o","type":"Orifice","ports":{"a":"n1","b":"n2"},"params":{"area":1e-6,"operating_flow":0,)"
      R"("transition_pressure_drop":1e3}},)"
      R"({"name":"v2","type":"Volume","ports":{"a":"n2"},"params":{"volume":1e-2}},)"
      R"({"name":"r","type":"Valve","ports":{"a":"n2","b":"tank"},"params":{"loss_coefficient":1e10}})"));
  TransientInputs in;
  const Waveform pulse = Waveform::parse("pulse:t0=1e-3,rise=1e-3,width=5e-3,fall=2e-3");
  in.sources.emplace_back("src", pulse);
  TransientOptions opt;
  opt.t_end = t_end;
  opt.dt_output = dt;
  opt.rtol = 1e-11;
  opt.max_order = 5;
  opt.outputs = {"pressure.n1", "pressure.n2", "flow.o.q"};
  const TransientResult res = transient(net, in, opt);
  ASSERT_TRUE(res.complete) << res.failure;
  ASSERT_EQ(res.time.size() % 2, 1u);
  const auto s = series(res);
  const auto &p1 = s.at("pressure.n1"), &p2 = s.at("pressure.n2"), &qo = s.at("flow.o.q");
  std::vector<double> input(res.time.size()), orifice(res.time.size()), valve(res.time.size());
  for (std::size_t k = 0; k < res.time.size(); ++k) {
    double rate = 0;
    input[k] = q * pulse.value(res.time[k], &rate) * p1[k];
    orifice[k] = (p1[k] - p2[k]) * qo[k];
    valve[k] = p2[k] * p2[k] / r_valve;
  }
  const double work = simpson(input, dt);
  const double stored = 0.5 * c * (p1.back() * p1.back() + p2.back() * p2.back());
  const double lost_orifice = simpson(orifice, dt), lost_valve = simpson(valve, dt);
  EXPECT_GT(lost_orifice, 1e-2 * work);  // the orifice's loss is a real part of the balance
  EXPECT_GT(stored, 1e-2 * work);
  EXPECT_NEAR(work, stored + lost_orifice + lost_valve, 1e-6 * work)
      << "work " << work << " J, stored " << stored << " J, orifice " << lost_orifice << " J, valve "
      << lost_valve << " J";
}

// Each law's Jacobian (law_jacobian) against central differences of its
// residual (law_residual) in u and in u', at states off the operating point
// (laminar and turbulent flows, the accumulator's taper and its neck), and
// at u = 0 equal to its own linear stamp (stamp_gc): the frequency domain's
// linearisation is the law's derivative.
TEST(TransientNonlinear, LawJacobiansMatchFiniteDifferencesAndTheLinearStamp) {
  const Network net = test::build_text(netlist(
      R"({"name":"o1","type":"Orifice","ports":{"a":"n1","b":"n2"},"params":{"area":1e-6,"operating_flow":2e-5,)"
      R"("transition_pressure_drop":1e5}},)"
      R"({"name":"o2","type":"Orifice","ports":{"a":"n2","b":"tank"},"params":{"area":1e-6,)"
      R"("operating_pressure_drop":4e4,"transition_pressure_drop":1e5}},)"
      R"({"name":"a1","type":"Accumulator","ports":{"a":"n1"},"params":{"precharge_pressure":1e6,)"
      R"("precharge_volume":1e-3,"working_pressure":1.002e6}},)"
      R"({"name":"a2","type":"Accumulator","ports":{"a":"n2"},"params":{"precharge_pressure":1e6,)"
      R"("precharge_volume":1e-3,"working_pressure":2e6,"neck_loss_coefficient":1e8,"neck_inertance":1e6}},)"
      R"({"name":"cyl","type":"Cylinder","ports":{"top":"n1","bottom":"n2","strut":"s"},"params":{)"
      R"("area_top":1e-3,"area_bottom":6e-4,"dead_volume_top":5e-5,"dead_volume_bottom":8e-5,)"
      R"("leakage_coefficient":1e-12,"friction_damping":300,"chamber_volumes":"stroke",)"
      R"("stroke_compression_limit":0.004,"stroke_extension_limit":0.004,"stop_stiffness":1e7}})"));
  const auto n = static_cast<std::size_t>(net.size());
  const auto nnz = static_cast<std::size_t>(net.pattern().nnz());
  std::vector<int> col_of(nnz);
  for (int j = 0; j < net.pattern().n; ++j)
    for (int p = net.pattern().col_ptr[j]; p < net.pattern().col_ptr[j + 1]; ++p)
      col_of[static_cast<std::size_t>(p)] = j;
  auto residual = [&](const Component& comp, const std::vector<double>& u, const std::vector<double>& du) {
    std::vector<double> r(n, 0.0);
    LawResidual out(r.data());
    std::string why;
    EXPECT_TRUE(comp.law_residual(LawState(0.0, u.data(), du.data()), out, &why)) << why;
    return r;
  };
  std::vector<std::vector<double>> states;
  for (double scale : {0.0, 1.0, -0.7}) {
    std::vector<double> u(n), du(n);
    for (std::size_t i = 0; i < n; ++i) {
      const UnknownKind kind = net.unknowns()[i].kind;
      const bool flow = kind == UnknownKind::Flow, stroke = kind == UnknownKind::Displacement;
      // The strut: into the stop's quadratic onset (4.5 mm) and past it (-5.6 mm).
      u[i] = scale * (stroke ? 4.5e-3 : (flow ? 1.3e-5 : 7e3) * (1.0 + 0.3 * static_cast<double>(i)));
      if (stroke && scale < 0) u[i] = -5.6e-3;
      du[i] = scale * (stroke ? 0.3 : (flow ? 2e-4 : 4e5) * (1.0 - 0.2 * static_cast<double>(i)));
    }
    states.push_back(u);
    states.push_back(du);
  }
  for (std::size_t ci = 0; ci < net.components().size(); ++ci) {
    const Component& comp = *net.components()[ci];
    ASSERT_TRUE(comp.has_law()) << comp.label();
    for (std::size_t st = 0; st < states.size(); st += 2) {
      const std::vector<double>& u = states[st];
      const std::vector<double>& du = states[st + 1];
      std::vector<double> g(nnz, 0.0), c(nnz, 0.0), g_lin(nnz, 0.0), c_lin(nnz, 0.0);
      GCStamp jac = net.real_stamp(g.data(), c.data());
      comp.law_jacobian(LawState(0.0, u.data(), du.data()), jac);
      GCStamp lin = net.real_stamp(g_lin.data(), c_lin.data());
      comp.stamp_gc(lin);
      for (int p : net.component_positions(ci)) {
        const auto P = static_cast<std::size_t>(p);
        const auto row = static_cast<std::size_t>(net.pattern().row_idx[P]);
        const auto col = static_cast<std::size_t>(col_of[P]);
        for (int rate = 0; rate < 2; ++rate) {
          std::vector<double> up = u, dup = du, um = u, dum = du;
          const UnknownKind kind = net.unknowns()[col].kind;
          const double h =
              1e-6 * (kind == UnknownKind::Flow ? 1e-4 : (kind == UnknownKind::Displacement ? 1e-2 : 1e5));
          (rate ? dup : up)[col] += h;
          (rate ? dum : um)[col] -= h;
          const double rp = residual(comp, up, dup)[row], rm = residual(comp, um, dum)[row];
          const double fd = (rp - rm) / (2 * h);
          const double exact = rate ? c[P] : g[P];
          // Truncation (1e-6 relative) plus the cancellation in rp - rm (rounding of the row's size).
          const double roundoff = 1e-14 * std::max(std::fabs(rp), std::fabs(rm)) / h;
          EXPECT_NEAR(exact, fd, 1e-6 * (std::fabs(fd) + std::fabs(exact)) + roundoff + 1e-18)
              << comp.label() << " state " << st / 2 << " d row " << row << " / d " << (rate ? "u'" : "u")
              << " " << col;
          if (st == 0) {
            EXPECT_NEAR(exact, rate ? c_lin[P] : g_lin[P], 1e-12 * std::fabs(exact) + 1e-30)
                << comp.label() << ": the law's slope at the operating point is its linear stamp";
          }
        }
      }
    }
  }
}

// The shipped quarter car with its strut circuit, the cylinder's parameters
// changed: a system whose law (the cylinder's) sits on a strut node, so its
// state and its Jacobian go through the substitution delta = G_a x.
SystemModel strut_system(const std::string& name, const nlohmann::json& cylinder_params) {
  nlohmann::json c =
      nlohmann::json::parse(test::slurp(test::source_path("netlists/circuits/quarter_car_strut.json")));
  c.erase("$schema");
  c["include"] = {test::source_path("netlists/common/iso_vg32.json")};
  for (const auto& [k, v] : cylinder_params.items()) c["components"][0]["params"][k] = v;
  const nlohmann::json sys = {{"vehicle", test::source_path("netlists/vehicles/quarter_car.json")},
                              {"netlist", test::write_temp(name + "_circuit.json", c.dump())},
                              {"attach", {{"strut", "s"}}}};
  return System::load(test::write_temp(name + ".json", sys.dump())).build(default_registry());
}

// The zero-amplitude limit in a system: bumps of 20, 2 and 0.2 mm on the
// quarter car whose cylinder's chambers follow the stroke (and whose
// accumulator follows p V^gamma). Every output's nonlinear-minus-linear
// difference over its peak falls like the amplitude.
TEST(TransientNonlinear, StrutLawConvergesToTheLinearSystemAtSmallBumps) {
  const SystemModel model = strut_system("strut_volumes", {{"chamber_volumes", "stroke"}});
  std::vector<double> rel;
  for (const char* height : {"20 mm", "2 mm", "0.2 mm"}) {
    const TransientInputs in =
        parse_transient_inputs({std::string("bump:length=0.5,start=1,height=") + height});
    TransientOptions opt;
    opt.t_end = 1.5;
    opt.dt_output = 0.005;
    opt.rtol = 1e-10;
    const TransientResult nl = transient(model, in, opt);
    opt.model = "linear";
    const TransientResult lin = transient(model, in, opt);
    ASSERT_TRUE(nl.complete && lin.complete) << nl.failure << lin.failure;
    double worst = 0;
    for (std::size_t i = 0; i < lin.names.size(); ++i) {
      double diff = 0, peak = 0;
      for (std::size_t k = 0; k < lin.time.size(); ++k) {
        diff = std::max(diff, std::fabs(nl.values[i][k] - lin.values[i][k]));
        peak = std::max(peak, std::fabs(lin.values[i][k]));
      }
      worst = std::max(worst, diff / peak);
    }
    rel.push_back(worst);
  }
  std::printf("difference / peak at the three amplitudes: %.3e %.3e %.3e (ratios %.3f, %.3f)\n", rel[0],
              rel[1], rel[2], rel[0] / rel[1], rel[1] / rel[2]);
  for (std::size_t i = 0; i + 1 < rel.size(); ++i) {
    const double ratio = rel[i] / rel[i + 1];
    EXPECT_GT(ratio, 9.0) << rel[i] << " / " << rel[i + 1];
    EXPECT_LT(ratio, 11.0) << rel[i] << " / " << rel[i + 1];
  }
  EXPECT_GT(rel[0], 1e-4);
}

// The end stop: a 60 mm bump compresses the linear strut by well over 10 mm;
// with a compression stop at 5 mm (k = 1e8 N/m) the strut stays within the
// stop plus its onset and the stop force's penetration.
TEST(TransientNonlinear, EndStopLimitsTheStrutCompression) {
  const SystemModel model =
      strut_system("strut_stop", {{"stroke_compression_limit", 0.005}, {"stroke_extension_limit", 0.005}});
  const TransientInputs in = parse_transient_inputs({"bump:length=0.5,start=1,height=60 mm"});
  TransientOptions opt;
  opt.t_end = 1.5;
  opt.dt_output = 0.002;
  opt.outputs = {"sws.s"};
  const TransientResult nl = transient(model, in, opt);
  ASSERT_TRUE(nl.complete) << nl.failure;
  opt.model = "linear";
  const TransientResult lin = transient(model, in, opt);
  auto extreme = [](const std::vector<double>& v) {
    double m = 0;
    for (double x : v) m = std::max(m, std::fabs(x));
    return m;
  };
  EXPECT_GT(extreme(lin.values[0]), 0.01);
  EXPECT_LT(extreme(nl.values[0]), 0.005 + 1e-3 + 1e-3);  // the stop, its onset, 1e5 N / k
  EXPECT_GT(extreme(nl.values[0]), 0.005);
}

// A top chamber of 5 mL over a 40 mm bore has no volume left at 4 mm of
// compression: a 60 mm bump drives the strut past that, and the run ends
// there naming the cylinder, the time and the chamber.
TEST(TransientNonlinear, EmptiedCylinderChamberEndsTheRun) {
  const SystemModel model =
      strut_system("strut_empty", {{"chamber_volumes", "stroke"}, {"dead_volume_top", 5e-6}});
  const TransientInputs in = parse_transient_inputs({"bump:length=0.5,start=1,height=60 mm"});
  TransientOptions opt;
  opt.t_end = 1.5;
  opt.dt_output = 0.002;
  opt.outputs = {"sws.s"};
  const TransientResult r = transient(model, in, opt);
  EXPECT_FALSE(r.complete);
  EXPECT_NE(r.failure.find("Cylinder 'cyl' at t = "), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("the top chamber's volume is <= 0"), std::string::npos) << r.failure;
  ASSERT_GT(r.time.size(), 10u);  // the samples up to the failure are kept
  // The bump starts 1 m ahead of the wheel and lasts 0.5 m: the end is on it.
  const double speed = model.operating_point.speed_kmh / 3.6;
  EXPECT_GT(r.time.back(), 1.0 / speed);
  EXPECT_LT(r.time.back(), 1.5 / speed);
  opt.model = "linear";
  EXPECT_TRUE(transient(model, in, opt).complete);
}

}  // namespace
}  // namespace hydronet
