# analysis: roads, ISO 2631, random response, mode stiffness, design rules, sweeps, regression.
hydronet_library(analysis
  SOURCES design.cpp equilibrium.cpp handling.cpp iso2631.cpp mode_stiffness.cpp random_response.cpp regression.cpp results.cpp road.cpp road_event.cpp transient.cpp
          sweep/evaluator.cpp sweep/grid.cpp sweep/result_io.cpp sweep/runner.cpp sweep/selection.cpp
  LINKS hydronet::vehicle)
# SUNDIALS stays private: no hydronet header includes a SUNDIALS header.
target_link_libraries(hydronet_analysis PRIVATE SUNDIALS::ida SUNDIALS::sunlinsolklu SUNDIALS::sunmatrixsparse
                      SUNDIALS::nvecserial)
hydronet_header_root(analysis ${CMAKE_CURRENT_SOURCE_DIR})
