# Test executables, chosen by file name (globbed: a new file is picked up by
# the right one at the next build):
#   hydronet_cli_tests    tests that run the hydronet executable: every file
#                         under tests/cli/ and every tests/**/*_cli_test.cpp.
#                         Only these see test::run_cli (HYDRONET_CLI defined).
#   hydronet_tests        library tests: every other tests/**/*_test.cpp. They
#                         call the library only; a run_cli call does not compile.
#   hydronet_alloc_tests  tests/alloc/ (malloc interposed for the whole process).
# A file that needs both a library check and a CLI check is two files:
# NAME_test.cpp and NAME_cli_test.cpp (shared helpers in a header beside them).
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE HYDRONET_LIBRARY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
file(GLOB_RECURSE HYDRONET_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_cli_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/cli/*_test.cpp)
list(REMOVE_DUPLICATES HYDRONET_CLI_TEST_SOURCES)
list(REMOVE_ITEM HYDRONET_LIBRARY_TEST_SOURCES ${HYDRONET_CLI_TEST_SOURCES})
list(FILTER HYDRONET_LIBRARY_TEST_SOURCES EXCLUDE REGEX "/alloc/")  # its own executable, below

function(hydronet_gtest_target target)
  add_executable(${target} ${ARGN} support/test_support.cpp)
  target_link_libraries(${target} PRIVATE hydronet::hydronet GTest::gtest GTest::gtest_main hydronet_warnings)
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${target} PRIVATE HYDRONET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()
function(hydronet_add_gtest_executable target)
  hydronet_gtest_target(${target} ${ARGN})
  gtest_discover_tests(${target} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

hydronet_add_gtest_executable(hydronet_tests ${HYDRONET_LIBRARY_TEST_SOURCES})
hydronet_add_gtest_executable(hydronet_cli_tests ${HYDRONET_CLI_TEST_SOURCES})
target_compile_definitions(hydronet_cli_tests PRIVATE HYDRONET_CLI="$<TARGET_FILE:hydronet>")
add_dependencies(hydronet_cli_tests hydronet)

# A ThreadSanitizer build (tools/sanitize.sh) checks the threaded code, the
# sweep runner: its tests in two executables of their own, run directly (not
# in ctest), so only they and the CLI are built there.
if(HYDRONET_SANITIZE MATCHES "thread")
  hydronet_gtest_target(hydronet_sweep_tests sweep/sweep_runner_test.cpp sweep/sweep_test.cpp)
  hydronet_gtest_target(hydronet_sweep_cli_tests sweep/sweep_cli_test.cpp)
  target_compile_definitions(hydronet_sweep_cli_tests PRIVATE HYDRONET_CLI="$<TARGET_FILE:hydronet>")
  add_dependencies(hydronet_sweep_cli_tests hydronet)
endif()

# Every shipped netlist validates against the generated JSON Schema.
file(GLOB HYDRONET_SHIPPED_NETLISTS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/netlists/circuits/*.json
  ${PROJECT_SOURCE_DIR}/netlists/examples/*.json ${PROJECT_SOURCE_DIR}/netlists/common/*.json)
add_test(NAME schema.shipped_netlists
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_schema.py
          ${PROJECT_SOURCE_DIR}/docs/netlist.schema.json ${HYDRONET_SHIPPED_NETLISTS})
# The same for vehicle and system files (schemas generated from the body-kind
# declarations; tests/core/reference_docs_test.cpp checks they are current).
file(GLOB HYDRONET_SHIPPED_VEHICLES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/netlists/vehicles/*.json)
file(GLOB HYDRONET_SHIPPED_SYSTEMS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/netlists/systems/*.json)
add_test(NAME schema.shipped_vehicles
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_schema.py
          ${PROJECT_SOURCE_DIR}/docs/vehicle.schema.json ${HYDRONET_SHIPPED_VEHICLES})
add_test(NAME schema.shipped_systems
  COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_schema.py
          ${PROJECT_SOURCE_DIR}/docs/system.schema.json ${HYDRONET_SHIPPED_SYSTEMS})

# The examples run as a user would run them.
add_test(NAME examples.port_impedance
  COMMAND example_port_impedance ${PROJECT_SOURCE_DIR}/netlists/examples/strut_accumulator_line.json chamber R_T=2e9)
add_test(NAME examples.custom_component COMMAND example_custom_component)

# The shipped netlists' golden results, run the way a user project runs its own.
file(GLOB HYDRONET_GOLDEN_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/golden/*.golden.json)
foreach(golden IN LISTS HYDRONET_GOLDEN_FILES)
  get_filename_component(stem ${golden} NAME_WE)
  hydronet_add_netlist_test(golden.${stem} ${golden})
endforeach()

# The example user project, configured against an installed hydronet: install
# into the build tree, configure examples/regression_project, run its ctest.
add_test(NAME examples.regression_project
  COMMAND ${CMAKE_COMMAND} -DHYDRONET_BUILD=${PROJECT_BINARY_DIR} -DHYDRONET_SOURCE=${PROJECT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/examples/regression_project/run_example.cmake)
add_test(NAME examples.truck_system
  COMMAND example_truck_system ${PROJECT_SOURCE_DIR}/netlists/systems/tri_axle_his.json R_A=1.6e9)

# The MPI sweep driver on 2 ranks against the single-process run (when built).
if(TARGET hydronet_mpi)
  add_test(NAME mpi.sweep_two_ranks
    COMMAND ${PROJECT_SOURCE_DIR}/tests/mpi/sweep_two_ranks.sh $<TARGET_FILE:hydronet> $<TARGET_FILE:hydronet_mpi>
            ${MPIEXEC_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # OpenMPI refuses root without these (CI containers run as root).
  set_tests_properties(mpi.sweep_two_ranks PROPERTIES
    ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  # Under LeakSanitizer OpenMPI's own start-up allocations are reported from its
  # dlclose'd components ("<unknown module>", no name to suppress): memory errors
  # are still checked, leaks not.
  if(HYDRONET_SANITIZE MATCHES "address")
    set_property(TEST mpi.sweep_two_ranks APPEND PROPERTY ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
endif()

# The design-study figures regenerate from one command each (tools/design_study.sh).
foreach(study IN ITEMS rt-rb radar)
  add_test(NAME study.${study}
    COMMAND ${PROJECT_SOURCE_DIR}/tests/study/check_study.sh ${study} ${CMAKE_CURRENT_BINARY_DIR}/design-study
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(study.${study} PROPERTIES ENVIRONMENT "HYDRONET=$<TARGET_FILE:hydronet>;HYDRONET_PYTHON=${Python3_EXECUTABLE}")
endforeach()

# The circuit diagrams in docs/figures/circuits/ are the current `hydronet draw` output.
add_test(NAME docs.circuit_figures COMMAND ${PROJECT_SOURCE_DIR}/tools/draw_figures.sh --check
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.circuit_figures PROPERTIES ENVIRONMENT "HYDRONET=$<TARGET_FILE:hydronet>")

# "No allocation per frequency", counted: malloc is interposed for this whole
# process, so it is its own executable. Not in a sanitizer build: the
# sanitizer's allocator replaces the malloc these tests count.
if(HYDRONET_SANITIZED)
  message(STATUS "hydronet: tests/alloc (NoAllocation.*) left out: sanitizer build")
else()
  add_executable(hydronet_alloc_tests alloc/no_allocation_test.cpp)
  target_link_libraries(hydronet_alloc_tests PRIVATE hydronet::hydronet GTest::gtest GTest::gtest_main hydronet_warnings)
  target_compile_definitions(hydronet_alloc_tests PRIVATE HYDRONET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(hydronet_alloc_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endif()
add_test(NAME examples.design_sweep
  COMMAND example_design_sweep ${PROJECT_SOURCE_DIR}/netlists/systems/tri_axle_his.json)
set_tests_properties(examples.design_sweep PROPERTIES PASS_REGULAR_EXPRESSION "resumed result equals the uninterrupted run.*best compromise R_A = ")

# Fuzz targets of the readers (libFuzzer with HYDRONET_FUZZ, else plain
# programs), their reproducers run as ctest cases.
add_subdirectory(fuzz)

# The layers only look down (docs/architecture.md): the include graph, and a
# planted upward include that the check must report.
add_test(NAME layers.include_graph COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers.planted_violation COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py --self-test)

# docs/cli.md holds each command's --help output, generated by
# tools/gen_cli_docs.py; the test regenerates it and fails on any difference.
add_test(NAME docs.cli_help COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/gen_cli_docs.py
                                    $<TARGET_FILE:hydronet> ${PROJECT_SOURCE_DIR}/docs/cli.md --check)

# Style: every tracked C++ file as clang-format writes it, and a mis-formatted
# snippet that the check must report.
find_program(HYDRONET_CLANG_FORMAT NAMES clang-format-14 clang-format)
if(HYDRONET_CLANG_FORMAT)
  add_test(NAME style.clang_format COMMAND ${PROJECT_SOURCE_DIR}/tools/check_format.sh)
  add_test(NAME style.clang_format_self_test COMMAND ${PROJECT_SOURCE_DIR}/tools/check_format.sh --self-test)
  set_tests_properties(style.clang_format style.clang_format_self_test PROPERTIES
    ENVIRONMENT "CLANG_FORMAT=${HYDRONET_CLANG_FORMAT}")
endif()

# clang-tidy over the whole library (tools/tidy.sh) as a ctest, off by default:
# about 7 CPU-minutes (14 minutes on a shared 2-core machine), so .ci/run checks
# core/base and core/network only. -DHYDRONET_TIDY_TEST=ON before a merge.
option(HYDRONET_TIDY_TEST "ctest style.clang_tidy: clang-tidy over core/ and components/" OFF)
if(HYDRONET_TIDY_TEST)
  add_test(NAME style.clang_tidy COMMAND ${PROJECT_SOURCE_DIR}/tools/tidy.sh)
  set_tests_properties(style.clang_tidy PROPERTIES ENVIRONMENT "BUILD_DIR=${PROJECT_BINARY_DIR}" TIMEOUT 3600)
endif()
