// The contact stage's cut (contact/contact_stage.hpp: cut_work): each thread's range of block
// chunks takes about the same work, the per-block loops' ranges (w.block_cut) follow it, and
// last step's cut stays while it is within kCutSlack of the best, so that noise in the measured
// chunk times does not move blocks between the cores' caches every step. The results never
// depend on the cut (test_determinism); this is about where the work goes.
#include <catch2/catch.hpp>
#include <vector>

#include "contact/contact_stage.hpp"
#include "contact/pair_scatter.hpp"
#include "world.hpp"

using namespace dem;

namespace {
// A world of `cb` full block chunks with 100 disc pairs each and no wall contacts.
void make_chunks(World& w, std::size_t cb) {
  w.s.blocks.resize(cb * kBlockChunk);
  w.pair_chunk.resize(cb + 1);
  for (std::size_t c = 0; c <= cb; ++c) w.pair_chunk[c] = 100 * c;
}
}  // namespace

TEST_CASE("the contact stage's cut balances the chunks and holds still within its slack",
          "[threads]") {
  World w;
  const std::size_t cb = 10, n = cb * kBlockChunk;
  make_chunks(w, cb);
  // Before any timing: by the pair counts, equal here, so the middle chunk edge.
  cut_work(w, cb, 2);
  CHECK(w.chunk_cut == std::vector<std::size_t>{0, 5, cb});
  CHECK(w.block_cut == std::vector<std::size_t>{0, 5 * kBlockChunk, n});
  CHECK(w.wall_cut == std::vector<std::size_t>{0, 0, 0});  // no wall contacts
  // Three ranges: the edges nearest a third and two thirds of the work.
  cut_work(w, cb, 3);
  CHECK(w.chunk_cut == std::vector<std::size_t>{0, 3, 7, cb});

  // Timed: chunks 0-3 cost 1, chunk 4 costs 1, chunks 5-9 cost y in all. The best edge is 4
  // (half the work, (8 + y) / 2, lies nearer 4 than 5 for y < 4); the cut at 5 leaves its longest
  // range at 5 against max(4, 1 + y) at 4.
  auto costs = [&](double y) {
    w.chunk_cost.assign(cb, 1.0);
    for (std::size_t c = 5; c < cb; ++c) w.chunk_cost[c] = y / 5.0;
  };
  SECTION("within the slack the last cut stays") {
    cut_work(w, cb, 2);  // the last cut: 5
    costs(3.95);         // longest 5 at edge 5 against 4.95 at edge 4: 1.0 % longer
    cut_work(w, cb, 2);
    CHECK(w.chunk_cut == std::vector<std::size_t>{0, 5, cb});
    CHECK(w.block_cut[1] == 5 * kBlockChunk);
  }
  SECTION("beyond the slack the cut moves to the best edge") {
    cut_work(w, cb, 2);
    costs(3.5);  // longest 5 at edge 5 against 4.5 at edge 4: 11 % longer
    cut_work(w, cb, 2);
    CHECK(w.chunk_cut == std::vector<std::size_t>{0, 4, cb});
    CHECK(w.block_cut[1] == 4 * kBlockChunk);
  }
  SECTION("a different thread count cuts afresh") {
    costs(3.95);
    cut_work(w, cb, 3);
    cut_work(w, cb, 2);  // the last cut had three ranges: no slack, the best edge
    CHECK(w.chunk_cut == std::vector<std::size_t>{0, 4, cb});
  }
}

TEST_CASE("a chunk's smoothed time moves a quarter of the way, a spike counting as twice it",
          "[threads]") {
  CHECK(smoothed_chunk_cost(-1.0, 3e-5) == 3e-5);  // the first time: taken as it is
  CHECK(smoothed_chunk_cost(4e-5, 2e-5) == Approx(3.5e-5));
  CHECK(smoothed_chunk_cost(4e-5, 8e-5) == Approx(5e-5));         // twice the cost: counted fully
  CHECK(smoothed_chunk_cost(4e-5, 4e-3) == Approx(5e-5));         // a hundred times: as twice
  CHECK(smoothed_chunk_cost(4e-5, 1e-9) == Approx(3.000025e-5));  // no floor on the way down
}
