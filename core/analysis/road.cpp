#include <hydronet/analysis/road.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <hydronet/base/constants.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/base/parameter.hpp>
#include <hydronet/vehicle/system.hpp>

namespace hydronet {

namespace {
// ISO 8608:2016, the classes' geometric-mean displacement PSD: G_d(n) =
// G_d(n0) (n/n0)^-w, w = 2, G_d(n0) = 4^(k+1) 1e-6 m^3 for class k = 1 (A) .. 8 (H).
constexpr double iso8608_n0_cycle_per_m = 0.1;       // reference spatial frequency n0
constexpr double iso8608_gd_unit_m3 = 1e-6;          // G_d(n0) of class k is 4^(k+1) of these
constexpr double iso8608_waviness = 2.0;             // w [1]
constexpr double iso8608_n_min_cycle_per_m = 0.011;  // the standard's band of n
constexpr double iso8608_n_max_cycle_per_m = 2.83;
// Wong, Theory of Ground Vehicles, "highway with gravel": S(n) = C n^-w, n in cycle/m.
constexpr double gravel_coefficient_m3 = 4.4e-6;
constexpr double gravel_waviness = 2.1;
// What a road table may hold: wavelengths from 100 km to 0.1 mm, and PSDs up
// to 1e10 m^3 (ISO 8608 class H extended to 1e-5 cycle/m is 2.6e7 m^3; a
// synthetic white-velocity road reaches a few 1e4). Beyond these a value is a
// typing error, and 1e308 overflows the output PSDs.
constexpr double table_n_min_cycle_per_m = 1e-5, table_n_max_cycle_per_m = 1e4;
constexpr double table_psd_max_m3 = 1e10;
}  // namespace

RoadSpectrum RoadSpectrum::parse(const std::string& spec) {
  RoadSpectrum r;
  r.name_ = spec;
  if (spec == "gravel") {
    r.kind_ = Kind::Power;
    r.coefficient_ = gravel_coefficient_m3;
    r.waviness_ = gravel_waviness;
    r.n_ref_ = 1.0;
    r.description_ =
        "gravel road: Wong's 'highway with gravel' fit S(n) = 4.4e-6 n^-2.1 m^3 (the paper's measured PSD is "
        "not public)";
    return r;
  }
  if (spec.rfind("iso8608:", 0) == 0 && spec.size() == 9 && spec[8] >= 'A' && spec[8] <= 'H') {
    const int k = spec[8] - 'A' + 1;
    r.kind_ = Kind::Power;
    r.coefficient_ = std::pow(4.0, k + 1) * iso8608_gd_unit_m3;
    r.waviness_ = iso8608_waviness;
    r.n_ref_ = iso8608_n0_cycle_per_m;
    r.n_min_ = iso8608_n_min_cycle_per_m;
    r.n_max_ = iso8608_n_max_cycle_per_m;
    r.description_ = std::string("ISO 8608 class ") + spec[8] +
                     ": G_d(0.1) = " + format_number(r.coefficient_) +
                     " m^3 (geometric mean), w = 2, 0.011-2.83 cycle/m";
    return r;
  }
  if (spec.rfind("table:", 0) == 0) {
    const std::string path = spec.substr(6);
    std::istringstream in;
    try {
      in.str(read_text_file(path, "road PSD table"));  // a regular file within the size limit
    } catch (const InputError& e) {
      throw InputError::for_field("road", e.what());
    }
    std::string line;
    int lineno = 0;
    while (std::getline(in, line)) {
      ++lineno;
      if (line.empty() || line[0] == '#') continue;
      std::replace(line.begin(), line.end(), ',', ' ');
      std::istringstream ss(line);
      double n, g;
      if (!(ss >> n >> g)) {
        if (lineno == 1) continue;  // header
        throw InputError(path + ":" + std::to_string(lineno) + ": expected 'n_cycle_per_m,psd_m3'");
      }
      const std::string at = path + ":" + std::to_string(lineno) + ": ";
      if (!(n >= table_n_min_cycle_per_m && n <= table_n_max_cycle_per_m))
        throw InputError(at + "n_cycle_per_m = " + format_number(n) + " violates " +
                         format_number(table_n_min_cycle_per_m) +
                         " <= n_cycle_per_m <= " + format_number(table_n_max_cycle_per_m));
      if (!(g >= 0 && g <= table_psd_max_m3) || !usable_real(g))
        throw InputError(at + "psd_m3 = " + format_number(g) + " violates 0 <= psd_m3 <= " +
                         format_number(table_psd_max_m3) + " (finite, not subnormal)");
      if (!r.table_n_.empty() && n <= r.table_n_.back())
        throw InputError(at + "n_cycle_per_m = " + format_number(n) + " must be above the previous row's " +
                         format_number(r.table_n_.back()) + " (increasing)");
      r.table_n_.push_back(n);
      r.table_g_.push_back(g);
    }
    if (r.table_n_.size() < 2) throw InputError(path + ": a road PSD table needs at least two rows");
    r.kind_ = Kind::Table;
    r.waviness_ = 2.0;
    r.description_ = "table " + path + " (" + std::to_string(r.table_n_.size()) + " rows)";
    return r;
  }
  throw InputError::for_field("road", spec + ": expected gravel, iso8608:A..H or table:FILE");
}

double RoadSpectrum::spatial_psd(double n) const {
  if (!(n > 0)) return 0.0;
  if (kind_ == Kind::Power) {
    if (n < n_min_ || n > n_max_) return 0.0;
    return coefficient_ * std::pow(n / n_ref_, -waviness_);
  }
  if (n < table_n_.front() || n > table_n_.back()) return 0.0;
  const auto it = std::upper_bound(table_n_.begin(), table_n_.end(), n);
  const std::size_t i =
      std::min<std::size_t>(static_cast<std::size_t>(it - table_n_.begin()), table_n_.size() - 1);
  const double n0 = table_n_[i - 1], n1 = table_n_[i], g0 = table_g_[i - 1], g1 = table_g_[i];
  if (g0 <= 0 || g1 <= 0) return g0 + (g1 - g0) * (n - n0) / (n1 - n0);
  return g0 * std::pow(g1 / g0, std::log(n / n0) / std::log(n1 / n0));
}

void check_speed_kmh(double speed_kmh) {
  if (!OperatingPoint::valid_speed(speed_kmh))
    throw InputError::for_field("speed_kmh", format_number(speed_kmh) + ": the speed must be " +
                                                 format_number(OperatingPoint::min_speed_kmh) + " .. " +
                                                 format_number(OperatingPoint::max_speed_kmh) +
                                                 " km/h (a creep to above the land speed record)");
}

Coherence parse_coherence(const std::string& t) {
  if (t == "isotropic") return Coherence::Isotropic;
  if (t == "full") return Coherence::Full;
  if (t == "none") return Coherence::None;
  throw InputError::for_field("coherence", t + ": expected isotropic, full or none");
}

const char* coherence_name(Coherence c) {
  switch (c) {
    case Coherence::Isotropic:
      return "isotropic";
    case Coherence::Full:
      return "full";
    case Coherence::None:
      return "none";
  }
  return "";
}

double isotropic_coherence(double n, double b, double w) {
  const double z = two_pi * n * b;
  if (z < 1e-12) return 1.0;
  if (z > 700.0) return 0.0;  // z^nu K_nu(z) ~ e^-z: below 1e-300 (and cyl_bessel_k would throw)
  const double nu = 0.5 * w;
  // [2/Gamma(nu)] (z/2)^nu K_nu(z)
  return 2.0 / std::tgamma(nu) * std::pow(0.5 * z, nu) * std::cyl_bessel_k(nu, z);
}

RoadInputs::RoadInputs(const VehicleModel& v, RoadSpectrum spectrum, double speed, Coherence coherence)
    : spectrum_(std::move(spectrum)), speed_(speed), coherence_(coherence) {
  if (!OperatingPoint::valid_speed(speed * kmh_per_m_per_s))
    throw InputError::for_field("speed_m_s",
                                format_number(speed) + " m/s: the speed must be " +
                                    format_number(OperatingPoint::min_speed_kmh / kmh_per_m_per_s) + " .. " +
                                    format_number(OperatingPoint::max_speed_kmh / kmh_per_m_per_s) + " m/s");
  if (v.road_inputs.empty()) throw InputError(v.file + ": the vehicle has no road inputs");
  double lead = -1e300;
  for (const auto& r : v.road_inputs) lead = std::max(lead, r.x);
  double yl = 0, yr = 0;
  int nl = 0, nr = 0;
  for (const auto& r : v.road_inputs) {
    delay_.push_back((lead - r.x) / speed);
    y_.push_back(r.y);
    if (r.y >= 0) {
      yl += r.y;
      ++nl;
    } else {
      yr += r.y;
      ++nr;
    }
  }
  if (nl > 0 && nr > 0) track_ = yl / nl - yr / nr;
  num_tracks_ = (nl > 0 && nr > 0) ? 2 : 1;
  for (double y : y_) track_of_.push_back(num_tracks_ == 2 && y < 0 ? 1 : 0);
}

double RoadInputs::track_coherence(double f_hz) const {
  if (num_tracks_ == 1) return 1.0;
  switch (coherence_) {
    case Coherence::Full:
      return 1.0;
    case Coherence::None:
      return 0.0;
    case Coherence::Isotropic:
      break;
  }
  return isotropic_coherence(f_hz / speed_, track_, spectrum_.waviness());
}

void RoadInputs::spectral_matrix(double f_hz, Eigen::MatrixXcd& s) const {
  const int n = static_cast<int>(delay_.size());
  if (s.rows() != n || s.cols() != n) s.resize(n, n);
  const double g = spectrum_.temporal_psd(f_hz, speed_);
  const double gamma01 = track_coherence(f_hz);
  const double w = two_pi * f_hz;
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < n; ++k) {
      const double gamma = track_of_[i] == track_of_[k] ? 1.0 : gamma01;
      s(i, k) = g * gamma * std::polar(1.0, -w * (delay_[i] - delay_[k]));
    }
}

}  // namespace hydronet
