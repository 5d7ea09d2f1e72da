# libmeshtex: one static library, one source directory per module
# (MESHTEX_MODULES, listed in the top-level CMakeLists.txt).
set(_sources)
foreach(module IN LISTS MESHTEX_MODULES)
  file(GLOB _module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  list(APPEND _sources ${_module_sources})
endforeach()

# Image I/O: OpenImageIO pulls in some 260 shared libraries whose eager
# relocation costs about half a second per process, so it lives in a module
# of its own, meshtex-image-codec.so beside the programs, which the small
# meshtex_image archive (read_image, write_image) loads on first use. A
# program that never touches an image never pays for it, so every program
# and test binary links meshtex_image.
set(_image_sources ${CMAKE_CURRENT_SOURCE_DIR}/io/image.cpp ${CMAKE_CURRENT_SOURCE_DIR}/io/image_loader.cpp)
list(REMOVE_ITEM _sources ${_image_sources})

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/meshtex/version.h @ONLY)

add_library(meshtex STATIC ${_sources})
target_include_directories(meshtex PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(meshtex
  PUBLIC fmt::fmt Threads::Threads
  PRIVATE TBB::tbb CLI11::CLI11 nlohmann_json::nlohmann_json
          OpenMeshCore draco::draco meshoptimizer::meshoptimizer OpenSubdiv::osdCPU tomlplusplus::tomlplusplus
          PkgConfig::SPNG PkgConfig::LIBDEFLATE ZLIB::ZLIB)

add_library(meshtex-image-codec MODULE io/image.cpp)
set_target_properties(meshtex-image-codec PROPERTIES PREFIX ""
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
target_include_directories(meshtex-image-codec PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(meshtex-image-codec PRIVATE OpenImageIO::OpenImageIO fmt::fmt)

add_library(meshtex_image STATIC io/image_loader.cpp)
target_link_libraries(meshtex_image PUBLIC meshtex)
add_dependencies(meshtex_image meshtex-image-codec)
# Third-party headers stay inside the modules (see docs/architecture.md); the adapter
# headers in include/meshtex/adapters/ are the exception and link on demand.
target_compile_definitions(meshtex PRIVATE _USE_MATH_DEFINES)

# CGAL is header-only and heavy: only the CGAL adapter, the surface
# distances and the atlas' LSCM flattening compile it, with the rounding
# mode flag CGAL's interval arithmetic requires.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/cgal_view.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/check/mesh_distance.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/uv/atlas_flatten_lscm.cpp
  PROPERTIES COMPILE_OPTIONS "-frounding-math")

# The normal-map loops call sqrt on values >= 1: without errno they vectorise.
file(GLOB _normalmap_sources ${CMAKE_CURRENT_SOURCE_DIR}/normalmap/*.cpp)
set_source_files_properties(${_normalmap_sources} PROPERTIES COMPILE_OPTIONS "-fno-math-errno")

# Perlin's noise is bit-exact with his Java reference only without fused
# multiply-adds, which a -march build would otherwise let GCC contract.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/texture/perlin_noise.cpp
  PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
