// ReorderStage: every `reorder_every` steps, sorts the blocks along a Hilbert curve of their
// cells (Settings::reorder_every; in the pipeline only when it is > 0).
// Rationale: cache locality of the pair loop and the force gather. Blocks move and mix, and a
// scene may list them in any order, so after a while a contact's two blocks sit far apart in
// memory and every partner access misses the cache. Sorting by a space-filling curve of the
// search cells (hilbert.hpp) puts partners near each other in memory again, whatever the
// domain's shape. Everything indexed by block index moves with the blocks: the block arrays
// (the shape index included; the shapes stay where they are), and the contact lists with their
// history, remapped and re-sorted by key (the search merges sorted key lists). A pair whose i
// and j swap has its oriented quantities turned round (a polygon pair's force on j, torques on
// i and j, rolling or rocking moment on i, normal from i to j); the tangential spring is a scalar
// along t = perp(n), and its sign does not change (swapping i and j turns both n and the relative
// velocity round, so the tangential slip rate is the same). The stage forces a search in the
// same step, so the incidence lists (and with them the summation order of the forces, by
// partner index) follow the new order: results change only at the rounding level. (Disc pairs
// carry no force record: they add into the block sums each step, contact/pair_scatter.hpp.)
// The schedule is the first step and every step with steps % reorder_every == 0, so a restart
// reproduces it bit for bit.
#pragma once
#include <cstdint>
#include <vector>

#include "stage.hpp"

namespace dem {

struct BlockArrays;
struct State;

class ReorderStage final : public Stage {
 public:
  explicit ReorderStage(int every) : every_(static_cast<std::uint64_t>(every)) {}
  const char* name() const override { return "reorder"; }
  const char* category() const override { return "search"; }
  void run(World& w) override;

 private:
  std::uint64_t every_;
};

// The blocks' order along a Hilbert curve over square cells of side `cell` (m) spanning their
// bounding box: order[new index] = old index; ties (blocks in one cell) keep their current
// order, so the result is fully deterministic.
std::vector<std::int32_t> spatial_order(const BlockArrays& B, double cell);

// Moves block order[k] to index k, and remaps the contact lists to match (see above). Returns
// false, and changes nothing, when `order` is the identity.
bool apply_block_order(State& s, const std::vector<std::int32_t>& order);

// Both, with the search's cell (2 r_max + margin); forces a search when the order changed.
bool reorder_blocks(World& w);

}  // namespace dem
