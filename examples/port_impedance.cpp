// Port impedance of a shipped netlist from C++: load, override a parameter,
// build once, sweep the frequency with one reusable workspace.
//
//   build/examples/example_port_impedance netlists/examples/strut_accumulator_line.json chamber
//
// Prints f [Hz], |Z| [Pa s m^-3], arg Z [deg] and the equivalent strut damping
// c = Re(Z) S^2 [N s/m] for a 50 mm bore (a valve R on area S acts as c = R S^2).
#include <cmath>
#include <cstdio>
#include <exception>

#include <hydronet/base/frequency_grid.hpp>
#include <hydronet/components/register.hpp>
#include <hydronet/network/ac_solver.hpp>
#include <hydronet/network/netlist.hpp>

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s NETLIST PORT [NAME=VALUE]...\n", argv[0]);
    return 2;
  }
  try {
    hydronet::Netlist netlist = hydronet::Netlist::load(argv[1]);
    for (int i = 3; i < argc; ++i) netlist.set_from_string(argv[i]);  // like --set
    const hydronet::Network network = netlist.build(hydronet::default_registry());
    hydronet::PortImpedance port(network, {argv[2]});

    const double area = M_PI * 0.05 * 0.05 / 4.0;  // S [m^2]
    Eigen::MatrixXcd z;
    std::printf("%10s %14s %10s %14s\n", "f [Hz]", "|Z| [Pa s m^-3]", "arg [deg]", "c [N s m^-1]");
    for (double f_hz : hydronet::log_grid(0.5, 50.0, 11)) {
      port.compute({0.0, 2.0 * M_PI * f_hz}, z);
      const std::complex<double> zp = z(0, 0);
      std::printf("%10.3f %14.6e %10.3f %14.6e\n", f_hz, std::abs(zp), std::arg(zp) * 180.0 / M_PI,
                  zp.real() * area * area);
    }
    return 0;
  } catch (const hydronet::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "internal error: %s\n", e.what());
    return 1;
  }
}
