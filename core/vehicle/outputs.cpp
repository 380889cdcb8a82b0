#include <hydronet/vehicle/outputs.hpp>

namespace hydronet {

namespace {
OutputDef blank(const VehicleModel& v, int n_road, std::string name, std::string unit) {
  OutputDef d;
  d.name = std::move(name);
  d.unit = std::move(unit);
  d.c0 = d.c1 = d.c2 = Eigen::VectorXd::Zero(v.num_dofs());
  d.w0 = d.w1 = Eigen::VectorXd::Zero(n_road);
  return d;
}
}  // namespace

std::vector<OutputDef> standard_outputs(const VehicleModel& v) {
  const int nr = static_cast<int>(v.road_inputs.size());
  std::vector<OutputDef> out;
  if (int i = v.dof_index("heave"); i >= 0) {
    auto d = blank(v, nr, "heave_acceleration", "m s^-2");
    d.c2[i] = 1.0;
    out.push_back(d);
  }
  for (const char* name : {"pitch", "roll"})
    if (int i = v.dof_index(name); i >= 0) {
      auto d = blank(v, nr, std::string(name) + "_angle", "rad");
      d.c0[i] = 1.0;
      out.push_back(d);
    }
  // Suspension roll: body roll relative to the mean roll of the axles, what an
  // anti-roll device changes (at low frequency the whole vehicle follows the road).
  if (int i = v.dof_index("roll"); i >= 0 && !v.axle_rolls.empty()) {
    auto d = blank(v, nr, "suspension_roll_angle", "rad");
    d.c0[i] = 1.0;
    for (const auto& a : v.axle_rolls) d.c0 -= a / static_cast<double>(v.axle_rolls.size());
    out.push_back(d);
  }
  std::vector<OutputDef> sws, tyre;
  for (const auto& s : v.struts) {
    auto d = blank(v, nr, "sws." + s.name, "m");
    d.c0 = s.g;
    sws.push_back(d);
  }
  for (const auto& t : v.tyres) {
    // Dynamic load: tyre compression (w - z) times k, plus c times its rate.
    auto d = blank(v, nr, "tyre_force." + t.name, "N");
    d.c0 = -t.stiffness * t.g;
    d.c1 = -t.damping * t.g;
    d.w0[t.road] = t.stiffness;
    d.w1[t.road] = t.damping;
    tyre.push_back(d);
  }
  out.insert(out.end(), sws.begin(), sws.end());
  out.insert(out.end(), tyre.begin(), tyre.end());
  const WheelStations& ws = v.wheel_stations;
  if (ws.defined) {
    const auto& names = WheelStations::mode_names();
    // Conjugate pairs: F_TCM rows are force, moment (pitch, roll, slave
    // pitches) and moment x length (warp).
    const char* disp_unit[6] = {"m", "rad", "rad", "m^-1", "rad", "rad"};
    const char* force_unit[6] = {"N", "N m", "N m", "N m^2", "N m", "N m"};
    for (int m = 0; m < 6; ++m) {
      auto d = blank(v, nr, "wheel_station_displacement." + names[m], disp_unit[m]);
      for (int c = 0; c < 6; ++c) d.c0 += ws.dv_tcm(m, c) * sws[ws.struts[c]].c0;
      out.push_back(d);
    }
    for (int m = 0; m < 6; ++m) {
      auto d = blank(v, nr, "wheel_station_force." + names[m], force_unit[m]);
      for (int c = 0; c < 6; ++c) {
        const OutputDef& t = tyre[ws.tyres[c]];
        d.c0 += ws.f_tcm(m, c) * t.c0;
        d.c1 += ws.f_tcm(m, c) * t.c1;
        d.w0 += ws.f_tcm(m, c) * t.w0;
        d.w1 += ws.f_tcm(m, c) * t.w1;
      }
      out.push_back(d);
    }
  }
  return out;
}

Eigen::RowVectorXcd evaluate_output(const OutputDef& d, std::complex<double> s, const Eigen::MatrixXcd& x) {
  const Eigen::VectorXcd c = d.c0.cast<std::complex<double>>() + s * d.c1.cast<std::complex<double>>() +
                             (s * s) * d.c2.cast<std::complex<double>>();
  return c.transpose() * x +
         (d.w0.cast<std::complex<double>>() + s * d.w1.cast<std::complex<double>>()).transpose();
}

}  // namespace hydronet
