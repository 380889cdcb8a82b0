// The transient (IDA on the lumped DAE) against the frequency domain: the
// response of a linear system to a road bump is the inverse Fourier transform
// of H(j w) W(j w), H from the coupled frequency-domain solve of the same
// lumped network (CoupledResponse: StrutStiffness, a different assembly and
// solver) and W the bump's Fourier transform (Gauss-Legendre quadrature of
// its closed-form profile). The inverse transform is the Fourier series of
// period T (Poisson summation): the response has decayed long before T, so the
// periodic images add nothing measurable.
#include <cmath>
#include <complex>
#include <cstdio>
#include <ostream>
#include <vector>

#include <gtest/gtest.h>

#include <hydronet/analysis/transient.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/outputs.hpp>

#include "support/test_support.hpp"

namespace hydronet {
namespace {

constexpr double kPi = 3.14159265358979323846;

// 8-point Gauss-Legendre nodes and weights on [-1, 1].
constexpr double kGaussX[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                               -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                               0.7966664774136267,  0.9602898564975363};
constexpr double kGaussW[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                               0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                               0.2223810344533745, 0.1012285362903763};

// Fourier transform of the time profile p(t) = H (1 - cos(2 pi (t - t0)/Tb)) / 2 on [t0, t0 + Tb].
std::complex<double> bump_transform(double w, double height, double t0, double tb) {
  constexpr int panels = 64;
  std::complex<double> sum = 0;
  for (int p = 0; p < panels; ++p) {
    const double a = tb * p / panels, b = tb * (p + 1) / panels;
    for (int k = 0; k < 8; ++k) {
      const double tau = 0.5 * (a + b) + 0.5 * (b - a) * kGaussX[k];
      const double v = 0.5 * height * (1 - std::cos(2 * kPi * tau / tb));
      sum += 0.5 * (b - a) * kGaussW[k] * v * std::exp(std::complex<double>(0, -w * tau));
    }
  }
  return sum * std::exp(std::complex<double>(0, -w * t0));
}

struct Case {
  const char* system;
  const char* track;  // of the bump
  int max_order;
};

// The case's name in test listings (not its bytes, which hold pointers).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.system << ", bump on " << c.track << ", BDF" << c.max_order;
}

class TransientOracle : public ::testing::TestWithParam<Case> {};

TEST_P(TransientOracle, BumpResponseEqualsInverseFourierTransformOfTheFrf) {
  const Case c = GetParam();
  const System sys = System::load(test::source_path(std::string("netlists/systems/") + c.system));
  const SystemModel model = sys.build(default_registry());
  // The frequency domain on the very lumped network the transient integrates.
  SystemModel lumped = model;
  lumped.network = model.lumped_network;

  const double height = 0.02, length = 0.5, start = 2.0, kmh = 36.0;
  const double v = kmh / 3.6;
  TransientInputs in;
  in.road.push_back(RoadEvent::parse(std::string("bump:height=20 mm,length=0.5,start=2,track=") + c.track));
  in.speed_kmh = kmh;
  TransientOptions opt;
  opt.model = "linear";  // the frequency domain's model: what the oracle compares with
  opt.t_end = 3.0;
  opt.dt_output = 0.01;
  opt.rtol = 1e-9;
  opt.max_order = c.max_order;
  const TransientResult tr = transient(model, in, opt);
  ASSERT_TRUE(tr.complete) << tr.failure;

  // The road inputs' transforms: input k on the bump's track sees it delayed by (x_lead - x_k)/v.
  const VehicleModel& veh = model.vehicle;
  double x_lead = -1e300;
  for (const auto& r : veh.road_inputs) x_lead = std::max(x_lead, r.x);
  const std::string track = c.track;
  std::vector<double> delay;
  std::vector<bool> on;
  for (const auto& r : veh.road_inputs) {
    delay.push_back((x_lead - r.x) / v);
    const bool left = r.y >= 0;
    on.push_back(track == "both" || (track == "left") == left);
  }
  std::vector<OutputDef> defs;
  for (const auto& d : standard_outputs(veh))
    for (const auto& name : tr.names)
      if (d.name == name) defs.push_back(d);
  ASSERT_EQ(defs.size(), tr.names.size());

  const double period = 32.0, f_max = 2000.0;
  const int m_max = static_cast<int>(f_max * period);
  CoupledResponse resp(lumped);
  Eigen::MatrixXcd x;
  std::vector<std::vector<double>> fft(defs.size(), std::vector<double>(tr.time.size(), 0.0));
  for (int m = 0; m <= m_max; ++m) {
    const double w = 2 * kPi * m / period;
    // The struts-held network is singular at exactly 0 Hz (a closed circuit
    // fixes no mean pressure); the response is continuous there, and 1e-7 rad/s
    // changes Y_0 by far less than the tolerance.
    const std::complex<double> s(0, m == 0 ? 1e-7 : w);
    resp.compute(s, x);
    const std::complex<double> p = bump_transform(w, height, start / v, length / v);
    for (std::size_t o = 0; o < defs.size(); ++o) {
      // The state part only: the direct feedthrough (w0 + s w1)^T W is added
      // exactly in the time domain below (its transform decays too slowly for
      // a truncated series).
      const Eigen::RowVectorXcd h =
          evaluate_output(defs[o], s, x) -
          (defs[o].w0.cast<std::complex<double>>() + s * defs[o].w1.cast<std::complex<double>>()).transpose();
      std::complex<double> y = 0;
      for (Eigen::Index k = 0; k < h.size(); ++k)
        if (on[static_cast<std::size_t>(k)])
          y += h[k] * p * std::exp(std::complex<double>(0, -w * delay[static_cast<std::size_t>(k)]));
      // y(t) = (1/T) [Y_0 + 2 sum_{m >= 1} Re(Y_m e^{j w t})]
      const double weight = (m == 0 ? 1.0 : 2.0) / period;
      const std::complex<double> step = std::exp(std::complex<double>(0, w * opt.dt_output));
      std::complex<double> e = 1;  // e^{j w t_k}, t_k = k dt
      for (std::size_t k = 0; k < tr.time.size(); ++k) {
        fft[o][k] += weight * (y * e).real();
        e *= step;
        if (k % 64 == 63)
          e = std::exp(std::complex<double>(0, w * tr.time[k + 1 < tr.time.size() ? k + 1 : k]));
      }
    }
  }
  // The direct part, from the bump's profile at each input.
  for (std::size_t o = 0; o < defs.size(); ++o)
    for (std::size_t k = 0; k < tr.time.size(); ++k)
      for (Eigen::Index i = 0; i < defs[o].w0.size(); ++i) {
        if (!on[static_cast<std::size_t>(i)]) continue;
        const double tau = (tr.time[k] - delay[static_cast<std::size_t>(i)]) * v / length - start / length;
        if (tau <= 0 || tau >= 1) continue;
        const double w = 0.5 * height * (1 - std::cos(2 * kPi * tau));
        const double rate = 0.5 * height * 2 * kPi * std::sin(2 * kPi * tau) * v / length;
        fft[o][k] += defs[o].w0[i] * w + defs[o].w1[i] * rate;
      }
  int compared = 0;
  double worst = 0;
  for (std::size_t o = 0; o < defs.size(); ++o) {
    double peak = 0, err = 0;
    for (std::size_t k = 0; k < tr.time.size(); ++k) {
      peak = std::max(peak, std::fabs(fft[o][k]));
      err = std::max(err, std::fabs(fft[o][k] - tr.values[o][k]));
    }
    if (peak == 0) continue;  // an output the bump does not reach (by symmetry)
    ++compared;
    worst = std::max(worst, err / peak);
    EXPECT_LE(err, 1e-5 * peak) << c.system << " " << tr.names[o] << ": peak " << peak << ", max error "
                                << err;
  }
  EXPECT_GE(compared, 3);
  std::printf("%s: %d outputs, largest error %.2e of the peak, %ld IDA steps\n", c.system, compared, worst,
              tr.steps);
}

INSTANTIATE_TEST_SUITE_P(ShippedSystems, TransientOracle,
                         ::testing::Values(Case{"quarter_car_strut.json", "both", 5},
                                           Case{"half_car_his.json", "left", 5},
                                           Case{"tri_axle_tucs.json", "left", 5},
                                           Case{"tri_axle_his.json", "left", 5}),
                         [](const auto& param_info) {
                           std::string n = param_info.param.system;
                           return n.substr(0, n.find('.'));
                         });

}  // namespace
}  // namespace hydronet
