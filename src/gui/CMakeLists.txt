# sand: the Qt workbench. sand_gui_core holds everything but main() so tests/gui can drive the
# worker, the view and the renderer directly. Uses dem (and sand_lua when it is built) through
# their public headers only.
add_library(sand_gui_core STATIC
  frame.cpp
  worker.cpp
  worker_open.cpp
  session.cpp
  palette.cpp
  disc_raster.cpp
  renderer.cpp
  render_layers.cpp
  picking.cpp
  scene_view.cpp
  info_panel.cpp
  cost_text.cpp
  display_panel.cpp
  view_export.cpp
  main_window.cpp
  bench.cpp
  probe_values.cpp
  probe_dock.cpp
)
set_target_properties(sand_gui_core PROPERTIES AUTOMOC ON)
target_include_directories(sand_gui_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sand_gui_core PUBLIC sand_dem sand_plot Qt6::Widgets Qt6::Charts)
if(TARGET sand_lua)
  # The editor (edit/): the scene document, undo commands, tools, panels, script dock, autosave.
  target_sources(sand_gui_core PRIVATE
    edit/scene_document.cpp
    edit/commands.cpp
    edit/scene_frame.cpp
    edit/snapping.cpp
    edit/select_tool.cpp
    edit/draw_tools.cpp
    edit/editor.cpp
    edit/properties_panel.cpp
    edit/scene_panels.cpp
    edit/code_editor.cpp
    edit/script_dock.cpp
    edit/autosave.cpp
    edit/editor_window.cpp
  )
  target_include_directories(sand_gui_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/edit ${PROJECT_SOURCE_DIR}/src/lua)
  target_link_libraries(sand_gui_core PUBLIC sand_lua)
  target_include_directories(sand_gui_core PRIVATE ${PROJECT_SOURCE_DIR}/src/lua)
  target_compile_definitions(sand_gui_core PRIVATE SAND_HAVE_LUA=1)
else()
  message(STATUS "sand: sand_lua not available, the workbench opens checkpoints only")
  target_compile_definitions(sand_gui_core PRIVATE SAND_HAVE_LUA=0)
endif()

add_executable(sand main.cpp)
target_link_libraries(sand PRIVATE sand_gui_core)
if(TARGET sand_lua)
  target_compile_definitions(sand PRIVATE SAND_HAVE_LUA=1)
else()
  target_compile_definitions(sand PRIVATE SAND_HAVE_LUA=0)
endif()
