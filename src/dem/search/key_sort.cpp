#include "search/key_sort.hpp"

#include <omp.h>

#include <algorithm>

#include "grow.hpp"
#include "parallel.hpp"
#include "search/search.hpp"

namespace dem {

namespace {
constexpr std::size_t kBuckets = std::size_t{1} << kRadixBits;

// a[p], a[q] in order, without a branch (the comparison's outcome is a coin toss).
inline void order(std::uint64_t* a, std::size_t p, std::size_t q) {
  const std::uint64_t x = a[p], y = a[q];
  const bool swap = y < x;
  a[p] = swap ? y : x, a[q] = swap ? x : y;
}
// Sorts a block's partners: 2-4 (most blocks) by sorting networks, more by insertion.
inline void sort_few(std::uint64_t* a, std::size_t len) {
  switch (len) {
    case 0:
    case 1:
      return;
    case 2:
      order(a, 0, 1);
      return;
    case 3:
      order(a, 0, 1), order(a, 1, 2), order(a, 0, 1);
      return;
    case 4:
      order(a, 0, 1), order(a, 2, 3), order(a, 0, 2), order(a, 1, 3), order(a, 1, 2);
      return;
    default:
      for (std::size_t p = 1; p < len; ++p)
        for (std::size_t q = p; q > 0 && a[q - 1] > a[q]; --q) std::swap(a[q - 1], a[q]);
  }
}
}  // namespace

void radix_sort(std::vector<std::uint64_t>& v, std::vector<std::uint64_t>& tmp, int bits, int team,
                std::vector<std::uint32_t>& counts) {
  const std::size_t n = v.size();
  grow_to(tmp, n);
  team = std::max(team, 1);
  grow_to(counts, static_cast<std::size_t>(team) * kBuckets);
  int passes = 0;
  for (int shift = 0; shift < bits; shift += kRadixBits) ++passes;
  constexpr std::uint64_t mask = kBuckets - 1;
  std::uint64_t* const v0 = v.data();
  std::uint64_t* const t0 = tmp.data();
  std::uint32_t* const all = counts.data();
#pragma omp parallel num_threads(team) if (team > 1)
  {
    const auto [t, nt, lo, hi] = thread_share(n);
    std::uint32_t* my = all + t * kBuckets;
    std::uint32_t pos[kBuckets];
    std::uint64_t* src = v0;
    std::uint64_t* dst = t0;
    for (int shift = 0; shift < bits; shift += kRadixBits) {
      std::fill(my, my + kBuckets, 0u);
      for (std::size_t k = lo; k < hi; ++k) ++my[(src[k] >> shift) & mask];
#pragma omp barrier
      // This part's place for each bucket: every part's earlier buckets, then the earlier
      // parts' share of this bucket (stable: the parts keep their order).
      std::uint32_t sum = 0;
      for (std::size_t b = 0; b < kBuckets; ++b)
        for (std::size_t u = 0; u < nt; ++u) {
          if (u == t) pos[b] = sum;
          sum += all[u * kBuckets + b];
        }
      for (std::size_t k = lo; k < hi; ++k) dst[pos[(src[k] >> shift) & mask]++] = src[k];
#pragma omp barrier
      std::swap(src, dst);
    }
  }
  if (passes % 2) v.swap(tmp);
}

void sort_by_first_block(const std::vector<KeySpan>& parts, std::size_t n_blocks, int team,
                         const std::size_t* cut, std::vector<std::uint32_t>& start,
                         std::vector<std::uint32_t>& cursors, std::vector<std::uint64_t>& sorted) {
  std::size_t m = 0;
  for (const KeySpan& s : parts) m += s.size;
  if (m < 4096) {
    sorted.clear();
    for (const KeySpan& s : parts) sorted.insert(sorted.end(), s.keys, s.keys + s.size);
    std::sort(sorted.begin(), sorted.end());
    return;
  }
  const std::size_t n = n_blocks;
  grow_to(sorted, m);
  grow_to(start, n + 1);
  grow_to(cursors, n);
  team = std::max(team, 1);
  const std::size_t ranges = static_cast<std::size_t>(team);
  auto range_begin = [&](std::size_t q) { return cut ? cut[q] : n * q / ranges; };
  std::vector<std::size_t> range_total(ranges, 0);
  std::uint64_t* const out = sorted.data();
  std::uint32_t* const cur = cursors.data();
  std::uint32_t* const first = start.data();
  // Each range of first blocks (one a thread, or several if the team is smaller) is counted,
  // placed and sorted by one thread: it reads every part but takes only its blocks' pairs, so no
  // two threads write to the same cache lines (bar the ranges' ends) and each sorts the pairs it
  // wrote itself.
#pragma omp parallel num_threads(team) if (team > 1)
  {
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
    for (std::size_t q = t; q < ranges; q += nt) {
      const std::size_t b0 = range_begin(q), width = range_begin(q + 1) - b0;
      std::fill(first + b0, first + b0 + width, 0u);
      for (const KeySpan& s : parts)
        for (std::size_t k = 0; k < s.size; ++k) {
          const std::size_t i = key_hi(s.keys[k]);
          if (i - b0 < width) ++first[i];  // unsigned: i in [b0, b0 + width)
        }
      std::size_t total = 0;
      for (std::size_t b = b0; b < b0 + width; ++b) total += first[b];
      range_total[q] = total;
    }
#pragma omp barrier
    for (std::size_t q = t; q < ranges; q += nt) {
      const std::size_t b0 = range_begin(q), b1 = range_begin(q + 1), width = b1 - b0;
      std::size_t run = 0;
      for (std::size_t u = 0; u < q; ++u) run += range_total[u];
      for (std::size_t b = b0; b < b1; ++b) {
        const std::uint32_t c = first[b];
        first[b] = cur[b] = static_cast<std::uint32_t>(run);
        run += c;
      }
      if (q + 1 == ranges) first[n] = static_cast<std::uint32_t>(m);
      for (const KeySpan& s : parts)
        for (std::size_t k = 0; k < s.size; ++k) {
          const std::uint64_t key = s.keys[k];
          const std::size_t i = key_hi(key);
          if (i - b0 < width) out[cur[i]++] = key;
        }
    }
#pragma omp barrier
    // Each block's few partners (first[b1] is the next range's: after the barrier).
    for (std::size_t q = t; q < ranges; q += nt)
      for (std::size_t b = range_begin(q); b < range_begin(q + 1); ++b)
        sort_few(out + first[b], first[b + 1] - first[b]);
  }
}

}  // namespace dem
