# Benchmarks (not tests): see docs/performance.md.
add_executable(bench_pile bench_pile.cpp)
target_link_libraries(bench_pile PRIVATE sand_dem)
add_executable(bench_soak bench_soak.cpp)
target_link_libraries(bench_soak PRIVATE sand_dem)
