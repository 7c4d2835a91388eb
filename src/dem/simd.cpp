// simd.hpp: the processor check and the SAND_SIMD override, in one place.
#include "simd.hpp"

#include <cstdlib>
#include <cstring>

#include "simd_avx2.hpp"

namespace dem {

bool avx2_available() {
#if defined(SAND_X4)
  return __builtin_cpu_supports("avx2");
#else
  return false;
#endif
}

int simd_lanes() {
  int widest = 1;
#if defined(__SSE2__)
  widest = 2;
#endif
  if (avx2_available()) widest = 4;
  if (const char* env = std::getenv("SAND_SIMD")) {
    if (std::strcmp(env, "scalar") == 0) return 1;
    if (std::strcmp(env, "sse2") == 0) return widest < 2 ? widest : 2;
  }
  return widest;
}

}  // namespace dem
