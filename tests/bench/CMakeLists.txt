# Benchmarks (not run by ctest unless labelled)
