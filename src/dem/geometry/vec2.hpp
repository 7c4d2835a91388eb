// Vec2: the 2D vector used everywhere in the engine.
// Rationale: a plain aggregate of two doubles (no Eigen expression templates) so that hot
// loops compile to straight scalar code and results stay bit-identical across compilers.
#pragma once
#include <cmath>

namespace dem {

struct Vec2 {
  double x = 0.0;  // m (or m/s, N, ... by context)
  double y = 0.0;

  constexpr Vec2 operator+(Vec2 o) const { return {x + o.x, y + o.y}; }
  constexpr Vec2 operator-(Vec2 o) const { return {x - o.x, y - o.y}; }
  constexpr Vec2 operator-() const { return {-x, -y}; }
  constexpr Vec2 operator*(double s) const { return {x * s, y * s}; }
  constexpr Vec2 operator/(double s) const { return {x / s, y / s}; }
  constexpr Vec2& operator+=(Vec2 o) {
    x += o.x;
    y += o.y;
    return *this;
  }
  constexpr Vec2& operator-=(Vec2 o) {
    x -= o.x;
    y -= o.y;
    return *this;
  }
  constexpr bool operator==(const Vec2&) const = default;
};

constexpr Vec2 operator*(double s, Vec2 v) {
  return {s * v.x, s * v.y};
}
constexpr double dot(Vec2 a, Vec2 b) {
  return a.x * b.x + a.y * b.y;
}
constexpr double cross(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}
constexpr Vec2 perp(Vec2 a) {
  return {-a.y, a.x};
}  // rotated +90 degrees
inline double norm(Vec2 a) {
  return std::sqrt(dot(a, a));
}
constexpr double norm2(Vec2 a) {
  return dot(a, a);
}

// Axis-aligned box.
struct Box {
  Vec2 lo{0, 0};
  Vec2 hi{0, 0};
  bool contains(Vec2 p) const { return p.x >= lo.x && p.x <= hi.x && p.y >= lo.y && p.y <= hi.y; }
};

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace dem
