find_package(benchmark REQUIRED)
find_package(LAPACK REQUIRED)  # the band-LU floor of the ladder benchmark
add_executable(hydronet_bench impedance_bench.cpp his_impedance_bench.cpp sweep_bench.cpp transient_bench.cpp)
target_link_libraries(hydronet_bench PRIVATE hydronet::hydronet benchmark::benchmark benchmark::benchmark_main
  LAPACK::LAPACK hydronet_warnings)
target_compile_definitions(hydronet_bench PRIVATE HYDRONET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
