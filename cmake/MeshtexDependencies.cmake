# Dependency lookup for meshtex on Debian 12, with workarounds for the
# packaging bugs of its packages, each explained where it is worked around.

find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(tomlplusplus REQUIRED)   # meshtex-check config files
find_package(TBB REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

# OpenMesh 9.0 ships no version file, so no version may be asked for; its
# targets are not namespaced.
find_package(OpenMesh REQUIRED)
if(NOT TARGET OpenMeshCore)
  message(FATAL_ERROR "OpenMesh found but target OpenMeshCore is missing")
endif()

# OpenImageIO 2.4.7's target lists /usr/include/opencv4, which only exists
# when libopencv-dev is installed; CMake then refuses to generate. Drop it.
find_package(OpenImageIO CONFIG REQUIRED)
get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_inc EXCLUDE REGEX "opencv4")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${_oiio_inc}")
# OpenEXR (OpenImageIO's EXR library) for its thread pool's size, which the
# image codec module empties at exit.
find_package(OpenEXR CONFIG REQUIRED)

# PNG's own path (lib/io/png_*.cpp): libdeflate inflates and deflates,
# libspng decodes interlaced and damaged files, zlib joins the bands. Neither libspng 0.7.3 nor libdeflate 1.14 ships a
# CMake config; both ship pkg-config files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(ZLIB REQUIRED)

# Draco 1.5.5 is built with transcoder support: some of its headers include
# <Eigen/Geometry> without depending on Eigen. Add Eigen to its interface.
find_package(draco CONFIG REQUIRED)
set_property(TARGET draco::draco APPEND PROPERTY
  INTERFACE_LINK_LIBRARIES Eigen3::Eigen)

# meshoptimizer 0.18 (libmeshoptimizer-dev): EXT_meshopt_compression in the
# glTF reader and writer. Its config works as shipped.
find_package(meshoptimizer CONFIG REQUIRED)

# OpenSubdiv 3.5.0's config references libosdCPU.a / libosdGPU.a, which
# libosd-dev does not ship, so find_package(OpenSubdiv) is a hard error:
# FindMeshtexOpenSubdiv.cmake finds the header and the shared CPU library
# directly (installed with meshtex, for meshtexConfig.cmake).
find_package(MeshtexOpenSubdiv REQUIRED)

# Embree 3.13 (libembree-dev): ray casting for the bakes from a detailed
# mesh (lib/raycast). Its config works as shipped and finds TBB itself.
find_package(embree 3 REQUIRED)

# CGAL is header-only; keep it to the few translation units that need it.
find_package(CGAL REQUIRED)
