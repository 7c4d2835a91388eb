# GUI tests (Qt Test, offscreen platform): the worker and its commands, the view, the
# renderer's pixels, the plot library, and the no-display message of `sand`.
function(sand_gui_test name)
  add_executable(${name} ${name}.cpp)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_link_libraries(${name} PRIVATE sand_gui_core Qt6::Test)
  if(TARGET sand_lua)
    target_compile_definitions(${name} PRIVATE SAND_HAVE_LUA=1)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

sand_gui_test(test_gui_worker)
sand_gui_test(test_gui_render)
sand_gui_test(test_gui_view)
sand_gui_test(test_plot)
sand_gui_test(test_probe_dock)

# Without a display `sand` must say so, point to sand-run, and exit with status 4.
add_test(NAME test_gui_no_display
         COMMAND sh -c "out=$(env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM \"$1\" scene.lua 2>&1); rc=$?; echo \"$out\"; [ $rc -eq 4 ] && echo \"$out\" | grep -q 'use sand-run'"
                 sh $<TARGET_FILE:sand>)
set_tests_properties(test_gui_no_display PROPERTIES LABELS unit TIMEOUT 60)

# The editor (issue 5): tools, undo, save/load, panels, the script dock; autosave recovery
# after a SIGKILLed `sand`.
if(TARGET sand_lua)
  sand_gui_test(test_gui_editor)
  target_compile_definitions(test_gui_editor PRIVATE SAND_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts"
                             SAND_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  sand_gui_test(test_gui_autosave)
  target_compile_definitions(test_gui_autosave PRIVATE SAND_EXE="$<TARGET_FILE:sand>")
  add_dependencies(test_gui_autosave sand)
endif()

# The README's editor screenshot (not a test): editor_screenshot docs/screenshot-editor.png
if(TARGET sand_lua)
  add_executable(editor_screenshot editor_screenshot.cpp)
  target_link_libraries(editor_screenshot PRIVATE sand_gui_core Qt6::Test)
  target_compile_definitions(editor_screenshot PRIVATE SAND_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts"
                             SAND_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
endif()
