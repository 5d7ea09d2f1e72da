# Benchmarks are built but never run by ctest: speed is measured side by side
# with peer programs by tests/bench/*.sh, not in timed tests.
