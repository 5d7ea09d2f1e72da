# libmeshtex: one static library (and with MESHTEX_SHARED a shared one from
# the same objects), one source directory per module (MESHTEX_MODULES,
# listed in the top-level CMakeLists.txt).
set(_sources)
foreach(module IN LISTS MESHTEX_MODULES)
  file(GLOB _module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  list(APPEND _sources ${_module_sources})
endforeach()

# Image I/O: OpenImageIO pulls in some 260 shared libraries whose eager
# relocation costs about half a second per process, so it lives in a module
# of its own, meshtex-image-codec.so beside the programs (installed in
# LIBDIR/meshtex), which read_image and write_image (io/image_loader.cpp) load
# on first use. A program that never touches an image never pays for it.
# meshtex_image is the library plus the codec: every program and test binary
# links it, so building any of them builds the codec.
list(REMOVE_ITEM _sources ${CMAKE_CURRENT_SOURCE_DIR}/io/image.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/exr_header.cpp)

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/meshtex/version.h @ONLY)

# Where installed programs and libraries look for the codec (image_loader.cpp).
file(RELATIVE_PATH _codec_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
  ${CMAKE_INSTALL_PREFIX}/${MESHTEX_INSTALL_CODECDIR})
set_property(SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/io/image_loader.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  MESHTEX_CODEC_FROM_BINDIR="${_codec_from_bindir}"
  MESHTEX_CODEC_INSTALLED="${CMAKE_INSTALL_PREFIX}/${MESHTEX_INSTALL_CODECDIR}")

# Third-party libraries the library uses privately; the header-only ones are
# needed to build it only, so an installed static archive does not ask its
# users for them.
set(_private_dependencies TBB::tbb embree OpenMeshCore draco::draco meshoptimizer::meshoptimizer
  OpenSubdiv::osdCPU tomlplusplus::tomlplusplus PkgConfig::SPNG PkgConfig::LIBDEFLATE ZLIB::ZLIB ${CMAKE_DL_LIBS}
  $<BUILD_INTERFACE:CLI11::CLI11> $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

# The public interface, shared by the static and the shared library: the
# source and generated headers in the build, include/ once installed.
function(meshtex_public_interface target)
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  target_link_libraries(${target} PUBLIC fmt::fmt Threads::Threads PRIVATE ${_private_dependencies})
endfunction()

add_library(meshtex STATIC ${_sources})
meshtex_public_interface(meshtex)

add_library(meshtex-image-codec MODULE io/image.cpp io/exr_header.cpp)
set_target_properties(meshtex-image-codec PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_RUNTIME_OUTPUT_DIRECTORY})
target_include_directories(meshtex-image-codec PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OpenEXR directly only to empty its thread pool at exit (image.cpp).
target_link_libraries(meshtex-image-codec PRIVATE OpenImageIO::OpenImageIO OpenEXR::OpenEXR fmt::fmt)

add_library(meshtex_image INTERFACE)
target_link_libraries(meshtex_image INTERFACE meshtex)
add_dependencies(meshtex_image meshtex-image-codec)

# libmeshtex.so from the same objects, compiled once with -fPIC (calls inside
# the library may still be inlined: nothing interposes its symbols). Its
# SONAME carries major and minor version: 0.x releases break the ABI.
if(MESHTEX_SHARED)
  set_target_properties(meshtex PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(meshtex PRIVATE -fno-semantic-interposition)
  add_library(meshtex_shared SHARED $<TARGET_OBJECTS:meshtex>)
  meshtex_public_interface(meshtex_shared)
  set_target_properties(meshtex_shared PROPERTIES OUTPUT_NAME meshtex
    VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
  add_dependencies(meshtex_shared meshtex-image-codec)
  add_library(meshtex::meshtex ALIAS meshtex_shared)
else()
  add_library(meshtex::meshtex ALIAS meshtex_image)
endif()
# Third-party headers stay inside the modules (see docs/architecture.md); the adapter
# headers in include/meshtex/adapters/ are the exception and link on demand.
target_compile_definitions(meshtex PRIVATE _USE_MATH_DEFINES)

# CGAL is header-only and heavy: only the CGAL adapter, the surface
# distances (their AABB trees) and the atlas' LSCM flattening compile it,
# with the rounding mode flag CGAL's interval arithmetic requires.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/cgal_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/check/mesh_distance.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/check/hausdorff.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/uv/atlas_flatten_lscm.cpp
  PROPERTIES COMPILE_OPTIONS "-frounding-math")

# The normal-map loops call sqrt on values >= 1: without errno they vectorise.
file(GLOB _normalmap_sources ${CMAKE_CURRENT_SOURCE_DIR}/normalmap/*.cpp)
set_source_files_properties(${_normalmap_sources} PROPERTIES COMPILE_OPTIONS "-fno-math-errno")

# Perlin's noise is bit-exact with his Java reference only without fused
# multiply-adds, which a -march build would otherwise let GCC contract.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/texture/perlin_noise.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
