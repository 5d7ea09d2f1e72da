# libmeshtex: one static library, one source directory per module.
# Modules are listed in dependency order (DESIGN.md's module table).
set(MESHTEX_MODULES core io cli)

set(_sources)
foreach(module IN LISTS MESHTEX_MODULES)
  file(GLOB _module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/*.cpp)
  list(APPEND _sources ${_module_sources})
endforeach()

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/meshtex/version.h @ONLY)

add_library(meshtex STATIC ${_sources})
target_include_directories(meshtex PUBLIC
  ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_BINARY_DIR}/include)
target_link_libraries(meshtex
  PUBLIC fmt::fmt Threads::Threads
  PRIVATE TBB::tbb CLI11::CLI11 nlohmann_json::nlohmann_json
          OpenMeshCore OpenImageIO::OpenImageIO draco::draco)
# Third-party headers stay inside the modules (see DESIGN.md); the adapter
# headers in include/meshtex/adapters/ are the exception and link on demand.
target_compile_definitions(meshtex PRIVATE _USE_MATH_DEFINES)

# CGAL is header-only and heavy: only the CGAL adapter compiles it, with the
# rounding mode flag CGAL's interval arithmetic requires.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/core/cgal_view.cpp
  PROPERTIES COMPILE_OPTIONS "-frounding-math")
