// Determinism: the same scene gives bit-identical states (a state hash), whatever the number
// of threads, the search margin, the search method or the width of the pair kernel.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdlib>
#include <cstring>
#include <string>

#include "helpers.hpp"
#include "simd.hpp"
#include "world.hpp"

using namespace dem;

namespace {
Scene pile(SearchMethod search, double margin) {
  Scene s;
  s.settings.search = search;
  s.settings.margin = margin;
  s.add_material(test::material(2500, 1e5, 0.5, 0.5));
  test::polyline(s, {{0, 0.3}, {0, 0}, {0.3, 0}, {0.3, 0.3}});
  std::uint64_t st = 99;
  auto u = [&] {
    st = st * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(st >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 60; ++i)
    for (int j = 0; j < 40; ++j)
      test::disc(s, 0.004 + i * 0.0048, 0.004 + j * 0.0048, 0.0016 + 0.0007 * u());
  return s;
}
std::uint64_t hash_after(Scene s, int threads, int steps) {
  SimulationOptions o;
  o.threads = threads;
  Simulation sim(std::move(s), o);
  sim.run(steps);
  return sim.state_hash();
}
// What the state hash leaves out but the search computes: the energy dissipated by the merges
// (dropped springs) and by the contacts, the critical step from the last search, the searches.
struct Tallies {
  std::uint64_t hash = 0, searches = 0;
  double dissipated = 0.0, critical_dt = 0.0;
  std::uint64_t stiffness = 0;  // the last search's per-block stiffness sums, hashed bit by bit
};
void check_same(const Tallies& a, const Tallies& b) {
  CHECK(a.hash == b.hash);
  CHECK(a.searches == b.searches);
  CHECK(a.dissipated == b.dissipated);  // bitwise: exact comparison on purpose
  CHECK(a.critical_dt == b.critical_dt);
  // Every block's sum, not only the largest (which alone sets the critical step): a sum the
  // threads added in another order would show only here.
  CHECK(a.stiffness == b.stiffness);
}
Tallies tallies_after(Scene s, int threads, int steps) {
  SimulationOptions o;
  o.threads = threads;
  Simulation sim(std::move(s), o);
  sim.run(steps);
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the sums' bits
  for (const double v : sim.world().stiffness_sum) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h = (h ^ bits) * 1099511628211ull;
  }
  return {sim.state_hash(), sim.searches(), sim.energy().dissipated, sim.current_critical_dt(), h};
}
// The run of `s` with the scalar loops (SAND_SIMD=scalar) against the widest on 1 and 2 threads.
Tallies same_as_scalar(const Scene& s, int steps = 150) {
  REQUIRE(setenv("SAND_SIMD", "scalar", 1) == 0);
  const Tallies scalar = tallies_after(s, 1, steps);
  unsetenv("SAND_SIMD");
  check_same(tallies_after(s, 1, steps), scalar);
  check_same(tallies_after(s, 2, steps), scalar);
  omp_set_num_threads(1);
  return scalar;
}
}  // namespace

TEST_CASE("the same scene gives bit-identical states", "[determinism]") {
  const auto a = hash_after(pile(SearchMethod::Nbs, 0.0004), 1, 3000);
  const auto b = hash_after(pile(SearchMethod::Nbs, 0.0004), 1, 3000);
  CHECK(a == b);
  SECTION("1 and 2 threads") {
    CHECK(hash_after(pile(SearchMethod::Nbs, 0.0004), 2, 3000) == a);
  }
  SECTION("another margin") {
    CHECK(hash_after(pile(SearchMethod::Nbs, 0.0011), 1, 3000) == a);
  }
  SECTION("grid and all-pairs search") {
    CHECK(hash_after(pile(SearchMethod::Grid, 0.0004), 1, 3000) == a);
    CHECK(hash_after(pile(SearchMethod::AllPairs, 0.0004), 1, 1000) ==
          hash_after(pile(SearchMethod::Nbs, 0.0004), 1, 1000));
  }
  omp_set_num_threads(1);
}

namespace {
// Above the sizes where the loops go parallel (src/dem/parallel.hpp: 16,384 blocks or pairs),
// so 2 threads really split the work, and more than one fixed block chunk
// (contact/pair_scatter.hpp), so pairs whose j lies in a later chunk take the foreign lists.
Scene big_pile(bool effects, int rows = 115) {
  Scene s;
  Material m = test::material(2500, 1e5, 0.5, 0.5);
  if (effects) m.rolling = 0.05, m.cohesion = 0.02, m.rolling_damping = 0.3;
  s.add_material(m);
  const double pitch = 0.002;
  test::disc_rows_in_box(s, rows, 160, 7);  // 115 rows: 18,400 discs (+ polygons with effects)
  if (effects) {
    for (int i = 0; i < 40; ++i) {  // squares dropped on top
      BlockSpec b;
      b.kind = BlockKind::Polygon;
      const double x = 0.01 + i * 0.0075, y = rows * pitch * 0.87 + 0.004, h = 0.0016;
      b.vertices = {{x - h, y - h}, {x + h, y - h}, {x + h, y + h}, {x - h, y + h}};
      s.add_block(b);
    }
    s.settings.damping = DampingKind::Local;
    s.settings.damping_value = 0.05;
    FluidSpec f;
    f.level = 0.1;
    s.set_fluid(f);
  }
  return s;
}
}  // namespace

TEST_CASE("bit-identical with 1 and 2 threads where the loops really run in parallel",
          "[determinism]") {
  for (const bool effects : {false, true}) {
    INFO((effects ? "rolling, cohesion, polygons, local damping, fluid" : "discs"));
    const Scene s = big_pile(effects);
    REQUIRE(s.blocks.size() > 16384);
    const Tallies one = tallies_after(s, 1, 150);
    REQUIRE(one.searches > 1);  // searches after the first, merging into lists with history
    REQUIRE(one.dissipated > 0.0);
    check_same(tallies_after(s, 2, 150), one);
    // Three parts (more threads than this machine's cores): the contact stage's cut and the
    // per-block loops' ranges (block_ranges.hpp) with an odd count.
    check_same(tallies_after(s, 3, 150), one);
  }
  omp_set_num_threads(1);
}

// Fewer blocks than the per-block loops' own threshold, more pairs than the contact stage's: the
// per-block loops follow the contact stage onto the threads (block_ranges.cpp), over ranges cut
// at the edges of only a few block chunks. With the effects, so do the damping's chunks, the
// fluid's loop and the polygons' vertices (and adaptive damping's two passes over the chunks).
TEST_CASE("bit-identical on one to three threads where only the pair count is above the threshold",
          "[determinism]") {
  for (const int variant : {0, 1, 2}) {
    INFO((variant == 0   ? "discs"
          : variant == 1 ? "rolling, cohesion, polygons, local damping, fluid"
                         : "discs, adaptive damping"));
    Scene s = big_pile(variant == 1, 60);  // 9,600 discs (+ 40 squares)
    if (variant == 2) s.settings.damping = DampingKind::Adaptive, s.settings.damping_value = 0.5;
    REQUIRE(s.blocks.size() < 16384);
    {
      SimulationOptions o;
      o.threads = 2;
      Simulation sim(s, o);
      sim.run(1);
      REQUIRE(sim.world().s.pairs.size() + sim.world().s.wall_contacts.size() > 16384);
      REQUIRE(sim.world().contact_team == 2);
    }
    const Tallies one = tallies_after(s, 1, 150);
    REQUIRE(one.searches > 1);
    check_same(tallies_after(s, 2, 150), one);
    check_same(tallies_after(s, 3, 150), one);
  }
  omp_set_num_threads(1);
}

TEST_CASE("the scalar, two-lane and four-lane pair kernels give the same run", "[determinism]") {
  // SAND_SIMD lowers the widest loops the stages pick (simd.hpp);
  // on a processor without AVX2 the first two runs take the same kernel.
  const Scene s = big_pile(false);
  const int widest = simd_lanes();
  INFO("widest pair kernel here: " << widest << " lanes");
  const Tallies wide = tallies_after(s, 1, 150);
  REQUIRE(wide.searches > 1);
  for (const char* lanes : {"sse2", "scalar"}) {
    INFO("SAND_SIMD=" << lanes);
    REQUIRE(setenv("SAND_SIMD", lanes, 1) == 0);
    REQUIRE(simd_lanes() == (std::string(lanes) == "scalar" ? 1 : std::min(widest, 2)));
    check_same(tallies_after(s, 1, 150), wide);
    check_same(tallies_after(s, 2, 150), wide);
  }
  unsetenv("SAND_SIMD");
  CHECK(simd_lanes() == widest);
  omp_set_num_threads(1);
}

namespace {
// big_pile's discs with the box of another material (stiffer, less friction, a dashpot, and
// rolling resistance that only the disc-wall contacts have). With `split`, every other disc is
// of a third material that copies the discs' own: the same physics, but the discs no longer
// share one material, so every pair looks its parameters up in the table.
Scene two_material_pile(bool split) {
  Scene s = big_pile(false);
  Material bed = test::material(2500, 2e5, 0.3, 0.8);
  bed.name = "bed", bed.rolling = 0.05;
  // The bed first: the discs' material is 1, so a kernel that took the table's first entry
  // would run them with the bed's stiffness.
  s.materials.insert(s.materials.begin(), bed);
  for (BlockSpec& b : s.blocks) b.material += 1;
  s.walls[0].material = 0;
  if (split) {
    Material copy = s.materials[1];
    copy.name = "copy";
    const int m = s.add_material(copy);
    for (std::size_t k = 1; k < s.blocks.size(); k += 2) s.blocks[k].material = m;
  }
  return s;
}
}  // namespace

TEST_CASE("discs of one material among walls of another, and of two: every pair kernel, same bits",
          "[determinism]") {
  const Scene shared = two_material_pile(false), split = two_material_pile(true);
  {
    SimulationOptions o;
    o.threads = 1;
    CHECK(Simulation(shared, o).world().table.disc_material == 1);
    CHECK(Simulation(split, o).world().table.disc_material == -1);
  }
  // The per-pair look-up in the scalar loop, with the rolling kernel for every pair (the walls'
  // material has rolling), against the hoisted parameters (the widest kernel, no rolling in the
  // disc pairs) and the four-lane look-up: the same run.
  REQUIRE(setenv("SAND_SIMD", "scalar", 1) == 0);
  const Tallies looked_up = tallies_after(split, 1, 150);
  unsetenv("SAND_SIMD");
  REQUIRE(looked_up.searches > 1);
  REQUIRE(looked_up.dissipated > 0.0);
  check_same(tallies_after(shared, 1, 150), looked_up);
  check_same(tallies_after(shared, 2, 150), looked_up);
  check_same(tallies_after(split, 1, 150), looked_up);
  check_same(tallies_after(split, 2, 150), looked_up);
  omp_set_num_threads(1);
}

TEST_CASE("rolling resistance: the four-lane and scalar rolling kernels give the same run",
          "[determinism][rolling]") {
  Scene s = big_pile(false);
  s.materials[0].rolling = 0.05, s.materials[0].rolling_damping = 0.3;
  CHECK(same_as_scalar(s).searches > 1);
}

TEST_CASE("rolling, cohesion, polygons and effects: the four-lane and scalar kernels, same run",
          "[determinism]") {
  CHECK(same_as_scalar(big_pile(true)).searches > 1);
}

TEST_CASE("viscous and adaptive damping: the four-lane and scalar loops give the same run",
          "[determinism][effects]") {
  for (const DampingKind kind : {DampingKind::Viscous, DampingKind::Adaptive}) {
    Scene s = big_pile(false);
    s.settings.damping = kind;
    s.settings.damping_value = kind == DampingKind::Viscous ? 5.0 : 0.5;
    INFO((kind == DampingKind::Viscous ? "viscous" : "adaptive"));
    CHECK(same_as_scalar(s).dissipated > 0.0);
  }
}
