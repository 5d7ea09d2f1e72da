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

# The analytic plane of tests/bench/displace.sh.
add_executable(meshtex-bench-displace-plane displace_plane.cpp)
target_link_libraries(meshtex-bench-displace-plane PRIVATE meshtex meshtex_image)
