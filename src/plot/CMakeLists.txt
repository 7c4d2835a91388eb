# sand_plot: charts of energies and probes (Qt Charts), shared by the workbench and sand-run.
# Offscreen-capable (renders to QImage or SVG without a window); no dependency on src/gui or dem.
add_library(sand_plot STATIC
  energy_history.cpp
  energy_chart.cpp
  chart_export.cpp
  line_chart.cpp
  svg_device.cpp
)
set_target_properties(sand_plot PROPERTIES AUTOMOC ON)
target_include_directories(sand_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(sand_plot PUBLIC Qt6::Widgets Qt6::Charts)
