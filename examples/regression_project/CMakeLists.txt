# A user project that keeps regression tests of its own netlist with an
# installed hydronet:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/hydronet/install
#   cmake --build build && ctest --test-dir build
cmake_minimum_required(VERSION 3.20)
project(my_his_circuits NONE)
enable_testing()
find_package(hydronet CONFIG REQUIRED)
hydronet_add_netlist_test(my_circuit.golden golden/my_circuit.golden.json)
