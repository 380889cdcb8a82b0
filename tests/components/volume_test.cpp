// Volume: q = s (V / beta) p to tank. Oracles: Z = 1/(sC) with C = V / beta,
// beta the fluid's effective bulk modulus or the volume's own bulk_modulus;
// entrained air 1/beta_e = (1 - x)/beta + x/(n p_abs).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>

#include <Eigen/Core>

#include <hydronet/network/ac_solver.hpp>
#include "support/test_support.hpp"

namespace hydronet {
using cplx = std::complex<double>;

namespace {

using test::build_text;
using test::fails_with;
using test::port_z;
using test::rel_err;
using test::s_at;

const double kFreqsHz[] = {0.1, 3.0, 70.0, 900.0};

// A Volume at node n; `fluid` is the fluid object's body.
std::string volume(const std::string& params, const std::string& fluid) {
  return R"({"fluid":{)" + fluid +
         R"(},"components":[{"name":"vol","type":"Volume",)"
         R"("ports":{"a":"n"},"params":{)" +
         params + "}}]}";
}

const std::string kOil = R"("density":870,"kinematic_viscosity":3.2e-5,"bulk_modulus":1.5e9)";

void expect_compliance(const Network& net, double c) {
  for (double f : kFreqsHz) {
    const cplx s = s_at(f);
    EXPECT_LE(rel_err(port_z(net, "n", s), 1.0 / (s * c)), 1e-12) << f;
  }
  // s -> 0: an open circuit (|Z| -> inf); s -> inf: a short (|Z| -> 0), Z s = 1/C throughout.
  EXPECT_LE(rel_err(port_z(net, "n", s_at(1e-6)) * s_at(1e-6), 1.0 / c), 1e-12);
  EXPECT_LE(rel_err(port_z(net, "n", s_at(1e6)) * s_at(1e6), 1.0 / c), 1e-12);
}

}  // namespace

// Oracle: C = V / beta_oil when the fluid has no entrained air.
TEST(Volume, ComplianceFromFluidBulkModulus) {
  expect_compliance(build_text(volume(R"("volume":5e-4)", kOil)), 5e-4 / 1.5e9);
}

// Oracle: C = V / bulk_modulus when the volume gives its own (fluid's ignored,
// also its entrained air).
TEST(Volume, OwnBulkModulusOverridesFluid) {
  expect_compliance(build_text(volume(R"("volume":5e-4,"bulk_modulus":8e8)", kOil)), 5e-4 / 8e8);
  expect_compliance(build_text(volume(R"("volume":5e-4,"bulk_modulus":8e8)",
                                      kOil + R"(,"entrained_air_fraction":0.02,"operating_pressure":2e6)")),
                    5e-4 / 8e8);
}

// Oracle: 1/beta_e = (1 - x)/beta + x/(n p_abs), n = air_polytropic_index (default 1.4).
TEST(Volume, EntrainedAirSoftensTheFluid) {
  const double v = 5e-4, beta = 1.5e9, x = 0.01, p_abs = 3e6;
  for (double n : {1.0, 1.4}) {
    const double inv_beta_e = (1.0 - x) / beta + x / (n * p_abs);
    const std::string index = n == 1.4 ? "" : R"(,"air_polytropic_index":1)";
    expect_compliance(
        build_text(volume(R"("volume":5e-4)",
                          kOil + R"(,"entrained_air_fraction":0.01,"operating_pressure":3e6)" + index)),
        v * inv_beta_e);
  }
  // The air term dominates (beta / beta_e = 4.6 for n = 1.4): the check is sensitive to it.
  EXPECT_GT((0.99 / beta + 0.01 / (1.4 * p_abs)) * beta, 4.0);
}

// Oracle: the messages of the declared bounds and of the fluid's air check.
TEST(Volume, ParameterErrors) {
  EXPECT_TRUE(fails_with(volume(R"("volume":0)", kOil),
                         "test.json: /components/0/params/volume: Volume 'vol': volume = 0 "
                         "violates volume > 0"));
  EXPECT_TRUE(fails_with(volume(R"("volume":1e-3,"bulk_modulus":-1)", kOil),
                         "test.json: /components/0/params/bulk_modulus: Volume 'vol': "
                         "bulk_modulus = -1 violates bulk_modulus > 0"));
  EXPECT_TRUE(fails_with(volume(R"("volume":1e-3)", kOil + R"(,"entrained_air_fraction":0.01)"),
                         "test.json: /fluid: fluid: entrained_air_fraction = 0.01 needs "
                         "operating_pressure (absolute, Pa) to give the air's compliance"));
  EXPECT_TRUE(
      fails_with(volume(R"("volume":1e-3)", kOil + R"(,"entrained_air_fraction":1,"operating_pressure":1e6)"),
                 "test.json: /fluid/entrained_air_fraction: fluid: entrained_air_fraction = 1 violates "
                 "0 <= entrained_air_fraction < 1"));
  EXPECT_TRUE(fails_with(volume(R"("volume":1e-3)", kOil + R"(,"air_polytropic_index":0.9)"),
                         "test.json: /fluid/air_polytropic_index: fluid: air_polytropic_index = 0.9 violates "
                         "1 <= air_polytropic_index <= 2"));
}

}  // namespace hydronet
