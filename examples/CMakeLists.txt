# Programs that use the library the way a user would. Built with the project
# (tests run them), and also buildable alone against an installed hydronet:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=<prefix>
# (ctest install.outside_project does exactly that).
cmake_minimum_required(VERSION 3.20)
if(NOT PROJECT_NAME STREQUAL "hydronet")
  project(hydronet_examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  find_package(hydronet 0.2 CONFIG REQUIRED)
  add_library(hydronet_warnings INTERFACE)  # the project's warning flags stay in the project
endif()

foreach(example IN ITEMS quick_start port_impedance custom_component truck_system design_sweep)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE hydronet::hydronet hydronet_warnings)
endforeach()
