// WallPieces: every wall compiled into short primitive pieces (segments and sub-arcs).
// Rationale: the search maps each piece by its own bounding rectangle (a piece's rectangle is
// never thicker than a search cell, so a long diagonal wall covers few cells, and a long straight
// horizontal or vertical wall stays one piece), and the contact stage treats
// consecutive pieces whose directions differ by less than ~30 degrees as one smooth wall: they
// share a `group`, and a block has one contact per group, carrying its tangential spring.
// Polygon blocks also need the wall's real vertices (corners: free ends and joints that are not
// mere cuts of a long line or arc), which can poke into a polygon's edge; each corner is owned by
// one group, as the shared vertex at a sharp joint is.
#pragma once
#include <cstdint>
#include <vector>

#include "geometry/spline.hpp"
#include "geometry/vec2.hpp"
#include "model/scene.hpp"

namespace dem {

enum class PieceKind : std::uint8_t { Segment = 0, Arc = 1 };

struct WallPiece {
  PieceKind kind = PieceKind::Segment;
  Vec2 a, b;               // segment end points (m)
  Vec2 center;             // arc centre (m)
  double radius = 0.0;     // arc radius (m)
  double a0 = 0.0;         // arc start angle (rad)
  double sweep = 0.0;      // arc sweep (rad, > 0)
  std::int32_t wall = 0;   // wall id
  std::int32_t group = 0;  // smooth group id (one contact per block and group)
  // End ownership at a sharp joint: an end shared with a neighbour piece in another group is
  // owned by exactly one of them, so a block at the vertex gets one contact, not two.
  bool skip_start = false;
  bool skip_end = false;
  // Segments: the straight line la -> lb (the user's or the spline's segment) this piece was cut
  // from, and its share [t0, t1] of it; polygon contacts measure on la -> lb, so that how a line
  // is cut (which depends on the search cell) changes no result.
  Vec2 la, lb;
  double t0 = 0.0, t1 = 1.0;
  // Spline pieces: the curve (WallPieces::splines[spline]) over parameters [u0, u1] is what discs
  // touch (the straight piece is the search primitive and the polygons' wall), so the bed is
  // smooth for discs: no kink, no force spike at a joint. `shift`: how far the wall has moved;
  // `curve_box`: the stretch's bounding box (before the shift), part of bounds(); `pad`: the
  // stretch's largest distance from the straight piece (a bound for quick rejections).
  std::int32_t spline = -1;
  double u0 = 0.0, u1 = 0.0;
  double s0 = 0.0, s1 = 0.0;  // the parameters at la and lb (Newton's start: s0 + (s1 - s0) t)
  Vec2 shift;
  Box curve_box;
  double pad = 0.0;
  std::int32_t prev = -1, next = -1;          // neighbour pieces of the same wall (-1: free end)
  std::int32_t corner_a = -1, corner_b = -1;  // corner at a / b owned by this piece's group, or -1
  Box bounds() const;
};

// A real vertex of a wall: a free end, or a joint between two pieces that is not an artificial
// cut (pieces cut from one straight line or one arc meet at no corner).
struct WallCorner {
  Vec2 p;                  // m
  Vec2 d_in, d_out;        // unit directions of the wall arriving at and leaving p
  bool free = false;       // a free end of an open wall
  std::int32_t wall = 0;   // wall id
  std::int32_t group = 0;  // the group that owns it
};

struct WallGroup {
  std::int32_t wall = 0;
  std::int32_t first_piece = 0;  // pieces of a group are contiguous
  std::int32_t last_piece = 0;
};

struct WallPieces {
  std::vector<WallPiece> pieces;
  std::vector<WallGroup> groups;
  std::vector<std::uint16_t> wall_material;   // by wall id
  std::vector<Vec2> wall_velocity;            // by wall id, m/s
  std::vector<std::uint8_t> wall_alive;       // by wall id
  std::vector<double> wall_remove_at;         // by wall id, s
  std::vector<std::vector<Vec2>> wall_lines;  // by wall id: the drawn polyline (for output)
  std::vector<WallCorner> corners;            // real vertices (polygon contacts use them)
  std::vector<CubicSpline2D> splines;         // the curves of spline walls (WallPiece::spline)
  std::vector<double> wall_deviation;         // by wall id, m: splines' largest distance from the
                                              //   curve to its pieces (0 for other walls)
};

// Compiles walls; pieces are cut no longer than `max_piece` (m). Smooth joints: < `smooth_deg`.
// `min_piece` is the shortest spline piece (tied to the smallest block).
WallPieces compile_walls(const std::vector<WallSpec>& walls, double max_piece, double min_piece,
                         double smooth_deg = 30.0);

// Translates every piece of wall `w` by d.
void translate_wall(WallPieces& wp, int w, Vec2 d);
// Puts wall `w` at `offset` from where it is in `rest` (the walls as compiled): its pieces,
// lines and corners become rest + offset. Moving walls are placed this way each step, not
// translated by v dt, so their geometry is a function of the offset alone and a restarted
// run (which places them from the checkpoint's offset) continues bit-identically.
void place_wall(WallPieces& wp, const WallPieces& rest, int w, Vec2 offset);

}  // namespace dem
