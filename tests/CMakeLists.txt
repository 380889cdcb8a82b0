# One GoogleTest executable for the whole suite; every tests/**/*_test.cpp is in it.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB_RECURSE HYDRONET_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER HYDRONET_TEST_SOURCES EXCLUDE REGEX "/alloc/")  # its own executable, below
add_executable(hydronet_tests ${HYDRONET_TEST_SOURCES} support/test_support.cpp)
target_link_libraries(hydronet_tests PRIVATE hydronet::hydronet GTest::gtest GTest::gtest_main
  hydronet_warnings)
target_include_directories(hydronet_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(hydronet_tests PRIVATE
  HYDRONET_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  HYDRONET_CLI="$<TARGET_FILE:hydronet>")
add_dependencies(hydronet_tests hydronet)
gtest_discover_tests(hydronet_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)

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
endif()

# The design-study figures regenerate from one command each (tools/design_study.sh).
foreach(study IN ITEMS rt-rb radar)
  add_test(NAME study.${study}
    COMMAND ${PROJECT_SOURCE_DIR}/tests/study/check_study.sh ${study} ${CMAKE_CURRENT_BINARY_DIR}/design-study
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(study.${study} PROPERTIES ENVIRONMENT "HYDRONET=$<TARGET_FILE:hydronet>;HYDRONET_PYTHON=${Python3_EXECUTABLE}")
endforeach()

# "No allocation per frequency", counted: malloc is interposed for this whole
# process, so it is its own executable.
add_executable(hydronet_alloc_tests alloc/no_allocation_test.cpp)
target_link_libraries(hydronet_alloc_tests PRIVATE hydronet::hydronet GTest::gtest GTest::gtest_main hydronet_warnings)
target_compile_definitions(hydronet_alloc_tests PRIVATE HYDRONET_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(hydronet_alloc_tests WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
add_test(NAME examples.design_sweep
  COMMAND example_design_sweep ${PROJECT_SOURCE_DIR}/netlists/systems/tri_axle_his.json)
set_tests_properties(examples.design_sweep PROPERTIES PASS_REGULAR_EXPRESSION "best compromise R_A = ")

# The layers only look down (docs/architecture.md): the include graph, and a
# planted upward include that the check must report.
add_test(NAME layers.include_graph COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR})
add_test(NAME layers.planted_violation COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/check_layers.py --self-test)
