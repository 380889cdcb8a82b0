# The library layers (docs/architecture.md). Each folder core/<layer>/ is one
# target hydronet_<layer> (exported as hydronet::<layer>) that links only the
# layers below it; components/ is hydronet_components on the network layer.
#
# Public headers are included as <hydronet/<layer>/x.hpp>. In the build tree
# that path is a directory of symbolic links, <build>/include/hydronet/<layer>
# -> core/<layer> (sources and headers stay side by side, one folder a layer);
# `cmake --install` copies the headers to <prefix>/include/hydronet/<layer>.
set(HYDRONET_BUILD_INCLUDE_DIR ${PROJECT_BINARY_DIR}/include)
file(MAKE_DIRECTORY ${HYDRONET_BUILD_INCLUDE_DIR}/hydronet)

# hydronet_header_root(<name> <source folder>): <hydronet/<name>/...> resolves
# to the folder's headers in the build tree and is installed from it.
function(hydronet_header_root name folder)
  set(link ${HYDRONET_BUILD_INCLUDE_DIR}/hydronet/${name})
  if(IS_SYMLINK ${link} OR EXISTS ${link})
    file(REMOVE ${link})
  endif()
  file(CREATE_LINK ${folder} ${link} SYMBOLIC)
  install(DIRECTORY ${folder}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/hydronet/${name}
          FILES_MATCHING PATTERN "*.hpp")
endfunction()

# hydronet_library(<layer> SOURCES <files...> LINKS <targets...>)
function(hydronet_library layer)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINKS" ${ARGN})
  set(target hydronet_${layer})
  add_library(${target} ${ARG_SOURCES})
  add_library(hydronet::${layer} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${HYDRONET_BUILD_INCLUDE_DIR}>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${ARG_LINKS} PRIVATE $<BUILD_INTERFACE:hydronet_warnings>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${layer} POSITION_INDEPENDENT_CODE ON
    OUTPUT_NAME hydronet_${layer} VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
  install(TARGETS ${target} EXPORT hydronetTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endfunction()
