// The two- and four-pairs-at-a-time disc kernels (contact/disc_disc_x2.hpp, disc_disc_x4.hpp;
// the second where the processor has AVX2) give bit for bit what the scalar kernel
// (contact/disc_disc.hpp) gives: the pairs' history and forces, the blocks' sums,
// the forces sent to later chunks, the energy dissipated and the contact count, for each of the
// four kernels (dashpot or not, friction or not), on states of a cloud falling into a box
// (lasting contacts, first touches and releases inside the step, pairs far apart), over ranges
// of every length modulo 4. Discs of three materials: the four-lane kernel that takes each
// pair's parameters from the table against the scalar look-up. Rolling resistance (with its
// dashpot): the four-lane rolling kernel against the scalar one, the springs' history too.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>

#include "contact/disc_disc.hpp"
#include "contact/disc_disc_x2.hpp"
#include "contact/disc_disc_x4.hpp"
#include "helpers.hpp"
#include "world.hpp"

using namespace dem;

#if defined(__SSE2__)
namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  // memcmp must not see the null data() of an empty vector (the rolling springs without rolling).
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

struct Outcome {
  BlockPairs pairs;
  std::vector<BlockForce> sums;
  std::vector<ForeignForce> foreign, later;  // j below the split, and from it on
  KernelEnergy energy;
};

// kLanes 1: the scalar kernel, 2: SSE2, 4: AVX2. kOne: the one-material kernels (hoisted
// parameters); else the per-pair look-up (no two-lane kernel). kRolling: the rolling kernels.
template <bool D, bool F, int kLanes, bool kOne = true, bool kRolling = false,
          bool kCohesion = false>
Outcome run_kernel(const World& w, const std::vector<HotBlock>& hot, std::size_t begin,
                   std::size_t end, std::int32_t own_end) {
  Outcome o;
  o.pairs = w.s.pairs;
  o.sums.assign(w.s.blocks.size(), BlockForce{});
  // The foreign forces split half-way between the chunk's end and the last block, as at the end
  // of a thread's range (pair_scatter.hpp).
  const std::int32_t n = static_cast<std::int32_t>(w.s.blocks.size());
  const PairScatter out{o.sums.data(), own_end, own_end + (n - own_end) / 2, &o.foreign, &o.later};
  if constexpr (kLanes == 4)
    disc_disc_x4_kernel(D, F, kOne, kRolling, kCohesion)(hot.data(), w.s.blocks, o.pairs, w.table,
                                                         w.dt, begin, end, out, o.energy);
  else if constexpr (kLanes == 2)
    disc_disc_range_x2<D, F>(hot.data(), o.pairs, w.table, w.dt, begin, end, out, o.energy);
  else
    disc_disc_range<D, F, kOne, kRolling, kCohesion>(w.s.blocks, hot.data(), o.pairs, w.table, w.dt,
                                                     begin, end, out, o.energy);
  return o;
}

void same_outcome(const Outcome& a, const Outcome& b) {
  CHECK(same_bits(a.pairs.active, b.pairs.active));
  CHECK(same_bits(a.pairs.ft, b.pairs.ft));
  CHECK(same_bits(a.pairs.fn, b.pairs.fn));
  CHECK(same_bits(a.pairs.mr, b.pairs.mr));  // rolling springs (empty without rolling)
  CHECK(same_bits(a.sums, b.sums));
  for (const auto& [p, q] : {std::pair{&a.foreign, &b.foreign}, std::pair{&a.later, &b.later}}) {
    REQUIRE(p->size() == q->size());
    for (std::size_t k = 0; k < p->size(); ++k) {
      const ForeignForce &x = (*p)[k], &y = (*q)[k];
      CHECK((x.j == y.j && std::memcmp(&x.fx, &y.fx, 3 * sizeof(double)) == 0));
    }
  }
  CHECK(std::memcmp(&a.energy.dissipated, &b.energy.dissipated, sizeof(double)) == 0);
  CHECK(a.energy.contacts == b.energy.contacts);
}

template <bool D, bool F, bool kOne = true, bool kRolling = false, bool kCohesion = false>
void compare_kernels(const World& w, const std::vector<HotBlock>& hot) {
  const std::size_t np = w.s.pairs.size();
  const std::int32_t n = static_cast<std::int32_t>(w.s.blocks.size());
  const bool x4 = disc_disc_x4_kernel(D, F, kOne, kRolling, kCohesion) != nullptr;
  constexpr bool kEffects = kRolling || kCohesion;
  // Four starts: every range length modulo 4 (the lanes past the end of a range write nothing).
  for (std::size_t begin = 0; begin < 4; ++begin) {
    for (const std::int32_t own_end : {n, n / 2}) {  // n / 2: half the partners are foreign
      INFO("dashpot " << D << " friction " << F << " begin " << begin << " own_end " << own_end);
      const Outcome a = run_kernel<D, F, 1, kOne, kRolling, kCohesion>(w, hot, begin, np, own_end);
      if (own_end < n) REQUIRE((!a.foreign.empty() && !a.later.empty()));  // both lists in use
      if (kOne && !kEffects) same_outcome(a, run_kernel<D, F, 2>(w, hot, begin, np, own_end));
      if (x4)
        same_outcome(a, run_kernel<D, F, 4, kOne, kRolling, kCohesion>(w, hot, begin, np, own_end));
    }
  }
}
// 600 discs dropped in rows into a box (of material 0), disc (row, k) of material
// material(row, k).
template <class M>
Scene cloud(Scene s, M material) {
  test::polyline(s, {{0, 0.3}, {0, 0}, {0.12, 0}, {0.12, 0.3}});
  for (int row = 0; row < 30; ++row)
    for (int k = 0; k < 20; ++k)
      test::disc(s, 0.004 + 0.0056 * k + 0.001 * (row % 2), 0.004 + 0.006 * row,
                 0.0022 + 0.0003 * ((k * 7 + row * 3) % 5), {0.05 * ((k % 3) - 1.0), -0.3},
                 material(row, k));
  return s;
}
Scene cloud(Scene s) {
  return cloud(std::move(s), [](int, int) { return 0; });
}
// Three materials in turn, (k + row) % 3.
Scene cloud3(Scene s) {
  return cloud(std::move(s), [](int row, int k) { return (k + row) % 3; });
}
// `first`'s scene; with `several`, a plain material (softer, no effect) and `third` after it.
Scene with_materials(Material first, bool several, Material third) {
  Scene s;
  s.add_material(first);
  if (several) {
    Material plain = test::material(2000, 4e4, 0.3, 0.8);
    plain.name = "plain", third.name = "third";
    s.add_material(plain);
    s.add_material(third);
  }
  return s;
}
// The packed records the kernels read, from the blocks.
std::vector<HotBlock> hot_of(const BlockArrays& B) {
  std::vector<HotBlock> hot(B.size());
  for (std::size_t k = 0; k < B.size(); ++k)
    hot[k] = {B.x[k], B.y[k], B.vx[k], B.vy[k], B.spin[k], B.radius[k]};
  return hot;
}
}  // namespace

TEST_CASE("the two- and four-lane disc kernels equal the scalar one bit for bit", "[contacts]") {
  if (!disc_disc_x4_kernel(true, true, true))
    WARN("no AVX2 here: the four-lane kernel is not compared");
  // 600 discs dropped in rows into a box, with damping and friction: at the sampled steps some
  // pairs touch lastingly, some touch or separate inside the step, some are far apart.
  Scene s;
  s.add_material(test::material(2500, 1e5, 0.5, 0.5));
  Simulation sim(cloud(s));
  int far = 0, window = 0, lasting = 0;
  for (int snapshot = 0; snapshot < 4; ++snapshot) {
    sim.run(1500);
    const World& w = sim.world();
    const BlockArrays& B = w.s.blocks;
    const std::vector<HotBlock> hot = hot_of(B);
    const BlockPairs& P = w.s.pairs;
    for (std::size_t p = 0; p < P.size(); ++p) {  // which path each pair takes (the scalar tests)
      const HotBlock &a = hot[P.i[p]], &b = hot[P.j[p]];
      const double dx = b.x - a.x, dy = b.y - a.y, rsum = a.radius + b.radius;
      const double dvx = b.vx - a.vx, dvy = b.vy - a.vy, d2 = dx * dx + dy * dy;
      const double reach = rsum + 0.5 * w.dt * std::sqrt(dvx * dvx + dvy * dvy);
      if (d2 >= rsum * rsum && !P.active[p] && d2 >= reach * reach) {
        ++far;
        continue;
      }
      // The dashpot kernel's test for a lasting contact (linear_cundall.hpp); the others take
      // the scalar law in the window.
      const double d = std::sqrt(d2), delta = rsum - d;
      const double vn = (dvx * dx + dvy * dy) / d, h = 0.5 * std::abs(vn) * w.dt;
      const double shifted = delta - P.cn[p] * vn * w.table.table[0].inv_kn;
      ++((vn < 0.0 ? delta : shifted) >= h ? lasting : window);
    }
    compare_kernels<true, true>(w, hot);
    compare_kernels<true, false>(w, hot);
    compare_kernels<false, true>(w, hot);
    compare_kernels<false, false>(w, hot);
  }
  INFO("far " << far << " window " << window << " lasting " << lasting);
  CHECK(far > 100);
  CHECK(window > 0);
  CHECK(lasting > 1000);
}

TEST_CASE("the four-lane kernel for several materials equals the scalar look-up bit for bit",
          "[contacts]") {
  if (!disc_disc_x4_kernel(true, true, false)) {
    WARN("no AVX2 here: the four-lane kernel is not compared");
    return;
  }
  // Three materials that differ in every parameter the law reads (stiffnesses, friction,
  // restitution), the discs of all three in turn, so the four lanes of a group mostly hold pairs
  // of different parameters; the box of the first.
  Scene s;
  s.add_material(test::material(2500, 1e5, 0.5, 0.5));
  Material soft = test::material(2000, 4e4, 0.3, 0.8), stiff = test::material(2700, 3e5, 0.7, 0.2);
  soft.name = "soft", stiff.name = "stiff", stiff.kt = 0.3 * stiff.kn;
  s.add_material(soft);
  s.add_material(stiff);
  Simulation sim(cloud3(s));
  REQUIRE(sim.world().table.disc_material == -1);
  int mixed = 0;  // touching pairs of two materials
  for (int snapshot = 0; snapshot < 4; ++snapshot) {
    sim.run(1500);
    const World& w = sim.world();
    const BlockArrays& B = w.s.blocks;
    const std::vector<HotBlock> hot = hot_of(B);
    for (std::size_t p = 0; p < w.s.pairs.size(); ++p)
      mixed += w.s.pairs.active[p] && B.material[w.s.pairs.i[p]] != B.material[w.s.pairs.j[p]];
    compare_kernels<true, true, false>(w, hot);
    compare_kernels<true, false, false>(w, hot);
    compare_kernels<false, true, false>(w, hot);
    compare_kernels<false, false, false>(w, hot);
  }
  CHECK(mixed > 1000);
}

TEST_CASE("the four-lane rolling kernel equals the scalar one bit for bit", "[contacts][rolling]") {
  if (!disc_disc_x4_kernel(true, true, true, true)) {
    WARN("no AVX2 here: the four-lane kernel is not compared");
    return;
  }
  // The cloud of the first case with rolling resistance and its dashpot; then with three
  // materials, one of them without rolling (its pairs skip the spring) and one without the
  // dashpot.
  for (const bool several : {false, true}) {
    INFO((several ? "three materials" : "one material"));
    Material m = test::material(2500, 1e5, 0.5, 0.5), stiff = test::material(2700, 3e5, 0.7);
    m.rolling = 0.1, m.rolling_damping = 0.3, stiff.rolling = 0.2;
    const Scene s = with_materials(m, several, stiff);
    Simulation sim(several ? cloud3(s) : cloud(s));
    std::size_t springs = 0;  // pairs with a loaded rolling spring
    for (int snapshot = 0; snapshot < 3; ++snapshot) {
      sim.run(1500);
      const World& w = sim.world();
      const BlockArrays& B = w.s.blocks;
      const std::vector<HotBlock> hot = hot_of(B);
      REQUIRE(w.s.pairs.mr.size() == w.s.pairs.size());
      for (double mr : w.s.pairs.mr) springs += mr != 0.0;
      if (several) {
        compare_kernels<true, true, false, true>(w, hot);
        compare_kernels<false, true, false, true>(w, hot);
      } else {
        compare_kernels<true, true, true, true>(w, hot);
        compare_kernels<true, false, true, true>(w, hot);
        compare_kernels<false, true, true, true>(w, hot);
        compare_kernels<false, false, true, true>(w, hot);
      }
    }
    CHECK(springs > 500);
  }
}

TEST_CASE("the four-lane cohesion kernel equals the scalar one bit for bit",
          "[contacts][cohesion]") {
  if (!disc_disc_x4_kernel(true, true, true, false, true)) {
    WARN("no AVX2 here: the four-lane kernel is not compared");
    return;
  }
  // The cloud of the first case with bonds (C = 1 N; a disc, 1 m thick, weighs 0.37-0.89 N), alone
  // and with rolling resistance; then three materials, one not cohesive. The upper half of the
  // bonded pile is then pulled up: bonds in tension, bonds that break.
  for (const bool several : {false, true}) {
    INFO((several ? "three materials" : "one material"));
    Material m = test::material(2500, 1e5, 0.5, 0.5), strong = test::material(2700, 3e5, 0.7);
    m.cohesion = 1.0, m.rolling = 0.1, strong.cohesion = 2.0;
    const Scene s = with_materials(m, several, strong);
    Simulation sim(several ? cloud3(s) : cloud(s));
    int pulling = 0;  // bonds in tension: the law only a bond has
    for (int snapshot = 0; snapshot < 6; ++snapshot) {
      if (snapshot == 3) {  // the upper half of the bonded pile pulled up: bonds stretch, break
        BlockArrays& B = sim.world().s.blocks;
        std::vector<double> y = B.y;
        std::nth_element(y.begin(), y.begin() + y.size() / 2, y.end());
        for (std::size_t k = 0; k < B.size(); ++k)
          if (B.y[k] > y[y.size() / 2]) B.vy[k] += 0.3;
      }
      sim.run(snapshot < 3 ? 1000 : 5);
      const World& w = sim.world();
      const BlockArrays& B = w.s.blocks;
      const std::vector<HotBlock> hot = hot_of(B);
      for (std::size_t p = 0; p < w.s.pairs.size(); ++p)
        pulling += w.s.pairs.active[p] && w.s.pairs.fn[p] < 0.0;
      if (several) {
        compare_kernels<true, true, false, false, true>(w, hot);
        compare_kernels<true, true, false, true, true>(w, hot);
      } else {
        compare_kernels<true, true, true, false, true>(w, hot);
        compare_kernels<true, false, true, false, true>(w, hot);
        compare_kernels<false, true, true, false, true>(w, hot);
        compare_kernels<false, false, true, false, true>(w, hot);
        compare_kernels<true, true, true, true, true>(w, hot);
      }
    }
    CHECK(pulling > 50);
  }
}
#endif
