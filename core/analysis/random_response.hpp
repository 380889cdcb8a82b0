// Random-road response: output PSDs S_y = H S_w H^H and RMS values by
// integration over a band, on a log-spaced frequency grid refined (intervals
// doubled) until every reported RMS value changes by less than the tolerance.
// The grid is aligned with the one-third-octave bands (band edges
// 10^((k +- 1/2)/10) Hz are grid points, `points_per_band` intervals in each),
// so the band-weighted a_w integrals have no partial intervals. With the road's
// track factor S_w = G_z E Gamma E^H (road.hpp) each frequency costs one
// network factorisation and an n_tracks-wide vehicle solve.
//
// Reported (keys as in the JSON of `hydronet response`):
//   roll_angle, suspension_roll_angle, pitch_angle [rad], heave_acceleration [m s^-2],
//   a_w [m s^-2]: ISO 2631-1 (paper eq. 22) over one-third-octave bands 0.5-80 Hz,
//     a_w^2 = sum_i (k_b W_k,i s_b,i)^2 + (k_p W_e,i s_p,i)^2 + (k_r W_e,i s_r,i)^2,
//     s_i the band RMS of the heave, pitch and roll accelerations, W at the band
//     centre, k_b = 1, k_p = 0.4 m/rad, k_r = 0.63 m/rad;
//   sws.<strut> [m]; dlc.<road input> = sigma(tyre force)/static tyre load [1],
//   tyre_force.<road input> [N] (both summed over the tyres on that road input);
//   wheel_station_mode_displacement.<mode>, wheel_station_mode_force.<mode>.
// Static tyre loads come from the vehicle's static equilibrium under gravity
// (K x = F_g).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <hydronet/analysis/road.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

struct RandomResponseOptions {
  double f_min_hz = 0.5, f_max_hz = 80.0;  // RMS band
  double tolerance = 1e-3;                 // relative change between refinements
  int points_per_band = 8;                 // intervals per 1/3-octave band, first grid
  int max_points = 65537;                  // largest grid
  // PSDs to keep on the final grid (output names of outputs.hpp).
  std::vector<std::string> psd_outputs{
      "roll_angle",         "suspension_roll_angle",           "pitch_angle",
      "heave_acceleration", "wheel_station_displacement.roll", "wheel_station_displacement.warp"};
};

struct RandomResponse {
  std::map<std::string, double> rms;          // see above
  std::map<std::string, double> static_load;  // per road input [N]
  int grid_points = 0;
  bool converged = false;
  double last_change = 0;  // max relative RMS change of the last refinement
  std::vector<double> psd_freqs_hz;
  std::map<std::string, std::vector<double>> psd;  // one-sided [unit^2/Hz]
};

// The options a caller chose, checked before any solve (the one check):
// InputError::for_field "band_hz" unless kMinFrequencyHz <= f_min_hz < f_max_hz <=
// kMaxFrequencyHz (frequency_grid.hpp),
// or "tolerance" unless 0 < tolerance < 1.
void check_random_response_options(const RandomResponseOptions& options);

RandomResponse random_response(const SystemModel& system, const RoadInputs& road,
                               const RandomResponseOptions& options = {});

// The keys random_response() reports for this vehicle, in a stable order
// (body indexes, a_w, sws.*, dlc.*, tyre_force.*, wheel-station modes), with units.
struct MetricInfo {
  std::string key, unit;
};
std::vector<MetricInfo> random_response_metrics(const VehicleModel& vehicle);

}  // namespace hydronet
