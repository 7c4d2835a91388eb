// Convex polygons (PBlock shapes): mass properties, validation, rotation, distance to a point.
// Rationale: pure geometry shared by the engine (blocks, contact kernels, generator) and the
// tests. A polygon is validated and normalised once (counter-clockwise, collinear vertices
// dropped, centroid at the origin of its body frame); the contact kernels then only transform
// body-frame vertices by the block's angle. The rotation uses our own sine and cosine (Cody-Waite
// reduction and Taylor polynomials on |r| <= pi/4, + - * / only), so polygon scenes are
// bit-identical across C libraries, as the disc code is (it uses no trigonometry at all).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "geometry/vec2.hpp"

namespace dem {

inline constexpr int kMaxPolygonVertices = 64;  // the overlap clipper tracks edges in 64-bit masks

// sin(a) and cos(a), to ~1 ulp for |a| < 1e6 rad, identical on every machine.
inline void sin_cos(double a, double& s, double& c) {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // pi/2 to 33 bits (k * kPio2Hi is exact)
  constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
  const double k = std::floor(a * kTwoOverPi + 0.5);
  const double r = (a - k * kPio2Hi) - k * kPio2Lo;  // |r| <= pi/4 (+ rounding)
  const double z = r * r;
  // Taylor series (Horner): the first omitted terms are below 5e-17 for |r| <= pi/4.
  constexpr double kS[] = {-1.0 / 6,        1.0 / 120,          -1.0 / 5040,           1.0 / 362880,
                           -1.0 / 39916800, 1.0 / 6227020800.0, -1.0 / 1307674368000.0};
  constexpr double kC[] = {
      -0.5,           1.0 / 24,          -1.0 / 720,           1.0 / 40320,
      -1.0 / 3628800, 1.0 / 479001600.0, -1.0 / 87178291200.0, 1.0 / 20922789888000.0};
  double ps = kS[6], pc = kC[7];
  for (int i = 5; i >= 0; --i) ps = kS[i] + z * ps;
  for (int i = 6; i >= 0; --i) pc = kC[i] + z * pc;
  const double sr = r + r * z * ps;
  const double cr = 1.0 + z * pc;
  // k mod 4 in doubles: the same as (long long)k & 3 for any representable k, and no undefined
  // conversion for an angle too large to reduce (a crafted checkpoint): that gives NaN.
  if (!(std::abs(k) < 0x1p52)) {
    s = c = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  const long long q = static_cast<long long>(k - 4.0 * std::floor(k * 0.25));
  switch (q) {
    case 0:
      s = sr, c = cr;
      break;
    case 1:
      s = cr, c = -sr;
      break;
    case 2:
      s = -sr, c = -cr;
      break;
    default:
      s = -cr, c = sr;
      break;
  }
}

// Rotation of a body-frame vector by the angle whose sine and cosine are (s, c).
inline Vec2 rotate(Vec2 v, double s, double c) {
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// A validated convex polygon. Mass properties are per unit density and thickness:
// mass = rho * thickness * area, I = rho * thickness * polar.
struct ConvexPolygon {
  std::vector<Vec2> local;       // m, body-frame vertices, counter-clockwise, about the centroid
  Vec2 centroid;                 // m, world position of the centroid
  double area = 0.0;             // m^2
  double polar = 0.0;            // m^4, polar second moment of area about the centroid
  double bounding_radius = 0.0;  // m, largest distance from the centroid to a vertex
  double mean_edge = 0.0;        // m, perimeter / number of vertices
};

// Validates world-space vertices (either winding) and computes the polygon. `angle` (rad) is
// the block's initial angle: body-frame vertices are R(-angle) (v - centroid). Collinear
// vertices are dropped (they do not change the shape). Returns false and says why in `why`
// when the input is not a proper convex polygon (fewer than 3 vertices, more than
// kMaxPolygonVertices, non-finite, coincident vertices, no area, not convex, self-overlapping).
bool make_convex_polygon(const std::vector<Vec2>& world, double angle, ConvexPolygon& out,
                         std::string& why);

// Mean edge length of a closed polygon (m).
double mean_edge_length(const Vec2* v, int n);

// Signed distance from p to a convex CCW polygon's boundary (< 0 inside), the closest boundary
// point and the unit normal of the closest feature pointing out of the polygon (towards p when
// outside; the outward normal of the nearest edge when inside).
struct PolygonDistance {
  double sd = 0.0;  // m
  Vec2 q;           // m, closest boundary point
  Vec2 n;           // unit
};

inline PolygonDistance polygon_distance(Vec2 p, const Vec2* v, int n) {
  PolygonDistance r;
  double max_s = -INFINITY, best2 = INFINITY;
  int max_k = 0;
  Vec2 best_q = v[0];
  for (int k = 0; k < n; ++k) {
    const Vec2 a = v[k], b = v[k + 1 == n ? 0 : k + 1];
    const Vec2 e = b - a;
    const double len = norm(e);
    const double s = cross(p - a, e) / len;  // > 0: p is right of a->b, i.e. outside this edge
    if (s > max_s) max_s = s, max_k = k;
    const double t = std::clamp(dot(p - a, e) / (len * len), 0.0, 1.0);
    const Vec2 q = a + e * t;
    const double d2 = norm2(p - q);
    if (d2 < best2) best2 = d2, best_q = q;
  }
  if (max_s <= 0.0) {  // inside: the nearest edge line is the nearest boundary (convex)
    const Vec2 a = v[max_k], e = v[max_k + 1 == n ? 0 : max_k + 1] - a;
    const double len = norm(e);
    r.n = Vec2{e.y, -e.x} / len;
    r.sd = max_s;
    r.q = p - r.n * max_s;
    return r;
  }
  const double d = std::sqrt(best2);
  r.sd = d;
  r.q = best_q;
  if (d > 0.0) {
    r.n = (p - best_q) / d;
  } else {  // outside by less than the rounding: the nearest edge's normal
    const Vec2 e = v[max_k + 1 == n ? 0 : max_k + 1] - v[max_k];
    r.n = Vec2{e.y, -e.x} / norm(e);
  }
  return r;
}

}  // namespace dem
