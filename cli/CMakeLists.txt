# The command-line tool: the commands in a library shared with the MPI driver.
add_library(hydronet_cli STATIC
  draw_command.cpp
  check_command.cpp cli_util.cpp components_command.cpp design_command.cpp entry.cpp frf_command.cpp
  frequency_plot.cpp impedance_command.cpp modes_command.cpp regress_command.cpp response_command.cpp stiffness_command.cpp
  sweep_command.cpp transfer_command.cpp transient_command.cpp equilibrium_command.cpp handling_command.cpp)
target_include_directories(hydronet_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hydronet_cli PUBLIC hydronet::hydronet CLI11::CLI11 PRIVATE hydronet_warnings)
target_compile_definitions(hydronet_cli PRIVATE HYDRONET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYDRONET_PYTHON="${Python3_EXECUTABLE}")
add_executable(hydronet main.cpp)
target_link_libraries(hydronet PRIVATE hydronet_cli hydronet_warnings)
# build/hydronet, as the README and the docs write it.
set_target_properties(hydronet PROPERTIES EXPORT_NAME cli RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
install(TARGETS hydronet EXPORT hydronetTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# hydronet_mpi: `sweep` split over MPI ranks, one result file on rank 0.
# Optional: built when an MPI implementation is found (OpenMPI from Debian).
option(HYDRONET_MPI "Build the MPI sweep driver hydronet_mpi when MPI is found" ON)
if(HYDRONET_MPI)
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    add_executable(hydronet_mpi mpi/hydronet_mpi.cpp)
    target_link_libraries(hydronet_mpi PRIVATE hydronet_cli MPI::MPI_CXX hydronet_warnings)
    set_target_properties(hydronet_mpi PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
    install(TARGETS hydronet_mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
    message(STATUS "hydronet: MPI ${MPI_CXX_VERSION} found; building hydronet_mpi")
  else()
    message(STATUS "hydronet: no MPI found; hydronet_mpi is not built (apt install libopenmpi-dev openmpi-bin)")
  endif()
endif()
