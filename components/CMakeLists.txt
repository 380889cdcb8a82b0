# components: the generic component library, on the network layer only.
# Registered by an explicit list (register.cpp), so no linker can drop a
# self-registering object.
hydronet_library(components
  SOURCES register.cpp
          hydraulic/accumulator.cpp hydraulic/flow_source.cpp hydraulic/inertance.cpp
          hydraulic/line_model.cpp hydraulic/orifice.cpp hydraulic/pipe.cpp
          hydraulic/pressure_source.cpp hydraulic/valve.cpp hydraulic/volume.cpp
          transducers/cylinder.cpp
  LINKS hydronet::network)
hydronet_header_root(components ${CMAKE_CURRENT_SOURCE_DIR})
