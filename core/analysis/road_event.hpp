// Deterministic inputs of a transient: road events under the wheel tracks and
// time waveforms of the netlist's sources.
//
// Road events are profiles of road height h(s) [m] along the distance s [m]
// travelled, on the left track (road inputs with y >= 0, road.hpp), the right
// track, or both. At t = 0 the leading road input (largest x) is at s = 0; input
// i at x_i reaches distance s at t = (s + x_lead - x_i) / v, the same axle
// delays as the frequency domain. Kinds (spec "KIND:key=value,..."; lengths
// and heights take units, "height=50 mm"):
//   bump     height H, length L: h = H (1 - cos(2 pi xi)) / 2, xi = (s - start)/L in [0, 1]
//   pothole  depth D, length L:  the same dip, h = -D (1 - cos(2 pi xi)) / 2
//   ramp     height H, length L: h = H (1 - cos(pi xi)) / 2 on [0, 1], H after it
//   table    file=FILE: CSV rows "s_m,left_m[,right_m]" (one height column: both
//            tracks), linear between rows, the first height before and the last after
// Every profile is continuous with a continuous slope except at its ends
// (the table at its rows), which are breakpoints of the integration.
//
// Source waveforms w(t) [1] scale a source's amplitude (its phasor, at phase
// 0). Spec "KIND:key=value,..." with times in s (units allowed):
//   step   t0 (0), rise (1e-3): 0 before t0, a linear rise over `rise`, then 1
//   pulse  t0, rise, width, fall: a trapezoid (width: time at 1)
//   sine   f (Hz, required), t0 (0), cycles (0: no end): sin(2 pi f (t - t0)) after t0
//   table  file=FILE: CSV rows "t_s,value", linear between rows, held outside
#pragma once

#include <complex>
#include <memory>
#include <string>
#include <vector>

namespace hydronet {

// A random road realised for one run (RoadEvent::realise).
struct RoadRealisation {
  double ds = 0, length = 0, fade = 0;      // grid spacing, period and fade-in length [m]
  std::vector<double> height[2], slope[2];  // per track, on the grid over one period
  // The series: spatial frequencies [cycle/m] and complex amplitudes per track [m].
  std::vector<double> n;
  std::vector<std::complex<double>> c[2];
};

class RoadEvent {
 public:
  enum class Kind { Bump, Pothole, Ramp, Table, Random };
  enum class Track { Both, Left, Right };
  // Throws InputError::for_field("input", ...) naming the key and the rule.
  static RoadEvent parse(const std::string& spec);
  static RoadEvent bump(double height, double length, double start, Track track = Track::Both);
  // Height [m] and slope dh/ds [1] on track (0 left, 1 right).
  double height(double s, int track, double* slope) const;
  // A random road's realisation at speed [m s^-1], for tracks `track_separation`
  // [m] apart (the frequency domain's B); nothing for the other kinds.
  // Throws InputError::for_field("input") when the grid would be too large.
  void realise(double speed, double track_separation);
  const RoadRealisation* realisation() const { return realised_.get(); }
  // Distances where the profile's slope or curvature jumps.
  std::vector<double> breakpoints() const;
  bool on_track(int track) const {
    return track_ == Track::Both || (track_ == Track::Left ? track == 0 : track == 1);
  }
  const std::string& spec() const { return spec_; }
  Kind kind() const { return kind_; }

 private:
  std::string spec_;
  Kind kind_ = Kind::Bump;
  Track track_ = Track::Both;
  double height_ = 0.05, length_ = 0.5, start_ = 5.0;
  std::vector<double> s_, left_, right_;  // table rows
  std::string road_ = "gravel", coherence_ = "isotropic";
  unsigned long long seed_ = 1;
  double f_min_ = 0.5, f_max_ = 80.0, period_ = 100.0, fade_ = 1.0;
  std::shared_ptr<const RoadRealisation> realised_;
};

class Waveform {
 public:
  enum class Kind { Step, Pulse, Sine, Table };
  // Throws InputError::for_field("input", ...).
  static Waveform parse(const std::string& spec);
  static Waveform step(double t0, double rise);
  static Waveform sine(double f_hz, double t0 = 0.0);
  // w(t) [1] and dw/dt [s^-1].
  double value(double t, double* rate) const;
  std::vector<double> breakpoints() const;
  const std::string& spec() const { return spec_; }

 private:
  std::string spec_;
  Kind kind_ = Kind::Step;
  double t0_ = 0, rise_ = 1e-3, width_ = 0, fall_ = 1e-3, f_ = 0, cycles_ = 0;
  std::vector<double> t_, v_;
};

// A lateral acceleration history a_y(t) [m s^-2] (positive to the LEFT: a
// left turn; core/analysis/handling.hpp for how it loads the DOFs). Spec
// "KIND:key=value,..." (ay required except for the table; units allowed):
//   turn        ay, t0 (0 s), ramp (1 s): a linear ramp to ay over `ramp`, then held (a steady turn)
//   step_steer  ay, t0 (0 s), rise (0.15 s): ISO 7401 step steer as its a_y: a half-cosine
//               rise 0 -> ay over `rise` (the standard's steering rise time), then held
//   sine_dwell  ay, t0 (0 s), f (0.7 Hz), dwell (0.5 s): FMVSS 126 shape: ay sin(2 pi f tau) up
//               to 3/4 of a cycle, held at -ay for `dwell`, the last quarter cycle, then 0
//   fishhook    ay, t0 (0 s), ramp (0.3 s), hold (0.25 s), dwell (3 s): NHTSA fishhook shape:
//               linear 0 -> ay over `ramp`, held for `hold`, ay -> -ay over 2 ramp, held at -ay
//               for `dwell`, back to 0 over `ramp`
//   ay_table    file=FILE: CSV rows "t_s,ay_m_s2", linear between rows, held outside
// These are the a_y the vehicle sees, not steering inputs (no tyre or yaw
// model): the standards' manoeuvre shapes at a chosen level.
class LateralInput {
 public:
  enum class Kind { Turn, StepSteer, SineDwell, Fishhook, Table };
  // True for the kinds above ("turn", ...): the head of a --input spec.
  static bool is_kind(const std::string& head);
  // Throws InputError::for_field("input", ...) naming the key and the rule.
  static LateralInput parse(const std::string& spec);
  static LateralInput turn(double ay, double ramp, double t0 = 0.0);
  // a_y(t) [m s^-2] and da_y/dt [m s^-3].
  double value(double t, double* rate) const;
  // Times [s] where the slope (or the curvature) jumps.
  std::vector<double> breakpoints() const;
  const std::string& spec() const { return spec_; }

 private:
  std::string spec_;
  Kind kind_ = Kind::Turn;
  double ay_ = 0, t0_ = 0, ramp_ = 1.0, hold_ = 0.25, dwell_ = 0.5, f_ = 0.7;
  std::vector<double> t_, v_;
};

}  // namespace hydronet
