// The scaling benchmarks' piles (issue #8): the settled 10,000-disc benchmark tile (pile.hpp,
// 100 x 100 discs) repeated side by side in one box, every other copy mirrored, then settled as
// the tile was and cached. bench_scaling times SAND on them from 1e4 to 1e6 discs; bench_peers
// --tiles times LAMMPS and SAND on the same piles side by side.
#pragma once
#include <cstdio>
#include <utility>

#include "pile.hpp"

namespace bench {

// `tiles` copies of `tile` side by side, one box around them all. Every other tile is the mirror
// image of the first (x -> w - x), so the discs on either side of a seam are each other's
// reflections: a disc overlaps its own image by twice its overlap with the wall it replaced, and
// any other disc's image by no more than it overlaps that disc (for two points on one side of a
// line, the image of one is at least as far from the other). So the seams start without the
// random overlaps of a repeated tile. `translate` repeats the tile unmirrored.
inline dem::Scene tiled_pile(const dem::Scene& tile, int tiles, bool translate) {
  dem::Scene s = tile;
  const dem::WallSpec& box = tile.walls[0];
  const double w = box.points[2].x, h = box.points[0].y;
  s.blocks.clear();
  for (int t = 0; t < tiles; ++t)
    for (const dem::BlockSpec& b : tile.blocks) {
      dem::BlockSpec c = b;
      if (!translate && t % 2 == 1) {
        c.position.x = w - c.position.x;
        c.velocity.x = -c.velocity.x;
        c.spin = -c.spin;  // discs: the angle does not matter
      }
      c.position.x += t * w;
      s.blocks.push_back(c);
    }
  s.walls[0].points = {{0, h}, {0, 0}, {tiles * w, 0}, {tiles * w, h}};
  return s;
}

// The most damped steps a tiled pile is settled for (bench_scaling --settle changes it; the
// cache's name holds it, so the benchmarks that keep it share the caches).
inline constexpr int kTiledSettleSteps = 20000;

// The seams are not at rest: the discs by a seam slump, at 0.1-0.2 m/s, and used up the search
// margin 3.4 times as often as the settled tile (2.4 times with mirrored tiles: a mirrored seam
// has no wall to lean on, and by our reading its contacts carry no friction, by symmetry). So a
// tiled pile is settled the way the tile was (settle_cached), in 500-step chunks, at most
// `max_steps` (in the cache's name), and its positions are cached beside the tile's.
inline dem::Scene settle_tiled(dem::Scene s, int tiles, bool translate, int max_steps,
                               int threads) {
  if (tiles == 1 || max_steps <= 0) return s;  // the tile is settled already
  char cache[128];
  std::snprintf(cache, sizeof cache, "bench-cache-tiled-%d-%s-%d.bin", tiles,
                translate ? "translated" : "mirrored", max_steps);
  return settle_cached(std::move(s), cache, 500, max_steps, threads, "tiled discs");
}

}  // namespace bench
