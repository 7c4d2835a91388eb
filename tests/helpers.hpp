// Small scene builders shared by the tests.
#pragma once
#include <cmath>
#include <cstdint>

#include "model/scene.hpp"
#include "simulation.hpp"

namespace test {

inline dem::Material material(double density, double kn, double friction = 0.0, double e = 1.0) {
  dem::Material m;
  m.name = "m";
  m.density = density;
  m.kn = kn;
  m.friction = friction;
  m.restitution = e;
  return m;
}

inline int disc(dem::Scene& s, double x, double y, double r, dem::Vec2 v = {}, int mat = 0) {
  dem::BlockSpec b;
  b.position = {x, y};
  b.radius = r;
  b.velocity = v;
  b.material = mat;
  return s.add_block(b);
}

inline int segment(dem::Scene& s, dem::Vec2 a, dem::Vec2 b, int mat = 0) {
  dem::WallSpec w;
  w.kind = dem::WallKind::Segment;
  w.points = {a, b};
  w.material = mat;
  return s.add_wall(w);
}

inline int polyline(dem::Scene& s, std::vector<dem::Vec2> pts, bool closed = false, int mat = 0) {
  dem::WallSpec w;
  w.kind = dem::WallKind::Polyline;
  w.points = std::move(pts);
  w.closed = closed;
  w.material = mat;
  return s.add_wall(w);
}

// `rows` rows of `cols` discs in a box (a floor and two sides, 0.4 m high) with a pitch of 2 mm,
// every other row shifted; radii 0.85-1.15 mm and velocities of +-2.5 cm/s from a generator
// seeded with `seed`, all of material 0 (which the caller adds).
inline void disc_rows_in_box(dem::Scene& s, int rows, int cols, std::uint64_t seed) {
  const double pitch = 0.002;
  polyline(s, {{0, 0.4}, {0, 0}, {cols * pitch + 0.002, 0}, {cols * pitch + 0.002, 0.4}});
  std::uint64_t st = seed;
  auto u = [&] {
    st = st * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(st >> 11) * 0x1.0p-53;
  };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < cols; ++i)
      disc(s, 0.0015 + i * pitch + 0.0005 * (j % 2), 0.0012 + j * pitch * 0.87,
           0.00085 + 0.0003 * u(), {0.05 * (u() - 0.5), 0.05 * (u() - 0.5)});
}

}  // namespace test
