// A Frame made from a scene description (no simulation): what the view draws while editing.
// Rationale: the editor reuses the run's renderer, so an edited scene looks exactly like the
// first frame of its run; walls are compiled by dem's own wall builder (compile_walls), so the
// spline pieces drawn are the pieces the engine will use.
#pragma once
#include "frame.hpp"
#include "model/wall_pieces.hpp"

namespace sand::gui {

// Walls compiled as the simulation compiles them (pieces, the drawn lines, spline deviations).
dem::WallPieces compile_scene_walls(const dem::Scene& scene);
// Blocks at their positions, walls as drawn lines; `serial`/`scene_serial` as given.
FramePtr scene_frame(const dem::Scene& scene, std::uint64_t serial, std::uint64_t scene_serial,
                     const std::string& title);

}  // namespace sand::gui
