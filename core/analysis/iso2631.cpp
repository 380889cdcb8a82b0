#include <hydronet/analysis/iso2631.hpp>

#include <cmath>

namespace hydronet {

std::complex<double> iso2631_weighting(Weighting w, double f_hz) {
  using c = std::complex<double>;
  const c s(0.0, 2.0 * M_PI * f_hz);
  const double tau = 2.0 * M_PI;
  const double w1 = tau * 0.4, w2 = tau * 100.0, q1 = 1.0 / std::sqrt(2.0), q2 = q1;
  const c hh = 1.0 / (1.0 + w1 / (q1 * s) + (w1 / s) * (w1 / s));
  const c hl = 1.0 / (1.0 + s / (q2 * w2) + (s / w2) * (s / w2));
  double f34 = 12.5;
  if (w == Weighting::Wd) f34 = 2.0;
  if (w == Weighting::We) f34 = 1.0;
  const double w3 = tau * f34, w4 = tau * f34, q4 = 0.63;
  const c ht = (1.0 + s / w3) / (1.0 + s / (q4 * w4) + (s / w4) * (s / w4));
  c hs = 1.0;
  if (w == Weighting::Wk) {
    const double w5 = tau * 2.37, q5 = 0.91, w6 = tau * 3.35, q6 = 0.91;
    hs = (s * s + w5 * s / q5 + w5 * w5) / (s * s + w6 * s / q6 + w6 * w6);
  }
  return hh * hl * ht * hs;
}

std::vector<ThirdOctaveBand> third_octave_bands(double f_min, double f_max) {
  std::vector<ThirdOctaveBand> out;
  for (int k = -30; k <= 40; ++k) {
    const double fc = std::pow(10.0, k / 10.0);
    if (fc < f_min * (1 - 1e-9) || fc > f_max * (1 + 1e-9)) continue;
    out.push_back({fc, fc * std::pow(10.0, -0.05), fc * std::pow(10.0, 0.05)});
  }
  return out;
}

}  // namespace hydronet
