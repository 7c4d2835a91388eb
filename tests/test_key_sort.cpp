// The search's sorts (search/key_sort.hpp) give exactly what std::sort gives, on one thread or
// several, with the keys in one part or several, odd and even numbers of radix passes, and
// below and above the sizes where they change method.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <random>

#include "search/key_sort.hpp"
#include "search/search.hpp"

using namespace dem;

namespace {
std::vector<std::uint64_t> random_keys(unsigned seed, std::size_t n, int bits) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint64_t> v(n);
  // Few distinct high parts (many keys per bucket in the upper passes) and random low bits.
  for (std::uint64_t& k : v) {
    const std::uint64_t high = rng() % 977, low = rng() >> (64 - (bits - 10));
    k = high << (bits - 10) | low;
  }
  return v;
}

// Unique (i, j) pair keys, i < j < n_blocks, each block with a few partners, in no order.
std::vector<std::uint64_t> random_pairs(unsigned seed, std::size_t n_blocks, std::size_t per) {
  std::mt19937_64 rng(seed);
  std::vector<std::uint64_t> v;
  for (std::size_t i = 0; i + 1 < n_blocks; ++i)
    for (std::size_t q = 0, count = rng() % (2 * per + 1); q < count; ++q) {
      const std::size_t j = i + 1 + rng() % std::min<std::size_t>(n_blocks - i - 1, 400);
      v.push_back(pair_key(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j)));
    }
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::shuffle(v.begin(), v.end(), rng);
  return v;
}
}  // namespace

TEST_CASE("the radix sort equals std::sort on any number of threads", "[search]") {
  for (const std::size_t n : {std::size_t{5000}, kParallelRadix + 12345}) {
    for (const int bits : {33, 44}) {  // 3 passes (odd: the result comes back by a swap) and 4
      INFO("n " << n << ", bits " << bits);
      const std::vector<std::uint64_t> keys = random_keys(17 + bits, n, bits);
      std::vector<std::uint64_t> expect = keys;
      std::sort(expect.begin(), expect.end());
      for (const int team : {1, 2, 3}) {
        INFO("threads " << team);
        std::vector<std::uint64_t> v = keys, tmp;
        std::vector<std::uint32_t> counts;
        radix_sort(v, tmp, bits, team, counts);
        CHECK(v == expect);
      }
    }
  }
  omp_set_num_threads(1);
}

TEST_CASE("the pair sort by first block equals std::sort, in parts, on any number of threads",
          "[search]") {
  const std::size_t n_blocks = 30000;
  const std::vector<std::uint64_t> keys = random_pairs(5, n_blocks, 3);
  REQUIRE(keys.size() > 50000);
  std::vector<std::uint64_t> expect = keys;
  std::sort(expect.begin(), expect.end());
  for (const std::size_t nparts : {1, 2, 3}) {
    std::vector<KeySpan> parts;
    for (std::size_t p = 0; p < nparts; ++p) {  // uneven parts, as the walk's threads write them
      const std::size_t b = keys.size() * p * p / (nparts * nparts);
      const std::size_t e = keys.size() * (p + 1) * (p + 1) / (nparts * nparts);
      parts.push_back({keys.data() + b, e - b});
    }
    for (const int team : {1, 2, 3}) {
      // Even ranges of first blocks, and uneven ones (the contact stage's cut), one empty.
      std::vector<std::size_t> uneven = {0};
      for (int q = 1; q < team; ++q) uneven.push_back(n_blocks * (q == 1 ? 1 : 5) / 7);
      if (team == 3) uneven.back() = uneven[1];  // the second range empty
      uneven.push_back(n_blocks);
      for (const std::size_t* cut : {static_cast<const std::size_t*>(nullptr),
                                     static_cast<const std::size_t*>(uneven.data())}) {
        INFO(nparts << " parts, threads " << team << (cut ? ", uneven ranges" : ""));
        std::vector<std::uint32_t> start, cursors;
        std::vector<std::uint64_t> sorted;
        sort_by_first_block(parts, n_blocks, team, cut, start, cursors, sorted);
        CHECK(sorted == expect);
        // Again into the same scratch (kept from search to search), from a smaller list.
        std::vector<KeySpan> half = parts;
        half.back().size /= 2;
        std::vector<std::uint64_t> want;
        for (const KeySpan& s : half) want.insert(want.end(), s.keys, s.keys + s.size);
        std::sort(want.begin(), want.end());
        sort_by_first_block(half, n_blocks, team, cut, start, cursors, sorted);
        CHECK(sorted == want);
      }
    }
  }
  // Few pairs (a comparison sort).
  std::vector<KeySpan> few = {{keys.data(), 1000}, {keys.data() + 5000, 700}};
  std::vector<std::uint64_t> want(keys.begin(), keys.begin() + 1000);
  want.insert(want.end(), keys.begin() + 5000, keys.begin() + 5700);
  std::sort(want.begin(), want.end());
  std::vector<std::uint32_t> start, cursors;
  std::vector<std::uint64_t> sorted;
  sort_by_first_block(few, n_blocks, 2, nullptr, start, cursors, sorted);
  CHECK(sorted == want);
  omp_set_num_threads(1);
}
