#include <hydronet/analysis/iso2631.hpp>

#include <cmath>

#include <hydronet/base/constants.hpp>

namespace hydronet {

namespace {
// One-third-octave bands, base ten (IEC 61260-1): centres 10^(k/10) Hz, edges
// at centre * 10^(+-1/20); k runs over 10^-3 .. 10^4 Hz.
constexpr int first_band_index = -30, last_band_index = 40;
constexpr double band_edge_exponent = 0.05;
}  // namespace

std::complex<double> iso2631_weighting(Weighting w, double f_hz) {
  using c = std::complex<double>;
  using namespace iso2631;
  const c s(0.0, two_pi * f_hz);
  const double tau = two_pi;
  // Q1 = Q2 = 1/sqrt 2: Butterworth band limiting (Annex A).
  const double w1 = tau * highpass_hz, w2 = tau * lowpass_hz, q1 = 1.0 / std::sqrt(2.0), q2 = q1;
  const c hh = 1.0 / (1.0 + w1 / (q1 * s) + (w1 / s) * (w1 / s));
  const c hl = 1.0 / (1.0 + s / (q2 * w2) + (s / w2) * (s / w2));
  double f34 = wk_transition_hz;
  if (w == Weighting::Wd) f34 = wd_transition_hz;
  if (w == Weighting::We) f34 = we_transition_hz;
  const double w3 = tau * f34, w4 = tau * f34, q4 = transition_q;
  const c ht = (1.0 + s / w3) / (1.0 + s / (q4 * w4) + (s / w4) * (s / w4));
  c hs = 1.0;
  if (w == Weighting::Wk) {
    const double w5 = tau * wk_step_f5_hz, q5 = wk_step_q5, w6 = tau * wk_step_f6_hz, q6 = wk_step_q6;
    hs = (s * s + w5 * s / q5 + w5 * w5) / (s * s + w6 * s / q6 + w6 * w6);
  }
  return hh * hl * ht * hs;
}

std::vector<ThirdOctaveBand> third_octave_bands(double f_min, double f_max) {
  std::vector<ThirdOctaveBand> out;
  for (int k = first_band_index; k <= last_band_index; ++k) {
    const double fc = std::pow(10.0, k / 10.0);
    if (fc < f_min * (1 - 1e-9) || fc > f_max * (1 + 1e-9)) continue;
    out.push_back({fc, fc * std::pow(10.0, -band_edge_exponent), fc * std::pow(10.0, band_edge_exponent)});
  }
  return out;
}

}  // namespace hydronet
