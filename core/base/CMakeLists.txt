# base: diagnostics, JSON input, expressions, parameters, frequency grids. Links nothing of hydronet.
hydronet_library(base
  SOURCES diagnostics.cpp expression.cpp frequency_grid.cpp json_io.cpp limits.cpp parallel.cpp parameter.cpp
          parameter_table.cpp sha256.cpp
  LINKS nlohmann_json::nlohmann_json Threads::Threads)
target_compile_definitions(hydronet_base PUBLIC JSON_DIAGNOSTICS=1)
hydronet_header_root(base ${CMAKE_CURRENT_SOURCE_DIR})
