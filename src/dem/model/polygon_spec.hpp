// Polygon block specs from their world vertices: area centroid and bounding radius.
// Rationale: a polygon's position is derived data (the centroid of its outline). The Lua
// loader, the workbench's polygon tool and its rotate tool all compute it here, with the same
// arithmetic, so a scene written to Lua and read back has bit-identical positions.
#pragma once
#include <string>
#include <vector>

#include "geometry/vec2.hpp"
#include "model/scene.hpp"

namespace dem {

// Sets b.position (area centroid) and b.radius (bounding radius) from b.vertices (convex, either
// winding), with the engine's rule (make_convex_polygon). Returns "" or what is wrong (too few
// vertices, not finite, coincident, no area, not convex, overlapping itself); b is unchanged then.
std::string set_polygon_geometry(BlockSpec& b);

// The vertices turned by `angle` (rad, counter-clockwise) about `pivot`.
std::vector<Vec2> rotated(const std::vector<Vec2>& v, Vec2 pivot, double angle);

}  // namespace dem
