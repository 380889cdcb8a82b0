#include <hydronet/network/fluid.hpp>

#include <cmath>

namespace hydronet {

double Fluid::effective_bulk_modulus() const {
  if (entrained_air_fraction <= 0.0) return bulk_modulus;
  const double x = entrained_air_fraction;
  return 1.0 / ((1.0 - x) / bulk_modulus + x / (air_polytropic_index * operating_pressure));
}

const std::vector<ParamSpec>& Fluid::specs() {
  static const std::vector<ParamSpec> s = {
      // Plausible ranges of a liquid (the models are for liquids): from
      // liquefied gases (~400 kg m^-3) to mercury (13 600), from inviscid to
      // pitch-like (10 m^2 s^-1), bulk moduli from foamy oil to beyond steel.
      ParamSpec::real("density", "kg m^-3", "Fluid density rho")
          .at_least(100)
          .at_most(25000)
          .typical(500, 2000),
      ParamSpec::real("kinematic_viscosity", "m^2 s^-1", "Kinematic viscosity nu")
          .at_least(0)
          .at_most(10)
          .typical(1e-7, 1e-3),
      ParamSpec::real("bulk_modulus", "Pa", "Bulk modulus of the air-free liquid")
          .at_least(1e6)
          .at_most(1e12)
          .typical(1e8, 1e10),
      ParamSpec::real("entrained_air_fraction", "1", "Volume fraction of entrained air at operating_pressure")
          .with_default(0.0)
          .at_least(0)
          .less_than(1),
      ParamSpec::real("air_polytropic_index", "1", "Polytropic index of the entrained air")
          .with_default(1.4)
          .at_least(1)
          .at_most(2),
      ParamSpec::real("operating_pressure", "Pa",
                      "Absolute pressure at which entrained_air_fraction is given "
                      "(required when entrained_air_fraction > 0)")
          .optional()
          .at_least(1e3)
          .at_most(1e9)
          .typical(1e4, 1e8),
  };
  return s;
}

Fluid Fluid::read(const nlohmann::json& obj, const Where& where, const ParameterTable& table,
                  Diagnostics& diags) {
  const ParamValues v = read_params(specs(), obj, where, table, diags);
  Fluid f;
  f.density = v.real("density");
  f.kinematic_viscosity = v.real("kinematic_viscosity");
  f.bulk_modulus = v.real("bulk_modulus");
  f.entrained_air_fraction = v.real("entrained_air_fraction");
  f.air_polytropic_index = v.real("air_polytropic_index");
  f.operating_pressure = v.real("operating_pressure");
  if (f.entrained_air_fraction > 0.0 && !v.given("operating_pressure")) {
    diags.error(where.file, where.pointer, where.component,
                v.show("entrained_air_fraction") +
                    " needs operating_pressure (absolute, Pa) to give the air's compliance");
    f.entrained_air_fraction = 0.0;
  }
  // Keep the rest of the reader going with finite values when fields were bad.
  if (!(f.density >= 100)) f.density = 870.0;
  if (!(f.bulk_modulus >= 1e6)) f.bulk_modulus = 1.5e9;
  return f;
}

double accumulator_capacity(double precharge_pressure, double precharge_volume, double working_pressure,
                            double polytropic_index, bool polytropic_law) {
  if (polytropic_law) {
    const double vw =
        precharge_volume * std::pow(precharge_pressure / working_pressure, 1.0 / polytropic_index);
    return vw / (polytropic_index * working_pressure);
  }
  return precharge_pressure * precharge_volume / (polytropic_index * working_pressure * working_pressure);
}

double accumulator_mean_gas_volume(double precharge_pressure, double precharge_volume,
                                   double working_pressure, double polytropic_index, bool polytropic_law) {
  return polytropic_index * working_pressure *
         accumulator_capacity(precharge_pressure, precharge_volume, working_pressure, polytropic_index,
                              polytropic_law);
}

double accumulator_pressure_for_capacity(double precharge_pressure, double precharge_volume, double capacity,
                                         double polytropic_index, bool polytropic_law) {
  // paper: C = P_P V_P / (gamma P^2); polytropic: C = V_P P_P^(1/gamma) / (gamma P^(1 + 1/gamma)).
  if (polytropic_law)
    return std::pow(precharge_volume * std::pow(precharge_pressure, 1.0 / polytropic_index) /
                        (polytropic_index * capacity),
                    polytropic_index / (polytropic_index + 1.0));
  return std::sqrt(precharge_pressure * precharge_volume / (polytropic_index * capacity));
}

}  // namespace hydronet
