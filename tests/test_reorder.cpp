// Spatial re-ordering (search/reorder_stage.hpp): the Hilbert key visits every cell once, moving
// one cell at a time; a run that re-orders its blocks every 50 steps ends where the same run
// without re-ordering does (the same ids at the same positions, to rounding, the same contacts,
// the energy balance closed) for a shuffled pile of polydisperse frictional discs with rolling
// resistance, damping and a moving wall, and for a pile of polygons; the blocks really move in
// memory (contact partners end near each other); an arbitrary permutation applied in the middle
// of a run changes nothing but rounding (which checks every oriented quantity that is turned
// round when a pair's i and j swap: a wrong sign shows up in the forces or in the energy
// book-keeping); index_of and the tracking probe follow the blocks.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "model/generate.hpp"
#include "model/generate_polygons.hpp"
#include "polygon_helpers.hpp"
#include "probe/probe_set.hpp"
#include "search/hilbert.hpp"
#include "search/reorder_stage.hpp"
#include "world.hpp"

using namespace dem;

namespace {

// A deterministic shuffle (our own generator: the same on every standard library).
template <class T>
void shuffle(std::vector<T>& v, std::uint64_t seed) {
  Rng rng(seed);
  for (std::size_t k = v.size(); k > 1; --k)
    std::swap(v[k - 1], v[static_cast<std::size_t>(rng.next() % k)]);
}

// Random velocities (up to v m/s a component) and spins (up to w rad/s): contacts at once.
void stir(Scene& s, double v, double w, std::uint64_t seed) {
  Rng rng(seed);
  for (BlockSpec& b : s.blocks) {
    b.velocity = {rng.uniform(-v, v), rng.uniform(-v, v)};
    b.spin = rng.uniform(-w, w);
  }
}

// About 2,500 discs of radii 1-2 mm (friction, rolling resistance, a dashpot, local damping) in
// a box whose right side is a piston moving in, listed in a shuffled order.
Scene shuffled_pile(int reorder_every) {
  Scene s;
  Material m = test::material(2500, 2e5, 0.5, 0.6);
  m.rolling = 0.05;
  s.add_material(m);
  test::polyline(s, {{0.0, 0.3}, {0.0, 0.0}, {0.2, 0.0}});
  WallSpec piston;
  piston.kind = WallKind::Segment;
  piston.points = {{0.2, 0.0}, {0.2, 0.3}};
  piston.velocity = {-0.05, 0.0};
  s.add_wall(piston);
  GenerateSpec g;
  g.region = {1e-5, 1e-5, 0.2 - 1e-5, 0.14};  // touching the floor and the piston
  g.r_min = 0.001, g.r_max = 0.002;
  g.layout = Layout::Dense;
  g.seed = 11;
  generate_discs(s, g);
  stir(s, 0.05, 0.0, 3);
  shuffle(s.blocks, 99);
  s.settings.damping = DampingKind::Local;
  s.settings.damping_value = 0.05;
  s.settings.reorder_every = reorder_every;
  return s;
}

// About 500 polygons (and 100 discs among them: disc-polygon pairs too) in a box, stirred and
// listed in a shuffled order.
Scene polygon_pile(int reorder_every) {
  Scene s;
  s.add_material(test::material(2650, 1e5, 0.5, 0.5));
  test::polyline(s, {{-0.1, 0.3}, {-0.1, 0}, {0.1, 0}, {0.1, 0.3}});
  PolygonGenerateSpec g;
  g.region = {-0.1 + 1e-5, 1e-5, 0.1 - 1e-5, 0.12};
  g.r_min = 0.003, g.r_max = 0.004;
  g.layout = Layout::Hexagonal;
  g.seed = 5;
  generate_polygons(s, g);
  GenerateSpec d;
  d.region = {-0.1 + 1e-5, 0.12, 0.1 - 1e-5, 0.14};
  d.r_min = 0.002, d.r_max = 0.003;
  d.layout = Layout::Hexagonal;
  generate_discs(s, d);
  stir(s, 0.2, 5.0, 4);
  shuffle(s.blocks, 7);
  s.settings.damping = DampingKind::Local;
  s.settings.damping_value = 0.1;
  s.settings.reorder_every = reorder_every;
  return s;
}

bool has_stage(const Simulation& sim, const std::string& name) {
  const auto e = sim.effects();
  return std::find(e.begin(), e.end(), name) != e.end();
}

// Largest distance between the positions of the same id in two runs (m), and of angles (rad).
struct Gap {
  double position = 0.0, angle = 0.0, velocity = 0.0;
};
Gap gap(const Simulation& a, const Simulation& b) {
  const BlockArrays &A = a.blocks(), &B = b.blocks();
  REQUIRE(A.size() == B.size());
  Gap g;
  for (std::size_t k = 0; k < A.size(); ++k) {
    const int q = b.index_of(A.id[k]);
    REQUIRE(q >= 0);
    g.position = std::max(g.position, std::hypot(A.x[k] - B.x[q], A.y[k] - B.y[q]));
    g.angle = std::max(g.angle, std::abs(A.angle[k] - B.angle[q]));
    g.velocity = std::max(g.velocity, std::hypot(A.vx[k] - B.vx[q], A.vy[k] - B.vy[q]));
  }
  return g;
}

// Mean |i - j| over the touching block pairs (discs and polygons).
double mean_index_distance(const Simulation& sim) {
  const State& s = sim.world().s;
  double sum = 0.0;
  int n = 0;
  for (std::size_t p = 0; p < s.pairs.size(); ++p)
    if (s.pairs.active[p]) sum += s.pairs.j[p] - s.pairs.i[p], ++n;
  for (std::size_t p = 0; p < s.poly_pairs.size(); ++p)
    if (s.poly_pairs.active[p]) sum += s.poly_pairs.j[p] - s.poly_pairs.i[p], ++n;
  return n ? sum / n : 0.0;
}

bool is_identity(const std::vector<std::int32_t>& ids) {
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (ids[k] != static_cast<std::int32_t>(k)) return false;
  return true;
}

// Every list keeps its invariants: i < j, sorted by key, indices in range.
void check_lists(const Simulation& sim) {
  const State& s = sim.world().s;
  const auto n = static_cast<std::int32_t>(s.blocks.size());
  for (std::size_t p = 0; p < s.pairs.size(); ++p) {
    REQUIRE(s.pairs.i[p] < s.pairs.j[p]);
    REQUIRE(s.pairs.j[p] < n);
    if (p > 0)
      REQUIRE(pair_key(s.pairs.i[p - 1], s.pairs.j[p - 1]) < pair_key(s.pairs.i[p], s.pairs.j[p]));
  }
  for (std::size_t p = 0; p < s.poly_pairs.size(); ++p) {
    REQUIRE(s.poly_pairs.i[p] < s.poly_pairs.j[p]);
    if (p > 0)
      REQUIRE(pair_key(s.poly_pairs.i[p - 1], s.poly_pairs.j[p - 1]) <
              pair_key(s.poly_pairs.i[p], s.poly_pairs.j[p]));
  }
  const WallContacts& C = s.wall_contacts;
  for (std::size_t k = 1; k < C.size(); ++k)
    REQUIRE(std::pair(C.block[k - 1], C.group[k - 1]) < std::pair(C.block[k], C.group[k]));
  const PolyWallContacts& V = s.poly_walls;
  for (std::size_t k = 1; k < V.size(); ++k)
    REQUIRE(std::tuple(V.block[k - 1], V.group[k - 1], V.feature[k - 1]) <
            std::tuple(V.block[k], V.group[k], V.feature[k]));
}

double balance_error(const Simulation& sim, const Energy& e0) {
  return std::abs(sim.energy().total() - e0.total());
}

}  // namespace

TEST_CASE("hilbert index: every cell once, consecutive cells are neighbours", "[reorder]") {
  for (int bits : {1, 3, 5}) {
    const std::uint32_t side = 1u << bits;
    std::vector<std::pair<std::uint64_t, std::pair<int, int>>> cells;
    for (std::uint32_t x = 0; x < side; ++x)
      for (std::uint32_t y = 0; y < side; ++y)
        cells.push_back({hilbert_index(x, y, bits), {static_cast<int>(x), static_cast<int>(y)}});
    std::sort(cells.begin(), cells.end());
    for (std::size_t k = 0; k < cells.size(); ++k) {
      REQUIRE(cells[k].first == k);  // a bijection onto [0, side^2)
      if (k == 0) continue;
      const auto [x0, y0] = cells[k - 1].second;
      const auto [x1, y1] = cells[k].second;
      REQUIRE(std::abs(x1 - x0) + std::abs(y1 - y0) == 1);  // one step at a time
    }
  }
  // The widest grids: 32 bits a side, no overflow (the last cell of the curve is (2^32 - 1, 0)).
  CHECK(hilbert_index(0, 0, 32) == 0);
  CHECK(hilbert_index(0xffffffffu, 0, 32) == ~std::uint64_t{0});
}

TEST_CASE("spatial order: a long strip stays local, ties keep their order", "[reorder]") {
  // 1000 x 4 cells of blocks listed row by row: consecutive blocks along the curve are near.
  BlockArrays B;
  const int nx = 1000, ny = 4;
  B.resize(nx * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) B.x[j * nx + i] = i + 0.5, B.y[j * nx + i] = j + 0.5;
  const std::vector<std::int32_t> order = spatial_order(B, 1.0);
  std::vector<std::int32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  REQUIRE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());  // a permutation
  double worst = 0.0, mean = 0.0;
  for (std::size_t k = 1; k < order.size(); ++k) {
    const double d =
        std::hypot(B.x[order[k]] - B.x[order[k - 1]], B.y[order[k]] - B.y[order[k - 1]]);
    worst = std::max(worst, d), mean += d / (order.size() - 1);
  }
  INFO("steps between consecutive blocks: worst " << worst << ", mean " << mean);
  CHECK(worst < 8.5);  // never across the strip (row-major order jumps 999 cells at row ends)
  CHECK(mean < 1.2);   // row-major: 1.75
  // Two blocks in one cell keep their relative order.
  BlockArrays T;
  T.resize(3);
  T.x = {0.1, 0.2, 5.0}, T.y = {0.1, 0.2, 5.0};
  const auto o = spatial_order(T, 1.0);
  CHECK(std::find(o.begin(), o.end(), 0) < std::find(o.begin(), o.end(), 1));
}

TEST_CASE("reorder: a shuffled disc pile ends where it ends without re-ordering", "[reorder]") {
  Scene with = shuffled_pile(50), without = shuffled_pile(0);
  with.probes.tracked = without.probes.tracked = {7, 1234};
  with.probes.every = without.probes.every = 10;
  Simulation a(with), b(without);
  REQUIRE(a.blocks().size() > 2000);
  CHECK(has_stage(a, "reorder"));
  CHECK(!has_stage(b, "reorder"));
  const Energy e0a = a.energy(), e0b = b.energy();
  const double d0 = mean_index_distance(b);
  const int steps = 1000;  // 20 re-orderings
  a.run(steps), b.run(steps);
  // The blocks moved in memory, and contact partners are near each other now.
  CHECK(!is_identity(a.blocks().id));
  CHECK(is_identity(b.blocks().id));
  const double da = mean_index_distance(a), db = mean_index_distance(b);
  INFO("mean |i - j| over contacts: at start " << d0 << ", re-ordered " << da << ", not " << db);
  CHECK(db > 300.0);     // shuffled: partners anywhere in memory
  CHECK(da < 0.1 * db);  // re-ordered: partners close
  check_lists(a);
  // The same physics: only the summation order changed.
  const Gap g = gap(a, b);
  INFO("position gap " << g.position << " m, angle gap " << g.angle << " rad");
  CHECK(g.position < 1e-9 * 0.001);  // 1e-9 of the smallest radius
  CHECK(g.angle < 1e-9);
  CHECK(a.contact_count() == b.contact_count());
  CHECK(a.contact_count() > 3500);
  const Energy ea = a.energy(), eb = b.energy();
  CHECK(ea.dissipated > 0.0);
  CHECK(ea.boundary_work != 0.0);  // the piston worked
  CHECK(ea.dissipated == Approx(eb.dissipated).epsilon(1e-9));
  CHECK(ea.kinetic == Approx(eb.kinetic).epsilon(1e-7));
  CHECK(ea.strain == Approx(eb.strain).epsilon(1e-7));
  // The energy balance is as closed with re-ordering as without.
  INFO("balance error: re-ordered " << balance_error(a, e0a) << " J, not " << balance_error(b, e0b)
                                    << " J, dissipated " << ea.dissipated << " J");
  CHECK(balance_error(a, e0a) < 1e-3 * ea.dissipated);
  CHECK(std::abs(balance_error(a, e0a) - balance_error(b, e0b)) < 1e-6 * ea.dissipated);
  // Tracking follows the ids.
  for (int id : {7, 1234}) {
    const TrackProbe *ta = a.probes()->track(id), *tb = b.probes()->track(id);
    REQUIRE(ta);
    REQUIRE(tb);
    REQUIRE(ta->samples.size() == tb->samples.size());
    REQUIRE(ta->samples.size() > 30);
    const TrackSample &sa = ta->samples.back(), &sb = tb->samples.back();
    CHECK(std::hypot(sa.x - sb.x, sa.y - sb.y) < 1e-12);
    const int k = a.index_of(id);
    CHECK(sa.x == a.blocks().x[k]);
  }
}

TEST_CASE("reorder: index_of finds every block after re-ordering and removal", "[reorder]") {
  Simulation sim(shuffled_pile(20));
  sim.run(40);
  const BlockArrays& B = sim.blocks();
  REQUIRE(!is_identity(B.id));
  for (std::size_t k = 0; k < B.size(); ++k) REQUIRE(sim.index_of(B.id[k]) == static_cast<int>(k));
  const int n = static_cast<int>(B.size());
  CHECK(sim.index_of(-1) == -1);
  CHECK(sim.index_of(n) == -1);
  const int gone = B.id[n / 2];
  sim.remove_block(gone);
  CHECK(sim.index_of(gone) == -1);
  sim.run(25);  // another re-ordering, after the removal
  for (std::size_t k = 0; k < B.size(); ++k) REQUIRE(sim.index_of(B.id[k]) == static_cast<int>(k));
  CHECK(sim.index_of(gone) == -1);
  CHECK(B.size() == static_cast<std::size_t>(n - 1));
}

TEST_CASE("reorder: an arbitrary permutation mid-run changes nothing but rounding", "[reorder]") {
  // A random permutation (not a spatial one) swaps i and j of about half the pairs, so every
  // quantity that turns round with a pair (force on j, torques, rolling and rocking moments,
  // normals) is exercised; the polygons' energy book-keeping reads last step's pair force.
  for (const bool polygons : {false, true}) {
    const std::string what = polygons ? "polygons" : "discs";
    INFO(what);
    const Scene s = polygons ? polygon_pile(0) : shuffled_pile(0);
    Simulation a(s), b(s);
    const int settle = polygons ? 1000 : 150;
    a.run(settle), b.run(settle);
    REQUIRE(a.state_hash() == b.state_hash());
    REQUIRE(a.contact_count() > 100);
    const Energy e0 = a.energy();
    std::vector<std::int32_t> order(a.blocks().size());
    std::iota(order.begin(), order.end(), 0);
    shuffle(order, 123);
    REQUIRE(apply_block_order(b.world().s, order));
    b.world().need_search = true;
    check_lists(b);
    CHECK(b.contact_count() == a.contact_count());  // nothing lost or doubled
    CHECK(b.energy().total() == Approx(e0.total()).epsilon(1e-12));
    a.run(50), b.run(50);
    const Gap g = gap(a, b);
    INFO("position gap " << g.position << " m, velocity gap " << g.velocity << " m/s");
    CHECK(g.position < 1e-12);
    CHECK(g.velocity < 1e-9);
    CHECK(a.contact_count() == b.contact_count());
    const Energy ea = a.energy(), eb = b.energy();
    CHECK(ea.dissipated == Approx(eb.dissipated).epsilon(1e-10));
    CHECK(ea.total() == Approx(eb.total()).epsilon(1e-10));
  }
}

TEST_CASE("reorder: a shuffled polygon pile ends where it ends without re-ordering", "[reorder]") {
  Simulation a(polygon_pile(50)), b(polygon_pile(0));
  REQUIRE(a.world().polygons);
  const Energy e0 = a.energy();
  const int steps = 3000;  // 60 re-orderings
  a.run(steps), b.run(steps);
  CHECK(!is_identity(a.blocks().id));
  check_lists(a);
  const Gap g = gap(a, b);
  INFO("position gap " << g.position << " m, angle gap " << g.angle << " rad");
  CHECK(g.position < 1e-9 * 0.012);
  CHECK(g.angle < 1e-9);
  CHECK(a.contact_count() == b.contact_count());
  CHECK(a.contact_count() > 100);
  const Energy ea = a.energy(), eb = b.energy();
  CHECK(ea.dissipated == Approx(eb.dissipated).epsilon(1e-9));
  CHECK(balance_error(a, e0) < 1e-3 * ea.dissipated);
  CHECK(mean_index_distance(a) < 0.2 * mean_index_distance(b));
}
