cmake_minimum_required(VERSION 3.20)
# The version is written here only; hydronet/version.hpp and the package's
# version file are generated from it.
project(hydronet VERSION 0.2.0 LANGUAGES CXX)

# Release by default: the per-frequency loop is the product.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(HYDRONET_WERROR "Treat compiler warnings as errors (on in CI)" OFF)
option(HYDRONET_BUILD_TESTS "Build the test suite" ON)
option(BUILD_SHARED_LIBS "Build the hydronet libraries as shared libraries" OFF)
if(HYDRONET_BUILD_TESTS)
  enable_testing()  # before the subdirectories that register tests of their own (python/)
endif()
# HYDRONET_SANITIZE, HYDRONET_FUZZ: before any target, so that every one gets them.
include(HydronetSanitize)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(KLU REQUIRED)
find_package(UDUNITS2 REQUIRED)  # cmake/FindUDUNITS2.cmake
# IDA and its KLU linear solver: the transient analysis (Debian libsundials-dev).
find_package(SUNDIALS 6.4 CONFIG REQUIRED COMPONENTS ida sunlinsolklu sunmatrixsparse nvecserial)
find_package(Threads REQUIRED)
# Scripts (tests, plots) and the Python module use the interpreter CMake finds;
# tools/setup.sh points it at Debian's python3, which its python3-* packages serve.
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

add_library(hydronet_warnings INTERFACE)
target_compile_options(hydronet_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion
  -Wno-sign-conversion
  # GCC 12 reports false positives inside inlined nlohmann-json and libstdc++ code at -O2
  # (GCC bugs 105329, 105651); they are not in hydronet code. (Clang: unknown options.)
  "$<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds;-Wno-stringop-overflow;-Wno-restrict>")
if(HYDRONET_WERROR)
  target_compile_options(hydronet_warnings INTERFACE -Werror)
endif()

# The layers, bottom up (docs/architecture.md); each links only those below it.
include(HydronetLayers)
configure_file(cmake/version.hpp.in ${HYDRONET_BUILD_INCLUDE_DIR}/hydronet/version.hpp @ONLY)
install(FILES ${HYDRONET_BUILD_INCLUDE_DIR}/hydronet/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hydronet)
add_subdirectory(core/base)
add_subdirectory(core/network)
add_subdirectory(core/vehicle)
add_subdirectory(core/analysis)
add_subdirectory(components)

# Umbrellas: hydronet::core (the four core layers) and hydronet::hydronet
# (core and the component library), with the header <hydronet/hydronet.hpp>.
add_library(hydronet_core INTERFACE)
target_link_libraries(hydronet_core INTERFACE hydronet::analysis)
set_target_properties(hydronet_core PROPERTIES EXPORT_NAME core)
add_library(hydronet::core ALIAS hydronet_core)
add_library(hydronet_hydronet INTERFACE)
target_link_libraries(hydronet_hydronet INTERFACE hydronet::core hydronet::components)
set_target_properties(hydronet_hydronet PROPERTIES EXPORT_NAME hydronet)
add_library(hydronet::hydronet ALIAS hydronet_hydronet)
install(TARGETS hydronet_core hydronet_hydronet EXPORT hydronetTargets)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/core/hydronet.hpp ${HYDRONET_BUILD_INCLUDE_DIR}/hydronet/hydronet.hpp SYMBOLIC)
install(FILES core/hydronet.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hydronet)

# The command-line tool and the MPI driver, on top of everything.
add_subdirectory(cli)

# The Python module, also on top (needs pybind11-dev and python3-numpy).
# Off in a sanitizer build (cmake/HydronetSanitize.cmake).
include(CMakeDependentOption)
cmake_dependent_option(HYDRONET_PYTHON "Build the Python module hydronet" ON "NOT HYDRONET_SANITIZED" OFF)
if(HYDRONET_PYTHON)
  add_subdirectory(python)
endif()

include(HydronetRegression)

# The CMake package: find_package(hydronet) gives the library targets, the
# hydronet::cli executable and hydronet_add_netlist_test().
install(DIRECTORY netlists/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hydronet/netlists)
install(FILES tools/plot_common.py tools/plot_frequency.py tools/plot_response.py tools/plot_sweep.py
              tools/plot_transient.py tools/plot_handling.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hydronet/tools)
set(HYDRONET_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/hydronet)
install(EXPORT hydronetTargets NAMESPACE hydronet:: DESTINATION ${HYDRONET_CMAKE_DIR})
configure_package_config_file(cmake/hydronetConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/hydronetConfig.cmake
  INSTALL_DESTINATION ${HYDRONET_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hydronetConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hydronetConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/hydronetConfigVersion.cmake
  cmake/HydronetRegression.cmake cmake/FindKLU.cmake cmake/FindUDUNITS2.cmake DESTINATION ${HYDRONET_CMAKE_DIR})

if(HYDRONET_BUILD_TESTS)
  add_subdirectory(tests)
  # Install, then build examples/ as an outside project against the prefix
  # and compare with the installed CLI and Python module.
  if(HYDRONET_PYTHON)
    add_test(NAME install.outside_project
      COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/install/outside_project.py
              ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${HYDRONET_PYTHON_INSTALL_DIR}
              ${PROJECT_BINARY_DIR}/_outside_project)
    set_tests_properties(install.outside_project PROPERTIES TIMEOUT 900 RUN_SERIAL TRUE)
  endif()
endif()

# Benchmarks: on when Google Benchmark is installed (tools/setup.sh installs it).
find_package(benchmark QUIET)
option(HYDRONET_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${benchmark_FOUND})
if(HYDRONET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

add_subdirectory(examples)
