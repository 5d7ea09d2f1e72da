# Benchmarks are built but never run by ctest: speed is measured side by side
# with peer programs by tests/bench/*.sh, never in timed tests.
add_executable(meshtex-bench-grid generate_grid.cpp)
target_link_libraries(meshtex-bench-grid PRIVATE meshtex)

# CGAL and OpenMesh subdividers beside meshtex's (tests/bench/subdivide.sh).
# CGAL stays in this one file, with the rounding mode its interval
# arithmetic requires.
add_executable(meshtex-bench-subdivide-peers subdivide_peers.cpp)
target_link_libraries(meshtex-bench-subdivide-peers PRIVATE meshtex CGAL::CGAL OpenMeshCore)
target_compile_options(meshtex-bench-subdivide-peers PRIVATE -frounding-math)

# The distance of uniform levels to the limit surface (tests/bench/subdivide.sh).
add_executable(meshtex-bench-limit-distance limit_distance.cpp)
target_link_libraries(meshtex-bench-limit-distance PRIVATE meshtex)

# --tolerance near extraordinary vertices before and after issue 21
# (docs/benchmarks.md); it calls the internal tessellator for "before".
add_executable(meshtex-bench-subdivide-corners subdivide_corners.cpp)
target_link_libraries(meshtex-bench-subdivide-corners PRIVATE meshtex)

# The analytic plane of tests/bench/displace.sh.
add_executable(meshtex-bench-displace-plane displace_plane.cpp)
target_link_libraries(meshtex-bench-displace-plane PRIVATE meshtex meshtex_image)

# meshtex-normalmap against analytic normals and beside NVTT 2.0
# (tests/bench/normalmap.sh); NVTT is optional, bench-only.
add_executable(meshtex-bench-normalmap normalmap_peers.cpp)
target_link_libraries(meshtex-bench-normalmap PRIVATE meshtex)
find_library(NVTT_LIBRARY nvtt)
find_path(NVTT_INCLUDE_DIR nvtt/nvtt.h)
if(NVTT_LIBRARY AND NVTT_INCLUDE_DIR)
  target_compile_definitions(meshtex-bench-normalmap PRIVATE MESHTEX_HAVE_NVTT)
  target_include_directories(meshtex-bench-normalmap PRIVATE ${NVTT_INCLUDE_DIR})
  target_link_libraries(meshtex-bench-normalmap PRIVATE ${NVTT_LIBRARY})
endif()

# PNG reading and writing at every --png-level beside OpenImageIO's PNG
# (tests/bench/png.sh), which it calls through the codec module directly.
add_executable(meshtex-bench-png png_io.cpp)
target_link_libraries(meshtex-bench-png PRIVATE meshtex meshtex_image ${CMAKE_DL_LIBS})
target_compile_definitions(meshtex-bench-png PRIVATE MESHTEX_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

# meshtex-render's scene drawn by Mesa's llvmpipe through EGL's surfaceless
# platform (tests/bench/render.sh); built only when the GL and EGL
# development files are there (libgl-dev, libegl-dev: libglvnd).
find_package(OpenGL COMPONENTS OpenGL EGL)
if(OpenGL_OpenGL_FOUND AND OpenGL_EGL_FOUND)
  add_executable(meshtex-bench-render-llvmpipe render_llvmpipe.cpp)
  target_link_libraries(meshtex-bench-render-llvmpipe PRIVATE meshtex meshtex_image CLI11::CLI11 OpenGL::OpenGL OpenGL::EGL)
else()
  message(STATUS "GL or EGL development files not found: meshtex-bench-render-llvmpipe not built")
endif()

# The common measure of every atlas in tests/bench/atlas.sh (meshtex-atlas,
# xatlas, Blender's Smart UV Project).
add_executable(meshtex-bench-atlas-metrics atlas_metrics.cpp)
target_link_libraries(meshtex-bench-atlas-metrics PRIVATE meshtex CLI11::CLI11)

# meshtex-render's frames timed in one process as the llvmpipe peer is
# (tests/bench/render.sh): cold and warm frames, set-up included.
add_executable(meshtex-bench-render-frames render_frames.cpp)
target_link_libraries(meshtex-bench-render-frames PRIVATE meshtex meshtex_image CLI11::CLI11)

# Angles between two normal maps and differences of two scalar maps over the
# texels both cover (tests/bench/transfer.sh: meshtex-bake --from beside
# Blender's selected-to-active bake).
add_executable(meshtex-bench-normal-compare normal_map_compare.cpp)
target_link_libraries(meshtex-bench-normal-compare PRIVATE meshtex meshtex_image CLI11::CLI11)
