# Installs the hydronet build into a scratch prefix, then configures, builds
# and tests examples/regression_project against it (ctest: examples.regression_project).
set(prefix ${HYDRONET_BUILD}/_example_install)
set(work ${HYDRONET_BUILD}/_example_project)
file(REMOVE_RECURSE ${prefix} ${work})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${HYDRONET_BUILD} --prefix ${prefix} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${HYDRONET_SOURCE}/examples/regression_project -B ${work}
                        -DCMAKE_PREFIX_PATH=${prefix} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the example project against the installed hydronet failed")
endif()
execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${work} --output-on-failure RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the example project's golden test failed")
endif()
