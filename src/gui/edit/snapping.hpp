// Snapping of the cursor while editing: to a grid and to existing vertices (each a toggle).
// Rationale: pure functions of the scene and the camera, so tests can check them and tools
// never need to know how a point was snapped. Vertex snapping wins over the grid within a few
// pixels (a wall's end points and control points, arc centres and ends, disc centres and
// polygon vertices).
#pragma once
#include "camera.hpp"
#include "model/scene.hpp"

namespace sand::gui {

struct SnapOptions {
  bool grid = false;
  bool vertices = true;
  double grid_step = 0.0;  // m; 0: automatic (a round number ~ 20 pixels at the zoom)
  double pixels = 8.0;     // vertex capture radius (pixels)
};

// The grid spacing in use (m).
double grid_step(const SnapOptions& o, const Camera& cam);
// `p` snapped; `snapped` (optional) tells whether it moved.
dem::Vec2 snap(dem::Vec2 p, const dem::Scene& scene, const Camera& cam, const SnapOptions& o,
               bool* snapped = nullptr);

}  // namespace sand::gui
