#include <hydronet/analysis/random_response.hpp>

#include <algorithm>
#include <cmath>

#include <Eigen/LU>

#include <hydronet/analysis/iso2631.hpp>
#include <hydronet/base/constants.hpp>
#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/outputs.hpp>
#include <hydronet/vehicle/wheel_stations.hpp>

namespace hydronet {

namespace {

struct Metric {
  std::string key, unit;
  int output = -1;     // index into Plan::defs (-1: a_w)
  double scale = 1.0;  // divides the RMS (DLC: the static load)
};

// What to compute for a vehicle: the output functionals and the metrics on them.
struct Plan {
  std::vector<OutputDef> defs;
  std::vector<Metric> metrics;  // in report order
  std::map<std::string, double> static_load;
  int heave = -1, pitch = -1, roll = -1;  // a_w inputs (accelerations)
  bool has_aw() const { return heave >= 0 && pitch >= 0 && roll >= 0; }
  int index(const std::string& name) const {
    for (std::size_t i = 0; i < defs.size(); ++i)
      if (defs[i].name == name) return static_cast<int>(i);
    return -1;
  }
};

Plan make_plan(const VehicleModel& v) {
  Plan p;
  p.defs = standard_outputs(v);
  // Angular accelerations for a_w.
  for (const char* dof : {"pitch", "roll"})
    if (int i = v.dof_index(dof); i >= 0) {
      OutputDef d;
      d.name = std::string(dof) + "_acceleration";
      d.unit = "rad s^-2";
      d.c0 = d.c1 = d.c2 = Eigen::VectorXd::Zero(v.num_dofs());
      d.c2[i] = 1.0;
      d.w0 = d.w1 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(v.road_inputs.size()));
      p.defs.push_back(d);
    }
  // Static tyre loads from K x = F_g.
  const Eigen::VectorXd xs = v.stiffness.fullPivLu().solve(v.gravity_force);
  auto add = [&](const std::string& key, const std::string& output) {
    const int i = p.index(output);
    if (i >= 0) p.metrics.push_back({key, p.defs[i].unit, i, 1.0});
  };
  add("roll_angle", "roll_angle");
  add("suspension_roll_angle", "suspension_roll_angle");
  add("pitch_angle", "pitch_angle");
  add("heave_acceleration", "heave_acceleration");
  p.heave = p.index("heave_acceleration");
  p.pitch = p.index("pitch_acceleration");
  p.roll = p.index("roll_acceleration");
  if (p.has_aw()) p.metrics.push_back({"a_w", "m s^-2", -1, 1.0});
  for (const auto& s : v.struts) add("sws." + s.name, "sws." + s.name);
  // Per road input: the sum of the forces and static loads of its tyres
  // (several tyres may share one road input).
  const int n_road = static_cast<int>(v.road_inputs.size());
  std::vector<int> road_force(n_road, -1);
  std::vector<double> road_load(n_road, 0.0);
  for (const auto& t : v.tyres) {
    const OutputDef d = p.defs[p.index("tyre_force." + t.name)];
    road_load[t.road] += -t.stiffness * t.g.dot(xs);
    if (road_force[t.road] < 0) {
      p.defs.push_back(d);
      p.defs.back().name = "road_force." + v.road_inputs[t.road].name;
      road_force[t.road] = static_cast<int>(p.defs.size()) - 1;
    } else {
      OutputDef& sum = p.defs[road_force[t.road]];
      sum.c0 += d.c0;
      sum.c1 += d.c1;
      sum.c2 += d.c2;
      sum.w0 += d.w0;
      sum.w1 += d.w1;
    }
  }
  std::vector<Metric> tyre;
  for (int r = 0; r < n_road; ++r) {
    if (road_force[r] < 0) continue;
    const std::string corner = v.road_inputs[r].name;
    p.static_load[corner] = road_load[r];
    if (road_load[r] > 0) p.metrics.push_back({"dlc." + corner, "1", road_force[r], road_load[r]});
    tyre.push_back({"tyre_force." + corner, "N", road_force[r], 1.0});
  }
  p.metrics.insert(p.metrics.end(), tyre.begin(), tyre.end());
  for (const auto& m : WheelStations::mode_names())
    add("wheel_station_mode_displacement." + m, "wheel_station_displacement." + m);
  for (const auto& m : WheelStations::mode_names())
    add("wheel_station_mode_force." + m, "wheel_station_force." + m);
  return p;
}

// Log-spaced grid aligned with the 1/3-octave band edges 10^((q + 1/2)/10):
// from the edge at or below f_lo to the edge at or above f_hi, `per_band`
// intervals per band. Doubling per_band keeps every point (bitwise: the
// exponent (q0 + 1/2 + j/P)/10 is the same double for (2j, 2P)).
std::vector<double> aligned_grid(double f_lo, double f_hi, int per_band) {
  const int q0 = static_cast<int>(std::floor(10.0 * std::log10(f_lo) - 0.5 + 1e-9));
  const int q1 = static_cast<int>(std::ceil(10.0 * std::log10(f_hi) - 0.5 - 1e-9));
  const int n = (q1 - q0) * per_band + 1;
  std::vector<double> g(n);
  for (int j = 0; j < n; ++j) g[j] = std::pow(10.0, (q0 + 0.5 + static_cast<double>(j) / per_band) / 10.0);
  return g;
}

// The outputs actually needed, stacked as matrices: y = C(s) X + W(s) w,
// C = C0 + s C1 + s^2 C2 (n_used x n_dof), W = W0 + s W1 (n_used x n_road).
struct OutputStack {
  std::vector<int> used_of;        // Plan::defs index -> row, or -1
  std::vector<int> used;           // row -> Plan::defs index
  std::vector<std::string> names;  // row -> output name (for messages)
  Eigen::MatrixXd c0, c1, c2, w0, w1;
  int rows() const { return static_cast<int>(used.size()); }
};

OutputStack stack_outputs(const Plan& plan, const std::vector<std::string>& psd_outputs,
                          const VehicleModel& v) {
  OutputStack st;
  st.used_of.assign(plan.defs.size(), -1);
  auto use = [&](int d) {
    if (d >= 0 && st.used_of[d] < 0) {
      st.used_of[d] = static_cast<int>(st.used.size());
      st.used.push_back(d);
    }
  };
  for (const Metric& m : plan.metrics) use(m.output);
  if (plan.has_aw()) {
    use(plan.heave);
    use(plan.pitch);
    use(plan.roll);
  }
  for (const auto& name : psd_outputs) use(plan.index(name));
  const int nu = st.rows(), nd = v.num_dofs(), nr = static_cast<int>(v.road_inputs.size());
  st.c0.resize(nu, nd);
  st.c1.resize(nu, nd);
  st.c2.resize(nu, nd);
  st.w0.resize(nu, nr);
  st.w1.resize(nu, nr);
  for (int u = 0; u < nu; ++u) {
    const OutputDef& d = plan.defs[st.used[u]];
    st.names.push_back(d.name);
    st.c0.row(u) = d.c0.transpose();
    st.c1.row(u) = d.c1.transpose();
    st.c2.row(u) = d.c2.transpose();
    st.w0.row(u) = d.w0.transpose();
    st.w1.row(u) = d.w1.transpose();
  }
  return st;
}

// The ISO 2631-1 comfort bands and |W|^2 at their centres: W_k for the heave,
// W_e for pitch and roll.
struct AwBands {
  std::vector<ThirdOctaveBand> bands;
  std::vector<double> wk2, we2;
};

AwBands aw_bands() {
  AwBands aw;
  aw.bands = third_octave_bands(iso2631::band_low_hz, iso2631::band_high_hz);
  for (const auto& b : aw.bands) {
    aw.wk2.push_back(std::norm(iso2631_weighting(Weighting::Wk, b.centre_hz)));
    aw.we2.push_back(std::norm(iso2631_weighting(Weighting::We, b.centre_hz)));
  }
  return aw;
}

// The one-sided output PSDs at one frequency. The workspace is allocated once,
// here; operator() allocates nothing.
class PsdEvaluator {
 public:
  PsdEvaluator(const SystemModel& sys, const RoadInputs& road, const OutputStack& st)
      : road_(road),
        st_(st),
        solver_(sys),
        nu_(st.rows()),
        nr_(static_cast<int>(sys.vehicle.road_inputs.size())),
        nt_(road.num_tracks()),
        e_(Eigen::MatrixXcd::Zero(nr_, nt_)),
        xe_(sys.vehicle.num_dofs(), nt_),
        cs_(nu_, sys.vehicle.num_dofs()),
        ws_(nu_, nr_),
        he_(nu_, nt_) {}

  // out[u] = S_u(f) [unit^2/Hz] for every stacked output u.
  void operator()(double f, double* out) {
    const double g = road_.spectrum().temporal_psd(f, road_.speed());
    if (g == 0.0) {
      std::fill(out, out + nu_, 0.0);
      return;
    }
    const double w = two_pi * f;
    const cplx s(0.0, w);
    for (int i = 0; i < nr_; ++i) e_(i, road_.track(i)) = std::polar(1.0, -w * road_.delays()[i]);
    solver_.compute(s, e_, xe_);
    // C0 + s C1 + s^2 C2 and W0 + s W1 in real arithmetic (the same values as
    // the complex products, which would multiply by zero imaginary parts).
    const double s2r = -w * w;
    const double *c0 = st_.c0.data(), *c1 = st_.c1.data(), *c2 = st_.c2.data();
    cplx* cs = cs_.data();
    for (Eigen::Index e = 0; e < cs_.size(); ++e) cs[e] = cplx(c0[e] + s2r * c2[e], w * c1[e]);
    const double *w0 = st_.w0.data(), *w1 = st_.w1.data();
    cplx* ws = ws_.data();
    for (Eigen::Index e = 0; e < ws_.size(); ++e) ws[e] = cplx(w0[e], w * w1[e]);
    he_.noalias() = cs_.lazyProduct(xe_);
    he_.noalias() += ws_.lazyProduct(e_);
    // PSD = G h Gamma h^H, Gamma = [1 gamma; gamma 1] = L L^T with
    // L = [1 0; gamma sqrt(1 - gamma^2)]: a sum of squares |h L|^2, so an output
    // that cancels between the tracks (roll on a fully coherent road) cancels
    // in h_0 + gamma h_1 to rounding of h, not of |h|^2.
    const double gamma = road_.track_coherence(f);
    for (int u = 0; u < nu_; ++u) {
      const double acc =
          nt_ == 1 ? std::norm(he_(u, 0))
                   : std::norm(he_(u, 0) + gamma * he_(u, 1)) + (1.0 - gamma * gamma) * std::norm(he_(u, 1));
      out[u] = g * acc;
      if (!std::isfinite(out[u])) throw_non_finite(f, "the PSD of output '" + st_.names[u] + "'", out[u]);
    }
  }

 private:
  const RoadInputs& road_;
  const OutputStack& st_;
  CoupledResponse solver_;
  int nu_, nr_, nt_;
  Eigen::MatrixXcd e_, xe_, cs_, ws_, he_;
};

// PSDs on a grid: psd[k * nu + u] is output u at grid[k].
struct GridPsd {
  std::vector<double> grid, psd;
  std::vector<double> log_grid;  // ln f of every grid point, computed once for all integrals
  int nu = 0;
};

// Trapezoid in ln f of S(f) f over [a, b]; partial end intervals by linear
// interpolation in ln f (band edges are grid points, so a_w has none).
double integrate(const GridPsd& gp, int u, double a, double b) {
  const std::vector<double>& grid = gp.grid;
  const std::size_t nu = static_cast<std::size_t>(gp.nu);
  double acc = 0;
  const std::size_t k0 = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, std::upper_bound(grid.begin(), grid.end(), a) - grid.begin() - 1));
  for (std::size_t k = k0; k + 1 < grid.size(); ++k) {
    const double f0 = grid[k], f1 = grid[k + 1];
    if (f0 >= b) break;
    if (f1 <= a) continue;
    const double g0 = gp.psd[k * nu + u] * f0, g1 = gp.psd[(k + 1) * nu + u] * f1;
    const double l0 = gp.log_grid[k], l1 = gp.log_grid[k + 1];
    const double la = a > f0 ? std::log(a) : l0, lb = b < f1 ? std::log(b) : l1;
    const double ga = g0 + (g1 - g0) * (la - l0) / (l1 - l0), gb = g0 + (g1 - g0) * (lb - l0) / (l1 - l0);
    acc += 0.5 * (ga + gb) * (lb - la);
  }
  return acc;
}

// Band edges computed as the grid computes them, so the clipping is exact.
double band_edge(const ThirdOctaveBand& b, bool upper) {
  const double q = std::round(10.0 * std::log10(b.centre_hz));
  return std::pow(10.0, (q + (upper ? 0.5 : -0.5)) / 10.0);
}

// The grid for `per_band`, reusing every value of `prev` (the grid for
// per_band / 2: its points are the even ones) and evaluating the rest.
GridPsd refine(const GridPsd& prev, double f_lo, double f_hi, int per_band, PsdEvaluator& eval) {
  GridPsd next;
  next.nu = prev.nu;
  const std::size_t nu = static_cast<std::size_t>(prev.nu);
  next.grid = aligned_grid(f_lo, f_hi, per_band);
  const int n = static_cast<int>(next.grid.size());
  next.psd.resize(static_cast<std::size_t>(n) * nu);
  next.log_grid.resize(next.grid.size());
  for (std::size_t k = 0; k < next.grid.size(); ++k) next.log_grid[k] = std::log(next.grid[k]);
  for (int k = 0; k < n; ++k) {
    double* out = next.psd.data() + static_cast<std::size_t>(k) * nu;
    if (!prev.grid.empty() && k % 2 == 0)
      std::copy_n(prev.psd.data() + static_cast<std::size_t>(k / 2) * nu, nu, out);
    else
      eval(next.grid[k], out);
  }
  return next;
}

// Every metric's RMS over the band, and a_w (ISO 2631-1, paper eq. 22):
// a_w^2 = sum_i (k_b W_k,i s_b,i)^2 + (k_p W_e,i s_p,i)^2 + (k_r W_e,i s_r,i)^2.
std::map<std::string, double> rms_values(const Plan& plan, const OutputStack& st, const AwBands& aw,
                                         const GridPsd& gp, const RandomResponseOptions& opt) {
  using namespace iso2631;
  std::map<std::string, double> now;
  for (const Metric& m : plan.metrics) {
    if (m.output < 0) continue;
    now[m.key] = std::sqrt(integrate(gp, st.used_of[m.output], opt.f_min_hz, opt.f_max_hz)) / m.scale;
  }
  if (plan.has_aw()) {
    double aw2 = 0;
    for (std::size_t b = 0; b < aw.bands.size(); ++b) {
      const double lo = band_edge(aw.bands[b], false), hi = band_edge(aw.bands[b], true);
      aw2 += k_vertical * k_vertical * aw.wk2[b] * integrate(gp, st.used_of[plan.heave], lo, hi) +
             k_pitch * k_pitch * aw.we2[b] * integrate(gp, st.used_of[plan.pitch], lo, hi) +
             k_roll * k_roll * aw.we2[b] * integrate(gp, st.used_of[plan.roll], lo, hi);
    }
    now["a_w"] = std::sqrt(aw2);
  }
  for (const auto& kv : now)
    if (!std::isfinite(kv.second))
      throw InputError("the RMS value of '" + kv.first + "' over " + format_number(opt.f_min_hz) + " .. " +
                       format_number(opt.f_max_hz) + " Hz is " + format_number(kv.second) +
                       " (the parameters are beyond the range the model computes in)");
  return now;
}

// Largest relative change between two refinements (0 for the first).
double relative_change(const std::map<std::string, double>& now, std::map<std::string, double>& previous) {
  double change = 0, scale = 0;
  for (const auto& kv : now) scale = std::max(scale, std::abs(kv.second));
  if (!previous.empty())
    for (const auto& kv : now) {
      const double prev = previous[kv.first];
      // Values that vanish by symmetry (relative to the largest) are not compared.
      const double denom = std::max(std::abs(kv.second), 1e-300);
      if (std::abs(kv.second) < 1e-12 * scale && std::abs(prev) < 1e-12 * scale) continue;
      change = std::max(change, std::abs(kv.second - prev) / denom);
    }
  return change;
}

// The requested PSDs of the final grid, restricted to the RMS band.
void keep_psds(const Plan& plan, const OutputStack& st, const GridPsd& gp, const RandomResponseOptions& opt,
               RandomResponse& res) {
  const std::size_t nu = static_cast<std::size_t>(gp.nu);
  auto in_band = [&](double f) { return f >= opt.f_min_hz * (1 - 1e-12) && f <= opt.f_max_hz * (1 + 1e-12); };
  res.psd_freqs_hz.clear();
  for (double f : gp.grid)
    if (in_band(f)) res.psd_freqs_hz.push_back(f);
  for (const auto& name : opt.psd_outputs) {
    const int d = plan.index(name);
    if (d < 0) continue;
    std::vector<double> col;
    for (std::size_t k = 0; k < gp.grid.size(); ++k)
      if (in_band(gp.grid[k])) col.push_back(gp.psd[k * nu + st.used_of[d]]);
    res.psd[name] = col;
  }
}

}  // namespace

std::vector<MetricInfo> random_response_metrics(const VehicleModel& vehicle) {
  std::vector<MetricInfo> out;
  for (const Metric& m : make_plan(vehicle).metrics) out.push_back({m.key, m.unit});
  return out;
}

void check_random_response_options(const RandomResponseOptions& opt) {
  if (!(opt.f_min_hz >= kMinFrequencyHz) || !(opt.f_max_hz > opt.f_min_hz) ||
      !(opt.f_max_hz <= kMaxFrequencyHz))
    throw InputError::for_field("band_hz", "need " + format_number(kMinFrequencyHz) +
                                               " <= LOW < HIGH <= " + format_number(kMaxFrequencyHz) +
                                               " Hz, both finite (got " + format_number(opt.f_min_hz) +
                                               " .. " + format_number(opt.f_max_hz) + " Hz)");
  if (!(opt.tolerance > 0 && opt.tolerance < 1))
    throw InputError::for_field("tolerance", "need 0 < TOL < 1 (got " + format_number(opt.tolerance) + ")");
}

RandomResponse random_response(const SystemModel& sys, const RoadInputs& road,
                               const RandomResponseOptions& opt) {
  check_random_response_options(opt);
  const Plan plan = make_plan(sys.vehicle);
  RandomResponse res;
  res.static_load = plan.static_load;
  const OutputStack st = stack_outputs(plan, opt.psd_outputs, sys.vehicle);

  // a_w is defined over the ISO 2631-1 bands 0.5-80 Hz, whatever the RMS band.
  const AwBands aw = aw_bands();
  const double aw_lo = aw.bands.empty() ? opt.f_min_hz : aw.bands.front().lower_hz;
  const double aw_hi = aw.bands.empty() ? opt.f_max_hz : aw.bands.back().upper_hz;
  const double f_lo = std::min(opt.f_min_hz, aw_lo), f_hi = std::max(opt.f_max_hz, aw_hi);

  PsdEvaluator eval(sys, road, st);
  GridPsd gp;
  gp.nu = st.rows();
  std::map<std::string, double> previous;
  int per_band = std::max(1, opt.points_per_band);
  while (true) {
    gp = refine(gp, f_lo, f_hi, per_band, eval);
    const int n = static_cast<int>(gp.grid.size());
    const std::map<std::string, double> now = rms_values(plan, st, aw, gp, opt);
    const double change = relative_change(now, previous);
    res.rms = now;
    res.grid_points = n;
    res.last_change = change;
    if (!previous.empty() && change < opt.tolerance) {
      res.converged = true;
      break;
    }
    if (2 * n - 1 > opt.max_points) break;
    previous = now;
    per_band *= 2;
  }
  keep_psds(plan, st, gp, opt, res);
  return res;
}

}  // namespace hydronet
