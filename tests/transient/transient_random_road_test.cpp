// Oracles for a random-road transient (tri-axle TUCS, gravel road, 72 km/h).
//
// 1. Parseval, exact for this realisation: the road is a finite Fourier series
//    of period P, so once the start-up has died away every output is periodic,
//    and its mean square over one period is sum_k |Y_k|^2 / 2, Y_k = sum_i
//    H_i(j w_k) c_(track i),k e^(-j w_k tau_i): the frequency-domain FRF
//    (CoupledResponse) applied to the series' own amplitudes and the axle
//    delays. Bound: 3e-4 of the RMS (IDA at rtol 1e-8, the road's cubic
//    Hermite grid, the start-up left after 8 s; 4e-5 is what it is).
// 2. Statistics: with full left/right coherence the mean square does not
//    depend on the phases, and equals the frequency domain's RMS integral
//    (random_response) up to the series' quadrature of the band at 1/P =
//    0.05 Hz. Bound: 2 % of the RMS; roll is zero by symmetry there. (With isotropic coherence the mean
//    square of one realisation scatters about the same value by a few per cent; the Parseval check covers
//    that case exactly.)
#include <cmath>
#include <complex>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <hydronet/analysis/random_response.hpp>
#include <hydronet/analysis/road.hpp>
#include <hydronet/analysis/transient.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/outputs.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kKmh = 72.0, kPeriod = 20.0, kSettle = 8.0, kDt = 1e-3;

const std::vector<std::string> kOutputs = {"roll_angle", "pitch_angle", "heave_acceleration",
                                           "sws.fl",     "sws.mr",      "tyre_force.tyre_rl"};

// Mean square of each output over [kSettle, kSettle + kPeriod) of a transient.
std::map<std::string, double> transient_mean_square(const SystemModel& model, const std::string& road) {
  TransientInputs in = parse_transient_inputs({road});
  in.speed_kmh = kKmh;
  TransientOptions opt;
  opt.model = "linear";  // the frequency domain's model: what the oracle compares with
  opt.t_end = kSettle + kPeriod;
  opt.dt_output = kDt;
  opt.rtol = 1e-8;
  opt.max_order = 5;
  opt.outputs = kOutputs;
  const TransientResult r = transient(model, in, opt);
  EXPECT_TRUE(r.complete) << r.failure;
  std::map<std::string, double> ms;
  const auto first = static_cast<std::size_t>(std::lround(kSettle / kDt));
  const auto count = static_cast<std::size_t>(std::lround(kPeriod / kDt));
  for (std::size_t o = 0; o < r.names.size(); ++o) {
    double sum = 0;
    for (std::size_t k = first; k < first + count; ++k) sum += r.values[o][k] * r.values[o][k];
    ms[r.names[o]] = sum / static_cast<double>(count);  // exact for a trigonometric polynomial below Nyquist
  }
  return ms;
}

TEST(TransientRandomRoad, MeanSquareOverAPeriodIsParsevalsSumOfTheFrf) {
  const System sys = System::load(test::source_path("netlists/systems/tri_axle_tucs.json"));
  const SystemModel model = sys.build(default_registry());
  const std::string spec = "random:road=gravel,coherence=isotropic,seed=7,period=20,fade=1";
  const std::map<std::string, double> ms = transient_mean_square(model, spec);

  // The same realisation, as the transient makes it.
  const VehicleModel& v = model.vehicle;
  const double speed = kKmh / 3.6;
  double yl = 0, yr = 0, x_lead = -1e300;
  int nl = 0, nr = 0;
  for (const auto& r : v.road_inputs) {
    (r.y >= 0 ? (yl += r.y, ++nl) : (yr += r.y, ++nr));
    x_lead = std::max(x_lead, r.x);
  }
  RoadEvent road = RoadEvent::parse(spec);
  road.realise(speed, yl / nl - yr / nr);
  const RoadRealisation& re = *road.realisation();
  std::map<std::string, OutputDef> defs;
  for (const auto& d : standard_outputs(v)) defs[d.name] = d;

  CoupledResponse resp(model);
  Eigen::MatrixXcd x;
  std::map<std::string, double> parseval;
  for (std::size_t k = 0; k < re.n.size(); ++k) {
    const double w = 2 * kPi * re.n[k] * speed;
    const std::complex<double> s(0, w);
    resp.compute(s, x);
    for (const auto& name : kOutputs) {
      const Eigen::RowVectorXcd h = evaluate_output(defs.at(name), s, x);
      std::complex<double> y = 0;
      for (std::size_t i = 0; i < v.road_inputs.size(); ++i) {
        const int track = v.road_inputs[i].y >= 0 ? 0 : 1;
        const double tau = (x_lead - v.road_inputs[i].x) / speed;
        y += h[static_cast<Eigen::Index>(i)] * re.c[track][k] * std::exp(std::complex<double>(0, -w * tau));
      }
      parseval[name] += 0.5 * std::norm(y);
    }
  }
  for (const auto& name : kOutputs) {
    const double a = std::sqrt(ms.at(name)), b = std::sqrt(parseval.at(name));
    EXPECT_NEAR(a, b, 3e-4 * b) << name;
    std::printf("%-22s RMS transient %.6e, Parseval %.6e, relative difference %.1e\n", name.c_str(), a, b,
                std::fabs(a - b) / b);
  }
}

TEST(TransientRandomRoad, FullCoherenceMeanSquareEqualsTheFrequencyDomainRms) {
  const System sys = System::load(test::source_path("netlists/systems/tri_axle_tucs.json"));
  const SystemModel model = sys.build(default_registry());
  const std::map<std::string, double> ms =
      transient_mean_square(model, "random:road=gravel,coherence=full,seed=3,period=20,fade=1");
  const RoadInputs road(model.vehicle, RoadSpectrum::parse("gravel"), kKmh / 3.6, Coherence::Full);
  RandomResponseOptions ro;
  ro.tolerance = 1e-6;
  const RandomResponse rr = random_response(model, road, ro);
  for (const auto& [name, key] :
       std::vector<std::pair<std::string, std::string>>{{"pitch_angle", "pitch_angle"},
                                                        {"heave_acceleration", "heave_acceleration"},
                                                        {"sws.fl", "sws.fl"},
                                                        {"sws.mr", "sws.mr"}}) {
    const double a = std::sqrt(ms.at(name)), b = rr.rms.at(key);
    EXPECT_NEAR(a, b, 0.02 * b) << name;
    std::printf("%-22s RMS transient %.6e, frequency domain %.6e, relative difference %.1e\n", name.c_str(),
                a, b, std::fabs(a - b) / b);
  }
}

}  // namespace
}  // namespace hydronet
