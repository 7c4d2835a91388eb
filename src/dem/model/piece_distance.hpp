// The closest point of a wall piece to a disc centre, as the disc contacts see it.
// Rationale: one definition shared by the disc-wall kernel and the generators: segments and arcs
// are exact; a spline piece's closest point is on its stretch of the curve (the straight piece is
// only the search primitive), found by Newton's method from the projection on the piece.
#pragma once
#include "geometry/closest_point.hpp"
#include "geometry/spline.hpp"
#include "model/wall_pieces.hpp"

namespace dem {

// Segments measure on the whole line the piece was cut from (closest_on_line_part), so that how
// a line is cut (which depends on the search cell) changes no bit of a result.
inline ClosestPoint closest_on_piece(const std::vector<CubicSpline2D>& splines, const WallPiece& p,
                                     Vec2 c) {
  if (p.kind == PieceKind::Arc) return closest_on_arc(c, p.center, p.radius, p.a0, p.sweep);
  const ClosestPoint cp = closest_on_line_part(c, p.la, p.lb, p.t0, p.t1, p.a, p.b);
  if (p.spline < 0) return cp;
  const CubicSpline2D& sp = splines[p.spline];
  const double u = closest_parameter(sp, c - p.shift, p.u0, p.u1, p.s0 + (p.s1 - p.s0) * cp.t);
  return {sp.point(u) + p.shift, (u - p.u0) / (p.u1 - p.u0), u == p.u0 ? 1 : (u == p.u1 ? 2 : 0)};
}

}  // namespace dem
