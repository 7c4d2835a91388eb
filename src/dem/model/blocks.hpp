// BlockArrays: the state of every block as structure-of-arrays, indexed by block index.
// Rationale: the hot loops (contacts, gather, integrate) read a few arrays each; keeping each
// field contiguous gives streaming access and vectorisable integration. `id` maps an index to
// the stable user-visible block id (indices change when blocks are removed or re-ordered).
#pragma once
#include <cstdint>
#include <vector>

namespace dem {

struct BlockArrays {
  std::vector<double> x, y;         // m, centroid
  std::vector<double> vx, vy;       // m/s
  std::vector<double> angle;        // rad
  std::vector<double> spin;         // rad/s
  std::vector<double> fx, fy;       // N, total force of the last force evaluation
  std::vector<double> torque;       // N m
  std::vector<double> mass;         // kg
  std::vector<double> inv_mass;     // 1/kg
  std::vector<double> inv_inertia;  // 1/(kg m^2)
  std::vector<double> radius;       // m (polygons: bounding radius about the centroid)
  std::vector<double> x0, y0;       // m, position at start (displacement, stratigraphy)
  std::vector<std::uint16_t> material;
  std::vector<std::uint8_t> kind;   // BlockKind
  std::vector<std::int32_t> shape;  // polygons: index into the shape store; discs: -1
  std::vector<std::int32_t> id;     // stable block id

  std::size_t size() const { return x.size(); }

  template <class F>
  void for_each_array(F&& f) {
    f(x);
    f(y);
    f(vx);
    f(vy);
    f(angle);
    f(spin);
    f(fx);
    f(fy);
    f(torque);
    f(mass);
    f(inv_mass);
    f(inv_inertia);
    f(radius);
    f(x0);
    f(y0);
    f(material);
    f(kind);
    f(shape);
    f(id);
  }
  void resize(std::size_t n) {
    for_each_array([n](auto& a) { a.resize(n); });
  }
  // Moves block `from` into slot `to` (used by removal and re-ordering).
  void move(std::size_t from, std::size_t to) {
    for_each_array([from, to](auto& a) { a[to] = a[from]; });
  }
};

}  // namespace dem
