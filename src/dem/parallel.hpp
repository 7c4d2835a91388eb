// When a loop is worth splitting across threads.
// Rationale: a parallel region costs a fork and a barrier, and OpenMP threads spin while they
// wait; on a loaded machine that spinning can cost more than small loops themselves. Loops run
// in parallel only above these sizes. Results do not depend on it (fixed chunks, fixed order).
#pragma once
#include <omp.h>

#include <cstddef>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace dem {
inline constexpr std::ptrdiff_t kParallelBlocks = 16384;  // per-block loops
inline constexpr std::ptrdiff_t kParallelPairs = 16384;   // contact loops (pairs + wall contacts)

// Inside a parallel region: this thread's number t, the team's size nt, and its share [lo, hi)
// of n items (contiguous, in thread order).
struct ThreadShare {
  std::size_t t, nt, lo, hi;
};
inline ThreadShare thread_share(std::size_t n) {
  const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
  const std::size_t nt = static_cast<std::size_t>(omp_get_num_threads());
  return {t, nt, n * t / nt, n * (t + 1) / nt};
}

// Inside a wait loop: tells the core that it spins (on x86, PAUSE: less power, and the loop's
// exit is not mispredicted as a memory-order violation).
inline void spin_pause() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#endif
}
}  // namespace dem
