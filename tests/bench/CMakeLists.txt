# Benchmarks are built but never run by ctest: speed is measured side by side
# with peer programs by tests/bench/*.sh, never in timed tests.
add_executable(meshtex-bench-grid generate_grid.cpp)
target_link_libraries(meshtex-bench-grid PRIVATE meshtex)
