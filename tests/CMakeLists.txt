# Catch2 tests. Labels: unit (fast, every CI run), stability (hard cases), long (by hand).
add_library(sand_test_main STATIC test_main.cpp)
target_link_libraries(sand_test_main PUBLIC Catch2::Catch2)

function(sand_test name label)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE sand_test_main sand_dem)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ${label} TIMEOUT 1200)
endfunction()

sand_test(test_laws unit)

# Lua layer and sand-run: also linked with sand_lua; the project's scripts/ for require.
function(sand_lua_test name label)
  sand_test(${name} ${label} ${ARGN})
  target_link_libraries(${name} PRIVATE sand_lua)
  target_compile_definitions(${name} PRIVATE SAND_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
endfunction()

sand_lua_test(test_lua_sandbox unit)
sand_lua_test(test_lua_scene unit)
sand_lua_test(test_cli unit)
sand_lua_test(test_lua_probes unit)
target_compile_definitions(test_cli PRIVATE SAND_RUN="$<TARGET_FILE:sand-run>")
add_dependencies(test_cli sand-run)
sand_lua_test(test_cli_restart unit)
target_compile_definitions(test_cli_restart PRIVATE SAND_RUN="$<TARGET_FILE:sand-run>")
add_dependencies(test_cli_restart sand-run)
sand_lua_test(test_bad_inputs unit)
target_compile_definitions(test_bad_inputs PRIVATE SAND_RUN="$<TARGET_FILE:sand-run>")
add_dependencies(test_bad_inputs sand-run)
sand_test(test_static unit)
sand_test(test_incline unit)
sand_test(test_nbs unit)
sand_test(test_key_sort unit)
sand_test(test_pair_kernel unit)
sand_test(test_block_loops unit)
sand_test(test_energy unit)
sand_test(test_determinism unit)
# Two OpenMP threads on a machine that is running other tests: sleep at barriers, not spin.
set_tests_properties(test_determinism PROPERTIES ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")
sand_test(test_walls unit)
sand_test(test_polygon unit)
sand_test(test_polygon_dynamics unit)
sand_test(test_spline unit)
sand_test(test_arc unit)
sand_test(test_cost_estimate unit)
sand_test(test_probes unit)
sand_test(test_restart unit)
sand_test(test_reorder unit)
# The fuzzers' corpus, through the fuzz entry functions, with the normal compiler.
sand_lua_test(test_fuzz_corpus unit fuzz/fuzz_entries.cpp)
target_compile_definitions(test_fuzz_corpus PRIVATE SAND_FUZZ_CORPUS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus")
add_executable(test_hard_cases stability/test_hard_cases.cpp)
target_link_libraries(test_hard_cases PRIVATE sand_test_main sand_dem)
add_test(NAME test_hard_cases COMMAND test_hard_cases)
set_tests_properties(test_hard_cases PROPERTIES LABELS stability TIMEOUT 1200)

# GUI tests (Qt Test, offscreen) live in tests/gui.
if(SAND_GUI)
  add_subdirectory(gui)
endif()

# Stability suite, issue #9 additions: the short variants under `stability`, the 1e6-step ones
# under `long` (same executables, Catch2 tag filters).
foreach(name test_long_runs test_impacts)
  add_executable(${name} stability/${name}.cpp)
  target_link_libraries(${name} PRIVATE sand_test_main sand_dem)
  add_test(NAME ${name} COMMAND ${name} "~[long]")
  set_tests_properties(${name} PROPERTIES LABELS stability TIMEOUT 1200)
endforeach()
add_test(NAME test_long_runs_long COMMAND test_long_runs "[long]")
set_tests_properties(test_long_runs_long PROPERTIES LABELS long TIMEOUT 3600)
# Scene -> Lua writer (the workbench's Save): round trips through the loader and sand-run.
sand_lua_test(test_scene_writer unit)
target_compile_definitions(test_scene_writer PRIVATE SAND_RUN="$<TARGET_FILE:sand-run>"
                           SAND_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
add_dependencies(test_scene_writer sand-run)
# Effects (issue 7): rolling resistance, cohesion, pore fluid, moving walls, checks.
sand_test(test_rolling unit)
sand_test(test_cohesion unit)
sand_test(test_fluid unit)
sand_lua_test(test_effects unit)
