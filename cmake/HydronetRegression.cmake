# hydronet_add_netlist_test(NAME FILE [FILE...])
#
# Registers golden-result files (docs/regression.md) as one ctest test that
# runs `hydronet regress FILE...`. The test passes when every case is within
# its tolerances (exit 0); a failing case (exit 3) or stale inputs (exit 4)
# fail it. Works inside the hydronet build (target `hydronet`) and from an
# installed package (find_package(hydronet) defines hydronet::cli).
function(hydronet_add_netlist_test NAME)
  if(ARGC LESS 2)
    message(FATAL_ERROR "hydronet_add_netlist_test(NAME FILE...): give at least one golden file")
  endif()
  if(TARGET hydronet)
    set(_hydronet_exe $<TARGET_FILE:hydronet>)
  elseif(TARGET hydronet::cli)
    set(_hydronet_exe $<TARGET_FILE:hydronet::cli>)
  else()
    message(FATAL_ERROR "hydronet_add_netlist_test: no hydronet executable (find_package(hydronet) first)")
  endif()
  set(_files)
  foreach(_f IN LISTS ARGN)
    get_filename_component(_abs "${_f}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
    list(APPEND _files "${_abs}")
  endforeach()
  add_test(NAME ${NAME} COMMAND ${_hydronet_exe} regress ${_files})
endfunction()
