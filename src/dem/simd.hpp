// Which loop width the engine uses: the one policy behind every loop that comes in several widths
// (the disc pair kernel, the drift and the force gather: four lanes with AVX2, two with SSE2).
// Each *_x4_kernel() getter says only whether its four-lane loop was built and this processor
// runs it; the stages pick by simd_lanes() when the pipeline is built. Every width gives the
// same bits (tests/test_pair_kernel.cpp, test_block_loops.cpp, test_determinism.cpp).
#pragma once

namespace dem {

// True when the four-lane (AVX2) loops were built (simd_avx2.hpp) and the processor and the
// system report AVX2.
bool avx2_available();

// The widest loops to use: 4 (AVX2 available), 2 (SSE2, every x86-64) or 1. SAND_SIMD in the
// environment can lower it, never raise it: `sse2` puts every loop on two lanes, `scalar` the
// disc pair kernel on its scalar loop (the per-block loops stay on two lanes).
int simd_lanes();

}  // namespace dem
