#include <hydronet/analysis/road_event.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <sstream>

#include <unsupported/Eigen/FFT>

#include <hydronet/analysis/road.hpp>

#include <hydronet/base/constants.hpp>
#include <hydronet/base/diagnostics.hpp>
#include <hydronet/base/json_io.hpp>
#include <hydronet/base/parameter.hpp>
#include <hydronet/base/units.hpp>

namespace hydronet {

namespace {

constexpr double pi = 0.5 * two_pi;

// Road heights and event lengths a road can have [m]: a kerb is 0.2 m, a
// ditch a metre; events from 1 mm to 10 km long, starting within 100 km.
constexpr double kMaxRoadHeight = 10.0, kMinEventLength = 1e-3, kMaxDistance = 1e5;
// Source-waveform times [s] and frequencies [Hz].
constexpr double kMaxTime = 1e6, kMinRise = 1e-9, kMaxFrequency = 1e6;

[[noreturn]] void fail(const std::string& spec, const std::string& why) {
  throw InputError::for_field("input", "'" + spec + "': " + why);
}

// "KIND:k=v,k=v" -> kind and the key/value texts. A table's file may hold
// commas, so "file=" takes the rest of the text.
std::string split_spec(const std::string& spec, std::map<std::string, std::string>& kv) {
  const auto colon = spec.find(':');
  std::string kind = spec.substr(0, colon);
  if (colon == std::string::npos) return kind;
  std::string rest = spec.substr(colon + 1);
  while (!rest.empty()) {
    std::string item;
    if (rest.rfind("file=", 0) == 0) {
      item = rest;
      rest.clear();
    } else {
      const auto comma = rest.find(',');
      item = rest.substr(0, comma);
      rest = comma == std::string::npos ? "" : rest.substr(comma + 1);
    }
    const auto eq = item.find('=');
    if (eq == std::string::npos || eq == 0) fail(spec, "expected key=value, got '" + item + "'");
    const std::string key = item.substr(0, eq);
    if (!kv.emplace(key, item.substr(eq + 1)).second) fail(spec, "key '" + key + "' given twice");
  }
  return kind;
}

// Reads kv[key] as a quantity of `unit`, within [lo, hi]; `fallback` when absent.
double number(const std::string& spec, std::map<std::string, std::string>& kv, const std::string& key,
              const std::string& unit, double fallback, double lo, double hi) {
  auto it = kv.find(key);
  if (it == kv.end()) return fallback;
  const Quantity q = parse_quantity(it->second, unit);
  if (!q.ok) fail(spec, key + " = \"" + it->second + "\" " + q.error);
  if (!usable_real(q.value) || q.value < lo || q.value > hi)
    fail(spec, key + " = " + it->second + " violates " + format_number(lo) + " <= " + key +
                   " <= " + format_number(hi) + (unit == "1" ? "" : " [" + unit + "]"));
  kv.erase(it);
  return q.value;
}

void no_leftovers(const std::string& spec, const std::map<std::string, std::string>& kv,
                  const char* allowed) {
  if (!kv.empty()) fail(spec, "unknown key '" + kv.begin()->first + "' (keys: " + allowed + ")");
}

// CSV rows of `columns_min`..`columns_max` numbers, the first increasing.
std::vector<std::vector<double>> read_table(const std::string& spec, const std::string& path,
                                            const char* what, std::size_t columns_min,
                                            std::size_t columns_max) {
  std::istringstream in;
  try {
    in.str(read_text_file(path, what));
  } catch (const InputError& e) {
    fail(spec, e.what());
  }
  std::vector<std::vector<double>> rows;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    std::vector<double> row;
    double v;
    while (ss >> v) row.push_back(v);
    const bool numeric = ss.eof();
    if (!numeric && rows.empty() && row.empty()) continue;  // a header
    const std::string at = path + ":" + std::to_string(lineno) + ": ";
    if (!numeric || row.size() < columns_min || row.size() > columns_max)
      throw InputError::for_field(
          "input", at + "expected " + std::to_string(columns_min) +
                       (columns_max > columns_min ? " or " + std::to_string(columns_max) : "") + " numbers");
    for (double x : row)
      if (!usable_real(x) || std::fabs(x) > kMaxDistance * 10)
        throw InputError::for_field("input",
                                    at + format_number(x) + " is not a usable number (finite, |x| <= 1e6)");
    if (!rows.empty() && row[0] <= rows.back()[0])
      throw InputError::for_field("input", at + format_number(row[0]) + " must be above the previous row's " +
                                               format_number(rows.back()[0]) + " (increasing)");
    if (!rows.empty() && row.size() != rows[0].size())
      throw InputError::for_field("input", at + "every row needs the same number of columns");
    rows.push_back(std::move(row));
  }
  if (rows.size() < 2)
    throw InputError::for_field("input", path + ": a " + what + " needs at least two rows");
  return rows;
}

// Linear interpolation, held outside; slope of the segment (0 outside).
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at, double* slope) {
  if (at <= x.front()) {
    *slope = 0;
    return y.front();
  }
  if (at >= x.back()) {
    *slope = 0;
    return y.back();
  }
  const auto k = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  const double dx = x[k] - x[k - 1];
  *slope = (y[k] - y[k - 1]) / dx;
  return y[k - 1] + *slope * (at - x[k - 1]);
}

}  // namespace

RoadEvent RoadEvent::bump(double height, double length, double start, Track track) {
  RoadEvent e;
  e.spec_ = "bump";
  e.height_ = height;
  e.length_ = length;
  e.start_ = start;
  e.track_ = track;
  return e;
}

RoadEvent RoadEvent::parse(const std::string& spec) {
  std::map<std::string, std::string> kv;
  const std::string kind = split_spec(spec, kv);
  RoadEvent e;
  e.spec_ = spec;
  if (kind == "bump" || kind == "pothole" || kind == "ramp") {
    e.kind_ = kind == "bump" ? Kind::Bump : kind == "pothole" ? Kind::Pothole : Kind::Ramp;
    const char* h = e.kind_ == Kind::Pothole ? "depth" : "height";
    e.height_ = number(spec, kv, h, "m", 0.05, -kMaxRoadHeight, kMaxRoadHeight);
    e.length_ = number(spec, kv, "length", "m", 0.5, kMinEventLength, kMaxDistance);
    e.start_ = number(spec, kv, "start", "m", 5.0, 0.0, kMaxDistance);
  } else if (kind == "table") {
    e.kind_ = Kind::Table;
    auto it = kv.find("file");
    if (it == kv.end()) fail(spec, "a road table needs file=FILE (CSV rows s_m,left_m[,right_m])");
    const auto rows = read_table(spec, it->second, "road profile table", 2, 3);
    kv.erase(it);
    for (const auto& r : rows) {
      e.s_.push_back(r[0]);
      e.left_.push_back(r[1]);
      e.right_.push_back(r.size() > 2 ? r[2] : r[1]);
      if (std::fabs(e.left_.back()) > kMaxRoadHeight || std::fabs(e.right_.back()) > kMaxRoadHeight)
        fail(spec, "a height beyond +-" + format_number(kMaxRoadHeight) + " m at s = " + format_number(r[0]));
    }
  } else if (kind == "random") {
    e.kind_ = Kind::Random;
    for (const char* key : {"road", "coherence"}) {
      auto it = kv.find(key);
      if (it == kv.end()) continue;
      (std::string(key) == "road" ? e.road_ : e.coherence_) = it->second;
      kv.erase(it);
    }
    RoadSpectrum::parse(e.road_);   // the road's own message when it is not one
    parse_coherence(e.coherence_);  // likewise
    e.seed_ = static_cast<unsigned long long>(number(spec, kv, "seed", "1", 1, 0, 1e15));
    e.f_min_ = number(spec, kv, "f_min", "Hz", 0.5, 1e-3, 1e4);
    e.f_max_ = number(spec, kv, "f_max", "Hz", 80.0, 1e-3, 1e4);
    e.period_ = number(spec, kv, "period", "s", 100.0, 1.0, 1e5);
    e.fade_ = number(spec, kv, "fade", "s", 1.0, 0.0, 1e5);
    if (!(e.f_max_ > e.f_min_)) fail(spec, "f_max must be above f_min");
    if (e.f_max_ - e.f_min_ < 2.0 / e.period_)
      fail(spec, "the band holds fewer than two harmonics of 1/period: widen it or lengthen the period");
  } else {
    fail(spec, "unknown road event '" + kind + "' (bump, pothole, ramp, table, random)");
  }
  if (auto it = kv.find("track"); it != kv.end()) {
    if (it->second == "left")
      e.track_ = Track::Left;
    else if (it->second == "right")
      e.track_ = Track::Right;
    else if (it->second == "both")
      e.track_ = Track::Both;
    else
      fail(spec, "track = '" + it->second + "' must be left, right or both");
    kv.erase(it);
  }
  no_leftovers(spec, kv,
               e.kind_ == Kind::Table    ? "file, track"
               : e.kind_ == Kind::Random ? "road, coherence, seed, f_min, f_max, period, fade, track"
                                         : "height|depth, length, start, track");
  return e;
}

void RoadEvent::realise(double speed, double track_separation) {
  if (kind_ != Kind::Random) return;
  auto r = std::make_shared<RoadRealisation>();
  const RoadSpectrum road = RoadSpectrum::parse(road_);
  const Coherence coherence = parse_coherence(coherence_);
  r->length = speed * period_;
  r->fade = speed * fade_;
  const double dn = 1.0 / r->length;
  // At least 20 grid points per shortest wavelength, a power of two for the FFT.
  const double needed = 20.0 * f_max_ * period_;
  if (needed > double(1 << 24))
    fail(spec_, "the realisation would need " + format_number(needed) +
                    " grid points (20 per shortest wavelength over the period): lower f_max or the period");
  std::size_t m = 1024;
  while (static_cast<double>(m) < needed) m *= 2;
  r->ds = r->length / static_cast<double>(m);
  const auto k_min = static_cast<std::size_t>(std::ceil(f_min_ * period_));
  const auto k_max = static_cast<std::size_t>(std::floor(f_max_ * period_));
  std::mt19937_64 gen(seed_);
  auto phase = [&] { return two_pi * static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  std::vector<std::complex<double>> spec_h[2], spec_d[2];
  for (int t = 0; t < 2; ++t) {
    spec_h[t].assign(m, 0.0);
    spec_d[t].assign(m, 0.0);
  }
  for (std::size_t k = k_min; k <= k_max; ++k) {
    const double n = static_cast<double>(k) * dn;
    const double amp = std::sqrt(2.0 * road.spatial_psd(n) * dn);
    const double gamma = coherence == Coherence::Full ? 1.0
                         : coherence == Coherence::None
                             ? 0.0
                             : isotropic_coherence(n, track_separation, road.waviness());
    const double phi = phase(), psi = phase();  // both drawn for every k: one seed, one road
    const std::complex<double> left = std::polar(amp, phi);
    const std::complex<double> right =
        amp *
        (gamma * std::polar(1.0, phi) + std::sqrt(std::max(0.0, 1 - gamma * gamma)) * std::polar(1.0, psi));
    r->n.push_back(n);
    r->c[0].push_back(left);
    r->c[1].push_back(right);
    for (int t = 0; t < 2; ++t) {
      const std::complex<double> c = t == 0 ? left : right;
      spec_h[t][k % m] += c;
      spec_d[t][k % m] += c * std::complex<double>(0, two_pi * n);  // d/ds
    }
  }
  Eigen::FFT<double> fft;
  fft.SetFlag(Eigen::FFT<double>::Unscaled);  // h_j = sum_k c_k e^(+j 2 pi k j / m)
  std::vector<std::complex<double>> out;
  for (int t = 0; t < 2; ++t) {
    fft.inv(out, spec_h[t]);
    r->height[t].resize(m);
    for (std::size_t j = 0; j < m; ++j) r->height[t][j] = out[j].real();
    fft.inv(out, spec_d[t]);
    r->slope[t].resize(m);
    for (std::size_t j = 0; j < m; ++j) r->slope[t][j] = out[j].real();
  }
  realised_ = std::move(r);
}

double RoadEvent::height(double s, int track, double* slope) const {
  *slope = 0;
  if (!on_track(track)) return 0;
  if (kind_ == Kind::Random) {
    if (!realised_ || s <= 0) return 0;
    const RoadRealisation& r = *realised_;
    // Cubic Hermite on the periodic grid, then the fade-in (raised cosine).
    const double u = std::fmod(s, r.length) / r.ds;
    const auto m = r.height[track].size();
    const auto j = static_cast<std::size_t>(u) % m, j1 = (j + 1) % m;
    const double x = u - std::floor(u), h = r.ds;
    const double x2 = x * x, x3 = x2 * x;
    const double h00 = 2 * x3 - 3 * x2 + 1, h10 = x3 - 2 * x2 + x, h01 = -2 * x3 + 3 * x2, h11 = x3 - x2;
    const auto& y = r.height[track];
    const auto& d = r.slope[track];
    double v = h00 * y[j] + h10 * h * d[j] + h01 * y[j1] + h11 * h * d[j1];
    double dv = ((6 * x2 - 6 * x) * y[j] + (3 * x2 - 4 * x + 1) * h * d[j] + (-6 * x2 + 6 * x) * y[j1] +
                 (3 * x2 - 2 * x) * h * d[j1]) /
                h;
    if (s < r.fade) {
      const double w = 0.5 * (1 - std::cos(pi * s / r.fade)),
                   dw = 0.5 * pi / r.fade * std::sin(pi * s / r.fade);
      dv = dv * w + v * dw;
      v *= w;
    }
    *slope = dv;
    return v;
  }
  if (kind_ == Kind::Table) return interpolate(s_, track == 0 ? left_ : right_, s, slope);
  const double xi = (s - start_) / length_;
  if (xi <= 0) return 0;
  if (kind_ == Kind::Ramp) {
    if (xi >= 1) return height_;
    *slope = height_ * 0.5 * pi * std::sin(pi * xi) / length_;
    return height_ * 0.5 * (1 - std::cos(pi * xi));
  }
  if (xi >= 1) return 0;
  const double sign = kind_ == Kind::Pothole ? -1.0 : 1.0;
  *slope = sign * height_ * pi * std::sin(two_pi * xi) / length_;
  return sign * height_ * 0.5 * (1 - std::cos(two_pi * xi));
}

std::vector<double> RoadEvent::breakpoints() const {
  if (kind_ == Kind::Table) return s_;
  if (kind_ == Kind::Random) return {};  // smooth: C1 everywhere (Hermite, raised-cosine fade)
  return {start_, start_ + length_};
}

Waveform Waveform::step(double t0, double rise) {
  Waveform w;
  w.spec_ = "step";
  w.kind_ = Kind::Step;
  w.t0_ = t0;
  w.rise_ = rise;
  return w;
}

Waveform Waveform::sine(double f_hz, double t0) {
  Waveform w;
  w.spec_ = "sine";
  w.kind_ = Kind::Sine;
  w.f_ = f_hz;
  w.t0_ = t0;
  return w;
}

Waveform Waveform::parse(const std::string& spec) {
  std::map<std::string, std::string> kv;
  const std::string kind = split_spec(spec, kv);
  Waveform w;
  w.spec_ = spec;
  if (kind == "step" || kind == "pulse") {
    w.kind_ = kind == "step" ? Kind::Step : Kind::Pulse;
    w.t0_ = number(spec, kv, "t0", "s", 0.0, 0.0, kMaxTime);
    w.rise_ = number(spec, kv, "rise", "s", 1e-3, kMinRise, kMaxTime);
    if (w.kind_ == Kind::Pulse) {
      w.width_ = number(spec, kv, "width", "s", 0.0, 0.0, kMaxTime);
      w.fall_ = number(spec, kv, "fall", "s", w.rise_, kMinRise, kMaxTime);
    }
    no_leftovers(spec, kv, w.kind_ == Kind::Step ? "t0, rise" : "t0, rise, width, fall");
  } else if (kind == "sine") {
    w.kind_ = Kind::Sine;
    if (kv.find("f") == kv.end()) fail(spec, "a sine needs f=FREQUENCY (Hz)");
    w.f_ = number(spec, kv, "f", "Hz", 0.0, 1e-6, kMaxFrequency);
    w.t0_ = number(spec, kv, "t0", "s", 0.0, 0.0, kMaxTime);
    w.cycles_ = number(spec, kv, "cycles", "1", 0.0, 0.0, 1e9);
    no_leftovers(spec, kv, "f, t0, cycles");
  } else if (kind == "table") {
    w.kind_ = Kind::Table;
    auto it = kv.find("file");
    if (it == kv.end()) fail(spec, "a waveform table needs file=FILE (CSV rows t_s,value)");
    for (const auto& r : read_table(spec, it->second, "waveform table", 2, 2)) {
      w.t_.push_back(r[0]);
      w.v_.push_back(r[1]);
    }
    kv.erase(it);
    no_leftovers(spec, kv, "file");
  } else {
    fail(spec, "unknown waveform '" + kind + "' (step, pulse, sine, table)");
  }
  return w;
}

double Waveform::value(double t, double* rate) const {
  *rate = 0;
  switch (kind_) {
    case Kind::Step:
    case Kind::Pulse: {
      const double t1 = t0_ + rise_, t2 = t1 + width_, t3 = t2 + fall_;
      if (t <= t0_) return 0;
      if (t < t1) {
        *rate = 1 / rise_;
        return (t - t0_) / rise_;
      }
      if (kind_ == Kind::Step || t <= t2) return 1;
      if (t < t3) {
        *rate = -1 / fall_;
        return (t3 - t) / fall_;
      }
      return 0;
    }
    case Kind::Sine: {
      const double tau = t - t0_;
      if (tau <= 0 || (cycles_ > 0 && tau * f_ >= cycles_)) return 0;
      *rate = two_pi * f_ * std::cos(two_pi * f_ * tau);
      return std::sin(two_pi * f_ * tau);
    }
    case Kind::Table:
      return interpolate(t_, v_, t, rate);
  }
  return 0;
}

std::vector<double> Waveform::breakpoints() const {
  switch (kind_) {
    case Kind::Step:
      return {t0_, t0_ + rise_};
    case Kind::Pulse:
      return {t0_, t0_ + rise_, t0_ + rise_ + width_, t0_ + rise_ + width_ + fall_};
    case Kind::Sine:
      if (cycles_ > 0) return {t0_, t0_ + cycles_ / f_};
      return {t0_};
    case Kind::Table:
      return t_;
  }
  return {};
}

// Lateral accelerations up to 100 g [m s^-2]; manoeuvre times as the waveforms'.
constexpr double kMaxLateral = 1e3;

bool LateralInput::is_kind(const std::string& head) {
  return head == "turn" || head == "step_steer" || head == "sine_dwell" || head == "fishhook" ||
         head == "ay_table";
}

LateralInput LateralInput::turn(double ay, double ramp, double t0) {
  LateralInput l;
  l.spec_ = "turn:ay=" + format_number(ay) + ",ramp=" + format_number(ramp) + ",t0=" + format_number(t0);
  l.ay_ = ay;
  l.ramp_ = ramp;
  l.t0_ = t0;
  return l;
}

LateralInput LateralInput::parse(const std::string& spec) {
  std::map<std::string, std::string> kv;
  const std::string kind = split_spec(spec, kv);
  LateralInput l;
  l.spec_ = spec;
  if (kind == "ay_table") {
    l.kind_ = Kind::Table;
    auto it = kv.find("file");
    if (it == kv.end()) fail(spec, "an ay_table needs file=FILE (CSV rows t_s,ay_m_s2)");
    for (const auto& r : read_table(spec, it->second, "lateral acceleration table", 2, 2)) {
      l.t_.push_back(r[0]);
      l.v_.push_back(r[1]);
    }
    kv.erase(it);
    no_leftovers(spec, kv, "file");
    return l;
  }
  if (!is_kind(kind))
    fail(spec, "unknown lateral input '" + kind + "' (turn, step_steer, sine_dwell, fishhook, ay_table)");
  if (kv.find("ay") == kv.end())
    fail(spec, "a " + kind + " needs ay=ACCELERATION (m s^-2, positive to the left)");
  l.ay_ = number(spec, kv, "ay", "m s^-2", 0.0, -kMaxLateral, kMaxLateral);
  l.t0_ = number(spec, kv, "t0", "s", 0.0, 0.0, kMaxTime);
  if (kind == "turn") {
    l.kind_ = Kind::Turn;
    l.ramp_ = number(spec, kv, "ramp", "s", 1.0, kMinRise, kMaxTime);
    no_leftovers(spec, kv, "ay, t0, ramp");
  } else if (kind == "step_steer") {
    l.kind_ = Kind::StepSteer;
    l.ramp_ = number(spec, kv, "rise", "s", 0.15, kMinRise, kMaxTime);
    no_leftovers(spec, kv, "ay, t0, rise");
  } else if (kind == "sine_dwell") {
    l.kind_ = Kind::SineDwell;
    l.f_ = number(spec, kv, "f", "Hz", 0.7, 1e-3, 1e3);
    l.dwell_ = number(spec, kv, "dwell", "s", 0.5, 0.0, kMaxTime);
    no_leftovers(spec, kv, "ay, t0, f, dwell");
  } else {
    l.kind_ = Kind::Fishhook;
    l.ramp_ = number(spec, kv, "ramp", "s", 0.3, kMinRise, kMaxTime);
    l.hold_ = number(spec, kv, "hold", "s", 0.25, 0.0, kMaxTime);
    l.dwell_ = number(spec, kv, "dwell", "s", 3.0, 0.0, kMaxTime);
    no_leftovers(spec, kv, "ay, t0, ramp, hold, dwell");
  }
  return l;
}

double LateralInput::value(double t, double* rate) const {
  *rate = 0;
  if (kind_ == Kind::Table) return interpolate(t_, v_, t, rate);
  const double tau = t - t0_;
  if (tau <= 0) return 0;
  switch (kind_) {
    case Kind::Turn:
      if (tau >= ramp_) return ay_;
      *rate = ay_ / ramp_;
      return ay_ * tau / ramp_;
    case Kind::StepSteer:
      if (tau >= ramp_) return ay_;
      *rate = ay_ * 0.5 * pi / ramp_ * std::sin(pi * tau / ramp_);
      return ay_ * 0.5 * (1 - std::cos(pi * tau / ramp_));
    case Kind::SineDwell: {
      const double w = two_pi * f_, t34 = 0.75 / f_;
      if (tau >= t34 && tau <= t34 + dwell_) return -ay_;
      const double s = tau < t34 ? tau : tau - dwell_;  // the sine's own time
      if (s >= 1 / f_) return 0;
      *rate = ay_ * w * std::cos(w * s);
      return ay_ * std::sin(w * s);
    }
    case Kind::Fishhook: {
      // Corners: t1 up, t2 end of hold, t3 at -ay, t4 end of dwell, t5 back at 0.
      const double t1 = ramp_, t2 = t1 + hold_, t3 = t2 + 2 * ramp_, t4 = t3 + dwell_, t5 = t4 + ramp_;
      if (tau >= t5) return 0;
      if (tau >= t1 && tau <= t2) return ay_;
      if (tau >= t3 && tau <= t4) return -ay_;
      *rate = (tau < t1 || tau > t4 ? 1.0 : -1.0) * ay_ / ramp_;
      if (tau < t1) return ay_ * tau / ramp_;
      if (tau < t3) return ay_ * (1 - (tau - t2) / ramp_);
      return -ay_ * (1 - (tau - t4) / ramp_);
    }
    case Kind::Table:
      break;
  }
  return 0;
}

std::vector<double> LateralInput::breakpoints() const {
  switch (kind_) {
    case Kind::Table:
      return t_;
    case Kind::Turn:
    case Kind::StepSteer:
      return {t0_, t0_ + ramp_};
    case Kind::SineDwell:
      return {t0_, t0_ + 0.75 / f_, t0_ + 0.75 / f_ + dwell_, t0_ + 1 / f_ + dwell_};
    case Kind::Fishhook: {
      const double t1 = t0_ + ramp_, t2 = t1 + hold_, t3 = t2 + 2 * ramp_, t4 = t3 + dwell_;
      return {t0_, t1, t2, t3, t4, t4 + ramp_};
    }
  }
  return {};
}

}  // namespace hydronet
