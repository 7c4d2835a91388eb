# libFuzzer targets (SAND_FUZZ=ON, clang only): fuzz_scene (scene script text) and
# fuzz_checkpoint (checkpoint bytes). How to run them: docs/fuzzing.md.
foreach(target scene checkpoint)
  add_executable(fuzz_${target} fuzz_${target}.cpp fuzz_entries.cpp)
  target_link_libraries(fuzz_${target} PRIVATE sand_lua sand_dem)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
