// Random road inputs (ISO 8608, the paper's gravel road, user tables) and the
// six-track spectral matrix of a multi-axle vehicle.
//
// Spatial displacement PSD G_d(n) [m^3 = m^2/(cycle/m)], n [cycle/m]:
//   iso8608:A..H   G_d(n) = G_d(n0) (n/n0)^-2, n0 = 0.1 cycle/m, geometric-mean
//                  G_d(n0) = 4^(k+1) 1e-6 m^3 (k = 1 for A ... 8 for H),
//                  zero outside the standard's band 0.011 <= n <= 2.83 cycle/m.
//   gravel         S(n) = 4.4e-6 n^-2.1 (Wong, Theory of Ground Vehicles,
//                  "highway with gravel"; the paper's measured spectrum, Ding &
//                  Ma 2000, is not public). Waviness w = 2.1.
//   table:FILE     CSV "n_cycle_per_m,psd_m3" rows, log-log interpolation,
//                  zero outside the table.
// Temporal one-sided PSD at speed v [m/s]: G_z(f) = G_d(f/v)/v [m^2/Hz].
// Multi-input: road input i (a tyre contact at x_i, y_i) sees the profile of
// its track delayed by tau_i = (x_lead - x_i)/v; inputs on the same side
// share a track. Cross-spectrum S_ik(f) = G_z(f) gamma_ik(n) exp(-j w (tau_i - tau_k)),
// gamma = 1 on one track; between the left and right tracks, B the distance
// between the mean y of the left (y >= 0) and of the right inputs (one B for
// every pair: with a per-pair |y_i - y_k| two inputs of one track would see
// different coherences with a third input and S would not be positive semidefinite):
//   isotropic  gamma = [2/Gamma(w/2)] (pi n B)^(w/2) K_(w/2)(2 pi n B)   (z K1(z) for w = 2)
//   full       gamma = 1;   none   gamma = 0.
#pragma once

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <hydronet/vehicle/vehicle.hpp>

namespace hydronet {

enum class Coherence { Isotropic, Full, None };

class RoadSpectrum {
 public:
  // "gravel", "iso8608:C", "table:FILE". Throws InputError::for_field("road", ...).
  static RoadSpectrum parse(const std::string& spec);
  double spatial_psd(double n_cycle_per_m) const;  // G_d(n) [m^3]
  double temporal_psd(double f_hz, double speed_m_s) const {
    return spatial_psd(f_hz / speed_m_s) / speed_m_s;
  }
  double waviness() const { return waviness_; }
  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }

 private:
  std::string name_, description_;
  enum class Kind { Power, Table } kind_ = Kind::Power;
  double coefficient_ = 0, waviness_ = 2, n_ref_ = 1, n_min_ = 0, n_max_ = 1e300;
  std::vector<double> table_n_, table_g_;
};

// Throws InputError::for_field("coherence", ...) for another name.
Coherence parse_coherence(const std::string& text);
// A forward speed [km/h] given by a caller: finite and > 0, else
// InputError::for_field("speed_kmh", ...). The one check of a speed argument.
void check_speed_kmh(double speed_kmh);
const char* coherence_name(Coherence c);

// Left/right coherence gamma(n) for track separation B [m] and waviness w.
double isotropic_coherence(double n_cycle_per_m, double track_m, double waviness);

// The road inputs' spectral matrix at one frequency (n_road x n_road, Hermitian).
class RoadInputs {
 public:
  RoadInputs(const VehicleModel& vehicle, RoadSpectrum spectrum, double speed_m_s, Coherence coherence);
  void spectral_matrix(double f_hz, Eigen::MatrixXcd& s) const;  // s resized once
  // The same matrix in factored form S = G_z(f) E Gamma E^H: E (n_road x
  // n_tracks) has E(i, track(i)) = exp(-j w tau_i), Gamma (n_tracks x n_tracks)
  // the track coherences (1 on the diagonal). Output PSDs then need one
  // n_tracks-wide solve instead of n_road columns. Track 0 is the left (y >= 0).
  int num_tracks() const { return num_tracks_; }
  int track(int input) const { return track_of_[input]; }
  double track_coherence(double f_hz) const;  // Gamma_01 (1 with a single track)
  double speed() const { return speed_; }
  const RoadSpectrum& spectrum() const { return spectrum_; }
  Coherence coherence() const { return coherence_; }
  const std::vector<double>& delays() const { return delay_; }

 private:
  RoadSpectrum spectrum_;
  double speed_;
  Coherence coherence_;
  std::vector<double> delay_, y_;
  double track_ = 0;           // left/right track separation B [m]
  std::vector<int> track_of_;  // road input -> track (0 .. num_tracks_-1)
  int num_tracks_ = 1;
};

}  // namespace hydronet
