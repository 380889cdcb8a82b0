// Pipe: distributed transmission line or lumped Pi sections. Oracles: the
// closed forms written here from notes 1.2-1.3 (Gamma, Z_c per friction model,
// dissipative through a power series of I0, I2), the blocked/open/loaded input
// impedances Z_c coth G, Z_c tanh G, Z_c (Z_L + Z_c tanh G)/(Z_c + Z_L tanh G),
// the lossless quarter-wave resonances, the hose-wall bulk modulus and the
// lumped Pi network solved by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist.hpp>
#include "support/test_support.hpp"

namespace hydronet {
using cplx = std::complex<double>;

namespace {

using test::build_text;
using test::fails_with;
using test::num;
using test::rel_err;
using test::s_at;

const double kFreqsHz[] = {0.1, 3.0, 70.0, 900.0};
constexpr double kRho = 870.0, kNu = 3.2e-5, kBeta = 1.1e9;  // build_text's default fluid

Eigen::MatrixXcd port_matrix(const Network& net, const std::vector<std::string>& ports, cplx s) {
  PortImpedance pi(net, ports);
  Eigen::MatrixXcd z;
  pi.compute(s, z);
  return z;
}
cplx port_z(const Network& net, const std::string& node, cplx s) { return port_matrix(net, {node}, s)(0, 0); }

// Pipe 'p' from node a to node `b` with the given params, then `extra` components.
std::string pipe(const std::string& b, const std::string& params, const std::string& extra = "") {
  return R"({"components":[{"name":"p","type":"Pipe","ports":{"a":"a","b":")" + b + R"("},"params":{)" +
         params + "}}" + extra + "]}";
}

std::string geometry(double l, double d, const std::string& friction) {
  return R"("length":)" + num(l) + R"(,"diameter":)" + num(d) + R"(,"friction":")" + friction + "\"";
}

using cld = std::complex<long double>;

// I_nu(z) = sum_k (z/2)^(2k+nu) / (k! (k+nu)!), summed in long double.
cplx bessel_i_series(int nu, cplx z) {
  const cld h = cld(z.real(), z.imag()) / 2.0L;
  cld term = 1.0L;
  for (int j = 1; j <= nu; ++j) term *= h / static_cast<long double>(j);
  cld sum = term;
  for (int k = 1; k < 2000; ++k) {
    term *= h * h / static_cast<long double>(k * (k + nu));
    sum += term;
    if (static_cast<long double>(k) > std::abs(h) && std::abs(term) < 1e-22L * std::abs(sum)) break;
  }
  return {static_cast<double>(sum.real()), static_cast<double>(sum.imag())};
}

// Hand closed forms of a uniform line (notes 1.2): Gamma and Z_c.
struct Wave {
  cplx gamma, zc;
};
Wave wave(double l, double d, const std::string& friction, cplx s, double beta = kBeta) {
  const double r = d / 2, area = M_PI * r * r, c = std::sqrt(beta / kRho), z0 = kRho * c / area;
  cplx k = 1.0;  // Gamma = (s l/c) k, Z_c = Z0 k
  if (friction == "linear") k = std::sqrt(1.0 + 8.0 * kNu / (s * r * r));
  if (friction == "dissipative") {
    const cplx kappa = r * std::sqrt(s / kNu);
    k = 1.0 / std::sqrt(bessel_i_series(2, kappa) / bessel_i_series(0, kappa));  // 1/sqrt(1 - B)
  }
  return {s * l / c * k, z0 * k};
}

double z0_of(double d, double beta = kBeta) { return kRho * std::sqrt(beta / kRho) / (M_PI * d * d / 4); }
// Lumped totals (notes 1.3).
double r_total(double l, double d) { return 128.0 * kRho * kNu * l / (M_PI * std::pow(d, 4)); }
double l_total(double l, double d) { return kRho * l / (M_PI * d * d / 4); }
double c_total(double l, double d, double beta = kBeta) { return M_PI * d * d / 4 * l / beta; }

}  // namespace

// Oracle: blocked end (b connects to nothing else), Z_in = Z_c coth Gamma, for
// the three friction models (dissipative in a 2 mm bore so |kappa| <= 14 for the
// series); s -> 0: Z_in -> 1/(s A l/beta) (the line's compliance).
TEST(Pipe, BlockedEndIsZcCothGamma) {
  for (const std::string fr : {"lossless", "linear", "dissipative"}) {
    const double l = 3.0, d = fr == "dissipative" ? 0.002 : 0.01;
    const Network net = build_text(pipe("b", geometry(l, d, fr)));
    for (double f : kFreqsHz) {
      const cplx s = s_at(f);
      const Wave w = wave(l, d, fr, s);
      EXPECT_LE(rel_err(port_z(net, "a", s), w.zc / std::tanh(w.gamma)), 1e-9) << fr << " " << f;
    }
    // Distance from the limit at 10 mHz: |Z' l| omega C_p / 3 <= 4e-5 (the 2 mm dissipative
    // line; 1e-8 lossless). Lower f is not used: the nodal stamp then loses ~1e-16/|Gamma|^2
    // to the cancellation of coth and csch (4e-9 here, 4e-5 at 0.1 mHz lossless).
    const cplx s = s_at(1e-2);
    EXPECT_LE(rel_err(port_z(net, "a", s), 1.0 / (s * c_total(l, d))), 1e-4) << fr;
  }
}

// Oracle: the two-port Z = Z_c [[coth G, csch G], [csch G, coth G]] (inverse
// of the nodal admittance), both ends free.
TEST(Pipe, TwoPortImpedanceMatrix) {
  const Network net = build_text(pipe("b", geometry(3.0, 0.01, "linear")));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    const Wave w = wave(3.0, 0.01, "linear", s);
    const Eigen::MatrixXcd z = port_matrix(net, {"a", "b"}, s);
    const cplx self = w.zc / std::tanh(w.gamma), mutual = w.zc / std::sinh(w.gamma);
    EXPECT_LE(rel_err(z(0, 0), self), 1e-9) << f;
    EXPECT_LE(rel_err(z(1, 1), self), 1e-9) << f;
    EXPECT_LE(rel_err(z(0, 1), mutual), 1e-9) << f;
    EXPECT_LE(rel_err(z(1, 0), mutual), 1e-9) << f;
  }
}

// Oracle: lossless blocked line Z_in = -j Z0 cot(omega l/c); its zeros (|Z_in|
// minima) are the quarter-wave resonances f_k = (2k - 1) c/(4 l).
TEST(Pipe, LosslessBlockedResonances) {
  const double l = 3.0, d = 0.01, c = std::sqrt(kBeta / kRho), z0 = z0_of(d);
  const Network net = build_text(pipe("b", geometry(l, d, "lossless")));
  for (double f : kFreqsHz) {
    const double omega = 2.0 * M_PI * f;
    EXPECT_LE(rel_err(port_z(net, "a", s_at(f)), cplx(0.0, -z0 / std::tan(omega * l / c))), 1e-9) << f;
  }
  for (int k = 1; k <= 3; ++k) {
    const double fk = (2 * k - 1) * c / (4 * l);  // 93.7, 281, 468 Hz
    const double at = std::abs(port_z(net, "a", s_at(fk)));
    EXPECT_LE(at, 1e-9 * z0) << k;
    EXPECT_GT(std::abs(port_z(net, "a", s_at(0.98 * fk))), 1e-2 * z0) << k;
    EXPECT_GT(std::abs(port_z(net, "a", s_at(1.02 * fk))), 1e-2 * z0) << k;
  }
}

// Oracle: open end (b to tank, directly or through a zeroed PressureSource),
// Z_in = Z_c tanh Gamma; s -> 0: Z_in -> R_p + s L_p (linear) and
// R_p + (4/3) s L_p (dissipative), with R_p = 128 mu l/(pi d^4), L_p = rho l/A.
TEST(Pipe, OpenEndIsZcTanhGamma) {
  const double l = 3.0, d = 0.01;
  const Network direct = build_text(pipe("tank", geometry(l, d, "linear")));
  const Network via_source = build_text(pipe(
      "m", geometry(l, d, "linear"),
      R"(,{"name":"ps","type":"PressureSource","ports":{"a":"tank","b":"m"},"params":{"pressure":1e5}})"));
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    const Wave w = wave(l, d, "linear", s);
    EXPECT_LE(rel_err(port_z(direct, "a", s), w.zc * std::tanh(w.gamma)), 1e-9) << f;
    EXPECT_LE(rel_err(port_z(via_source, "a", s), w.zc * std::tanh(w.gamma)), 1e-9) << f;
  }
  // A 0.3 m line at 1 mHz: the distance from the limits is ~2e-6 (|Gamma|^2, Z' series).
  const double ls = 0.3;
  const cplx s = s_at(1e-3);
  const cplx lin = port_z(build_text(pipe("tank", geometry(ls, d, "linear"))), "a", s);
  EXPECT_LE(rel_err(lin, r_total(ls, d) + s * l_total(ls, d)), 1e-5);
  const cplx dis = port_z(build_text(pipe("tank", geometry(ls, d, "dissipative"))), "a", s);
  EXPECT_LE(std::abs(dis.real() / r_total(ls, d) - 1.0), 1e-5);
  EXPECT_LE(std::abs(dis.imag() / (s.imag() * 4.0 / 3.0 * l_total(ls, d)) - 1.0), 1e-5);
}

// Oracle: s -> inf for the dissipative line: attenuation grows as sqrt(omega),
// the line looks infinitely long and Z_in -> Z_c -> Z0 at either termination
// (|kappa| = 140 at 100 kHz in a 2 mm bore: Z_c = Z0 (1 + O(1/kappa))).
TEST(Pipe, DissipativeHighFrequencyLimit) {
  const double d = 0.002;
  const Network blocked = build_text(pipe("b", geometry(3.0, d, "dissipative")));
  const Network open = build_text(pipe("tank", geometry(3.0, d, "dissipative")));
  const cplx s = s_at(1e5);
  EXPECT_LE(rel_err(port_z(blocked, "a", s), z0_of(d)), 0.02);
  EXPECT_LE(rel_err(port_z(open, "a", s), z0_of(d)), 0.02);
  EXPECT_LE(rel_err(port_z(blocked, "a", s), port_z(open, "a", s)), 1e-6);  // e^-2Re(G) ~ 1e-7
}

// Oracle: load transformation through the line, Z_in = Z_c (Z_L + Z_c tanh G) /
// (Z_c + Z_L tanh G), with a Valve load Z_L = R_L at end b.
TEST(Pipe, LoadTransformationThroughValve) {
  const double l = 3.0, d = 0.01, rl = 4e9;
  for (const std::string fr : {"lossless", "linear"}) {
    const Network net = build_text(pipe(
        "b", geometry(l, d, fr),
        R"(,{"name":"v","type":"Valve","ports":{"a":"b","b":"tank"},"params":{"loss_coefficient":4e9}})"));
    for (double f : kFreqsHz) {
      const cplx s = s_at(f);
      const Wave w = wave(l, d, fr, s);
      const cplx t = std::tanh(w.gamma);
      EXPECT_LE(rel_err(port_z(net, "a", s), w.zc * (rl + w.zc * t) / (w.zc + rl * t)), 1e-9)
          << fr << " " << f;
    }
  }
}

// Oracle: hose wall, 1/beta_e = 1/beta + d/(E e): blocked lossless line
// Z_in = -j Z0' cot(omega l/c'), c' = sqrt(beta_e/rho); s -> 0: 1/(s A l/beta_e).
// A pipe's own bulk_modulus replaces the fluid's.
TEST(Pipe, HoseWallAndOwnBulkModulus) {
  const double l = 3.0, d = 0.01, wall_e = 2e-3, wall_mod = 2e9;
  const double beta_e = 1.0 / (1.0 / kBeta + d / (wall_mod * wall_e));  // 0.29 GPa
  const double c = std::sqrt(beta_e / kRho);
  const Network hose =
      build_text(pipe("b", geometry(l, d, "lossless") + R"(,"wall_thickness":2e-3,"wall_modulus":2e9)"));
  for (double f : kFreqsHz) {
    const cplx expected(0.0, -z0_of(d, beta_e) / std::tan(2.0 * M_PI * f * l / c));
    EXPECT_LE(rel_err(port_z(hose, "a", s_at(f)), expected), 1e-9) << f;
  }
  // At 10 mHz the distance from the limit is (omega l/c')^2/3 <= 4e-8 (round-off ~1e-9).
  const cplx s = s_at(1e-2);
  EXPECT_LE(rel_err(port_z(hose, "a", s), 1.0 / (s * c_total(l, d, beta_e))), 1e-7);

  const Network own = build_text(pipe("b", geometry(l, d, "lossless") + R"(,"bulk_modulus":9e8)"));
  EXPECT_LE(rel_err(port_z(own, "a", s), 1.0 / (s * c_total(l, d, 9e8))), 1e-7);
  const Network own_hose = build_text(pipe(
      "b", geometry(l, d, "lossless") + R"(,"bulk_modulus":9e8,"wall_thickness":2e-3,"wall_modulus":2e9)"));
  EXPECT_LE(rel_err(port_z(own_hose, "a", s),
                    1.0 / (s * c_total(l, d, 1.0 / (1.0 / 9e8 + d / (wall_mod * wall_e))))),
            1e-7);
}

// Oracle: one Pi section C/2 | R + sL | C/2 with a blocked end, solved by hand:
// Z_in = 1/(sC/2 + 1/(R + sL + 2/(sC))); lossless sets R = 0.
TEST(Pipe, LumpedSinglePiSection) {
  const double l = 3.0, d = 0.01, c = c_total(l, d), ind = l_total(l, d);
  for (const std::string fr : {"lossless", "linear"}) {
    const double r = fr == "linear" ? r_total(l, d) : 0.0;
    const Network net = build_text(pipe("b", geometry(l, d, fr) + R"(,"model":"lumped")"));
    for (double f : {1e-4, 0.1, 3.0, 70.0, 900.0}) {
      const cplx s = s_at(f);
      EXPECT_LE(rel_err(port_z(net, "a", s), 1.0 / (s * c / 2.0 + 1.0 / (r + s * ind + 2.0 / (s * c)))),
                1e-12)
          << fr << " " << f;
    }
  }
}

// Oracle: N Pi sections approximate the exact line (hand Z_c, Gamma) with error
// ~1/N^2: err(N)/err(2N) in [3.5, 4.5] for N = 4, 8, 16 at 20 Hz (omega l/c = 0.34,
// first two-port resonance at omega l/c = pi), for lossless and linear friction.
TEST(Pipe, LumpedErrorFallsAsOneOverNSquared) {
  const double l = 3.0, d = 0.01, f = 20.0;
  const cplx s = s_at(f);
  for (const std::string fr : {"lossless", "linear"}) {
    const Wave w = wave(l, d, fr, s);
    Eigen::Matrix2cd exact;
    exact << w.zc / std::tanh(w.gamma), w.zc / std::sinh(w.gamma), w.zc / std::sinh(w.gamma),
        w.zc / std::tanh(w.gamma);
    std::vector<double> err;
    for (int n : {4, 8, 16, 32}) {
      const Network net =
          build_text(pipe("b", geometry(l, d, fr) + R"(,"model":"lumped","segments":)" + std::to_string(n)));
      err.push_back((port_matrix(net, {"a", "b"}, s) - exact).norm() / exact.norm());
    }
    for (std::size_t i = 0; i + 1 < err.size(); ++i) {
      EXPECT_GE(err[i] / err[i + 1], 3.5) << fr << " N = " << (4 << i);
      EXPECT_LE(err[i] / err[i + 1], 4.5) << fr << " N = " << (4 << i);
    }
    EXPECT_LT(err.back(), 1e-3) << fr;
  }
}

// Oracle: the sections' own network (2N unknowns, the sparse solve). With
// BuildOptions::condense_lumped_lines the N sections are one exact two-port:
// its 2 x 2 impedance matrix (both ends free) and the blocked-end impedance
// agree with the sections' to 1e-12 for N = 1 .. 1000, lossless and linear,
// over 0.1 .. 900 Hz (a 3 m line: resonances from ~190 Hz on, frequencies
// chosen off them), and the network holds 3 unknowns whatever N.
TEST(Pipe, LumpedCondensedTwoPortEqualsTheSections) {
  const double l = 3.0, d = 0.01;
  auto build_condensed = [](const std::string& text) {
    nlohmann::json doc = nlohmann::json::parse(text);
    doc["fluid"] = {{"density", kRho}, {"kinematic_viscosity", kNu}, {"bulk_modulus", kBeta}};
    BuildOptions condensed;
    condensed.condense_lumped_lines = true;
    return Netlist::parse(doc.dump(), "test.json").build(default_registry(), condensed);
  };
  for (const std::string fr : {"lossless", "linear"})
    for (int n : {1, 2, 3, 7, 10, 64, 100, 333, 1000}) {
      const std::string params = geometry(l, d, fr) + R"(,"model":"lumped","segments":)" + std::to_string(n);
      const Network sections = build_text(pipe("b", params));
      const Network two_port = build_condensed(pipe("b", params));
      const Network blocked = build_text(pipe("tank", params));
      const Network blocked_two_port = build_condensed(pipe("tank", params));
      EXPECT_EQ(two_port.size(), 3) << n;
      for (double f : {0.1, 3.0, 70.0, 123.0, 900.0}) {
        const cplx s = s_at(f);
        const Eigen::MatrixXcd want = port_matrix(sections, {"a", "b"}, s);
        EXPECT_LE((port_matrix(two_port, {"a", "b"}, s) - want).norm() / want.norm(), 1e-12)
            << fr << " N = " << n << " f = " << f;
        EXPECT_LE(rel_err(port_z(blocked_two_port, "a", s), port_z(blocked, "a", s)), 1e-12)
            << fr << " N = " << n << " f = " << f;
      }
    }
}

// Oracle: for modal analysis (BuildOptions) a dissipative line becomes lumped
// sections with its low-frequency limit R_p, (4/3) L_p: one section, open end,
// Z_in = 1/(sC/2 + 1/(R_p + (4/3) s L_p)).
TEST(Pipe, DistributedRealisedAsLumpedForModalAnalysis) {
  const double l = 3.0, d = 0.01;
  const std::string text = R"({"fluid":{"density":870,"kinematic_viscosity":3.2e-5,"bulk_modulus":1.1e9},)"
                           R"("components":[{"name":"p","type":"Pipe","ports":{"a":"a","b":"tank"},)"
                           R"("params":{"length":3,"diameter":0.01,"friction":"dissipative"}}]})";
  BuildOptions options;
  options.distributed_as_lumped_segments = 1;
  const Network net = Netlist::parse(text, "test.json").build(default_registry(), options);
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    const cplx series = r_total(l, d) + 4.0 / 3.0 * s * l_total(l, d);
    EXPECT_LE(rel_err(port_z(net, "a", s), 1.0 / (s * c_total(l, d) / 2.0 + 1.0 / series)), 1e-12) << f;
  }
}

// Oracle: the messages of the declared bounds and of the cross-parameter checks.
TEST(Pipe, ParameterErrors) {
  EXPECT_TRUE(fails_with(pipe("b", R"("length":3,"diameter":-0.012)"),
                         "test.json: /components/0/params/diameter: Pipe 'p': diameter = -0.012 "
                         "violates diameter > 0"));
  EXPECT_TRUE(fails_with(pipe("b", R"("length":0,"diameter":0.01)"),
                         "test.json: /components/0/params/length: Pipe 'p': length = 0 violates "
                         "length > 0"));
  EXPECT_TRUE(fails_with(pipe("b", R"("length":3,"diameter":0.01,"segments":4)"),
                         "test.json: /components/0/params/segments: Pipe 'p': segments = 4 applies "
                         "only to model \"lumped\""));
  EXPECT_TRUE(
      fails_with(pipe("b", R"("length":3,"diameter":0.01,"model":"lumped","friction":"dissipative")"),
                 "test.json: /components/0/params/friction: Pipe 'p': friction \"dissipative\" is frequency "
                 "dependent and needs model \"distributed\""));
  EXPECT_TRUE(fails_with(pipe("b", R"("length":3,"diameter":0.01,"wall_thickness":0.002)"),
                         "test.json: /components/0/params/wall_thickness: Pipe 'p': give both "
                         "wall_thickness and wall_modulus for a compliant hose wall"));
  EXPECT_TRUE(fails_with(pipe("b", R"("length":3,"diameter":0.01,"wall_modulus":2e9)"),
                         "test.json: /components/0/params/wall_modulus: Pipe 'p': give both "
                         "wall_thickness and wall_modulus for a compliant hose wall"));
  EXPECT_TRUE(fails_with(pipe("b", R"("length":3,"diameter":0.01,"model":"lumped","segments":2.5)"),
                         "test.json: /components/0/params/segments: Pipe 'p': segments = 2.5 "
                         "violates 1 <= segments <= 1e+08, integer"));
  EXPECT_TRUE(fails_with(pipe("b", R"("length":3,"diameter":0.01,"friction":"laminar")"),
                         "test.json: /components/0/params/friction: Pipe 'p': friction = "
                         "\"laminar\" violates friction in {linear, lossless, dissipative}"));
}

}  // namespace hydronet
