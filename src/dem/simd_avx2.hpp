// Where the four-lane (AVX2) loops are built: x86-64 with GCC or Clang. Each is compiled for AVX2
// by a function attribute (SAND_AVX2) rather than a file-wide -mavx2: a file-wide flag would also
// compile the inline functions its file includes for AVX2, and the linker may keep those copies
// for the whole program. They run only where the processor and the system report AVX2
// (simd.hpp); the build stays generic x86-64.
#pragma once
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define SAND_X4 1
#define SAND_AVX2 __attribute__((target("avx2")))
namespace dem {
SAND_AVX2 inline __m256d blend4(__m256d mask, __m256d a, __m256d b) {  // mask ? a : b, by lane
  return _mm256_blendv_pd(b, a, mask);
}
}  // namespace dem
#endif
