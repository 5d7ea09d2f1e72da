# find_package(MeshtexOpenSubdiv): OpenSubdiv's CPU library as the imported
# target OpenSubdiv::osdCPU, without OpenSubdiv's own CMake config.
#
# Debian 12's OpenSubdiv 3.5.0 config references libosdCPU.a / libosdGPU.a,
# which libosd-dev does not ship, so find_package(OpenSubdiv) is a hard
# error. This module finds the header and the shared CPU library directly.
# meshtex's build and its installed meshtexConfig.cmake both use it; a
# project that already defines OpenSubdiv::osdCPU keeps its own.
#
# Sets MeshtexOpenSubdiv_FOUND, OSD_INCLUDE_DIR and OSD_CPU_LIBRARY (cache).

if(TARGET OpenSubdiv::osdCPU)
  set(MeshtexOpenSubdiv_FOUND TRUE)
  return()
endif()

find_path(OSD_INCLUDE_DIR opensubdiv/version.h)
find_library(OSD_CPU_LIBRARY osdCPU)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MeshtexOpenSubdiv
  REQUIRED_VARS OSD_CPU_LIBRARY OSD_INCLUDE_DIR)

if(MeshtexOpenSubdiv_FOUND)
  add_library(OpenSubdiv::osdCPU UNKNOWN IMPORTED)
  set_target_properties(OpenSubdiv::osdCPU PROPERTIES
    IMPORTED_LOCATION "${OSD_CPU_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${OSD_INCLUDE_DIR}")
endif()
