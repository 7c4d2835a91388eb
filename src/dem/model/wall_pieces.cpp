// Compiling wall descriptions into pieces and smooth groups (see wall_pieces.hpp).
#include "model/wall_pieces.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/closest_point.hpp"
#include "geometry/spline.hpp"

namespace dem {

Box WallPiece::bounds() const {
  if (kind == PieceKind::Segment) {
    Box box{{std::min(a.x, b.x), std::min(a.y, b.y)}, {std::max(a.x, b.x), std::max(a.y, b.y)}};
    if (spline >= 0) {  // and the stretch of curve that discs touch
      box.lo.x = std::min(box.lo.x, curve_box.lo.x + shift.x);
      box.lo.y = std::min(box.lo.y, curve_box.lo.y + shift.y);
      box.hi.x = std::max(box.hi.x, curve_box.hi.x + shift.x);
      box.hi.y = std::max(box.hi.y, curve_box.hi.y + shift.y);
    }
    return box;
  }
  // Sub-arcs are short (<= 90 degrees): the box of the end points and the extreme points
  // of the circle that the sweep passes through.
  Box box{a, a};
  auto grow = [&](Vec2 p) {
    box.lo.x = std::min(box.lo.x, p.x), box.lo.y = std::min(box.lo.y, p.y);
    box.hi.x = std::max(box.hi.x, p.x), box.hi.y = std::max(box.hi.y, p.y);
  };
  grow(b);
  for (int q = -4; q <= 8; ++q) {
    const double ang = q * 0.5 * kPi;
    double rel = ang - a0;
    if (rel >= 0.0 && rel <= sweep) grow(center + Vec2{std::cos(ang), std::sin(ang)} * radius);
  }
  return box;
}

namespace {

// A spline piece's stretch of curve [u0, u1]: its bounding box and its largest distance from the
// straight piece (`pad`), from 17 samples, widened by a bound on the bulge between samples.
void set_curve_bounds(WallPiece& p, const CubicSpline2D& sp) {
  constexpr int kSamples = 16;
  Box box{sp.point(p.u0), sp.point(p.u0)};
  double dev = 0.0, bulge = 0.0;
  Vec2 prev = box.lo;
  for (int k = 0; k <= kSamples; ++k) {
    const double u = p.u0 + (p.u1 - p.u0) * k / kSamples;
    const Vec2 q = sp.point(u);
    box.lo.x = std::min(box.lo.x, q.x), box.lo.y = std::min(box.lo.y, q.y);
    box.hi.x = std::max(box.hi.x, q.x), box.hi.y = std::max(box.hi.y, q.y);
    dev = std::max(dev, norm(q - closest_on_segment(q, p.a, p.b).point));
    const double h = norm(q - prev);  // sagitta of the stretch between samples: h^2 kappa / 8
    bulge = std::max(bulge, h * h * std::abs(sp.curvature(u)) / 8.0);
    prev = q;
  }
  const double safety = 2.0 * bulge + 1e-9 * (1.0 + norm(p.b - p.a));
  box.lo.x -= safety, box.lo.y -= safety, box.hi.x += safety, box.hi.y += safety;
  p.curve_box = box;
  p.pad = dev + safety;
}

// All walls together are cut into at most this many pieces (about 300 MB of them; a 5 km wall
// with 1 mm discs): a wall far longer than the blocks are small (a typo in a script, a crafted
// checkpoint) is an error naming it, not gigabytes of pieces (or an overflowing piece count).
constexpr double kMaxWallPieces = 2'000'000;

// The pieces `length` (m) needs, checked against what is left of the budget.
int piece_count(const WallPieces& wp, double length, double max_piece, int wall, const char* key) {
  const double n = std::max(1.0, std::ceil(length / max_piece));
  if (!(n <= kMaxWallPieces - static_cast<double>(wp.pieces.size()))) {
    char msg[300];
    std::snprintf(msg, sizeof msg,
                  "wall %d would be cut into more than %.0f pieces in all: it spans %.4g m and a "
                  "piece at most %.4g m (the largest block's diameter plus the search margin)",
                  wall, kMaxWallPieces, length, max_piece);
    throw SceneError(msg, key);
  }
  return static_cast<int>(n);
}

// Appends the line a->b cut into pieces whose bounding rectangles are at most max_piece thick
// (the search maps a piece by its rectangle, clipped to the cells the blocks occupy): a slanted
// line is cut into pieces about a cell long, a horizontal or vertical one stays whole, so a long
// run-out floor costs one piece, not one per cell of its length (memory that grew with the
// domain). How a line is cut changes no contact result (closest_on_line_part).
void add_segment_pieces(WallPieces& wp, Vec2 a, Vec2 b, int wall, double max_piece) {
  const double len = norm(b - a);
  const double thick = len > 0.0 ? std::min(std::abs(b.x - a.x), std::abs(b.y - a.y)) : 0.0;
  const int n = piece_count(wp, thick, max_piece, wall, "points");
  for (int k = 0; k < n; ++k) {
    WallPiece p;
    p.kind = PieceKind::Segment;
    p.a = k == 0 ? a : a + (b - a) * (static_cast<double>(k) / n);
    p.b = k == n - 1 ? b : a + (b - a) * (static_cast<double>(k + 1) / n);
    p.la = a, p.lb = b;
    p.t0 = k == 0 ? 0.0 : static_cast<double>(k) / n;
    p.t1 = k == n - 1 ? 1.0 : static_cast<double>(k + 1) / n;
    p.wall = wall;
    wp.pieces.push_back(p);
  }
}

// Angle between the directions of two segments (radians, 0..pi).
double turn_angle(Vec2 d0, Vec2 d1) {
  return std::abs(std::atan2(cross(d0, d1), dot(d0, d1)));
}

// Groups the pieces [first, end) of one polyline by smooth joints and marks end ownership.
void group_polyline(WallPieces& wp, size_t first, size_t end, bool closed, double smooth_rad) {
  int group = static_cast<int>(wp.groups.size());
  wp.groups.push_back({wp.pieces[first].wall, static_cast<int>(first), static_cast<int>(first)});
  wp.pieces[first].group = group;
  for (size_t i = first + 1; i < end; ++i) {
    WallPiece& prev = wp.pieces[i - 1];
    WallPiece& cur = wp.pieces[i];
    if (turn_angle(prev.b - prev.a, cur.b - cur.a) >= smooth_rad) {
      prev.skip_end = true;  // the next piece owns the shared vertex
      ++group;
      wp.groups.push_back({cur.wall, static_cast<int>(i), static_cast<int>(i)});
    }
    cur.group = group;
    wp.groups.back().last_piece = static_cast<int>(i);
  }
  if (closed) {
    // The closing vertex joins two groups (the first and the last): the first piece owns it.
    wp.pieces[end - 1].skip_end = true;
  }
}

Vec2 unit(Vec2 d) {
  return d / norm(d);
}

// Links the pieces [first, end) of one polyline as neighbours and records its corners: the
// free ends and the joints between the user's (or the spline's) segments; `seg_first` holds the
// first piece of each segment. Cuts of one segment into several pieces make no corner. A joint
// is owned as the shared vertex is (group_polyline): by the next piece at a sharp joint and at
// the closing vertex of a closed line, by both pieces of a smooth joint (one group).
void link_polyline(WallPieces& wp, size_t first, size_t end, const std::vector<int>& seg_first,
                   bool closed, int wall) {
  for (size_t i = first + 1; i < end; ++i) {
    wp.pieces[i].prev = static_cast<int>(i - 1);
    wp.pieces[i - 1].next = static_cast<int>(i);
  }
  if (closed) {
    wp.pieces[end - 1].next = static_cast<int>(first);
    wp.pieces[first].prev = static_cast<int>(end - 1);
  }
  auto add = [&](Vec2 p, Vec2 din, Vec2 dout, bool free, int group) {
    wp.corners.push_back({p, din, dout, free, wall, group});
    return static_cast<int>(wp.corners.size()) - 1;
  };
  WallPiece& f = wp.pieces[first];
  WallPiece& l = wp.pieces[end - 1];
  if (!closed) {
    const Vec2 d0 = unit(f.b - f.a), d1 = unit(l.b - l.a);
    f.corner_a = add(f.a, d0, d0, true, f.group);
    const int c = add(l.b, d1, d1, true, l.group);
    wp.pieces[end - 1].corner_b = c;
  }
  const size_t segs = seg_first.size();
  for (size_t i = 0; i < segs; ++i) {
    if (i == 0 && !closed) continue;
    WallPiece& next = wp.pieces[seg_first[i]];
    WallPiece& prev = wp.pieces[i == 0 ? end - 1 : seg_first[i] - 1];
    const int c = add(next.a, unit(prev.b - prev.a), unit(next.b - next.a), false, next.group);
    next.corner_a = c;
    if (!prev.skip_end) prev.corner_b = c;
  }
}

}  // namespace

WallPieces compile_walls(const std::vector<WallSpec>& walls, double max_piece, double min_piece,
                         double smooth_deg) {
  WallPieces wp;
  const double smooth = smooth_deg * kPi / 180.0;
  for (size_t w = 0; w < walls.size(); ++w) {
    const WallSpec& s = walls[w];
    const int wid = static_cast<int>(w);
    wp.wall_material.push_back(static_cast<std::uint16_t>(s.material));
    wp.wall_velocity.push_back(s.velocity);
    wp.wall_alive.push_back(1);
    wp.wall_remove_at.push_back(s.remove_at);
    const size_t first = wp.pieces.size();
    std::vector<Vec2> line;
    std::vector<double> params;  // spline walls: the curve's parameter at each vertex of `line`
    double deviation = 0.0;
    switch (s.kind) {
      case WallKind::Segment:
      case WallKind::Polyline:
      case WallKind::Spline: {
        if (s.kind == WallKind::Spline) {
          const bool clamped = !s.boundary.natural;
          CubicSpline2D sp(s.points, clamped, s.boundary.start_angle_deg * kPi / 180.0,
                           s.boundary.end_angle_deg * kPi / 180.0);
          SplineCut cut = cut_spline(sp, s.max_curvature, min_piece);
          deviation = cut.max_deviation;
          line = std::move(cut.points);
          params = std::move(cut.params);
          wp.splines.push_back(std::move(sp));
        } else {
          line = s.points;
        }
        const bool closed = s.kind == WallKind::Polyline && s.closed;
        if (closed) line.push_back(line.front());
        std::vector<int> seg_first;
        for (size_t i = 1; i < line.size(); ++i) {
          seg_first.push_back(static_cast<int>(wp.pieces.size()));
          add_segment_pieces(wp, line[i - 1], line[i], wid, max_piece);
          if (params.empty()) continue;
          for (size_t k = seg_first.back(); k < wp.pieces.size(); ++k) {
            WallPiece& p = wp.pieces[k];
            p.spline = static_cast<std::int32_t>(wp.splines.size()) - 1;
            p.s0 = params[i - 1], p.s1 = params[i];
            p.u0 = p.s0 + (p.s1 - p.s0) * p.t0;
            p.u1 = p.s0 + (p.s1 - p.s0) * p.t1;
            set_curve_bounds(p, wp.splines.back());
          }
        }
        group_polyline(wp, first, wp.pieces.size(), closed, smooth);
        link_polyline(wp, first, wp.pieces.size(), seg_first, closed, wid);
        if (!params.empty()) {  // output draws the curve discs touch, 8 samples per piece
          std::vector<Vec2> curve;
          for (size_t i = 0; i + 1 < params.size(); ++i)
            for (int k = 0; k < 8; ++k)
              curve.push_back(
                  wp.splines.back().point(params[i] + (params[i + 1] - params[i]) * k / 8));
          curve.push_back(line.back());
          line = std::move(curve);
        }
        break;
      }
      case WallKind::Arc: {
        double a0 = s.from_deg * kPi / 180.0, a1 = s.to_deg * kPi / 180.0;
        double sweep = a1 - a0;
        sweep -= 2 * kPi * std::floor(sweep / (2 * kPi));
        if (sweep <= 0.0) sweep = 2 * kPi;  // from == to (mod 360): a full circle
        if (std::abs(s.to_deg - s.from_deg) >= 360.0) sweep = 2 * kPi;
        const double arc_len = sweep * s.radius;
        const int n = std::max(piece_count(wp, arc_len, max_piece, wid, "radius"),
                               static_cast<int>(std::ceil(sweep / (0.5 * kPi))));
        const int group = static_cast<int>(wp.groups.size());
        for (int k = 0; k < n; ++k) {
          WallPiece p;
          p.kind = PieceKind::Arc;
          p.center = s.center;
          p.radius = s.radius;
          p.a0 = a0 + sweep * k / n;
          p.sweep = sweep / n;
          p.a = s.center + Vec2{std::cos(p.a0), std::sin(p.a0)} * s.radius;
          p.b = s.center + Vec2{std::cos(p.a0 + p.sweep), std::sin(p.a0 + p.sweep)} * s.radius;
          p.wall = wid;
          p.group = group;
          wp.pieces.push_back(p);
        }
        wp.groups.push_back({wid, static_cast<int>(first), static_cast<int>(wp.pieces.size()) - 1});
        const int last = static_cast<int>(wp.pieces.size()) - 1;
        for (int k = static_cast<int>(first) + 1; k <= last; ++k)
          wp.pieces[k].prev = k - 1, wp.pieces[k - 1].next = k;
        if (sweep >= 2 * kPi) {  // a full circle: no ends
          wp.pieces[last].next = static_cast<int>(first), wp.pieces[first].prev = last;
        } else {
          const Vec2 t0{-std::sin(a0), std::cos(a0)},
              t1{-std::sin(a0 + sweep), std::cos(a0 + sweep)};
          wp.corners.push_back({wp.pieces[first].a, t0, t0, true, wid, group});
          wp.pieces[first].corner_a = static_cast<int>(wp.corners.size()) - 1;
          wp.corners.push_back({wp.pieces[last].b, t1, t1, true, wid, group});
          wp.pieces[last].corner_b = static_cast<int>(wp.corners.size()) - 1;
        }
        const int m = std::max(8, static_cast<int>(std::ceil(sweep / (kPi / 64))));
        for (int k = 0; k <= m; ++k) {
          const double ang = a0 + sweep * k / m;
          line.push_back(s.center + Vec2{std::cos(ang), std::sin(ang)} * s.radius);
        }
        break;
      }
    }
    wp.wall_lines.push_back(std::move(line));
    wp.wall_deviation.push_back(deviation);
  }
  return wp;
}

void translate_wall(WallPieces& wp, int w, Vec2 d) {
  for (WallPiece& p : wp.pieces) {
    if (p.wall != w) continue;
    p.a += d;
    p.b += d;
    p.la += d;
    p.lb += d;
    p.center += d;
    p.shift += d;
  }
  for (Vec2& q : wp.wall_lines[w]) q += d;
  for (WallCorner& c : wp.corners)
    if (c.wall == w) c.p += d;
}

void place_wall(WallPieces& wp, const WallPieces& rest, int w, Vec2 offset) {
  for (std::size_t k = 0; k < wp.pieces.size(); ++k) {
    WallPiece& p = wp.pieces[k];
    if (p.wall != w) continue;
    const WallPiece& r = rest.pieces[k];
    p.a = r.a + offset;
    p.b = r.b + offset;
    p.la = r.la + offset;
    p.lb = r.lb + offset;
    p.center = r.center + offset;
    p.shift = r.shift + offset;
  }
  std::vector<Vec2>& lines = wp.wall_lines[w];
  for (std::size_t k = 0; k < lines.size(); ++k) lines[k] = rest.wall_lines[w][k] + offset;
  for (std::size_t k = 0; k < wp.corners.size(); ++k)
    if (wp.corners[k].wall == w) wp.corners[k].p = rest.corners[k].p + offset;
}

}  // namespace dem
