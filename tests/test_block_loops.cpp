// The per-block loops' two-lane paths, and the four-lane paths where the processor has AVX2
// (integrate/drift_blocks_x4.cpp, contact/force_gather_x4.cpp), give bit for bit what their
// scalar loops give: the drift (integrate/drift_blocks.hpp: velocities, positions, angles, the
// packed records, the largest speed), the kick stage's loop (integrate/kick_blocks.hpp) and the
// force gather with or without gravity and the kick (contact/force_gather.hpp: forces,
// velocities), the damping loops (effects/damping_blocks.hpp: forces and the power absorbed,
// four lanes against scalar), over ranges of every length starting anywhere, with blocks that touch
// walls (the gather's scalar fallback) at even and odd places, and with values that are not finite,
// which every path must report.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "contact/force_gather.hpp"
#include "effects/damping_blocks.hpp"
#include "effects/fluid_blocks.hpp"
#include "integrate/drift_blocks.hpp"
#include "integrate/kick_blocks.hpp"
#include "world.hpp"

using namespace dem;

namespace {

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  // memcmp must not see the null data() of an empty vector.
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

std::vector<double> draw(std::mt19937& g, std::size_t n, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<double> v(n);
  for (double& x : v) x = u(g);
  return v;
}

struct DriftData {
  std::vector<double> x, y, vx, vy, an, om, fx, fy, tq, im, ii, r;
  std::vector<HotBlock> hot;
  DriftData(std::size_t n, unsigned seed) {
    std::mt19937 g(seed);
    x = draw(g, n, -2.0, 2.0), y = draw(g, n, 0.0, 1.0), vx = draw(g, n, -3.0, 3.0);
    vy = draw(g, n, -3.0, 3.0), an = draw(g, n, -6.0, 6.0), om = draw(g, n, -50.0, 50.0);
    fx = draw(g, n, -1.0, 1.0), fy = draw(g, n, -1.0, 1.0), tq = draw(g, n, -1e-3, 1e-3);
    im = draw(g, n, 50.0, 500.0), ii = draw(g, n, 1e7, 1e9), r = draw(g, n, 8e-4, 1.2e-3);
    hot.assign(n, HotBlock{-1.0, -1.0, -1.0, -1.0, -1.0, -1.0});
  }
  DriftArrays arrays(bool stream = false) {
    return {x.data(),  y.data(),  vx.data(), vy.data(), an.data(), om.data(),  fx.data(),
            fy.data(), tq.data(), im.data(), ii.data(), r.data(),  hot.data(), stream};
  }
  KickArrays kick_arrays() {
    return {vx.data(), vy.data(), om.data(), fx.data(), fy.data(), tq.data(), im.data(), ii.data()};
  }
  bool same(const DriftData& o) const {
    return same_bits(x, o.x) && same_bits(y, o.y) && same_bits(vx, o.vx) && same_bits(vy, o.vy) &&
           same_bits(an, o.an) && same_bits(om, o.om) && same_bits(hot, o.hot);
  }
};

struct Range {
  std::size_t b, e;
};
std::vector<Range> ranges_of(std::size_t n) {
  std::vector<Range> out{{0, n}};
  if (n > 1) out.push_back({1, n});
  if (n > 4) out.push_back({3, n - n / 3});
  if (n > 2) out.push_back({n - 2, n - 1});
  return out;
}

struct GatherData {
  std::vector<std::int32_t> woff;
  std::vector<std::uint8_t> ca;
  std::vector<BlockForce> sums;
  std::vector<double> cfx, cfy, ctq, fx, fy, tq, mass, im, ii, vx, vy, om;
  // Each block touches walls with the probability `walls` (0-2 contacts, some not active).
  GatherData(std::size_t n, unsigned seed, double walls) {
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    woff.assign(n + 1, 0);
    for (std::size_t k = 0; k < n; ++k)
      woff[k + 1] = woff[k] + (u(g) < walls ? 1 + static_cast<int>(u(g) * 2.0) : 0);
    const std::size_t nw = static_cast<std::size_t>(woff[n]);
    ca.resize(nw);
    for (auto& a : ca) a = u(g) < 0.7;
    cfx = draw(g, nw, -1.0, 1.0), cfy = draw(g, nw, -1.0, 1.0), ctq = draw(g, nw, -1e-3, 1e-3);
    sums.resize(n);
    for (auto& s : sums) s = {u(g) - 0.5, u(g) - 0.5, 1e-3 * (u(g) - 0.5)};
    fx.assign(n, -7.0), fy.assign(n, -7.0), tq.assign(n, -7.0);
    mass = draw(g, n, 2e-3, 2e-2), im = draw(g, n, 50.0, 500.0), ii = draw(g, n, 1e7, 1e9);
    vx = draw(g, n, -3.0, 3.0), vy = draw(g, n, -3.0, 3.0), om = draw(g, n, -50.0, 50.0);
  }
  GatherArrays arrays() {
    return {woff.data(), ca.data(), sums.data(), cfx.data(), cfy.data(),
            ctq.data(),  fx.data(), fy.data(),   tq.data(),  mass.data(),
            im.data(),   ii.data(), vx.data(),   vy.data(),  om.data()};
  }
  bool same(const GatherData& o) const {
    return same_bits(fx, o.fx) && same_bits(fy, o.fy) && same_bits(tq, o.tq) &&
           same_bits(vx, o.vx) && same_bits(vy, o.vy) && same_bits(om, o.om);
  }
};

// x4: the four-block loop to hold against the scalar one (contact/force_gather_x4.cpp), or none
// for the two-block loop.
template <bool kGravity, bool kKick>
void check_gather(const World& w, std::size_t n, unsigned seed, double walls,
                  GatherRange x4 = nullptr) {
  for (const Range& r : ranges_of(n)) {
    GatherData a(n, seed, walls), s(n, seed, walls);
    const bool bad_a =
        x4 ? x4(w, a.arrays(), 0.3, -9.81, 2e-6, r.b, r.e)
           : gather_blocks<kGravity, false, kKick, true>(w, a.arrays(), 0.3, -9.81, 2e-6, r.b, r.e);
    const bool bad_s =
        gather_blocks<kGravity, false, kKick, false>(w, s.arrays(), 0.3, -9.81, 2e-6, r.b, r.e);
    INFO("n " << n << " range " << r.b << "-" << r.e << " walls " << walls << " gravity "
              << kGravity << " kick " << kKick << " four lanes " << (x4 != nullptr));
    REQUIRE(a.same(s));
    REQUIRE(!bad_a);
    REQUIRE(!bad_s);
    // Outside the range nothing moved; inside, every force was written.
    const GatherData before(n, seed, walls);
    for (std::size_t k = 0; k < n; ++k) {
      const bool in = k >= r.b && k < r.e;
      REQUIRE((a.fx[k] == before.fx[k]) == !in);  // -7 before; a drawn sum is never -7
      if (!in) REQUIRE(a.vx[k] == before.vx[k]);
    }
  }
}

}  // namespace

TEST_CASE("drift: two lanes give the scalar loop's bits", "[loops]") {
  for (std::size_t n : {0, 1, 2, 3, 7, 36, 37, 1001}) {
    for (const Range& r : ranges_of(n)) {
      DriftData a(n, 11u + static_cast<unsigned>(n)), s(n, 11u + static_cast<unsigned>(n));
      const DriftData before = a;
      double vmax_a = 0.0, sum_a = 0.0, vmax_s = 0.0, sum_s = 0.0;
      drift_blocks<true>(a.arrays(), 1e-6, 2e-6, r.b, r.e, vmax_a, sum_a);
      drift_blocks<false>(s.arrays(), 1e-6, 2e-6, r.b, r.e, vmax_s, sum_s);
      INFO("n " << n << " range " << r.b << "-" << r.e);
      REQUIRE(a.same(s));
      DriftData streamed(n, 11u + static_cast<unsigned>(n));  // the records stored past the caches
      double vmax_t = 0.0, sum_t = 0.0;
      drift_blocks<true>(streamed.arrays(true), 1e-6, 2e-6, r.b, r.e, vmax_t, sum_t);
      REQUIRE(streamed.same(s));
      REQUIRE(vmax_t == vmax_s);
      REQUIRE(vmax_a == vmax_s);  // a max is exact in any order
      REQUIRE(std::isfinite(sum_a));
      REQUIRE(std::isfinite(sum_s));
      double vmax = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        const bool in = k >= r.b && k < r.e;
        REQUIRE((a.x[k] == before.x[k]) == !in);  // a drifted block moved (its velocity is not 0)
        if (!in) {
          REQUIRE(a.hot[k].x == -1.0);
          continue;
        }
        const HotBlock& h = a.hot[k];
        REQUIRE((h.x == a.x[k] && h.y == a.y[k] && h.vx == a.vx[k] && h.vy == a.vy[k] &&
                 h.spin == a.om[k] && h.radius == a.r[k]));
        vmax = std::max(vmax, a.vx[k] * a.vx[k] + a.vy[k] * a.vy[k]);
      }
      REQUIRE(vmax_a == vmax);
    }
  }
}

TEST_CASE("drift: four lanes (AVX2) give the scalar loop's bits", "[loops]") {
  const DriftRange x4 = drift_blocks_x4_kernel();
  if (!x4) {
    WARN("no AVX2 here: the four-block drift is not compared");
    return;
  }
  for (std::size_t n : {0, 1, 2, 3, 4, 5, 7, 8, 36, 37, 38, 39, 1001}) {
    for (const Range& r : ranges_of(n)) {
      for (const bool stream : {false, true}) {
        DriftData a(n, 11u + static_cast<unsigned>(n)), s(n, 11u + static_cast<unsigned>(n));
        double vmax_a = 0.0, sum_a = 0.0, vmax_s = 0.0, sum_s = 0.0;
        x4(a.arrays(stream), 1e-6, 2e-6, r.b, r.e, vmax_a, sum_a);
        drift_blocks<false>(s.arrays(), 1e-6, 2e-6, r.b, r.e, vmax_s, sum_s);
        INFO("n " << n << " range " << r.b << "-" << r.e << " stream " << stream);
        REQUIRE(a.same(s));  // velocities, positions, angles and every packed record
        REQUIRE(vmax_a == vmax_s);
        REQUIRE(std::isfinite(sum_a));
      }
    }
  }
  const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity()};
  for (std::size_t at : {std::size_t{0}, std::size_t{3}, std::size_t{5}, std::size_t{8}}) {
    for (double v : bad_values) {  // in the four lanes, the two lanes and the scalar tail
      DriftData a(9, 3), s(9, 3);
      a.tq[at] = s.tq[at] = v;
      double vmax_a = 0.0, sum_a = 0.0, vmax_s = 0.0, sum_s = 0.0;
      x4(a.arrays(), 1e-6, 2e-6, 0, 9, vmax_a, sum_a);
      drift_blocks<false>(s.arrays(), 1e-6, 2e-6, 0, 9, vmax_s, sum_s);
      INFO("block " << at << " torque " << v);
      // A spin that is not finite leaves the positions finite: the angle shows it.
      REQUIRE(!std::isfinite(a.an[at]));
      REQUIRE(std::memcmp(&a.an[at], &s.an[at], sizeof(double)) == 0);
      REQUIRE(vmax_a == vmax_s);
    }
    for (double v : bad_values) {
      DriftData a(9, 3);
      a.fy[at] = v;
      double vmax_a = 0.0, sum_a = 0.0;
      x4(a.arrays(), 1e-6, 2e-6, 0, 9, vmax_a, sum_a);
      INFO("block " << at << " force " << v);
      REQUIRE(!std::isfinite(sum_a));
      if (std::isnan(v)) REQUIRE(std::isfinite(vmax_a));  // a NaN speed is not kept
    }
  }
}

TEST_CASE("drift: a force that is not finite shows in the positions' sum on both paths",
          "[loops]") {
  const double bad_values[] = {std::numeric_limits<double>::quiet_NaN(),
                               std::numeric_limits<double>::infinity()};
  for (std::size_t at : {std::size_t{0}, std::size_t{5}, std::size_t{8}}) {  // lanes, lanes, tail
    for (double v : bad_values) {
      DriftData a(9, 3), s(9, 3);
      a.fx[at] = s.fx[at] = v;
      double vmax_a = 0.0, sum_a = 0.0, vmax_s = 0.0, sum_s = 0.0;
      drift_blocks<true>(a.arrays(), 1e-6, 2e-6, 0, 9, vmax_a, sum_a);
      drift_blocks<false>(s.arrays(), 1e-6, 2e-6, 0, 9, vmax_s, sum_s);
      INFO("block " << at << " value " << v);
      REQUIRE(!std::isfinite(sum_a));
      REQUIRE(!std::isfinite(sum_s));
      if (std::isnan(v)) REQUIRE(std::isfinite(vmax_a));  // a NaN speed is not kept
      REQUIRE(vmax_a == vmax_s);
    }
  }
}

TEST_CASE("force gather: two lanes give the scalar loop's bits", "[loops]") {
  const World w;  // only the polygon loops read it
  for (std::size_t n : {0, 1, 2, 3, 8, 37, 1000}) {
    for (double walls : {0.0, 0.05, 0.4, 1.0}) {
      const unsigned seed = 5u + static_cast<unsigned>(n);
      check_gather<true, true>(w, n, seed, walls);
      check_gather<true, false>(w, n, seed, walls);
      check_gather<false, true>(w, n, seed, walls);
      check_gather<false, false>(w, n, seed, walls);
    }
  }
}

TEST_CASE("force gather: four lanes (AVX2) give the scalar loop's bits", "[loops]") {
  if (!gather_blocks_x4_kernel(true, true)) {
    WARN("no AVX2 here: the four-block gather is not compared");
    return;
  }
  const World w;
  for (std::size_t n : {0, 1, 2, 3, 4, 5, 7, 8, 9, 37, 38, 39, 1000}) {
    for (double walls : {0.0, 0.05, 0.4, 1.0}) {
      const unsigned seed = 5u + static_cast<unsigned>(n);
      check_gather<true, true>(w, n, seed, walls, gather_blocks_x4_kernel(true, true));
      check_gather<true, false>(w, n, seed, walls, gather_blocks_x4_kernel(true, false));
      check_gather<false, true>(w, n, seed, walls, gather_blocks_x4_kernel(false, true));
      check_gather<false, false>(w, n, seed, walls, gather_blocks_x4_kernel(false, false));
    }
  }
  // A value that is not finite in the four lanes, the two lanes (a group with a wall contact)
  // and the tail is reported.
  for (std::size_t at : {std::size_t{0}, std::size_t{2}, std::size_t{5}, std::size_t{8}}) {
    for (int part = 0; part < 3; ++part) {
      for (const double walls : {0.0, 0.5}) {
        GatherData a(9, 21, walls);
        (&a.sums[at].fx)[part] = std::numeric_limits<double>::quiet_NaN();
        INFO("block " << at << " part " << part << " walls " << walls);
        REQUIRE(gather_blocks_x4_kernel(true, true)(w, a.arrays(), 0.0, -9.81, 2e-6, 0, 9));
      }
    }
  }
}

TEST_CASE("force gather: a force that is not finite is reported on both paths", "[loops]") {
  const World w;
  for (std::size_t at : {std::size_t{0}, std::size_t{3}, std::size_t{8}}) {
    for (int part = 0; part < 3; ++part) {  // the force's x, y or the torque
      const double walls = at == 3 ? 0.5 : 0.0;
      GatherData a(9, 21, walls), s(9, 21, walls);
      (&a.sums[at].fx)[part] = (&s.sums[at].fx)[part] = std::numeric_limits<double>::quiet_NaN();
      INFO("block " << at << " part " << part << " walls " << walls);
      REQUIRE(gather_blocks<true, false, true, true>(w, a.arrays(), 0.0, -9.81, 2e-6, 0, 9));
      REQUIRE(gather_blocks<true, false, true, false>(w, s.arrays(), 0.0, -9.81, 2e-6, 0, 9));
    }
  }
}

TEST_CASE("kick: two lanes give the scalar loop's bits and report what is not finite", "[loops]") {
  for (std::size_t n : {0, 1, 2, 3, 7, 36, 37, 1001}) {
    for (const Range& r : ranges_of(n)) {
      DriftData a(n, 31u + static_cast<unsigned>(n)), s(n, 31u + static_cast<unsigned>(n));
      const DriftData before = a;
      INFO("n " << n << " range " << r.b << "-" << r.e);
      REQUIRE(!kick_blocks<true>(a.kick_arrays(), 1e-6, r.b, r.e));
      REQUIRE(!kick_blocks<false>(s.kick_arrays(), 1e-6, r.b, r.e));
      REQUIRE(a.same(s));
      for (std::size_t k = 0; k < n; ++k)  // kicked inside the range only
        REQUIRE((a.vx[k] == before.vx[k]) == (k < r.b || k >= r.e));
    }
  }
  for (std::size_t at : {std::size_t{0}, std::size_t{5}, std::size_t{8}}) {  // lanes, lanes, tail
    for (int part = 0; part < 3; ++part) {
      DriftData a(9, 4), s(9, 4);
      double* fa[3] = {a.fx.data(), a.fy.data(), a.tq.data()};
      double* fs[3] = {s.fx.data(), s.fy.data(), s.tq.data()};
      fa[part][at] = fs[part][at] = std::numeric_limits<double>::quiet_NaN();
      INFO("block " << at << " part " << part);
      REQUIRE(kick_blocks<true>(a.kick_arrays(), 1e-6, 0, 9));
      REQUIRE(kick_blocks<false>(s.kick_arrays(), 1e-6, 0, 9));
    }
  }
}

TEST_CASE("kick: four lanes (AVX2) give the scalar loop's bits and report what is not finite",
          "[loops]") {
  const KickRange x4 = kick_blocks_x4_kernel();
  if (!x4) {
    WARN("no AVX2 here: the four-lane kick is not compared");
    return;
  }
  for (std::size_t n : {0, 1, 2, 3, 4, 5, 7, 36, 37, 1001}) {
    for (const Range& r : ranges_of(n)) {
      DriftData a(n, 41u + static_cast<unsigned>(n)), s(n, 41u + static_cast<unsigned>(n));
      INFO("n " << n << " range " << r.b << "-" << r.e);
      REQUIRE(!x4(a.kick_arrays(), 1e-6, r.b, r.e));
      REQUIRE(!kick_blocks<false>(s.kick_arrays(), 1e-6, r.b, r.e));
      REQUIRE(a.same(s));
    }
  }
  for (std::size_t at : {std::size_t{0}, std::size_t{3}, std::size_t{6}, std::size_t{8}}) {
    for (int part = 0; part < 3; ++part) {  // in the four lanes, and in the blocks left over
      DriftData a(9, 4);
      double* fa[3] = {a.fx.data(), a.fy.data(), a.tq.data()};
      fa[part][at] = std::numeric_limits<double>::quiet_NaN();
      INFO("block " << at << " part " << part);
      REQUIRE(x4(a.kick_arrays(), 1e-6, 0, 9));
    }
  }
}

namespace {
// Blocks for the damping loops: forces, velocities (some exactly zero: sign 0), masses and
// inertias (some inertias zero: the viscous torque's guard).
BlockArrays damping_blocks(std::size_t n, unsigned seed) {
  std::mt19937 g(seed);
  BlockArrays B;
  B.resize(n);
  B.fx = draw(g, n, -1.0, 1.0), B.fy = draw(g, n, -1.0, 1.0), B.torque = draw(g, n, -1e-3, 1e-3);
  B.vx = draw(g, n, -3.0, 3.0), B.vy = draw(g, n, -3.0, 3.0), B.spin = draw(g, n, -50.0, 50.0);
  B.mass = draw(g, n, 2e-3, 2e-2), B.inv_inertia = draw(g, n, 1e7, 1e9);
  for (std::size_t k = 0; k < n; ++k) {
    B.inv_mass[k] = 1.0 / B.mass[k];
    if (k % 5 == 1) B.vx[k] = 0.0;
    if (k % 7 == 2) B.vy[k] = 0.0, B.spin[k] = -0.0;
    if (k % 6 == 3) B.inv_inertia[k] = 0.0;
  }
  return B;
}
bool same_forces(const BlockArrays& a, const BlockArrays& b) {
  return same_bits(a.fx, b.fx) && same_bits(a.fy, b.fy) && same_bits(a.torque, b.torque);
}
}  // namespace

TEST_CASE("damping: four lanes (AVX2) give the scalar loops' forces and power, bit for bit",
          "[loops][effects]") {
  const DampRange local = local_damping_x4_kernel(), viscous = viscous_damping_x4_kernel();
  if (!local || !viscous) {
    WARN("no AVX2 here: the four-lane damping loops are not compared");
    return;
  }
  for (std::size_t n : {0, 1, 2, 3, 4, 5, 7, 36, 37, 1001}) {
    for (const Range& r : ranges_of(n)) {
      INFO("n " << n << " range " << r.b << "-" << r.e);
      BlockArrays a = damping_blocks(n, 51u + static_cast<unsigned>(n)), s = a;
      const double pa = local(DampArrays(a), 0.7, 1e-6, r.b, r.e);
      const double ps = local_damping_blocks(DampArrays(s), 0.7, 1e-6, r.b, r.e);
      REQUIRE(std::memcmp(&pa, &ps, sizeof(double)) == 0);
      REQUIRE(same_forces(a, s));
      if (r.e > r.b) REQUIRE(pa > 0.0);  // local damping absorbs power
      BlockArrays va = damping_blocks(n, 61u + static_cast<unsigned>(n)), vs = va;
      const double qa = viscous(DampArrays(va), 5.0, 1e-6, r.b, r.e);
      const double qs = viscous_damping_blocks(DampArrays(vs), 5.0, 1e-6, r.b, r.e);
      REQUIRE(std::memcmp(&qa, &qs, sizeof(double)) == 0);
      REQUIRE(same_forces(va, vs));
    }
  }
  // A force that is not finite reaches the power on both paths.
  BlockArrays a = damping_blocks(9, 7), s = a;
  a.fx[2] = s.fx[2] = std::numeric_limits<double>::quiet_NaN();
  CHECK(std::isnan(local(DampArrays(a), 0.7, 1e-6, 0, 9)));
  CHECK(std::isnan(local_damping_blocks(DampArrays(s), 0.7, 1e-6, 0, 9)));
}

namespace {
// Discs around a fluid's surface (level 0.5): wholly under, cut by it, above; velocities and
// spins random. `poison` puts a NaN height at block 6 (neither under nor above).
struct FluidData {
  std::vector<double> r, x, y, vx, vy, om, fx, fy, tq, diss, work;
  std::vector<std::int32_t> shape;
  FluidData(std::size_t n, unsigned seed, bool poison = false) {
    std::mt19937 g(seed);
    r = draw(g, n, 8e-4, 1.2e-3), x = draw(g, n, 0.0, 1.0), y = draw(g, n, 0.49, 0.51);
    for (std::size_t k = 0; k < n; ++k)
      if (k % 3 == 0) y[k] -= 0.2;  // most groups of four wholly under
    vx = draw(g, n, -1.0, 1.0), vy = draw(g, n, -1.0, 1.0), om = draw(g, n, -50.0, 50.0);
    fx = draw(g, n, -1.0, 1.0), fy = draw(g, n, -1.0, 1.0), tq = draw(g, n, -1e-3, 1e-3);
    diss.assign(n, 0.0), work.assign(n, 0.0), shape.assign(n, -1);
    if (poison && n > 6) y[6] = std::numeric_limits<double>::quiet_NaN();
  }
  FluidArrays arrays() {
    FluidArrays a{};
    a.rad = r.data(), a.x = x.data(), a.y = y.data(), a.vx = vx.data(), a.vy = vy.data();
    a.spin = om.data(), a.shape = shape.data(), a.fx = fx.data(), a.fy = fy.data();
    a.tq = tq.data(), a.diss = diss.data(), a.work = work.data();
    a.g = {0.0, -9.81}, a.vf = {0.3, 0.0}, a.rho = 1000.0, a.level = 0.5;
    a.quad = 0.5 * 1000.0 * 0.47 * 0.01, a.lin = 0.02, a.L = 0.01, a.dt = 1e-6;
    return a;
  }
  bool same(const FluidData& o) const {
    return same_bits(fx, o.fx) && same_bits(fy, o.fy) && same_bits(tq, o.tq) &&
           same_bits(diss, o.diss) && same_bits(work, o.work);
  }
};
}  // namespace

TEST_CASE("pore fluid: four lanes (AVX2) give the scalar loop's bits", "[loops][effects]") {
  const FluidRange x4 = fluid_blocks_x4_kernel();
  if (!x4) {
    WARN("no AVX2 here: the four-lane fluid loop is not compared");
    return;
  }
  int under = 0, cut = 0;
  for (const bool poison : {false, true})
    for (std::size_t n : {0, 1, 2, 3, 4, 5, 7, 36, 37, 1001}) {
      for (const Range& rg : ranges_of(n)) {
        INFO("n " << n << " range " << rg.b << "-" << rg.e << " poison " << poison);
        FluidData a(n, 71u + static_cast<unsigned>(n), poison), s = a;
        x4(a.arrays(), rg.b, rg.e);
        fluid_blocks(s.arrays(), rg.b, rg.e);
        REQUIRE(a.same(s));
        for (std::size_t k = rg.b; k < rg.e; ++k) {
          under += s.y[k] + s.r[k] <= 0.5;
          cut += std::abs(s.y[k] - 0.5) < s.r[k];
        }
      }
    }
  CHECK(under > 1000);  // the lanes' case
  CHECK(cut > 100);     // fluid_block's
}
