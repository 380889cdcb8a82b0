// Cylinder (double-acting, hydraulic <-> mechanical). Oracles derived here
// from the chamber equations (modelling-notes 1.8):
//   closed chambers:  s C_k p_k = -+ s S_k delta  =>  K_H = beta (S_t^2/V_t + S_b^2/V_b)
//   top chamber -- valve R -- accumulator C_a, bottom closed:
//     s C_t p_t - s S_t delta + (p_t - p_a)/R = 0,  (p_a - p_t)/R + s C_a p_a = 0
//     => p_a = p_t/(1 + s R C_a),  K_H = S_t^2/(C_t + C_a/(1 + s R C_a)) + S_b^2/C_b
//   leakage G_L between the closed chambers: a 2x2 solve by Cramer's rule;
//   s -> 0 limit (S_t - S_b)^2/(C_t + C_b); friction adds s c_f.
//   A closed-volume cylinder on a free mass m: omega^2 = K_H/m.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <hydronet/base/diagnostics.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/netlist.hpp>
#include <hydronet/network/strut_stiffness.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/system.hpp>
#include <hydronet/vehicle/vehicle.hpp>
#include "support/test_support.hpp"

namespace hydronet {
namespace {

using cplx = std::complex<double>;
using test::build_text;
using test::rel_err;

const double kBeta = 1.1e9;  // build_text's default fluid
const double kFreqsHz[] = {1e-3, 0.3, 1.7, 8.0, 40.0, 1e4};

cplx s_at(double f_hz) { return {0.0, 2.0 * M_PI * f_hz}; }

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A netlist with one Cylinder "cyl" (ports top, bot, strut) and extra components.
std::string cylinder_netlist(const std::string& cyl_params, const std::string& extra = "") {
  return R"({"components":[{"name":"cyl","type":"Cylinder","ports":{"top":"top","bottom":"bot","strut":"strut"},)"
         R"("params":{)" +
         cyl_params + "}}" + extra + "]}";
}

cplx kh(const Network& net, cplx s) {
  StrutStiffness k(net, {"strut"});
  Eigen::MatrixXcd m;
  k.compute(s, m);
  EXPECT_EQ(m.rows(), 1);
  EXPECT_EQ(m.cols(), 1);
  return m(0, 0);
}

// Pressures at top and bottom for a unit compression (StrutStiffness::solution).
std::pair<cplx, cplx> unit_pressures(const Network& net, cplx s) {
  StrutStiffness k(net, {"strut"});
  Eigen::MatrixXcd m;
  k.compute(s, m);
  const cplx* x = k.solution(0);
  return {x[net.node_index("top")], x[net.node_index("bot")]};
}

// The whole InputError text of a failing build ("" when it builds).
std::string error_text(const std::string& json) {
  try {
    build_text(json);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

::testing::AssertionResult fails_with(const std::string& json, const std::string& message) {
  try {
    build_text(json);
  } catch (const InputError& e) {
    if (std::string(e.what()).find(message) != std::string::npos) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "expected\n  " << message << "\ngot\n  " << e.what();
  }
  return ::testing::AssertionFailure() << "no InputError; expected\n  " << message;
}

}  // namespace

// (a) Closed dead volumes: K_H = beta (S_t^2/V_t + S_b^2/V_b), real and the
// same at every frequency; the chamber pressures are +beta S_t/V_t and
// -beta S_b/V_b per metre of compression.
TEST(Cylinder, ClosedVolumesStiffness) {
  const double st = 5.027e-3, sb = 2.992e-3, vt = 6e-4, vb = 9e-4;
  const Network net = build_text(cylinder_netlist(R"("area_top":)" + num(st) + R"(,"area_bottom":)" +
                                                  num(sb) + R"(,"dead_volume_top":)" + num(vt) +
                                                  R"(,"dead_volume_bottom":)" + num(vb)));
  const double expected = kBeta * (st * st / vt + sb * sb / vb);
  for (double f : kFreqsHz) {
    const cplx k = kh(net, s_at(f));
    EXPECT_LE(std::abs(k.real() - expected) / expected, 1e-12) << f;
    EXPECT_LE(std::abs(k.imag()), 1e-12 * expected) << f;
    const auto [pt, pb] = unit_pressures(net, s_at(f));
    EXPECT_LE(rel_err(pt, kBeta * st / vt), 1e-12) << f;
    EXPECT_LE(rel_err(pb, -kBeta * sb / vb), 1e-12) << f;
  }
  // An explicit bulk_modulus overrides the fluid's.
  const double beta2 = 7.0e8;
  const Network net2 = build_text(cylinder_netlist(
      R"("area_top":)" + num(st) + R"(,"area_bottom":)" + num(sb) + R"(,"dead_volume_top":)" + num(vt) +
      R"(,"dead_volume_bottom":)" + num(vb) + R"(,"bulk_modulus":)" + num(beta2)));
  const double expected2 = beta2 * (st * st / vt + sb * sb / vb);
  EXPECT_LE(rel_err(kh(net2, s_at(2.0)), expected2), 1e-12);
}

// (b) Top chamber through a valve R to an accumulator C_a, bottom closed.
TEST(Cylinder, ValveAccumulatorOnTopChamber) {
  const double st = 3.117e-3, sb = 2.099e-3, vt = 4e-4, vb = 5e-4, r = 1.6e9;
  const double pp = 2e6, vp = 3e-3, pw = 3.5e6;
  const double ca = pp * vp / (1.4 * pw * pw);  // paper gas law, gamma 1.4
  const double ct = vt / kBeta, cb = vb / kBeta;
  const std::string extra =
      R"(,{"name":"v","type":"Valve","ports":{"a":"top","b":"acc"},"params":{"loss_coefficient":)" + num(r) +
      R"(}},{"name":"a","type":"Accumulator","ports":{"a":"acc"},"params":{"precharge_pressure":)" + num(pp) +
      R"(,"precharge_volume":)" + num(vp) + R"(,"working_pressure":)" + num(pw) + "}}";
  const Network net = build_text(cylinder_netlist(R"("area_top":)" + num(st) + R"(,"area_bottom":)" +
                                                      num(sb) + R"(,"dead_volume_top":)" + num(vt) +
                                                      R"(,"dead_volume_bottom":)" + num(vb),
                                                  extra));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    const cplx expected = st * st / (ct + ca / (1.0 + s * r * ca)) + sb * sb / cb;
    EXPECT_LE(rel_err(kh(net, s), expected), 1e-11) << f;
  }
  // Limits: s -> 0 the accumulator is in parallel; s -> inf it is cut off.
  EXPECT_LE(rel_err(kh(net, s_at(1e-7)), st * st / (ct + ca) + sb * sb / cb), 1e-6);
  EXPECT_LE(rel_err(kh(net, s_at(1e7)), st * st / ct + sb * sb / cb), 1e-4);
}

// (c) Areas from bore and rod diameters: rod_down -> top = full bore,
// rod_up -> top = annulus. Read from the unit-compression chamber pressures
// p_t = beta S_t/V_t, p_b = -beta S_b/V_b (distinct volumes, so a swap shows).
TEST(Cylinder, AreasFromBoreAndRod) {
  const double d = 0.08, rod = 0.0509, vt = 3e-4, vb = 7e-4;
  const double full = M_PI * d * d / 4.0, annulus = M_PI * (d * d - rod * rod) / 4.0;
  for (const std::string inst : {"rod_down", "rod_up"}) {
    const Network net = build_text(cylinder_netlist(
        R"("bore_diameter":)" + num(d) + R"(,"rod_diameter":)" + num(rod) + R"(,"installation":")" + inst +
        R"(","dead_volume_top":)" + num(vt) + R"(,"dead_volume_bottom":)" + num(vb)));
    const double st = inst == "rod_down" ? full : annulus, sb = inst == "rod_down" ? annulus : full;
    const auto [pt, pb] = unit_pressures(net, s_at(1.0));
    EXPECT_LE(std::abs(pt.real() * vt / kBeta - st) / st, 1e-12) << inst;
    EXPECT_LE(std::abs(-pb.real() * vb / kBeta - sb) / sb, 1e-12) << inst;
    EXPECT_LE(rel_err(kh(net, s_at(1.0)), kBeta * (st * st / vt + sb * sb / vb)), 1e-12) << inst;
  }
  // The notes' substitute front cylinder: 80/50.9 mm rod-down, 5.027e-3 / 2.992e-3 m^2.
  EXPECT_NEAR(full, 5.027e-3, 0.0005e-3);
  EXPECT_NEAR(annulus, 2.992e-3, 0.0005e-3);
}

// (c) Cross-piston leakage G_L and seal friction c_f. Closed chambers:
//   (s C_t + G) p_t - G p_b = s S_t delta,  -G p_t + (s C_b + G) p_b = -s S_b delta
//   f = S_t p_t - S_b p_b + s c_f delta.
TEST(Cylinder, LeakageAndFriction) {
  const double st = 5.0e-3, sb = 3.0e-3, vt = 6e-4, vb = 4e-4, gl = 2e-11, cf = 3500.0;
  const double ct = vt / kBeta, cb = vb / kBeta;
  const Network net = build_text(
      cylinder_netlist(R"("area_top":)" + num(st) + R"(,"area_bottom":)" + num(sb) +
                       R"(,"dead_volume_top":)" + num(vt) + R"(,"dead_volume_bottom":)" + num(vb) +
                       R"(,"leakage_coefficient":)" + num(gl) + R"(,"friction_damping":)" + num(cf)));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    const cplx a11 = s * ct + gl, a12 = -gl, a21 = -gl, a22 = s * cb + gl;
    const cplx r1 = s * st, r2 = -s * sb;
    const cplx det = a11 * a22 - a12 * a21;
    const cplx pt = (r1 * a22 - a12 * r2) / det, pb = (a11 * r2 - a21 * r1) / det;
    const cplx expected = st * pt - sb * pb + s * cf;
    EXPECT_LE(rel_err(kh(net, s), expected), 1e-11) << f;
  }
  // Low-frequency limit: the chambers equalise through the leak.
  const cplx k0 = kh(net, s_at(1e-9));
  EXPECT_LE(std::abs(k0.real() - (st - sb) * (st - sb) / (ct + cb)) / ((st - sb) * (st - sb) / (ct + cb)),
            1e-6);
  // Friction alone: K_H = closed-volume stiffness + s c_f exactly.
  const Network fr = build_text(cylinder_netlist(
      R"("area_top":)" + num(st) + R"(,"area_bottom":)" + num(sb) + R"(,"dead_volume_top":)" + num(vt) +
      R"(,"dead_volume_bottom":)" + num(vb) + R"(,"friction_damping":)" + num(cf)));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(kh(fr, s), st * st / ct + sb * sb / cb + s * cf), 1e-12) << f;
  }
}

// (d) Parameter errors: the exact InputError text (one diagnostic each).
TEST(Cylinder, ParameterErrors) {
  const std::string vols = R"(,"dead_volume_top":1e-4,"dead_volume_bottom":1e-4)";
  EXPECT_EQ(error_text(cylinder_netlist(R"("area_top":1e-3,"area_bottom":1e-3,"bore_diameter":0.05,)"
                                        R"("rod_diameter":0.02,"installation":"rod_up")" +
                                        vols)),
            "test.json: /components/0/params: Cylinder 'cyl': give either area_top and area_bottom, or "
            "bore_diameter, rod_diameter and installation, not both");
  EXPECT_EQ(error_text(cylinder_netlist(
                R"("bore_diameter":0.05,"rod_diameter":0.05,"installation":"rod_up")" + vols)),
            "test.json: /components/0/params/rod_diameter: Cylinder 'cyl': rod_diameter = 0.05 "
            "violates rod_diameter < bore_diameter (bore_diameter = 0.05)");
  EXPECT_TRUE(fails_with(
      cylinder_netlist(R"("bore_diameter":0.05,"rod_diameter":0.06,"installation":"rod_up")" + vols),
      "rod_diameter = 0.06 violates rod_diameter < bore_diameter (bore_diameter = 0.05)"));
  EXPECT_EQ(error_text(cylinder_netlist(R"("bore_diameter":0.05,"rod_diameter":0.02)" + vols)),
            "test.json: /components/0/params: Cylinder 'cyl': give all of bore_diameter, rod_diameter and "
            "installation");
  EXPECT_TRUE(fails_with(cylinder_netlist(R"("area_top":1e-3)" + vols),
                         "Cylinder 'cyl': give both area_top and area_bottom"));
  EXPECT_TRUE(fails_with(cylinder_netlist(vols.substr(1)),
                         "Cylinder 'cyl': give area_top and area_bottom, or bore_diameter, rod_diameter and "
                         "installation"));
  EXPECT_TRUE(fails_with(
      cylinder_netlist(R"("bore_diameter":0.05,"rod_diameter":0.02,"installation":"sideways")" + vols),
      "installation"));
}

// (e) A closed-volume cylinder between a free rigid mass (heave only, no
// springs) and the ground: one oscillatory mode, omega^2 = K_H/m. The strut
// compression is delta = z_ground - z_body = -z, so G^T K_H G = K_H.
TEST(Cylinder, DeadVolumesOnAMass) {
  const double m = 750.0, st = 2.5e-3, sb = 1.5e-3, vt = 2e-4, vb = 3e-4;
  const std::string vehicle_text =
      R"({"bodies":[{"name":"body","kind":"rigid","mass":)" + num(m) +
      R"(,"dofs":{"heave":"z"}}],)"
      R"("struts":[{"name":"s","body_point":{"body":"body"},"axle_point":{"body":"ground"}}]})";
  const VehicleModel v = Vehicle::parse(vehicle_text, "mass.json").build();
  ASSERT_EQ(v.num_dofs(), 1);
  ASSERT_EQ(v.struts.size(), 1u);
  EXPECT_EQ(v.struts[0].g[0], -1.0);
  const Network net = build_text(cylinder_netlist(R"("area_top":)" + num(st) + R"(,"area_bottom":)" +
                                                  num(sb) + R"(,"dead_volume_top":)" + num(vt) +
                                                  R"(,"dead_volume_bottom":)" + num(vb)));
  const double omega2 = kBeta * (st * st / vt + sb * sb / vb) / m;
  Attachment a;
  a.node = "strut";
  a.strut = 0;
  for (bool undamped : {false, true}) {
    ModeOptions opts;
    opts.undamped = undamped;
    const std::vector<Mode> modes = compute_modes(v, &net, {a}, opts);
    ASSERT_EQ(modes.size(), 1u) << undamped;
    const double w = 2.0 * M_PI * modes[0].frequency_hz;
    EXPECT_LE(std::abs(w * w - omega2) / omega2, 1e-10) << undamped;
    EXPECT_LE(std::abs(modes[0].damping_ratio), 1e-10) << undamped;
    EXPECT_EQ(modes[0].dominant_dof, "z");
  }
  // Seal friction c_f: m z'' + c_f z' + K_H z = 0, zeta = c_f/(2 sqrt(K_H m));
  // the lossless build (undamped modes) drops it.
  const double cf = 9000.0;
  nlohmann::json doc = nlohmann::json::parse(cylinder_netlist(
      R"("area_top":)" + num(st) + R"(,"area_bottom":)" + num(sb) + R"(,"dead_volume_top":)" + num(vt) +
      R"(,"dead_volume_bottom":)" + num(vb) + R"(,"friction_damping":)" + num(cf)));
  doc["fluid"] = {{"density", 870.0}, {"kinematic_viscosity", 3.2e-5}, {"bulk_modulus", kBeta}};
  const Netlist nl = Netlist::parse(doc.dump(), "friction.json");
  const Network damped = nl.build(default_registry());
  BuildOptions lossless;
  lossless.lossless = true;
  const Network undamped = nl.build(default_registry(), lossless);
  const std::vector<Mode> md = compute_modes(v, &damped, {a});
  ASSERT_EQ(md.size(), 1u);
  EXPECT_LE(std::abs(std::norm(md[0].eigenvalue) - omega2) / omega2, 1e-10);
  const double zeta = cf / (2.0 * std::sqrt(omega2) * m);
  EXPECT_LE(std::abs(md[0].damping_ratio - zeta) / zeta, 1e-10);
  ModeOptions u;
  u.undamped = true;
  const std::vector<Mode> mu = compute_modes(v, &undamped, {a}, u);
  ASSERT_EQ(mu.size(), 1u);
  EXPECT_LE(std::abs(mu[0].damping_ratio), 1e-12);
  EXPECT_LE(std::abs(std::norm(mu[0].eigenvalue) - omega2) / omega2, 1e-10);
}

}  // namespace hydronet
