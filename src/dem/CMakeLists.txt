# sand_dem: the engine. No Qt, no Lua: Eigen and OpenMP only.
add_library(sand_dem STATIC
  geometry/spline.cpp
  model/scene.cpp
  model/generate.cpp
  model/wall_pieces.cpp
  model/polygon_spec.cpp
  model/scene_compare.cpp
  search/search.cpp
  search/all_pairs.cpp
  search/full_grid.cpp
  search/nbs.cpp
  search/key_sort.cpp
  search/search_stage.cpp
  search/reorder_stage.cpp
  contact/restitution.cpp
  contact/pair_params.cpp
  contact/contact_lists.cpp
  contact/contact_stage.cpp
  contact/disc_disc_x4.cpp
  contact/force_stage.cpp
  contact/force_gather_x4.cpp
  effects/damping.cpp
  effects/wall_motion.cpp
  effects/fluid.cpp
  model/effects_check.cpp
  contact/effect_kernels.cpp
  integrate/leapfrog.cpp
  integrate/drift_blocks_x4.cpp
  block_ranges.cpp
  probe/energy.cpp
  probe/cost_estimate.cpp
  probe/station.cpp
  probe/front.cpp
  probe/probe_set.cpp
  io/probe_csv.cpp
  io/checkpoint.cpp
  io/vtk_writer.cpp
  io/run_output.cpp
  simulation.cpp
  geometry/polygon.cpp
  geometry/polygon_overlap.cpp
  model/generate_polygons.cpp
  contact/poly_lists.cpp
  contact/poly_kernels.cpp
)
target_include_directories(sand_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sand_dem PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen)
