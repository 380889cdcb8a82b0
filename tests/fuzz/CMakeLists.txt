# One fuzz target a reader (fuzz_<name>.cpp; README.md). With HYDRONET_FUZZ
# (clang) each links libFuzzer (tools/fuzz.sh NAME SECONDS); otherwise
# fuzz_main.cpp makes it a program that runs the files given. Either way the
# ctest case fuzz.<name> runs it over regressions/<name>/ (reproducers of
# findings), corpus/<name>/ and the shipped files that seed it.
set(HYDRONET_FUZZ_TARGETS netlist vehicle system golden checkpoint sweep_result road_table expression)

# Shipped files that seed a target (besides corpus/<name>/).
set(seeds_netlist netlists/circuits/*.json netlists/common/*.json netlists/examples/*.json
    tests/invalid/*.json tests/invalid/includes/*.json)
set(seeds_vehicle netlists/vehicles/*.json)
set(seeds_system netlists/systems/*.json)
# Not roll_resistant_tri_axle.golden.json: its random-road case takes tens of
# seconds under ASan, a fuzzing timeout, not a finding.
set(seeds_golden tests/golden/half_car_and_quarter_car.golden.json tests/golden/strut_accumulator_line.golden.json
    tests/golden/tri_axle_tucs.golden.json)
# Seeds that run whole analyses: fuzz seeds, but already run as the golden.* tests.
set(HYDRONET_FUZZ_SEEDS_NOT_IN_CTEST golden)

add_custom_target(fuzz_all)
foreach(name IN LISTS HYDRONET_FUZZ_TARGETS)
  set(target fuzz_${name})
  add_executable(${target} fuzz_${name}.cpp fuzz_support.cpp)
  target_link_libraries(${target} PRIVATE hydronet::hydronet hydronet_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE HYDRONET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(HYDRONET_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE fuzz_main.cpp)
  endif()
  add_dependencies(fuzz_all ${target})

  set(patterns)
  foreach(p IN LISTS seeds_${name})
    list(APPEND patterns ${PROJECT_SOURCE_DIR}/${p})
  endforeach()
  set(shipped)
  if(patterns)
    file(GLOB shipped CONFIGURE_DEPENDS ${patterns})
  endif()
  file(GLOB own LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}/*)
  file(GLOB regressions LIST_DIRECTORIES false CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}/*)
  # The seed list tools/fuzz.sh copies into its corpus (one file a line).
  list(JOIN shipped "\n" lines)
  list(JOIN own "\n" own_lines)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name}.txt "${lines}\n${own_lines}\n")

  set(inputs ${regressions} ${own})
  if(NOT name IN_LIST HYDRONET_FUZZ_SEEDS_NOT_IN_CTEST)
    list(APPEND inputs ${shipped})
  endif()
  if(inputs)
    add_test(NAME fuzz.${name} COMMAND ${target} ${inputs})
    set_tests_properties(fuzz.${name} PROPERTIES ENVIRONMENT "TMPDIR=${CMAKE_CURRENT_BINARY_DIR}")
  endif()
endforeach()
