# network: the component interface and registry, fluid, netlist reader, the
# network, sparse solvers, port impedance and mechanical-port stiffness.
hydronet_library(network
  SOURCES ac_solver.cpp banded_solver.cpp component.cpp diagram.cpp fluid.cpp linear_solver.cpp netlist.cpp
          netlist_check.cpp network.cpp reference_docs.cpp registry.cpp series_parallel.cpp
          strut_stiffness.cpp
  LINKS hydronet::base Eigen3::Eigen KLU::KLU)
hydronet_header_root(network ${CMAKE_CURRENT_SOURCE_DIR})
