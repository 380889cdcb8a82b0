# Programs that use the library the way a user would. Built with the project;
# tests/examples run them so they keep working.
add_executable(example_port_impedance port_impedance.cpp)
target_link_libraries(example_port_impedance PRIVATE hydronet::hydronet hydronet_warnings)
add_executable(example_custom_component custom_component.cpp)
target_link_libraries(example_custom_component PRIVATE hydronet::hydronet hydronet_warnings)
add_executable(example_truck_system truck_system.cpp)
target_link_libraries(example_truck_system PRIVATE hydronet::hydronet hydronet_warnings)
add_executable(example_design_sweep design_sweep.cpp)
target_link_libraries(example_design_sweep PRIVATE hydronet::hydronet hydronet_warnings)
