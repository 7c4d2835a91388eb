# Benchmarks (not tests): see docs/performance.md.
add_executable(bench_pile bench_pile.cpp)
target_link_libraries(bench_pile PRIVATE sand_dem)
add_executable(bench_effects bench_effects.cpp)
target_link_libraries(bench_effects PRIVATE sand_dem)
