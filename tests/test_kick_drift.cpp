// The deferred kick (integrate/kick_drift.hpp): a run whose steps leave their closing kick to the
// next step's drift, which gathers, kicks and moves the blocks in one pass, must give the bits of
// the same steps taken one at a time (each closing with its own gather and kick), on 1 and 2
// threads, across the energy checks, and stop an unstable run at the same step, block and value.
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "helpers.hpp"
#include "simd.hpp"
#include "world.hpp"

using namespace dem;

namespace {
// Discs dropped into a box with gravity and friction: the bottom row and the sides touch the
// walls (the pass's two-lane groups), the rest only each other (its four-lane groups).
// `rows` 60 x 160 discs is above the sizes where the per-block loops run on two threads.
Scene box_of_discs(int rows, int cols) {
  Scene s;
  s.add_material(test::material(2500, 1e5, 0.5, 0.5));
  test::disc_rows_in_box(s, rows, cols, 11);
  return s;
}

struct Outcome {
  std::uint64_t hash = 0, searches = 0, last_good = 0;
  double dissipated = 0.0, kinetic = 0.0;
  std::uint64_t deferred = 0;
  int contacts = 0, team = 0;
};
Outcome outcome(const Simulation& sim) {
  const Energy e = sim.energy();
  return {sim.state_hash(),
          sim.searches(),
          sim.last_good().steps,
          e.dissipated,
          e.kinetic,
          sim.world().deferred_kicks,
          sim.contact_count(),
          sim.world().contact_team};
}
void check_same(const Outcome& a, const Outcome& b) {
  CHECK(a.hash == b.hash);
  CHECK(a.searches == b.searches);
  CHECK(a.last_good == b.last_good);
  CHECK(a.dissipated == b.dissipated);  // bitwise: exact comparisons on purpose
  CHECK(a.kinetic == b.kinetic);
  CHECK(a.contacts == b.contacts);
}
}  // namespace

TEST_CASE("a run that leaves its kicks to the next drift gives the bits of its steps one by one",
          "[integration]") {
  const bool lanes = simd_lanes() >= 4;  // the pass is four-lane only (kick_drift.hpp)
  for (const int threads : {1, 2}) {
    for (const int guard : {0, 7}) {  // guard 7: an energy check (and a snapshot) inside the run
      DYNAMIC_SECTION(threads << " threads, energy check every " << guard) {
        SimulationOptions o;
        o.threads = threads;
        o.guard_every = guard;
        o.defer_kick_blocks = 0;  // 1,600 discs, in cache: deferred all the same
        const Scene s = box_of_discs(20, 80);
        Simulation one(s, o), whole(s, o), pieces(s, o);
        for (int k = 0; k < 300; ++k) one.step();
        whole.run(300);
        pieces.run(120), pieces.run(1), pieces.run(179);
        const Outcome a = outcome(one), b = outcome(whole), c = outcome(pieces);
        check_same(a, b);
        check_same(a, c);
        CHECK(a.deferred == 0);  // step() never defers
        if (lanes) {
          // Every step of a run but its last and those that close on an energy check: steps
          // s0 + 1 .. s0 + n - 1 of a run of n from step s0, less the multiples of `guard`.
          auto deferred = [&](std::uint64_t s0, std::uint64_t n) {
            std::uint64_t d = 0;
            for (std::uint64_t m = s0 + 1; m < s0 + n; ++m) d += guard == 0 || m % guard != 0;
            return d;
          };
          CHECK(b.deferred == deferred(0, 300));
          CHECK(c.deferred == deferred(0, 120) + deferred(121, 179));
          CHECK(b.deferred > 200);
        }
        CHECK(a.contacts > 1000);  // the discs are in contact: forces reach the kicks
      }
    }
  }
  omp_set_num_threads(1);
}

TEST_CASE(
    "the deferred kick with moving and timed walls, a domain that removes blocks, and a "
    "callback that reads some steps",
    "[integration]") {
  // The box's discs under a lid coming down, beside a wall removed on time, in a domain that
  // cuts the pile: the discs beyond the cut go at the first step, and those that slump across it
  // after, in steps that left their kick (the domain's stage does it first).
  Scene s = box_of_discs(20, 80);
  WallSpec lid;
  lid.points = {{0.0, 0.036}, {0.2, 0.036}};
  lid.velocity = {0.0, -0.1};
  s.add_wall(lid);
  WallSpec timed;
  timed.points = {{0.0, 0.3}, {0.2, 0.3}};
  timed.remove_at = 0.004;
  s.add_wall(timed);
  s.settings.domain = Box{{-1.0, -1.0}, {0.1, 1.0}};
  SimulationOptions o;
  o.defer_kick_blocks = 0;
  Simulation one(s, o), whole(s, o), read(s, o);
  std::vector<double> e_one, e_read;
  for (int k = 0; k < 300; ++k) {
    one.step();
    if (one.steps() % 25 == 0) e_one.push_back(one.energy().total());
  }
  whole.run(300);
  read.run(
      300,
      [&] {
        if (read.steps() % 25 == 0) e_read.push_back(read.energy().total());
        return true;
      },
      [](std::uint64_t step) { return step % 25 == 0; });
  const Outcome a = outcome(one), b = outcome(whole), c = outcome(read);
  check_same(a, b);
  check_same(a, c);
  CHECK(e_read == e_one);  // bitwise, at the steps the callback reads
  CHECK(e_one.size() == 12);
  CHECK(one.blocks().size() == whole.blocks().size());
  CHECK(one.blocks().size() < 1600);  // the cut removed some
  CHECK(one.blocks().size() > 800);
  CHECK(whole.energy().removed == one.energy().removed);
  CHECK(!whole.wall_alive(2));  // the timed wall went
  if (simd_lanes() >= 4) {
    CHECK(b.deferred > 250);
    CHECK(c.deferred > 250);
    CHECK(c.deferred < b.deferred);        // not the steps the callback reads
    CHECK(whole.world().early_kicks > 0);  // blocks left in steps that had left their kick
  }
}

TEST_CASE("a run that its callback stops at a step it did not read ends with the state whole",
          "[integration]") {
  // The callback reads nothing (looks: never) and stops the run after step 137, which left its
  // kick: the run must do that kick before it returns (the GUI's cancel, a script's cap).
  SimulationOptions o;
  o.defer_kick_blocks = 0;
  const Scene s = box_of_discs(20, 80);
  Simulation one(s, o), stopped(s, o);
  for (int k = 0; k < 137; ++k) one.step();
  const std::uint64_t made = stopped.run(
      300, [&] { return stopped.steps() < 137; }, [](std::uint64_t) { return false; });
  CHECK(made == 137);
  CHECK(!stopped.world().kick_pending);
  check_same(outcome(one), outcome(stopped));
  if (simd_lanes() >= 4) {
    CHECK(stopped.world().deferred_kicks == 136 - 136 / 200);
    CHECK(stopped.world().early_kicks == 1);  // the last step's, done as the run stopped
  }
  // And a callback that throws: the same.
  Simulation thrown(s, o);
  CHECK_THROWS_AS(thrown.run(
                      300,
                      [&]() -> bool {
                        if (thrown.steps() == 137) throw std::runtime_error("stop");
                        return true;
                      },
                      [](std::uint64_t) { return false; }),
                  std::runtime_error);
  CHECK(!thrown.world().kick_pending);
  check_same(outcome(one), outcome(thrown));
}

TEST_CASE("the deferred kick on two threads where the per-block loops really split the blocks",
          "[integration]") {
  SimulationOptions o2;
  o2.threads = 2;
  const Scene s = box_of_discs(60, 160);         // 9,600 discs
  Simulation one(s), two(s, o2), by_default(s);  // two: 2 threads, by_default: one
  for (int k = 0; k < 120; ++k) one.step();
  two.run(120);
  by_default.run(120);
  const Outcome a = outcome(one), b = outcome(two), c = outcome(by_default);
  REQUIRE(b.team == 2);
  check_same(a, b);
  check_same(a, c);
  if (simd_lanes() >= 4) CHECK(b.deferred == 119);
  if (simd_lanes() >= 4) CHECK(c.deferred == 119);  // above kDeferKickBlocks (4,096)
  // Below it, a run kicks in the force stage (in cache, the two passes are as fast).
  Simulation small(box_of_discs(20, 80));
  small.run(50);
  CHECK(small.world().deferred_kicks == 0);
  CHECK(small.blocks().size() < kDeferKickBlocks);
  omp_set_num_threads(1);
}

namespace {
// The disc on a floor with friction whose inverse inertia is made NaN after 50 steps: the drift
// turns its spin into NaN, its floor contact's tangential force follows, and so does its spin at
// the kick, which a run leaves to the next drift. What the run's stop says, and what it leaves.
struct Stop {
  std::uint64_t step = 0, steps_after = 0;
  int block = -1;
  std::string reason;
  bool finite_after = false, pending_after = true;
  std::uint64_t deferred = 0;
};
Stop stop_of(bool whole) {
  Scene s;
  s.add_material(test::material(2500, 1e5, 0.5, 0.5));
  test::segment(s, {-1, 0}, {1, 0});
  test::disc(s, 0.3, 0.01, 0.01);
  test::disc(s, 0.0, 0.0099, 0.01);
  SimulationOptions o;
  o.defer_kick_blocks = 0;
  Simulation sim(s, o);
  sim.run(50);
  sim.world().s.blocks.inv_inertia[1] = std::numeric_limits<double>::quiet_NaN();
  const std::uint64_t deferred0 = sim.world().deferred_kicks;
  Stop out;
  try {
    if (whole)
      sim.run(10);
    else
      for (int k = 0; k < 10; ++k) sim.step();
  } catch (const UnstableError& err) {
    out.step = err.step, out.block = err.block, out.reason = err.reason;
  }
  out.steps_after = sim.steps();
  out.finite_after = std::isfinite(sim.blocks().spin[1]) && std::isfinite(sim.blocks().vx[1]);
  out.pending_after = sim.world().kick_pending;
  out.deferred = sim.world().deferred_kicks - deferred0;
  return out;
}
}  // namespace

TEST_CASE("a kick that goes non-finite in a deferred pass stops the run as the kick would",
          "[integration][stability]") {
  const Stop one = stop_of(false), whole = stop_of(true);
  CHECK(one.step == 51);  // the step whose kick it was (the drift's check sees only positions)
  CHECK(one.block == 1);
  CHECK(one.reason.find("is not finite") != std::string::npos);
  CHECK(whole.step == one.step);
  CHECK(whole.block == one.block);
  CHECK(whole.reason == one.reason);
  CHECK(whole.steps_after == one.steps_after);  // the last good state is back: step 0
  CHECK(one.steps_after == 0);
  CHECK(whole.finite_after);
  CHECK(!whole.pending_after);
  if (simd_lanes() >= 4) CHECK(whole.deferred == 1);  // the failing kick was the deferred one
}
