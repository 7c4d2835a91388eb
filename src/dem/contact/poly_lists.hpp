// Contact lists for polygon blocks, kept apart from the disc lists so that a scene without
// polygons runs exactly the disc code, and a scene with them runs each kind of pair through its
// own kernel.
// Rationale: PolyPairs holds the block pairs where one or both blocks are polygons (disc-polygon:
// closest feature; polygon-polygon: Feng's area potential); PolyWallContacts holds polygon-wall
// contacts, one per (polygon, smooth wall group, feature), where a feature is a polygon vertex
// (that may cross the wall), a wall corner (that may poke into the polygon), or, for an arc, its
// bulge (the arc's deepest point into a polygon on its convex side). Each entry keeps its own
// tangential spring, so a polygon lying flat on a floor has two contacts (two vertices), and a
// vertex sliding across the smooth joints of a group keeps its spring. The search's candidates
// are split by kind after the search (split_candidates); history is merged by key, as for discs.
// Every entry stores its normal spring energy at the last evaluation (J), which the energy probe
// sums and which is counted as dissipated when a contact is dropped.
#pragma once
#include <cstdint>
#include <vector>

#include "contact/contact_lists.hpp"
#include "model/blocks.hpp"
#include "model/shapes.hpp"
#include "model/wall_pieces.hpp"
#include "search/search.hpp"

namespace dem {

struct PairTable;

struct PolyPairs {
  std::vector<std::int32_t> i, j;    // block indices, i < j, at least one a polygon
  std::vector<double> lc;            // m, L_c of a polygon-polygon pair (area law); 0 otherwise
  std::vector<double> ft;            // N, tangential spring force (history, along t)
  std::vector<double> cn;            // N s/m, normal dashpot coefficient
  std::vector<std::uint8_t> active;  // touching at the last evaluation
  std::vector<double> fn;            // N, normal force (>= 0)
  std::vector<double> strain;        // J, normal (and rocking) spring energy, last evaluation
  std::vector<double> mr;            // N m, rocking moment spring of an area pair (history)
  std::vector<double> depth;         // m, overlap (area pairs: area / chord)
  std::vector<PairForce> force;      // on j (on i the opposite), torques on i and j
  std::vector<double> px, py;        // m, contact point
  std::vector<double> nx, ny;        // normal, from i to j
  std::size_t size() const { return i.size(); }
  void resize(std::size_t n);
  void move(std::size_t from, std::size_t to);
  template <class F>
  void for_each_array(F&& f) {  // every per-pair array
    f(i), f(j), f(lc), f(ft), f(cn), f(active), f(fn), f(strain), f(mr), f(depth), f(force);
    f(px), f(py), f(nx), f(ny);
  }
};

// Feature codes of a polygon-wall contact.
inline constexpr std::int32_t kBulgeFeature = kMaxPolygonVertices;       // arc bulge
inline constexpr std::int32_t kCornerFeature = kMaxPolygonVertices + 1;  // + corner index
// (features 0 .. kMaxPolygonVertices - 1: the polygon's vertices)

struct PolyWallContacts {
  std::vector<std::int32_t> block, group, feature;
  std::vector<std::int32_t> lo, hi;  // candidate pieces [lo, hi] of the group
  std::vector<double> ft, cn;        // N, N s/m
  std::vector<std::uint8_t> active;
  std::vector<double> fn;          // N
  std::vector<double> strain;      // J, normal spring energy at the last evaluation
  std::vector<double> depth;       // m
  std::vector<double> fx, fy, tq;  // N, N m: force and torque on the block
  std::vector<double> px, py;      // m, contact point
  std::vector<double> nx, ny;      // normal, from the wall into the block
  std::size_t size() const { return block.size(); }
  void resize(std::size_t n);
  void move(std::size_t from, std::size_t to);
  template <class F>
  void for_each_array(F&& f) {  // every per-contact array
    f(block), f(group), f(feature), f(lo), f(hi), f(ft), f(cn), f(active), f(fn), f(strain);
    f(depth), f(fx), f(fy), f(tq), f(px), f(py), f(nx), f(ny);
  }
};

// For each block, its entries in PolyPairs ((pair << 1) | (1 if the block is j)) and the range
// of its PolyWallContacts (sorted by block).
struct PolyIncidence {
  std::vector<std::int32_t> offset, entry, wall_offset;
  void build(const PolyPairs& p, const PolyWallContacts& w, std::size_t n_blocks);
};

// Moves the candidates that involve a polygon from `c` into `poly` (both stay ascending).
void split_candidates(Candidates& c, const std::vector<std::uint8_t>& kind, Candidates& poly);

// Replace the lists by the candidates, carrying history by key. Return the spring energy (J) of
// active contacts that were dropped.
double merge_poly_pairs(PolyPairs& pairs, const std::vector<std::uint64_t>& candidates,
                        const BlockArrays& B, const ShapeStore& shapes, const PairTable& table);
double merge_poly_walls(PolyWallContacts& wc, const std::vector<std::uint64_t>& candidates,
                        const WallPieces& walls, const BlockArrays& B, const ShapeStore& shapes,
                        const PairTable& table);

// The spring energy (J) of one entry: normal energy plus the tangential spring's.
inline double tangential_energy(double ft, double kt) {
  return 0.5 * ft * ft / kt;
}

}  // namespace dem
