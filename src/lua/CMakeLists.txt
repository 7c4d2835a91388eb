# sand_lua: Lua 5.4 embedding. The sandbox, the `sand` module, scene scripts -> dem::Scene.
# Depends on the engine (never the reverse); used by src/cli and src/gui.
add_library(sand_lua STATIC
  args.cpp
  errors.cpp
  sandbox.cpp
  bind_common.cpp
  bind_scene.cpp
  bind_fluid.cpp
  bind_generate.cpp
  bind_sim.cpp
  bind_probes.cpp
  bind_output.cpp
  script_runner.cpp
  scene_writer.cpp
)
target_include_directories(sand_lua PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sand_lua PUBLIC sand_dem PkgConfig::LUA54)
