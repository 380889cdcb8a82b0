#include <hydronet/analysis/design.hpp>

#include <cmath>

#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/vehicle/modes.hpp>

namespace hydronet {

AccumulatorDesign accumulator_design(double pp, double vp, double pw, double gamma) {
  if (!(pp > 0) || !(vp > 0) || !(pw > 0) || !(gamma >= 1))
    throw InputError(
        "accumulator: precharge pressure, precharge volume and working pressure must be > 0, gamma >= 1");
  if (pw < pp)
    throw InputError("accumulator: working pressure " + format_number(pw) +
                     " Pa violates working pressure >= precharge pressure " + format_number(pp) +
                     " Pa (the diaphragm would sit on its stop)");
  AccumulatorDesign d;
  d.capacity = accumulator_capacity(pp, vp, pw, gamma);
  d.gas_volume = pp * vp / pw;
  d.volume_change_ratio = 1.0 - d.gas_volume / vp;
  d.capacity_change_ratio = 1.0 - (d.gas_volume / vp) * (d.gas_volume / vp);
  return d;
}

AreaRatioDesign area_ratio_design(double lambda, double mu, double a_f, double b_m, double b_r, double l_f,
                                  double l_m, double l_r) {
  AreaRatioDesign d;
  d.lambda_f = 1.0 + 2.0 * mu * (1.0 - lambda);
  const double p = (d.lambda_f - 1.0) * (a_f + 0.5 * (b_m + b_r));
  const double r = (1.0 + d.lambda_f) * l_f + mu * (1.0 + lambda) * (l_m + l_r);
  d.pitch_factor = p * p;
  d.roll_factor = r * r;
  return d;
}

GasVolumeCheck gas_volume_check(const System& system, const Registry& registry, double roll_angle_rad) {
  if (!system.netlist()) throw InputError(system.file() + ": the system has no netlist");
  BuildOptions opts;
  opts.rigid_fluid = true;
  const SystemModel model = system.build(registry, opts);
  std::string why;
  const auto cf = paper_closed_form(model, *system.netlist(), &why);
  if (!cf) throw InputError(system.file() + ": the gas-volume rule needs the HIS pattern: " + why);
  const ParameterTable& p = system.netlist()->parameters();
  const AccumulatorDesign acc = accumulator_design(p.at("P_P").value, p.at("V_P").value, p.at("P_W").value,
                                                   p.count("gamma") ? p.at("gamma").value : 1.4);
  GasVolumeCheck g;
  g.gas_volume = acc.gas_volume;
  g.displaced_volume = std::abs(cf->roll_term * roll_angle_rad);
  g.max_roll_angle = acc.gas_volume / std::abs(cf->roll_term);
  g.ok = g.gas_volume - g.displaced_volume > 0.0;
  return g;
}

double body_roll_frequency_hz(const System& system, const Registry& registry) {
  BuildOptions opts;
  opts.lossless = true;
  const SystemModel model = system.build(registry, opts);
  ModeOptions mo;
  mo.undamped = true;
  for (const Mode& m : compute_modes(model, mo))
    if (m.dominant_dof == "roll") return m.frequency_hz;
  throw InputError(system.file() + ": no mode is dominated by the DOF 'roll'");
}

RollFrequencyDesign design_for_roll_frequency(System system, const Registry& registry,
                                              const std::string& parameter, double target_hz, double lower,
                                              double upper, double roll_angle_rad) {
  if (!(lower > 0) || !(upper > lower))
    throw InputError("--range: need 0 < LOWER < UPPER, got " + format_number(lower) + ":" +
                     format_number(upper));
  RollFrequencyDesign d;
  d.parameter = parameter;
  d.lower = lower;
  d.upper = upper;
  auto f_at = [&](double v) {
    system.set(parameter, v);
    return body_roll_frequency_hz(system, registry);
  };
  d.lower_frequency_hz = f_at(lower);
  d.upper_frequency_hz = f_at(upper);
  double lo = lower, hi = upper, flo = d.lower_frequency_hz, fhi = d.upper_frequency_hz;
  const bool increasing = fhi > flo;
  const double fmin = std::min(flo, fhi), fmax = std::max(flo, fhi);
  if (target_hz <= fmin || target_hz >= fmax) {
    const bool take_low = (target_hz <= fmin) == increasing;
    d.value = take_low ? lower : upper;
    d.roll_frequency_hz = take_low ? flo : fhi;
    d.reached = std::abs(d.roll_frequency_hz - target_hz) <= 1e-4 * target_hz;
  } else {
    for (int it = 0; it < 60 && hi / lo > 1.0 + 1e-9; ++it) {
      const double mid = std::sqrt(lo * hi);
      const double fm = f_at(mid);
      if ((fm < target_hz) == increasing)
        lo = mid;
      else
        hi = mid;
      d.value = mid;
      d.roll_frequency_hz = fm;
      if (std::abs(fm - target_hz) <= 1e-6 * target_hz) break;
    }
    d.reached = std::abs(d.roll_frequency_hz - target_hz) <= 1e-4 * target_hz;
  }
  system.set(parameter, d.value);
  d.gas = gas_volume_check(system, registry, roll_angle_rad);
  return d;
}

}  // namespace hydronet
