# Benchmarks (not tests): see docs/performance.md.
add_executable(bench_pile bench_pile.cpp)
target_link_libraries(bench_pile PRIVATE sand_dem)

# The accuracy-cost study (docs/accuracy-cost.md): needs Qt Charts for its PNG plots.
if(SAND_GUI)
  add_executable(accuracy_cost accuracy_cost.cpp accuracy/measure_contact.cpp accuracy/measure_column.cpp
                               accuracy/measure_spline.cpp accuracy/measure_damping.cpp accuracy/plot.cpp)
  target_include_directories(accuracy_cost PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(accuracy_cost PRIVATE sand_dem sand_plot Qt6::Widgets)
endif()
add_executable(bench_effects bench_effects.cpp)
target_link_libraries(bench_effects PRIVATE sand_dem)
add_executable(bench_soak bench_soak.cpp)
target_link_libraries(bench_soak PRIVATE sand_dem)
# SAND and LAMMPS side by side on the same pile (bench/peers; runs lmp if installed).
add_executable(bench_peers peers/bench_peers.cpp)
target_include_directories(bench_peers PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_peers PRIVATE sand_dem)
# Throughput versus N (1e4 to 1e6 discs) and memory versus the domain's length (issue #8).
add_executable(bench_scaling bench_scaling.cpp)
add_executable(bench_domain bench_domain.cpp)
foreach(b bench_scaling bench_domain)
  target_include_directories(${b} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${b} PRIVATE sand_dem)
  if(SAND_GUI)  # PNG plots through the accuracy study's Qt Charts helper
    target_sources(${b} PRIVATE accuracy/plot.cpp)
    target_compile_definitions(${b} PRIVATE SAND_BENCH_PLOTS)
    target_link_libraries(${b} PRIVATE sand_plot Qt6::Widgets)
  endif()
endforeach()
add_executable(bench_materials bench_materials.cpp)
target_include_directories(bench_materials PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_materials PRIVATE sand_dem)
add_executable(bench_polydisperse bench_polydisperse.cpp)
target_link_libraries(bench_polydisperse PRIVATE sand_dem)
# 1 versus T threads on one pile, alternating runs (issue #8: 2 threads at least 1.8x).
add_executable(bench_threads bench_threads.cpp)
target_include_directories(bench_threads PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bench_threads PRIVATE sand_dem)
