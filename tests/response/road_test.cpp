// Road inputs (core/road.*) against independent oracles: the ISO 8608 class
// table and the w = 2 law (modelling notes 3.2), Wong's gravel fit (3.1), a
// user table with log-log interpolation, the temporal PSD G_z(f) = G_d(f/v)/v
// and its white velocity PSD (3.3), the isotropic left/right coherence
// (3.4, closed forms for w = 1, 3 and the printed z K1(z) values), and the
// six-track spectral matrix of the tri-axle truck (delays, coherence
// structure, Hermitian and positive semidefinite). Identity: with full
// coherence and all inputs at one x the matrix is G_z * ones, so the response
// of the half car equals a single-track response from its summed FRF columns.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/base/diagnostics.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/outputs.hpp>
#include <hydronet/vehicle/system.hpp>
#include <hydronet/vehicle/vehicle.hpp>
#include "support/test_support.hpp"

namespace hydronet::test {
namespace {

using cd = std::complex<double>;

VehicleModel truck() { return Vehicle::load(source_path("netlists/vehicles/tri_axle_truck.json")).build(); }

bool throws_input_error(const std::string& spec, const std::string& needle) {
  try {
    (void)RoadSpectrum::parse(spec);
  } catch (const InputError& e) {
    return std::string(e.what()).find(needle) != std::string::npos;
  }
  return false;
}

TEST(RoadSpectrum, Iso8608ClassesGeometricMeanAndSlope) {
  // Notes 3.2: geometric mean G_d(n0) = 4^(k+1) 1e-6 m^3, k = 1 (A) .. 8 (H).
  const double table[8] = {16e-6, 64e-6, 256e-6, 1024e-6, 4096e-6, 16384e-6, 65536e-6, 262144e-6};
  for (int k = 0; k < 8; ++k) {
    const std::string spec = std::string("iso8608:") + static_cast<char>('A' + k);
    const RoadSpectrum r = RoadSpectrum::parse(spec);
    SCOPED_TRACE(spec);
    EXPECT_NEAR(r.spatial_psd(0.1), table[k], 1e-12 * table[k]);
    EXPECT_DOUBLE_EQ(r.waviness(), 2.0);
    // w = 2: G_d(n) = G_d(n0) (n0/n)^2 over the whole standard band.
    for (double n : {0.011, 0.02, 0.05, 0.3, 1.0, 2.0, 2.83}) {
      const double expect = table[k] * (0.1 / n) * (0.1 / n);
      EXPECT_NEAR(r.spatial_psd(n), expect, 1e-12 * expect) << "n = " << n;
    }
    // Zero outside 0.011 <= n <= 2.83 cycle/m.
    for (double n : {0.0, 1e-4, 0.0109, 2.84, 10.0, -1.0}) EXPECT_EQ(r.spatial_psd(n), 0.0) << "n = " << n;
  }
  // Class A in angular spatial frequency: G_d(Omega0 = 1 rad/m) = G_d(n = 1/2pi)/(2pi) = 1.005e-6 m^3.
  const RoadSpectrum a = RoadSpectrum::parse("iso8608:A");
  EXPECT_NEAR(a.spatial_psd(1.0 / (2.0 * M_PI)) / (2.0 * M_PI), 1.005e-6, 0.5e-9);
  for (const char* bad : {"iso8608:I", "iso8608:a", "iso8608:", "iso8608:AB", "iso:C", "asphalt", ""})
    EXPECT_TRUE(throws_input_error(bad, "expected gravel, iso8608:A..H or table:FILE")) << bad;
}

TEST(RoadSpectrum, GravelIsWongPowerLaw) {
  const RoadSpectrum g = RoadSpectrum::parse("gravel");
  EXPECT_DOUBLE_EQ(g.waviness(), 2.1);
  for (double n : {1e-3, 0.01, 0.1, 0.5, 1.0, 3.0, 10.0}) {
    const double expect = 4.4e-6 * std::pow(n, -2.1);
    EXPECT_NEAR(g.spatial_psd(n), expect, 1e-12 * expect) << "n = " << n;
  }
  // Notes 3.1: about 5.5e-4 m^3 at 0.1 cycle/m (upper class C).
  EXPECT_NEAR(g.spatial_psd(0.1), 5.5e-4, 0.05e-4);
}

TEST(RoadSpectrum, TableLogLogInterpolation) {
  const std::string path = write_temp("road/table_ok.csv",
                                      "n_cycle_per_m,psd_m3\n"
                                      "# comment\n"
                                      "0.01,1e-2\n"
                                      "0.1, 1e-4\n"
                                      "\n"
                                      "1.0,4e-6\n");
  const RoadSpectrum t = RoadSpectrum::parse("table:" + path);
  // At the rows exactly.
  EXPECT_NEAR(t.spatial_psd(0.01), 1e-2, 1e-15);
  EXPECT_NEAR(t.spatial_psd(0.1), 1e-4, 1e-17);
  EXPECT_NEAR(t.spatial_psd(1.0), 4e-6, 1e-19);
  // Straight lines in log-log: G = g0 (n/n0)^(ln(g1/g0)/ln(n1/n0)).
  for (double n : {0.012, 0.0316, 0.07}) {
    const double expect = 1e-2 * std::pow(n / 0.01, -2.0);
    EXPECT_NEAR(t.spatial_psd(n), expect, 1e-12 * expect) << n;
  }
  const double slope = std::log(4e-6 / 1e-4) / std::log(10.0);
  for (double n : {0.2, std::sqrt(0.1), 0.9}) {
    const double expect = 1e-4 * std::pow(n / 0.1, slope);
    EXPECT_NEAR(t.spatial_psd(n), expect, 1e-12 * expect) << n;
  }
  // Geometric midpoint = geometric mean of the two values.
  EXPECT_NEAR(t.spatial_psd(std::sqrt(0.1 * 1.0)), std::sqrt(1e-4 * 4e-6), 1e-18);
  // Zero outside the table.
  EXPECT_EQ(t.spatial_psd(0.0099), 0.0);
  EXPECT_EQ(t.spatial_psd(1.01), 0.0);
}

TEST(RoadSpectrum, TableErrorsAreInputErrors) {
  EXPECT_TRUE(throws_input_error("table:/nonexistent/dir/road.csv", "cannot open road PSD table"));
  const std::string decreasing = write_temp("road/decreasing.csv", "n,psd\n0.1,1e-4\n0.05,2e-4\n");
  EXPECT_TRUE(throws_input_error("table:" + decreasing, "increasing"));
  const std::string repeated = write_temp("road/repeated.csv", "0.1,1e-4\n0.1,2e-4\n");
  EXPECT_TRUE(throws_input_error("table:" + repeated, "increasing"));
  const std::string one = write_temp("road/one_row.csv", "n,psd\n0.1,1e-4\n");
  EXPECT_TRUE(throws_input_error("table:" + one, "at least two rows"));
  const std::string negative = write_temp("road/negative.csv", "0.1,1e-4\n0.2,-1e-5\n");
  EXPECT_TRUE(throws_input_error("table:" + negative, ":2: psd_m3 = -1e-05 violates 0 <= psd_m3 <= 1e+10"));
  // Values beyond any road used to give NaN responses.
  const std::string huge = write_temp("road/huge.csv", "0.1,1e-4\n0.2,1e308\n");
  EXPECT_TRUE(throws_input_error("table:" + huge, ":2: psd_m3 = 1e+308 violates 0 <= psd_m3 <= 1e+10"));
  const std::string tiny = write_temp("road/tiny.csv", "0.1,1e-4\n0.2,1e-320\n");
  EXPECT_TRUE(throws_input_error("table:" + tiny, "tiny.csv:2: "));  // subnormal, or not read as a number
  const std::string far = write_temp("road/far.csv", "0.1,1e-4\n1e308,1e-4\n");
  EXPECT_TRUE(throws_input_error("table:" + far,
                                 ":2: n_cycle_per_m = 1e+308 violates 1e-05 <= n_cycle_per_m <= 10000"));
  const std::string garbage = write_temp("road/garbage.csv", "0.1,1e-4\nabc,def\n0.3,1e-5\n");
  EXPECT_TRUE(throws_input_error("table:" + garbage, ":2: expected 'n_cycle_per_m,psd_m3'"));
}

TEST(RoadSpectrum, TemporalPsdAndWhiteVelocity) {
  const RoadSpectrum c = RoadSpectrum::parse("iso8608:C");
  const double v = 20.0;
  for (double f : {0.3, 1.0, 5.0, 30.0}) {
    EXPECT_DOUBLE_EQ(c.temporal_psd(f, v), c.spatial_psd(f / v) / v);
    // Notes 3.3: G_z(f) = G_d(n0) n0^2 v / f^2 and (2 pi f)^2 G_z = 4 pi^2 G_d(n0) n0^2 v = 2.0213e-3 m^2
    // s^-2/Hz.
    const double gz = 256e-6 * 0.01 * v / (f * f);
    EXPECT_NEAR(c.temporal_psd(f, v), gz, 1e-12 * gz);
    EXPECT_NEAR(std::pow(2.0 * M_PI * f, 2) * c.temporal_psd(f, v), 2.0213e-3, 0.5e-7) << f;
  }
  // The spatial band maps to 0.011 v .. 2.83 v Hz.
  EXPECT_GT(c.temporal_psd(0.011 * v * 1.001, v), 0.0);
  EXPECT_EQ(c.temporal_psd(0.011 * v * 0.999, v), 0.0);
  EXPECT_GT(c.temporal_psd(2.83 * v * 0.999, v), 0.0);
  EXPECT_EQ(c.temporal_psd(2.83 * v * 1.001, v), 0.0);
}

TEST(RoadCoherence, IsotropicValues) {
  // Notes 3.4, w = 2, B = 2 m: z K1(z) to the printed digits.
  const double n[5] = {0.01, 0.05, 0.1, 0.2, 0.5};
  const double printed[5] = {0.9787, 0.7685, 0.5002, 0.1827, 0.0062};
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(isotropic_coherence(n[i], 2.0, 2.0), printed[i], 0.5e-4) << "n = " << n[i];
  // Closed forms of [2/Gamma(w/2)] (z/2)^(w/2) K_(w/2)(z): w = 1 gives e^-z, w = 3 gives (1 + z) e^-z.
  for (double nn : {0.003, 0.02, 0.1, 0.4}) {
    const double z = 2.0 * M_PI * nn * 1.8;
    EXPECT_NEAR(isotropic_coherence(nn, 1.8, 1.0), std::exp(-z), 1e-12) << nn;
    EXPECT_NEAR(isotropic_coherence(nn, 1.8, 3.0), (1.0 + z) * std::exp(-z), 1e-12) << nn;
  }
  // gamma -> 1 as n B -> 0, decreasing in n.
  EXPECT_DOUBLE_EQ(isotropic_coherence(0.0, 2.0, 2.0), 1.0);
  EXPECT_NEAR(isotropic_coherence(1e-7, 2.0, 2.1), 1.0, 1e-5);
  double last = 1.0;
  for (double nn = 0.001; nn < 3; nn *= 1.5) {
    const double g = isotropic_coherence(nn, 1.9, 2.1);
    EXPECT_LT(g, last);
    EXPECT_GT(g, 0.0);
    last = g;
  }
  EXPECT_EQ(parse_coherence("isotropic"), Coherence::Isotropic);
  EXPECT_EQ(parse_coherence("full"), Coherence::Full);
  EXPECT_EQ(parse_coherence("none"), Coherence::None);
  EXPECT_THROW(parse_coherence("partial"), InputError);
}

// Which side of the truck an input is on, and its axle delay [s].
struct TruckInput {
  const char* name;
  bool left;
  double distance_behind_front;  // m
};
const TruckInput kTruck[6] = {{"fl", true, 0.0},         {"fr", false, 0.0},
                              {"ml", true, 3.4 + 0.625}, {"mr", false, 3.4 + 0.625},
                              {"rl", true, 3.4 + 1.975}, {"rr", false, 3.4 + 1.975}};

TEST(RoadInputs, TruckDelays) {
  const VehicleModel v = truck();
  ASSERT_EQ(v.road_inputs.size(), 6u);
  const double speed = 72.0 / 3.6;
  const RoadInputs road(v, RoadSpectrum::parse("gravel"), speed, Coherence::Isotropic);
  ASSERT_EQ(road.delays().size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(v.road_inputs[i].name, kTruck[i].name);
    EXPECT_NEAR(road.delays()[i], kTruck[i].distance_behind_front / speed, 1e-12) << kTruck[i].name;
  }
  EXPECT_THROW(RoadInputs(v, RoadSpectrum::parse("gravel"), 0.0, Coherence::Full), InputError);
  EXPECT_THROW(RoadInputs(v, RoadSpectrum::parse("gravel"), -3.0, Coherence::Full), InputError);
}

TEST(RoadInputs, TruckSpectralMatrixStructure) {
  const VehicleModel v = truck();
  const double speed = 15.0;
  const RoadSpectrum spec = RoadSpectrum::parse("iso8608:C");
  // The two wheel tracks: every input on a side runs on one track; the track
  // separation is the distance between the sides' mean lateral positions.
  double yl = 0, yr = 0;
  for (int i = 0; i < 6; ++i) (kTruck[i].left ? yl : yr) += v.road_inputs[i].y / 3.0;
  const double track = yl - yr;
  EXPECT_NEAR(track, 2.0 * (1.02 + 0.93 + 0.93) / 3.0, 1e-12);
  for (Coherence coh : {Coherence::Full, Coherence::None, Coherence::Isotropic}) {
    const RoadInputs road(v, spec, speed, coh);
    EXPECT_EQ(road.coherence(), coh);
    Eigen::MatrixXcd s;
    for (double f : {0.4, 1.3, 2.7, 8.0, 21.0}) {
      SCOPED_TRACE(std::string(coherence_name(coh)) + " f = " + std::to_string(f));
      road.spectral_matrix(f, s);
      ASSERT_EQ(s.rows(), 6);
      ASSERT_EQ(s.cols(), 6);
      const double gz = spec.spatial_psd(f / speed) / speed;
      const double w = 2.0 * M_PI * f;
      EXPECT_LT((s - s.adjoint()).norm(), 1e-14 * gz);
      for (int i = 0; i < 6; ++i)
        for (int k = 0; k < 6; ++k) {
          double gamma = 1.0;
          if (kTruck[i].left != kTruck[k].left) {
            if (coh == Coherence::None) gamma = 0.0;
            // w = 2: z K1(z), z = 2 pi n B (std::cyl_bessel_k as the independent K1).
            if (coh == Coherence::Isotropic) {
              const double z = 2.0 * M_PI * (f / speed) * track;
              gamma = z * std::cyl_bessel_k(1.0, z);
            }
          }
          const double dt = (kTruck[i].distance_behind_front - kTruck[k].distance_behind_front) / speed;
          const cd expect = gz * gamma * std::exp(cd(0.0, -w * dt));
          EXPECT_LT(std::abs(s(i, k) - expect), 1e-12 * gz) << i << "," << k;
        }
      // A spectral matrix is positive semidefinite.
      const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXcd>(s).eigenvalues();
      EXPECT_GT(ev.minCoeff(), -1e-12 * gz) << ev.transpose();
      if (coh == Coherence::Full) {
        EXPECT_NEAR(ev.maxCoeff(), 6.0 * gz, 1e-12 * gz);  // rank one
      }
    }
  }
}

// Full coherence, all inputs at one x (the half car): S = G_z ones, so the
// output PSD is G_z |sum_j h_j|^2, the single-track result.
TEST(RoadInputs, FullCoherenceZeroDelayIsSingleTrack) {
  const SystemModel sys =
      System::load(source_path("netlists/vehicles/half_car_roll.json")).build(default_registry());
  const VehicleModel& v = sys.vehicle;
  ASSERT_EQ(v.road_inputs.size(), 2u);
  const RoadSpectrum spec = RoadSpectrum::parse("gravel");
  const double speed = 25.0;
  const RoadInputs road(v, spec, speed, Coherence::Full);
  EXPECT_DOUBLE_EQ(road.delays()[0], 0.0);
  EXPECT_DOUBLE_EQ(road.delays()[1], 0.0);
  Eigen::MatrixXcd s;
  for (double f : {0.7, 3.0, 40.0}) {
    road.spectral_matrix(f, s);
    const double gz = spec.temporal_psd(f, speed);
    EXPECT_LT((s - gz * Eigen::MatrixXcd::Ones(2, 2)).norm(), 1e-15 * gz);
  }

  RandomResponseOptions opt;
  opt.psd_outputs = {"heave_acceleration", "sws.l", "tyre_force.tyre_r"};
  const RandomResponse res = random_response(sys, road, opt);
  ASSERT_TRUE(res.converged);
  const std::vector<OutputDef> defs = standard_outputs(v);
  CoupledResponse solver(sys);
  Eigen::MatrixXcd x;
  // Single track: the summed FRF columns, by Simpson in ln f over the band.
  const int n = 20000;  // even
  const double lo = std::log(opt.f_min_hz), hi = std::log(opt.f_max_hz), h = (hi - lo) / n;
  std::vector<double> acc(opt.psd_outputs.size(), 0.0);
  auto single_track = [&](double f, std::size_t o) {
    for (const OutputDef& d : defs)
      if (d.name == opt.psd_outputs[o])
        return std::norm(evaluate_output(d, cd(0.0, 2.0 * M_PI * f), x).sum()) * spec.temporal_psd(f, speed);
    ADD_FAILURE() << opt.psd_outputs[o];
    return 0.0;
  };
  for (int k = 0; k <= n; ++k) {
    const double f = std::exp(lo + k * h);
    solver.compute(cd(0.0, 2.0 * M_PI * f), x);
    const double wgt = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    for (std::size_t o = 0; o < acc.size(); ++o) acc[o] += wgt * h / 3.0 * single_track(f, o) * f;
  }
  // The PSDs on the response grid, point by point.
  for (std::size_t o = 0; o < opt.psd_outputs.size(); ++o) {
    const std::string& name = opt.psd_outputs[o];
    const std::vector<double>& psd = res.psd.at(name);
    ASSERT_EQ(psd.size(), res.psd_freqs_hz.size());
    for (std::size_t k = 0; k < psd.size(); k += 37) {
      const double f = res.psd_freqs_hz[k];
      solver.compute(cd(0.0, 2.0 * M_PI * f), x);
      const double expect = single_track(f, o);
      EXPECT_NEAR(psd[k], expect, 1e-9 * expect) << name << " at " << f << " Hz";
    }
    const std::string key = name.rfind("tyre_force.", 0) == 0 ? "tyre_force.r" : name;
    std::printf("[ 1 track  ] %-20s rms %.6e, summed-FRF Simpson %.6e (%.2e)\n", name.c_str(),
                res.rms.at(key), std::sqrt(acc[o]), res.rms.at(key) / std::sqrt(acc[o]) - 1);
    EXPECT_NEAR(res.rms.at(key), std::sqrt(acc[o]), 2e-3 * std::sqrt(acc[o])) << name;
  }
  // Symmetric vehicle, identical tracks: no roll.
  EXPECT_LT(res.rms.at("roll_angle"), 1e-12);
}

}  // namespace
}  // namespace hydronet::test
