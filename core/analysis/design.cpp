#include <hydronet/analysis/design.hpp>

#include <cmath>

#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/wheel_stations.hpp>

namespace hydronet {

void check_accumulator_input(const std::string& field, double v) {
  if (field == "gamma") {
    if (!(v >= 1 && v <= 2))
      throw InputError::for_field(field, "accumulator: gamma = " + format_number(v) +
                                             " violates 1 <= gamma <= 2 (a gas's polytropic index)");
    return;
  }
  if (!(v > 0) || !std::isnormal(v))
    throw InputError::for_field(field, "accumulator: " + field + " = " + format_number(v) + " violates " +
                                           field + " > 0 [" + (field == "precharge_volume" ? "m^3" : "Pa") +
                                           "], finite and not subnormal");
}

AccumulatorDesign accumulator_design(double pp, double vp, double pw, double gamma) {
  check_accumulator_input("precharge_pressure", pp);
  check_accumulator_input("precharge_volume", vp);
  check_accumulator_input("working_pressure", pw);
  check_accumulator_input("gamma", gamma);
  if (pw < pp)
    throw InputError::for_field(
        "working_pressure", "accumulator: working_pressure = " + format_number(pw) +
                                " Pa violates working_pressure >= precharge_pressure = " + format_number(pp) +
                                " Pa (the diaphragm would sit on its stop)");
  AccumulatorDesign d;
  d.capacity = accumulator_capacity(pp, vp, pw, gamma);
  d.gas_volume = pp * vp / pw;
  d.volume_change_ratio = 1.0 - d.gas_volume / vp;
  d.capacity_change_ratio = 1.0 - (d.gas_volume / vp) * (d.gas_volume / vp);
  if (!std::isnormal(d.capacity) || !std::isnormal(d.gas_volume))
    throw InputError("accumulator: precharge_pressure = " + format_number(pp) + ", precharge_volume = " +
                     format_number(vp) + ", working_pressure = " + format_number(pw) + " give capacity " +
                     format_number(d.capacity) + " m^3/Pa and gas volume " + format_number(d.gas_volume) +
                     " m^3, not finite, non-zero numbers: the values are beyond any accumulator");
  return d;
}

double capacity_change_ratio(double eta_v) { return 1.0 - (1.0 - eta_v) * (1.0 - eta_v); }

StrutGeometry strut_geometry(const System& system, const Registry& registry) {
  const SystemModel m = system.build(registry, SystemBuildOptions::frequency_domain());
  const WheelStations& ws = m.vehicle.wheel_stations;
  if (!ws.defined)
    throw InputError(system.file() + ": the vehicle declares no wheel_stations (corners fl..rr)");
  // Corners 0, 2, 4 (fl, ml, rl): one strut of the front, middle and rear
  // axles; x forward of the CG [m], |y| the half spacing [m].
  const auto& st = m.vehicle.struts;
  StrutGeometry g;
  g.a_f = st[ws.struts[0]].x;
  g.b_m = -st[ws.struts[2]].x;
  g.b_r = -st[ws.struts[4]].x;
  g.l_f = std::abs(st[ws.struts[0]].y);
  g.l_m = std::abs(st[ws.struts[2]].y);
  g.l_r = std::abs(st[ws.struts[4]].y);
  return g;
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
  const SystemModel model = system.build(registry, SystemBuildOptions::frequency_domain(opts));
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

std::optional<double> undamped_roll_frequency_hz(const System& system, const Registry& registry) {
  BuildOptions opts;
  opts.lossless = true;
  const SystemModel model = system.build(registry, opts);
  ModeOptions mo;
  mo.undamped = true;
  for (const Mode& m : compute_modes(model, mo))
    if (m.dominant_dof == "roll") return m.frequency_hz;
  return std::nullopt;
}

double body_roll_frequency_hz(const System& system, const Registry& registry) {
  if (const auto f = undamped_roll_frequency_hz(system, registry)) return *f;
  throw InputError(system.file() + ": no mode is dominated by the DOF 'roll'");
}

RollFrequencyDesign design_for_roll_frequency(System system, const Registry& registry,
                                              const std::string& parameter, double target_hz, double lower,
                                              double upper, double roll_angle_rad) {
  if (!(lower > 0) || !(upper > lower))
    throw InputError::for_field(
        "range", "need 0 < LOWER < UPPER, got " + format_number(lower) + ":" + format_number(upper));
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

const std::vector<std::string>& body_mode_names() {
  static const std::vector<std::string> names{"bounce", "pitch", "roll"};
  return names;
}

namespace {

// The diagonal and the bounce-pitch coupling, for K then C.
std::vector<ClosedFormTerm> compare_terms(const ModeStiffnessResult& r, const PaperClosedForm& cf) {
  const std::vector<std::string>& body = body_mode_names();
  const double kscale = cf.stiffness.cwiseAbs().maxCoeff(), cscale = cf.damping.cwiseAbs().maxCoeff();
  const int ij[4][2] = {{0, 0}, {1, 1}, {2, 2}, {0, 1}};
  std::vector<ClosedFormTerm> out;
  for (const auto& e : ij)
    for (int kind = 0; kind < 2; ++kind) {
      ClosedFormTerm t;
      t.numeric = kind == 0 ? r.body_stiffness(e[0], e[1]) : r.body_damping(e[0], e[1]);
      t.closed_form = kind == 0 ? cf.stiffness(e[0], e[1]) : cf.damping(e[0], e[1]);
      const double scale = kind == 0 ? kscale : cscale;
      t.term = std::string(kind == 0 ? "K " : "C ") + body[e[0]] + (e[0] == e[1] ? "" : "-" + body[e[1]]);
      t.relative_to_largest = std::abs(t.closed_form) < 1e-6 * scale;
      t.relative_difference =
          std::abs(t.numeric - t.closed_form) / (t.relative_to_largest ? scale : std::abs(t.closed_form));
      out.push_back(t);
    }
  return out;
}

}  // namespace

IncompressibleLimitCheck incompressible_limit_check(const System& system, const Registry& registry,
                                                    const std::vector<double>& frequencies_hz) {
  if (!system.netlist()) throw InputError(system.file() + ": the system has no netlist");
  BuildOptions opts;
  opts.rigid_fluid = true;
  const SystemModel limit = system.build(registry, SystemBuildOptions::frequency_domain(opts));
  IncompressibleLimitCheck c;
  c.numeric = added_mode_stiffness(limit, frequencies_hz);
  c.closed_form = paper_closed_form(limit, *system.netlist(), &c.why_no_closed_form);
  if (c.closed_form)
    for (const auto& r : c.numeric) c.terms.push_back(compare_terms(r, *c.closed_form));
  return c;
}

}  // namespace hydronet
