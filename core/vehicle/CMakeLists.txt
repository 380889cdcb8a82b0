# vehicle: bodies and struts, systems (a netlist on a vehicle), coupled solves, modes, outputs.
hydronet_library(vehicle
  SOURCES coupled_response.cpp modes.cpp outputs.cpp system.cpp system_diagram.cpp vehicle.cpp
          vehicle_schema.cpp wheel_stations.cpp
  LINKS hydronet::network)
hydronet_header_root(vehicle ${CMAKE_CURRENT_SOURCE_DIR})
