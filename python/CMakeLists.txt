# The Python module `hydronet` (pybind11 + NumPy from Debian): a package folder
# <build>/python/hydronet with the compiled _hydronet extension beside the
# pure-Python files, importable with PYTHONPATH=<build>/python, and installed
# into <prefix>/lib/python3.X/site-packages.
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

set(HYDRONET_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/hydronet)
pybind11_add_module(hydronet_python MODULE hydronet_module.cpp)
target_link_libraries(hydronet_python PRIVATE hydronet::hydronet hydronet_warnings)
# pybind11's headers trip -Wshadow / -Wconversion; they are not ours.
target_compile_options(hydronet_python PRIVATE -Wno-shadow -Wno-conversion -Wno-old-style-cast)
set_target_properties(hydronet_python PROPERTIES OUTPUT_NAME _hydronet
  LIBRARY_OUTPUT_DIRECTORY ${HYDRONET_PYTHON_PACKAGE_DIR})

set(HYDRONET_PYTHON_FILES __init__.py __init__.pyi _sweep.py py.typed)
foreach(f IN LISTS HYDRONET_PYTHON_FILES)
  configure_file(hydronet/${f} ${HYDRONET_PYTHON_PACKAGE_DIR}/${f} COPYONLY)
endforeach()

set(HYDRONET_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE STRING "Where `cmake --install` puts the Python package, relative to the prefix")
install(TARGETS hydronet_python LIBRARY DESTINATION ${HYDRONET_PYTHON_INSTALL_DIR}/hydronet)
list(TRANSFORM HYDRONET_PYTHON_FILES PREPEND hydronet/)
install(FILES ${HYDRONET_PYTHON_FILES} DESTINATION ${HYDRONET_PYTHON_INSTALL_DIR}/hydronet)

# The module against the CLI, from pytest (Debian python3-pytest): bit for bit
# where the CLI writes the same numbers, the CLI's messages on bad input.
if(HYDRONET_BUILD_TESTS)
  add_test(NAME python.module
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(python.module PROPERTIES ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;HYDRONET_CLI=$<TARGET_FILE:hydronet>;HYDRONET_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()
