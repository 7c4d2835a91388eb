// NBS finds exactly the candidate pairs that all-pairs (and the full grid) find, on random
// polydisperse packings (radius ratio up to 3), with blocks on cell boundaries, blocks far
// outside the initial region, wall pieces of every orientation, and across the column bands
// NBS walks in; and the search runs again exactly when a block has moved half the margin.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "helpers.hpp"
#include "model/wall_pieces.hpp"
#include "parallel.hpp"
#include "search/all_pairs.hpp"
#include "search/full_grid.hpp"
#include "search/nbs.hpp"

using namespace dem;

namespace {
struct Cloud {
  std::vector<double> x, y, r;
};

Cloud random_cloud(unsigned seed, int n, double rmin, double rmax, double extent) {
  std::mt19937_64 rng(seed);  // raw engine output only: same numbers on every library
  auto u = [&] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  Cloud c;
  for (int k = 0; k < n; ++k) {
    c.x.push_back(extent * u()), c.y.push_back(extent * u());
    c.r.push_back(rmin + (rmax - rmin) * u());
  }
  return c;
}

void compare(const Cloud& c, double margin, const WallPieces* walls, bool with_grid = true) {
  SearchInput in;
  in.x = c.x.data(), in.y = c.y.data(), in.r = c.r.data(), in.n = c.x.size();
  in.margin = margin;
  in.r_max = *std::max_element(c.r.begin(), c.r.end());
  in.walls = walls;
  AllPairsSearch ref;
  NbsSearch nbs;
  FullGridSearch grid;
  Candidates a, b, g;
  ref.find(in, a);
  nbs.find(in, b);
  REQUIRE(!a.block_pairs.empty());
  CHECK(b.block_pairs == a.block_pairs);
  CHECK(b.wall_pairs == a.wall_pairs);
  if (!with_grid) return;  // the full grid cannot hold a domain this large: NBS's point
  grid.find(in, g);
  CHECK(g.block_pairs == a.block_pairs);
  CHECK(g.wall_pairs == a.wall_pairs);
}
}  // namespace

TEST_CASE("NBS equals all-pairs on random polydisperse packings", "[nbs]") {
  for (unsigned seed = 1; seed <= 5; ++seed) {
    Cloud c = random_cloud(seed, 1500, 0.001, 0.003, 0.12);
    compare(c, 0.0005, nullptr);
  }
}

TEST_CASE("NBS equals all-pairs with blocks on cell boundaries and far away", "[nbs]") {
  Cloud c = random_cloud(7, 800, 0.002, 0.006, 0.1);
  const double margin = 0.001, cell = 2 * 0.006 + margin;
  // Blocks exactly on cell edges (relative to the lowest block, which is placed at 0,0).
  c.x.push_back(0), c.y.push_back(0), c.r.push_back(0.006);
  for (int k = 1; k < 40; ++k) {
    c.x.push_back(k * cell), c.y.push_back((k % 7) * cell), c.r.push_back(0.006);
    c.x.push_back(k * cell - 0.0119), c.y.push_back((k % 7) * cell), c.r.push_back(0.002);
  }
  // A cluster far outside the region, and lone blocks farther still.
  for (int k = 0; k < 30; ++k)
    c.x.push_back(50.0 + 0.004 * k), c.y.push_back(-20.0), c.r.push_back(0.0025);
  c.x.push_back(1e4), c.y.push_back(1e4), c.r.push_back(0.003);
  c.x.push_back(1e4 + 0.005), c.y.push_back(1e4), c.r.push_back(0.003);
  compare(c, margin, nullptr, false);
  // NBS memory does not depend on the spread: the same blocks, tightly packed, use as much.
  SearchInput in;
  in.x = c.x.data(), in.y = c.y.data(), in.r = c.r.data(), in.n = c.x.size();
  in.margin = margin, in.r_max = 0.006;
  NbsSearch spread;
  Candidates out;
  spread.find(in, out);
  Cloud packed = c;
  for (std::size_t k = 0; k < packed.x.size(); ++k)
    packed.x[k] = 0.013 * (k % 40), packed.y[k] = 0.013 * (k / 40);
  in.x = packed.x.data(), in.y = packed.y.data();
  NbsSearch tight;
  tight.find(in, out);
  CHECK(spread.memory_bytes() <= tight.memory_bytes() * 1.05);
}

TEST_CASE("NBS maps wall pieces into cells exactly like all-pairs", "[nbs]") {
  Cloud c = random_cloud(11, 1200, 0.001, 0.003, 0.2);
  Scene s;
  s.add_material(test::material(2500, 1e5));
  test::segment(s, {-0.05, -0.05}, {0.25, 0.27});  // long diagonal
  test::segment(s, {0.0, 0.1}, {0.2, 0.1});        // horizontal through the cloud
  test::polyline(s, {{0.02, 0.02}, {0.18, 0.03}, {0.19, 0.18}, {0.03, 0.17}}, true);
  WallSpec arc;
  arc.kind = WallKind::Arc;
  arc.center = {0.1, 0.1};
  arc.radius = 0.07;
  arc.from_deg = 200;
  arc.to_deg = 340;
  s.add_wall(arc);
  const double margin = 0.0005;
  const WallPieces wp = compile_walls(s.walls, 2 * 0.003 + margin, 0.001);
  compare(c, margin, &wp);
}

// NBS walks its cells in bands of 2^kBandBits columns (nbs.hpp): pairs and wall pieces across a
// band's edge are found through the neighbouring band. The clouds above span one band.
constexpr int kBand = 1 << NbsSearch::kBandBits;  // columns a band

TEST_CASE("NBS equals all-pairs across its column bands, with walls", "[nbs]") {
  const double rmin = 0.001, rmax = 0.003, margin = 0.0005, cell = 2 * rmax + margin;
  const double width = 10.3 * kBand * cell;  // ~10 bands
  for (unsigned seed = 21; seed <= 24; ++seed) {
    Cloud c = random_cloud(seed, 4000, rmin, rmax, 0.25);
    for (double& x : c.x) x *= width / 0.25;
    // Blocks on and either side of band edges (the lowest block sits at x = 0: columns count
    // from there), at every height.
    c.x.push_back(-0.01), c.y.push_back(0.0), c.r.push_back(rmax);
    for (int band = 1; band < 10; ++band)
      for (int k = 0; k < 12; ++k) {
        const double edge = -0.01 + kBand * band * cell, y = 0.02 * k;
        c.x.push_back(edge), c.y.push_back(y), c.r.push_back(rmax);
        c.x.push_back(edge - 0.0055), c.y.push_back(y + 0.004), c.r.push_back(0.0025);
        c.x.push_back(edge + 0.0055), c.y.push_back(y - 0.004), c.r.push_back(0.0025);
      }
    Scene s;
    s.add_material(test::material(2500, 1e5));
    test::segment(s, {-0.02, -0.005}, {width + 0.05, -0.005});  // one long floor piece
    test::segment(s, {0.1, 0.3}, {width - 0.1, 0.0});           // a slanted line across all bands
    const double upright = -0.01 + 3 * kBand * cell + 0.001;    // near a band edge
    test::segment(s, {upright, -0.01}, {upright, 0.26});
    const WallPieces wp = compile_walls(s.walls, cell, rmin);
    compare(c, margin, &wp, false);
  }
}

TEST_CASE("NBS on several threads (runs of bands each) equals all-pairs", "[nbs]") {
  // Above the parallel threshold (src/dem/parallel.hpp) the bands are shared out among the
  // threads; pairs across the edge between two threads' runs must be found exactly once.
  const double rmin = 0.001, rmax = 0.003, margin = 0.0005, cell = 2 * rmax + margin;
  Cloud c = random_cloud(31, 20000, rmin, rmax, 0.25);
  const double width = 10.3 * kBand * cell;  // ~10 bands
  for (double& x : c.x) x *= width / 0.25;
  REQUIRE(static_cast<std::ptrdiff_t>(c.x.size()) > kParallelBlocks);
  Scene s;
  s.add_material(test::material(2500, 1e5));
  test::segment(s, {-0.02, -0.005}, {width + 0.05, -0.005});
  const WallPieces wp = compile_walls(s.walls, cell, rmin);
  for (const int threads : {2, 3}) {
    INFO("threads " << threads);
    omp_set_num_threads(threads);
    compare(c, margin, &wp, false);
  }
  omp_set_num_threads(1);
}

TEST_CASE("NBS on several threads splits a band between rows and equals all-pairs", "[nbs]") {
  // The threads' runs start at the row nearest an equal share of the blocks, within a band: a
  // walk that starts there must still pair its first row with the row below, which the thread
  // before it walked. Narrower than a band (30 columns; 190, as the 40,000-disc benchmark pile)
  // and 2.7 bands wide, about 1.5 blocks a cell.
  const double rmin = 0.001, rmax = 0.003, margin = 0.0005, cell = 2 * rmax + margin;
  for (const int columns : {30, 190, kBand * 27 / 10}) {
    const int n = 20000;
    const double width = columns * cell, height = n / (1.5 * columns) * cell;
    Cloud c = random_cloud(41 + static_cast<unsigned>(columns), n, rmin, rmax, 1.0);
    for (double& x : c.x) x *= width;
    for (double& y : c.y) y *= height;
    REQUIRE(static_cast<std::ptrdiff_t>(c.x.size()) > kParallelBlocks);
    Scene s;
    s.add_material(test::material(2500, 1e5));
    test::segment(s, {-0.02, -0.005}, {width + 0.02, -0.005});
    test::segment(s, {width + 0.002, 0.0}, {width + 0.002, height});
    const WallPieces wp = compile_walls(s.walls, cell, rmin);
    for (const int threads : {2, 3, 4}) {
      INFO("columns " << columns << ", threads " << threads);
      omp_set_num_threads(threads);
      compare(c, margin, &wp, false);
    }
  }
  omp_set_num_threads(1);
}

// The search runs again when a block is half the margin from where the last search saw it (a
// pair closes by at most both blocks' displacements, so no contact can be missed), and only
// then: the displacement is measured, not bounded by speed x time.
TEST_CASE("a new search exactly when a block has moved half the margin", "[nbs][trigger]") {
  Scene s;
  s.add_material(test::material(2500, 1e5));
  s.settings.gravity = {0.0, 0.0};
  s.settings.margin = 2e-4;
  test::disc(s, 0.0, 0.0, 0.001, {0.3, 0.4});  // 0.5 m/s, straight on: nothing in its way
  test::disc(s, 0.0, 0.05, 0.001);
  Simulation sim(s);
  const double half = 0.5 * sim.margin();
  const BlockArrays& B = sim.blocks();
  double sx = B.x[0], sy = B.y[0];
  std::uint64_t searches = sim.searches();
  double longest = 0.0;  // the largest displacement from the last search's position seen
  for (int k = 0; k < 2000; ++k) {
    const double px = B.x[0], py = B.y[0];
    sim.step();
    const double d = std::hypot(B.x[0] - sx, B.y[0] - sy);
    if (sim.searches() != searches) {  // searched this step: the block had moved > half
      CHECK(std::hypot(px - sx, py - sy) <= half);  // ...this step, not before
      sx = B.x[0], sy = B.y[0], searches = sim.searches();
    } else {
      CHECK(d <= half);
      longest = std::max(longest, d);
    }
  }
  // Each search comes at the first step past half the margin: every (half + one step's travel)
  // at the most, every half at the least.
  const double path = 0.5 * 2000 * sim.dt(), step = 0.5 * sim.dt();
  CHECK(longest > half - step);  // the margin is used, not wasted
  CHECK(sim.searches() >= static_cast<std::uint64_t>(path / (half + step)));
  CHECK(sim.searches() <= static_cast<std::uint64_t>(path / half) + 2);
}

TEST_CASE("a disc rattling in place does not use up the search margin", "[nbs][trigger]") {
  // A disc bouncing between two walls 0.02 mm further apart than its diameter: it travels many
  // margins back and forth but never moves more than 0.02 mm from where it started.
  Scene s;
  s.add_material(test::material(2500, 1e5));
  s.settings.gravity = {0.0, 0.0};
  s.settings.margin = 2e-4;
  const double r = 0.001, gap = 2e-5;
  test::segment(s, {-r - 0.5 * gap, -0.01}, {-r - 0.5 * gap, 0.01});
  test::segment(s, {r + 0.5 * gap, -0.01}, {r + 0.5 * gap, 0.01});
  test::disc(s, 0.0, 0.0, r, {0.02, 0.0});  // bounces ~5 um deep: in free flight mostly
  Simulation sim(s);
  const std::uint64_t at_build = sim.searches();
  const double e0 = sim.energy().total();
  const BlockArrays& B = sim.blocks();
  int reversals = 0;
  double vx = B.vx[0], path = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const double x = B.x[0];
    sim.step();
    path += std::abs(B.x[0] - x);
    if ((B.vx[0] > 0) != (vx > 0)) ++reversals;
    vx = B.vx[0];
  }
  REQUIRE(reversals >= 20);           // it really rattles...
  REQUIRE(path > 20 * sim.margin());  // ...over many margins' worth of path
  CHECK(sim.searches() == at_build);  // and the candidates it started with stay valid
  CHECK(sim.energy().total() == Approx(e0).epsilon(1e-6));  // elastic walls: energy kept
}
