#include "probe/energy.hpp"

#include <algorithm>
#include <cmath>

#include "contact/rolling.hpp"
#include "world.hpp"

namespace dem {

// Polygon contacts keep their normal spring energy (area potential or point spring) from their
// last evaluation; the tangential spring's is ft^2 / (2 kt).
double polygon_strain(const World& w) {
  const BlockArrays& B = w.s.blocks;
  double e = 0.0;
  const PolyPairs& P = w.s.poly_pairs;
  for (std::size_t p = 0; p < P.size(); ++p)
    if (P.active[p])
      e += P.strain[p] +
           tangential_energy(P.ft[p], w.table(B.material[P.i[p]], B.material[P.j[p]]).kt);
  const PolyWallContacts& C = w.s.poly_walls;
  for (std::size_t k = 0; k < C.size(); ++k)
    if (C.active[k])
      e +=
          C.strain[k] +
          tangential_energy(C.ft[k], w.table(B.material[C.block[k]],
                                             w.walls.wall_material[w.walls.groups[C.group[k]].wall])
                                         .kt);
  return e;
}

double polygon_wall_power(const World& w) {
  const PolyWallContacts& C = w.s.poly_walls;
  double p = 0.0;
  for (std::size_t k = 0; k < C.size(); ++k) {
    if (!C.active[k]) continue;
    const Vec2 v = w.walls.wall_velocity[w.walls.groups[C.group[k]].wall];
    p += C.fx[k] * v.x + C.fy[k] * v.y;
  }
  return p;
}

void release_polygon_wall(World& w, int id) {
  const BlockArrays& B = w.s.blocks;
  PolyWallContacts& C = w.s.poly_walls;
  for (std::size_t k = 0; k < C.size(); ++k) {
    if (!C.active[k] || w.walls.groups[C.group[k]].wall != id) continue;
    const PairParams& pp = w.table(B.material[C.block[k]], w.walls.wall_material[id]);
    w.s.energy.dissipated += C.strain[k] + tangential_energy(C.ft[k], pp.kt);
    C.active[k] = 0, C.fn[k] = 0.0, C.ft[k] = 0.0, C.strain[k] = 0.0;
    C.fx[k] = C.fy[k] = C.tq[k] = 0.0;
  }
}

double pair_strain(const World& w, std::size_t p) {
  const BlockArrays& B = w.s.blocks;
  const BlockPairs& P = w.s.pairs;
  const int i = P.i[p], j = P.j[p];
  const PairParams& pp = w.table(B.material[i], B.material[j]);
  const double d = std::hypot(B.x[j] - B.x[i], B.y[j] - B.y[i]);
  // A cohesive bond's spring stores energy on both sides of touching (contact/cohesion.hpp).
  const double raw = B.radius[i] + B.radius[j] - d;
  const double delta = pp.cohesion > 0.0 ? raw : std::max(0.0, raw);
  double e = 0.5 * pp.kn * delta * delta + 0.5 * P.ft[p] * P.ft[p] * pp.inv_kt;
  if (P.rolling_history)
    e += rolling_strain(pp, B.radius[i] * B.radius[j] / (B.radius[i] + B.radius[j]), P.mr[p]);
  return e;
}

double wall_contact_strain(const World& w, std::size_t k) {
  const BlockArrays& B = w.s.blocks;
  const WallContacts& C = w.s.wall_contacts;
  const int b = C.block[k];
  const PairParams& pp =
      w.table(B.material[b], w.walls.wall_material[w.walls.groups[C.group[k]].wall]);
  const double d = std::hypot(B.x[b] - C.px[k], B.y[b] - C.py[k]);
  const double raw = B.radius[b] - d;
  const double delta = pp.cohesion > 0.0 ? raw : std::max(0.0, raw);
  double e = 0.5 * pp.kn * delta * delta + 0.5 * C.ft[k] * C.ft[k] * pp.inv_kt;
  if (C.rolling_history) e += rolling_strain(pp, B.radius[b], C.mr[k]);
  return e;
}

double block_energy(const World& w, std::size_t k) {
  const BlockArrays& B = w.s.blocks;
  const Vec2 g = w.scene.settings.gravity;
  const double inertia = B.inv_inertia[k] > 0.0 ? 1.0 / B.inv_inertia[k] : 0.0;
  return 0.5 * B.mass[k] * (B.vx[k] * B.vx[k] + B.vy[k] * B.vy[k]) +
         0.5 * inertia * B.spin[k] * B.spin[k] - B.mass[k] * (g.x * B.x[k] + g.y * B.y[k]);
}

Energy compute_energy(const World& w) {
  Energy e;
  const BlockArrays& B = w.s.blocks;
  const Vec2 g = w.scene.settings.gravity;
  for (std::size_t k = 0; k < B.size(); ++k) {
    const double inertia = B.inv_inertia[k] > 0.0 ? 1.0 / B.inv_inertia[k] : 0.0;
    e.kinetic += 0.5 * B.mass[k] * (B.vx[k] * B.vx[k] + B.vy[k] * B.vy[k]) +
                 0.5 * inertia * B.spin[k] * B.spin[k];
    e.potential -= B.mass[k] * (g.x * B.x[k] + g.y * B.y[k]);
  }
  for (std::size_t p = 0; p < w.s.pairs.size(); ++p)
    if (w.s.pairs.active[p]) e.strain += pair_strain(w, p);
  for (std::size_t k = 0; k < w.s.wall_contacts.size(); ++k)
    if (w.s.wall_contacts.active[k]) e.strain += wall_contact_strain(w, k);
  e.strain += polygon_strain(w);
  e.dissipated = w.s.energy.dissipated;
  e.boundary_work = w.s.energy.boundary_work;
  e.removed = w.s.energy.removed;
  return e;
}

double max_overlap_ratio(const World& w) {
  const BlockArrays& B = w.s.blocks;
  double m = 0.0;
  const BlockPairs& P = w.s.pairs;
  for (std::size_t p = 0; p < P.size(); ++p) {
    if (!P.active[p]) continue;
    const int i = P.i[p], j = P.j[p];
    const double d = std::hypot(B.x[j] - B.x[i], B.y[j] - B.y[i]);
    m = std::max(m, (B.radius[i] + B.radius[j] - d) / std::min(B.radius[i], B.radius[j]));
  }
  const WallContacts& C = w.s.wall_contacts;
  for (std::size_t k = 0; k < C.size(); ++k) {
    if (!C.active[k]) continue;
    const int b = C.block[k];
    const double d = std::hypot(B.x[b] - C.px[k], B.y[b] - C.py[k]);
    m = std::max(m, (B.radius[b] - d) / B.radius[b]);
  }
  // Polygon contacts: their overlap depth over the smaller (bounding) radius.
  const PolyPairs& Q = w.s.poly_pairs;
  for (std::size_t p = 0; p < Q.size(); ++p)
    if (Q.active[p]) m = std::max(m, Q.depth[p] / std::min(B.radius[Q.i[p]], B.radius[Q.j[p]]));
  const PolyWallContacts& V = w.s.poly_walls;
  for (std::size_t k = 0; k < V.size(); ++k)
    if (V.active[k]) m = std::max(m, V.depth[k] / B.radius[V.block[k]]);
  return m;
}

int count_contacts(const World& w) {
  int n = 0;
  for (std::uint8_t a : w.s.pairs.active) n += a;
  for (std::uint8_t a : w.s.wall_contacts.active) n += a;
  for (std::uint8_t a : w.s.poly_pairs.active) n += a;
  for (std::uint8_t a : w.s.poly_walls.active) n += a;
  return n;
}

void remove_block_at(World& w, std::size_t k) {
  BlockArrays& B = w.s.blocks;
  double e = block_energy(w, k);
  // Springs of its contacts go with it.
  const BlockPairs& P = w.s.pairs;
  for (std::size_t p = 0; p < P.size(); ++p)
    if (P.active[p] && (P.i[p] == static_cast<int>(k) || P.j[p] == static_cast<int>(k)))
      e += pair_strain(w, p);
  const WallContacts& C = w.s.wall_contacts;
  for (std::size_t q = 0; q < C.size(); ++q)
    if (C.active[q] && C.block[q] == static_cast<int>(k)) e += wall_contact_strain(w, q);
  const int kk = static_cast<int>(k);
  const PolyPairs& QP = w.s.poly_pairs;
  for (std::size_t p = 0; p < QP.size(); ++p)
    if (QP.active[p] && (QP.i[p] == kk || QP.j[p] == kk))
      e += QP.strain[p] +
           tangential_energy(QP.ft[p], w.table(B.material[QP.i[p]], B.material[QP.j[p]]).kt);
  const PolyWallContacts& QW = w.s.poly_walls;
  for (std::size_t q = 0; q < QW.size(); ++q)
    if (QW.active[q] && QW.block[q] == kk)
      e += QW.strain[q] +
           tangential_energy(
               QW.ft[q],
               w.table(B.material[k], w.walls.wall_material[w.walls.groups[QW.group[q]].wall]).kt);
  w.s.energy.removed += e;
  // Keep the order of the other blocks (so that sums keep their order): shift down.
  const std::size_t n = B.size();
  for (std::size_t q = k; q + 1 < n; ++q) B.move(q + 1, q);
  B.resize(n - 1);
  // Contact lists refer to indices: drop the block's entries and renumber.
  auto fix = [k](std::int32_t& v) {
    if (v > static_cast<std::int32_t>(k)) --v;
  };
  BlockPairs& PP = w.s.pairs;
  std::size_t o = 0;
  for (std::size_t p = 0; p < PP.size(); ++p) {
    if (PP.i[p] == static_cast<int>(k) || PP.j[p] == static_cast<int>(k)) continue;
    PP.i[o] = PP.i[p], PP.j[o] = PP.j[p], PP.ft[o] = PP.ft[p], PP.cn[o] = PP.cn[p];
    PP.active[o] = PP.active[p], PP.fn[o] = PP.fn[p];
    if (PP.rolling_history) PP.mr[o] = PP.mr[p];
    fix(PP.i[o]), fix(PP.j[o]);
    ++o;
  }
  PP.resize(o);
  WallContacts& CC = w.s.wall_contacts;
  o = 0;
  for (std::size_t q = 0; q < CC.size(); ++q) {
    if (CC.block[q] == static_cast<int>(k)) continue;
    CC.block[o] = CC.block[q], CC.group[o] = CC.group[q], CC.lo[o] = CC.lo[q], CC.hi[o] = CC.hi[q];
    CC.piece[o] = CC.piece[q], CC.ft[o] = CC.ft[q], CC.cn[o] = CC.cn[q],
    CC.active[o] = CC.active[q];
    CC.fn[o] = CC.fn[q], CC.fx[o] = CC.fx[q], CC.fy[o] = CC.fy[q], CC.tq[o] = CC.tq[q];
    CC.px[o] = CC.px[q], CC.py[o] = CC.py[q];
    if (CC.rolling_history) CC.mr[o] = CC.mr[q];
    fix(CC.block[o]);
    ++o;
  }
  CC.resize(o);
  w.incidence.build(w.s.wall_contacts, B.size());
  if (w.polygons) {  // the polygon lists likewise (the block's shape stays, unused)
    PolyPairs& PQ = w.s.poly_pairs;
    o = 0;
    for (std::size_t p = 0; p < PQ.size(); ++p) {
      if (PQ.i[p] == kk || PQ.j[p] == kk) continue;
      PQ.move(p, o), fix(PQ.i[o]), fix(PQ.j[o]);
      ++o;
    }
    PQ.resize(o);
    PolyWallContacts& WQ = w.s.poly_walls;
    o = 0;
    for (std::size_t q = 0; q < WQ.size(); ++q) {
      if (WQ.block[q] == kk) continue;
      WQ.move(q, o), fix(WQ.block[o]);
      ++o;
    }
    WQ.resize(o);
    w.poly_incidence.build(w.s.poly_pairs, w.s.poly_walls, B.size());
  }
  w.s.removed_blocks += 1;
  w.need_search = true;
}

}  // namespace dem
