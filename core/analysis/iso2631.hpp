// ISO 2631-1 frequency weightings (analog definitions of ISO 2631-1 Annex A /
// ISO 8041-1) and one-third-octave bands.
//   H(s) = H_h H_l H_t H_s
//   H_h = 1/(1 + w1/(Q1 s) + (w1/s)^2)              high-pass, Q1 = 1/sqrt 2
//   H_l = 1/(1 + s/(Q2 w2) + (s/w2)^2)              low-pass,  Q2 = 1/sqrt 2
//   H_t = K (1 + s/w3) / (1 + s/(Q4 w4) + (s/w4)^2) a-v transition
//   H_s = (s^2 + w5 s/Q5 + w5^2)/(s^2 + w6 s/Q6 + w6^2) (w5/w6)^... upward step, unity at high f
// Wk (vertical, seat): f1 0.4, f2 100, f3 = f4 12.5, Q4 0.63, f5 2.37, Q5 0.91, f6 3.35, Q6 0.91.
// We (rotational):     f1 0.4, f2 100, f3 = f4 1, Q4 0.63, no step.
// Wd (horizontal):     f1 0.4, f2 100, f3 = f4 2, Q4 0.63, no step.
// One-third-octave bands: exact centres f_c = 10^(k/10), edges f_c 10^(+-1/20).
#pragma once

#include <complex>
#include <vector>

namespace hydronet {

// Constants of ISO 2631-1:1997 (the comfort evaluation the paper's eq. 22 uses).
namespace iso2631 {
// Annex A (transfer-function parameters): band limiting, common to every weighting [Hz].
inline constexpr double highpass_hz = 0.4;   // f1
inline constexpr double lowpass_hz = 100.0;  // f2
// Annex A: a-v transition f3 = f4 [Hz] and its Q4 [1].
inline constexpr double wk_transition_hz = 12.5;
inline constexpr double wd_transition_hz = 2.0;
inline constexpr double we_transition_hz = 1.0;
inline constexpr double transition_q = 0.63;
// Annex A: Wk's upward step f5, Q5, f6, Q6 [Hz, 1].
inline constexpr double wk_step_f5_hz = 2.37;
inline constexpr double wk_step_q5 = 0.91;
inline constexpr double wk_step_f6_hz = 3.35;
inline constexpr double wk_step_q6 = 0.91;
// Clause 8.2 (comfort), seat surface (the paper's eq. 22): multiplying factors k of the vertical
// translation [1] and of the pitch (r_y) and roll (r_x) rotations [m/rad].
inline constexpr double k_vertical = 1.0;
inline constexpr double k_pitch = 0.4;
inline constexpr double k_roll = 0.63;
// Clause 8 (comfort): the frequency range of the evaluation [Hz].
inline constexpr double band_low_hz = 0.5;
inline constexpr double band_high_hz = 80.0;
}  // namespace iso2631

enum class Weighting { Wk, Wd, We };

std::complex<double> iso2631_weighting(Weighting w, double f_hz);

struct ThirdOctaveBand {
  double centre_hz, lower_hz, upper_hz;
};
// Bands whose exact centres lie in [f_min, f_max] (0.5..80 Hz gives 23).
std::vector<ThirdOctaveBand> third_octave_bands(double f_min_hz = iso2631::band_low_hz,
                                                double f_max_hz = iso2631::band_high_hz);

}  // namespace hydronet
