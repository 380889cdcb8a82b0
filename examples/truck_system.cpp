// The coupled truck from C++: load a system (vehicle + HIS netlist), override
// a parameter, compute the strut dynamic stiffness K_H(s), the added roll
// stiffness, a frequency response and the modes.
//
//   build/examples/example_truck_system netlists/systems/tri_axle_his.json
#include <cmath>
#include <cstdio>
#include <exception>

#include <hydronet/analysis/mode_stiffness.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/vehicle/coupled_response.hpp>
#include <hydronet/vehicle/modes.hpp>
#include <hydronet/vehicle/outputs.hpp>
#include <hydronet/vehicle/system.hpp>

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SYSTEM [NAME=VALUE]...\n", argv[0]);
    return 2;
  }
  try {
    hydronet::System system = hydronet::System::load(argv[1]);
    for (int i = 2; i < argc; ++i) system.set_from_string(argv[i]);  // like --set
    const hydronet::SystemModel model = system.build(hydronet::default_registry());
    const double f_hz = 1.0;
    const hydronet::cplx s(0.0, 2.0 * M_PI * f_hz);

    // Frequency response of the body roll angle to each road input.
    hydronet::CoupledResponse response(model);
    Eigen::MatrixXcd x;
    response.compute(s, x);
    for (const auto& out : hydronet::standard_outputs(model.vehicle)) {
      if (out.name != "roll_angle") continue;
      const Eigen::RowVectorXcd h = hydronet::evaluate_output(out, s, x);
      std::printf("roll angle per metre of road input at %g Hz:", f_hz);
      for (Eigen::Index r = 0; r < h.size(); ++r)
        std::printf(" %s %.3e", model.vehicle.road_inputs[r].name.c_str(), std::abs(h[r]));
      std::printf(" [rad/m]\n");
    }
    if (model.has_network()) {
      // K_H(s) seen by the six struts, and its projection on the body roll mode.
      const Eigen::MatrixXcd& kh = response.strut_stiffness();
      std::printf("K_H(fl, fl) at %g Hz = %.4e %+.4e j N m^-1\n", f_hz, kh(0, 0).real(), kh(0, 0).imag());
      const auto added = hydronet::added_mode_stiffness(model, {f_hz});
      std::printf("added roll stiffness %.4e N m rad^-1, roll damping %.4e N m s rad^-1\n",
                  added[0].body_stiffness(2, 2), added[0].body_damping(2, 2));
    }
    for (const auto& m : hydronet::compute_modes(model))
      if (m.frequency_hz < 3.0)
        std::printf("mode %.3f Hz, damping ratio %.3f, dominant %s\n", m.frequency_hz, m.damping_ratio,
                    m.dominant_dof.c_str());
    return 0;
  } catch (const hydronet::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 1;
  }
}
