# FindUDUNITS2: the UDUNITS-2 unit library (Debian's libudunits2-dev ships no CMake
# or pkg-config files). Defines UDUNITS2::UDUNITS2 and UDUNITS2_XML (the unit
# database, the fallback when ut_read_xml finds none through UDUNITS2_XML_PATH).
find_path(UDUNITS2_INCLUDE_DIR udunits2.h PATH_SUFFIXES udunits2)
find_library(UDUNITS2_LIBRARY udunits2)
find_file(UDUNITS2_XML udunits2.xml PATHS /usr/share/xml/udunits /usr/local/share/xml/udunits
          PATH_SUFFIXES share/xml/udunits share/udunits)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(UDUNITS2
  REQUIRED_VARS UDUNITS2_INCLUDE_DIR UDUNITS2_LIBRARY
  FAIL_MESSAGE "UDUNITS-2 not found (unit strings such as \"35 bar\"): install libudunits2-dev (tools/setup.sh does)")
if(UDUNITS2_FOUND AND NOT TARGET UDUNITS2::UDUNITS2)
  add_library(UDUNITS2::UDUNITS2 INTERFACE IMPORTED)
  set_target_properties(UDUNITS2::UDUNITS2 PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${UDUNITS2_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${UDUNITS2_LIBRARY}")
endif()
mark_as_advanced(UDUNITS2_INCLUDE_DIR UDUNITS2_LIBRARY UDUNITS2_XML)
