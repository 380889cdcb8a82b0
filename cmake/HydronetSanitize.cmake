# Sanitizer and fuzzing builds (docs/reliability.md; tools/sanitize.sh, tools/fuzz.sh).
#
#   -DHYDRONET_SANITIZE=address,undefined   (or thread, ...) every hydronet target,
#        compiled and linked with -fsanitize=<list>; the first report aborts.
#   -DHYDRONET_FUZZ=ON   (clang only) libFuzzer targets tests/fuzz/: everything is
#        compiled with -fsanitize=fuzzer-no-link,address,undefined (coverage for
#        the fuzzer), the fuzz targets link -fsanitize=fuzzer. Without it the fuzz
#        targets are plain programs that run the files given (tests/fuzz/fuzz_main.cpp).
#
# Included before the targets: add_compile_options/add_link_options reach every
# target defined below (not imported ones). The Python module is off in such a
# build (an extension would need the sanitizer runtime preloaded into python).
set(HYDRONET_SANITIZE "" CACHE STRING "Sanitizers for every hydronet target, e.g. address,undefined or thread")
option(HYDRONET_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; implies address,undefined)" OFF)

if(HYDRONET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HYDRONET_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(HYDRONET_SANITIZE STREQUAL "")
    set(HYDRONET_SANITIZE "address,undefined" CACHE STRING
        "Sanitizers for every hydronet target, e.g. address,undefined or thread" FORCE)
  endif()
  if(HYDRONET_SANITIZE MATCHES "thread|memory")
    message(FATAL_ERROR "HYDRONET_FUZZ runs with address,undefined, not HYDRONET_SANITIZE=${HYDRONET_SANITIZE}")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# True when the build carries a sanitizer runtime (tests/CMakeLists.txt leaves
# out what cannot run under one).
set(HYDRONET_SANITIZED OFF)
if(NOT HYDRONET_SANITIZE STREQUAL "")
  set(HYDRONET_SANITIZED ON)
  # Line tables are enough for the reports' stack traces and compile and link
  # much faster than full debug information (CI builds this tree twice).
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(hydronet_sanitize_debug -gline-tables-only)
  else()
    set(hydronet_sanitize_debug -g1)
  endif()
  add_compile_options(-fsanitize=${HYDRONET_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer
                      ${hydronet_sanitize_debug})
  add_link_options(-fsanitize=${HYDRONET_SANITIZE} -fno-sanitize-recover=all)
  message(STATUS "hydronet: sanitizers ${HYDRONET_SANITIZE}; the Python module is off")
endif()
