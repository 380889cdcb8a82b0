#include "core/random_response.hpp"

#include <cmath>

#include <Eigen/LU>

#include "core/coupled_response.hpp"
#include "core/iso2631.hpp"
#include "core/outputs.hpp"
#include "core/wheel_stations.hpp"

namespace hydronet {

namespace {

struct Metric {
  std::string key;
  std::vector<int> outputs;  // index into the output list (a_w uses three)
  double scale = 1.0;        // divides the RMS (DLC: the static load)
};

}  // namespace

RandomResponse random_response(const SystemModel& sys, const RoadInputs& road, const RandomResponseOptions& opt) {
  const VehicleModel& v = sys.vehicle;
  std::vector<OutputDef> defs = standard_outputs(v);
  auto index = [&](const std::string& name) {
    for (std::size_t i = 0; i < defs.size(); ++i)
      if (defs[i].name == name) return static_cast<int>(i);
    return -1;
  };
  // Angular accelerations for a_w.
  for (const char* dof : {"pitch", "roll"})
    if (int i = v.dof_index(dof); i >= 0) {
      OutputDef d;
      d.name = std::string(dof) + "_acceleration";
      d.unit = "rad s^-2";
      d.c0 = d.c1 = d.c2 = Eigen::VectorXd::Zero(v.num_dofs());
      d.c2[i] = 1.0;
      d.w0 = d.w1 = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(v.road_inputs.size()));
      defs.push_back(d);
    }

  RandomResponse res;
  // Static tyre loads from K x = F_g.
  const Eigen::VectorXd xs = v.stiffness.fullPivLu().solve(v.gravity_force);
  std::vector<Metric> metrics;
  auto add = [&](const std::string& key, const std::string& output, double scale = 1.0) {
    const int i = index(output);
    if (i >= 0) metrics.push_back({key, {i}, scale});
  };
  add("roll_angle", "roll_angle");
  add("suspension_roll_angle", "suspension_roll_angle");
  add("pitch_angle", "pitch_angle");
  add("heave_acceleration", "heave_acceleration");
  for (const auto& s : v.struts) add("sws." + s.name, "sws." + s.name);
  // Per road input: the sum of the forces and static loads of its tyres
  // (several tyres may share one road input).
  const int n_road = static_cast<int>(v.road_inputs.size());
  std::vector<int> road_force(n_road, -1);
  std::vector<double> road_load(n_road, 0.0);
  for (const auto& t : v.tyres) {
    const OutputDef d = defs[index("tyre_force." + t.name)];
    road_load[t.road] += -t.stiffness * t.g.dot(xs);
    if (road_force[t.road] < 0) {
      defs.push_back(d);
      defs.back().name = "road_force." + v.road_inputs[t.road].name;
      road_force[t.road] = static_cast<int>(defs.size()) - 1;
    } else {
      OutputDef& sum = defs[road_force[t.road]];
      sum.c0 += d.c0;
      sum.c1 += d.c1;
      sum.c2 += d.c2;
      sum.w0 += d.w0;
      sum.w1 += d.w1;
    }
  }
  for (int r = 0; r < n_road; ++r) {
    if (road_force[r] < 0) continue;
    const std::string corner = v.road_inputs[r].name;
    res.static_load[corner] = road_load[r];
    if (road_load[r] > 0) metrics.push_back({"dlc." + corner, {road_force[r]}, road_load[r]});
    metrics.push_back({"tyre_force." + corner, {road_force[r]}, 1.0});
  }
  for (const auto& m : WheelStations::mode_names()) {
    add("wheel_station_mode_displacement." + m, "wheel_station_displacement." + m);
    add("wheel_station_mode_force." + m, "wheel_station_force." + m);
  }
  const int i_heave = index("heave_acceleration"), i_pitch = index("pitch_acceleration"),
            i_roll = index("roll_acceleration");
  const bool has_aw = i_heave >= 0 && i_pitch >= 0 && i_roll >= 0;
  // a_w is defined over the ISO 2631-1 bands 0.5-80 Hz, whatever the RMS band.
  const std::vector<ThirdOctaveBand> bands = third_octave_bands(0.5, 80.0);
  const double aw_lo = bands.empty() ? opt.f_min_hz : bands.front().lower_hz;
  const double aw_hi = bands.empty() ? opt.f_max_hz : bands.back().upper_hz;
  const double f_lo = std::min(opt.f_min_hz, aw_lo), f_hi = std::max(opt.f_max_hz, aw_hi);

  CoupledResponse solver(sys);
  Eigen::MatrixXcd x, sw;
  const int no = static_cast<int>(defs.size());
  // psd_all[k][o] on the current grid.
  std::vector<double> grid;
  std::vector<std::vector<double>> psd_all;
  auto eval = [&](double f) {
    const cplx s(0.0, 2.0 * M_PI * f);
    solver.compute(s, x);
    road.spectral_matrix(f, sw);
    std::vector<double> out(no);
    for (int o = 0; o < no; ++o) {
      const Eigen::RowVectorXcd h = evaluate_output(defs[o], s, x);
      out[o] = std::max(0.0, (h * sw * h.adjoint())(0, 0).real());
    }
    return out;
  };
  auto integrate = [&](int o, double a, double b, const std::vector<double>* weight) {
    // Trapezoid in ln f of S(f) f; the a_w weight is constant within each band.
    double acc = 0;
    for (std::size_t k = 0; k + 1 < grid.size(); ++k) {
      const double f0 = grid[k], f1 = grid[k + 1];
      if (f1 <= a || f0 >= b) continue;
      const double w0 = weight ? (*weight)[k] : 1.0, w1 = weight ? (*weight)[k + 1] : 1.0;
      const double g0 = psd_all[k][o] * f0 * w0, g1 = psd_all[k + 1][o] * f1 * w1;
      // Clip the interval to [a, b] with linear interpolation in ln f.
      const double l0 = std::log(f0), l1 = std::log(f1);
      const double la = std::log(std::max(f0, a)), lb = std::log(std::min(f1, b));
      const double ga = g0 + (g1 - g0) * (la - l0) / (l1 - l0), gb = g0 + (g1 - g0) * (lb - l0) / (l1 - l0);
      acc += 0.5 * (ga + gb) * (lb - la);
    }
    return acc;
  };
  std::map<std::string, double> previous;
  int n = opt.initial_points;
  while (true) {
    // Log grid of n points; a refined grid contains the previous one.
    std::vector<double> next(n);
    for (int k = 0; k < n; ++k) next[k] = f_lo * std::pow(f_hi / f_lo, k / (n - 1.0));
    std::vector<std::vector<double>> next_psd(n);
    for (int k = 0; k < n; ++k) {
      if (!grid.empty() && k % 2 == 0) next_psd[k] = psd_all[k / 2];
      else next_psd[k] = eval(next[k]);
    }
    grid = std::move(next);
    psd_all = std::move(next_psd);
    std::map<std::string, double> now;
    for (const Metric& m : metrics) now[m.key] = std::sqrt(integrate(m.outputs[0], opt.f_min_hz, opt.f_max_hz, nullptr)) / m.scale;
    if (has_aw) {
      std::vector<double> wk(grid.size(), 0.0), we(grid.size(), 0.0);
      for (std::size_t k = 0; k < grid.size(); ++k)
        for (const auto& b : bands)
          if (grid[k] >= b.lower_hz && grid[k] < b.upper_hz) {
            wk[k] = std::norm(iso2631_weighting(Weighting::Wk, b.centre_hz));
            we[k] = std::norm(iso2631_weighting(Weighting::We, b.centre_hz));
          }
      const double aw2 = integrate(i_heave, aw_lo, aw_hi, &wk) + 0.4 * 0.4 * integrate(i_pitch, aw_lo, aw_hi, &we) +
                         0.63 * 0.63 * integrate(i_roll, aw_lo, aw_hi, &we);
      now["a_w"] = std::sqrt(aw2);
    }
    double change = 0, scale = 0;
    for (const auto& kv : now) scale = std::max(scale, std::abs(kv.second));
    if (!previous.empty())
      for (const auto& kv : now) {
        const double prev = previous[kv.first];
        // Values that vanish by symmetry are compared against 1e-9 of their own size class.
        const double denom = std::max(std::abs(kv.second), 1e-300);
        if (std::abs(kv.second) < 1e-12 * scale && std::abs(prev) < 1e-12 * scale) continue;
        change = std::max(change, std::abs(kv.second - prev) / denom);
      }
    res.rms = now;
    res.grid_points = n;
    res.last_change = change;
    if (!previous.empty() && change < opt.tolerance) {
      res.converged = true;
      break;
    }
    if (2 * n - 1 > opt.max_points) break;
    previous = now;
    n = 2 * n - 1;
  }
  res.psd_freqs_hz.clear();
  for (std::size_t k = 0; k < grid.size(); ++k)
    if (grid[k] >= opt.f_min_hz * (1 - 1e-12) && grid[k] <= opt.f_max_hz * (1 + 1e-12)) res.psd_freqs_hz.push_back(grid[k]);
  for (const auto& name : opt.psd_outputs) {
    const int o = index(name);
    if (o < 0) continue;
    std::vector<double> col;
    for (std::size_t k = 0; k < grid.size(); ++k)
      if (grid[k] >= opt.f_min_hz * (1 - 1e-12) && grid[k] <= opt.f_max_hz * (1 + 1e-12)) col.push_back(psd_all[k][o]);
    res.psd[name] = col;
  }
  return res;
}

}  // namespace hydronet
