cmake_minimum_required(VERSION 3.20)
project(hydronet VERSION 0.1.0 LANGUAGES CXX)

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

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(KLU REQUIRED)
find_package(Threads REQUIRED)

add_library(hydronet_warnings INTERFACE)
target_compile_options(hydronet_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion
  -Wno-sign-conversion
  # GCC 12 reports false positives inside inlined nlohmann-json and libstdc++ code at -O2
  # (GCC bugs 105329, 105651); they are not in hydronet code.
  -Wno-array-bounds -Wno-stringop-overflow -Wno-restrict)
if(HYDRONET_WERROR)
  target_compile_options(hydronet_warnings INTERFACE -Werror)
endif()

# core/: network, reader, assembly, solvers, analyses. Knows no concrete component.
file(GLOB HYDRONET_CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_library(hydronet_core STATIC ${HYDRONET_CORE_SOURCES})
target_include_directories(hydronet_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(hydronet_core PUBLIC JSON_DIAGNOSTICS=1)
target_link_libraries(hydronet_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json KLU::KLU Threads::Threads
  PRIVATE hydronet_warnings)
set_target_properties(hydronet_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# components/: the generic component library; registered by an explicit list
# (components/register.cpp) so no linker can drop a self-registering object.
file(GLOB_RECURSE HYDRONET_COMPONENT_SOURCES CONFIGURE_DEPENDS components/*.cpp)
add_library(hydronet_components STATIC ${HYDRONET_COMPONENT_SOURCES})
target_link_libraries(hydronet_components PUBLIC hydronet_core PRIVATE hydronet_warnings)
set_target_properties(hydronet_components PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_library(hydronet::hydronet INTERFACE IMPORTED GLOBAL)
target_link_libraries(hydronet::hydronet INTERFACE hydronet_components)

# The command-line tool: the commands in a library shared with the MPI driver.
file(GLOB HYDRONET_CLI_SOURCES CONFIGURE_DEPENDS cli/*.cpp)
list(REMOVE_ITEM HYDRONET_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp)
add_library(hydronet_cli STATIC ${HYDRONET_CLI_SOURCES})
target_link_libraries(hydronet_cli PUBLIC hydronet_components CLI11::CLI11 PRIVATE hydronet_warnings)
target_compile_definitions(hydronet_cli PRIVATE HYDRONET_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_executable(hydronet cli/main.cpp)
target_link_libraries(hydronet PRIVATE hydronet_cli hydronet_warnings)

# hydronet_mpi: `sweep` split over MPI ranks, one result file on rank 0.
# Optional: built when an MPI implementation is found (OpenMPI from Debian).
option(HYDRONET_MPI "Build the MPI sweep driver hydronet_mpi when MPI is found" ON)
if(HYDRONET_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    add_executable(hydronet_mpi cli/mpi/hydronet_mpi.cpp)
    target_link_libraries(hydronet_mpi PRIVATE hydronet_cli MPI::MPI_CXX hydronet_warnings)
    message(STATUS "hydronet: MPI ${MPI_CXX_VERSION} found; building hydronet_mpi")
  else()
    message(STATUS "hydronet: no MPI found; hydronet_mpi is not built (apt install libopenmpi-dev openmpi-bin)")
  endif()
endif()

include(HydronetRegression)

# Install: the tool, the shipped netlists, and a CMake package so that user
# projects can register golden files with hydronet_add_netlist_test().
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS hydronet EXPORT hydronetTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY netlists/ DESTINATION ${CMAKE_INSTALL_DATADIR}/hydronet/netlists)
install(FILES tools/plot_response.py tools/plot_sweep.py DESTINATION ${CMAKE_INSTALL_DATADIR}/hydronet/tools)
if(TARGET hydronet_mpi)
  install(TARGETS hydronet_mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(EXPORT hydronetTargets NAMESPACE hydronet:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hydronet)
set_target_properties(hydronet PROPERTIES EXPORT_NAME cli)
configure_package_config_file(cmake/hydronetConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/hydronetConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hydronet)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/hydronetConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/hydronetConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/hydronetConfigVersion.cmake
  cmake/HydronetRegression.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hydronet)

if(HYDRONET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

option(HYDRONET_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
if(HYDRONET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

add_subdirectory(examples)
