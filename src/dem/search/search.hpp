// Contact search: which blocks (and wall pieces) are near enough to be tested every step.
// Rationale: the search produces candidate pairs whose surfaces are closer than the search
// margin; the contact stage then tests only those until some block has moved more than half
// the margin. Three interchangeable methods give the *same* sorted candidate set: Munjiza's
// NBS (the default, O(N) time and memory), the full cell grid (memory grows with the domain's
// area) and all pairs (N^2, the reference). Tests compare them pair for pair.
#pragma once
#include <algorithm>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "model/scene.hpp"
#include "model/wall_pieces.hpp"

namespace dem {

struct SearchInput {
  const double* x = nullptr;  // m
  const double* y = nullptr;
  const double* r = nullptr;  // m, (bounding) radius
  std::size_t n = 0;
  double margin = 0.0;  // m, pairs closer than this (surface to surface) are candidates
  double r_max = 0.0;   // m, largest radius
  const WallPieces* walls = nullptr;
  // The threads' ranges of blocks (parts + 1 block indices: the contact stage's cut,
  // block_ranges.hpp), or none. The per-block passes of a search on that many threads follow it,
  // so each thread reads and writes mostly the blocks its core moved and will compute contacts
  // for; otherwise (or on another number of threads) they split the blocks evenly.
  const std::size_t* cut = nullptr;
  int parts = 0;
};

struct Candidates {
  std::vector<std::uint64_t> block_pairs;  // (i << 32 | j), i < j, ascending
  std::vector<std::uint64_t> wall_pairs;   // (block << 32 | piece), ascending
  // A search's scratch about as long as block_pairs (NBS collects the pairs in it before
  // sorting them), kept with the pairs so that its storage is reused from search to search.
  std::vector<std::uint64_t> scratch;
  void clear() { block_pairs.clear(), wall_pairs.clear(); }
};

inline std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  return (static_cast<std::uint64_t>(a) << 32) | b;
}
inline std::uint32_t key_hi(std::uint64_t k) {
  return static_cast<std::uint32_t>(k >> 32);
}
inline std::uint32_t key_lo(std::uint64_t k) {
  return static_cast<std::uint32_t>(k);
}
// [first, last): the keys (sorted) whose first block lies in [b0, b1).
inline std::pair<std::size_t, std::size_t> first_block_slice(const std::vector<std::uint64_t>& keys,
                                                             std::uint32_t b0, std::uint32_t b1) {
  const auto first = std::lower_bound(keys.begin(), keys.end(), pair_key(b0, 0));
  const auto last = std::lower_bound(first, keys.end(), pair_key(b1, 0));
  return {static_cast<std::size_t>(first - keys.begin()),
          static_cast<std::size_t>(last - keys.begin())};
}

class Search {
 public:
  virtual ~Search() = default;
  virtual void find(const SearchInput& in, Candidates& out) = 0;
  virtual std::size_t memory_bytes() const = 0;  // working memory held between searches
  virtual const char* name() const = 0;
};

std::unique_ptr<Search> make_search(SearchMethod m);

// Exact candidate tests shared by all methods.
inline bool near_pair(const SearchInput& in, std::size_t a, std::size_t b) {
  const double dx = in.x[b] - in.x[a], dy = in.y[b] - in.y[a];
  const double reach = in.r[a] + in.r[b] + in.margin;
  return dx * dx + dy * dy < reach * reach;
}
bool near_piece(const SearchInput& in, std::size_t a, const WallPiece& p);

}  // namespace dem
