# base: diagnostics, JSON input, expressions, parameters, units, frequency grids. Links nothing of hydronet.
hydronet_library(base
  SOURCES diagnostics.cpp expression.cpp frequency_grid.cpp json_io.cpp limits.cpp parallel.cpp parameter.cpp
          parameter_table.cpp sha256.cpp units.cpp
  LINKS nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(hydronet_base PUBLIC JSON_DIAGNOSTICS=1)
# UDUNITS-2 stays private: no hydronet header includes udunits2.h.
target_link_libraries(hydronet_base PRIVATE UDUNITS2::UDUNITS2)
if(UDUNITS2_XML)
  set_source_files_properties(units.cpp PROPERTIES COMPILE_DEFINITIONS "HYDRONET_UDUNITS2_XML=\"${UDUNITS2_XML}\"")
endif()
hydronet_header_root(base ${CMAKE_CURRENT_SOURCE_DIR})
