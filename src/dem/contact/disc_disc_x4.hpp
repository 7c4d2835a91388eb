// Disc-disc contacts four pairs at a time (AVX2), picked at run time where the processor has it;
// the same arithmetic as disc_disc_x2.hpp and disc_disc.hpp, so the same bits.
// Rationale: in a dense pile that fits the caches the pair loop is limited by how many
// instructions it issues (disc_disc_x2.hpp); AVX2 does four pairs' arithmetic per instruction.
// The build stays portable: only this kernel (disc_disc_x4.cpp) is compiled for AVX2, through a
// function attribute rather than a file-wide -mavx2 (a file-wide flag would also compile the
// inline functions it includes for AVX2, and the linker may keep those copies for the whole
// program), and it is used only when the processor and the system report AVX2.
// SAND_SIMD=sse2 (or scalar) in the environment picks the narrower kernels, to compare.
#pragma once
#include <cstddef>

namespace dem {

struct HotBlock;
struct BlockPairs;
struct PairTable;
struct PairScatter;
struct KernelEnergy;

using PairRange = void (*)(const HotBlock* hot, BlockPairs& pairs, const PairTable& table,
                           double dt, std::size_t begin, std::size_t end, const PairScatter& out,
                           KernelEnergy& e);

// The four-lane kernel for one material, or nullptr where this processor lacks AVX2.
PairRange disc_disc_x4_kernel(bool dashpot, bool friction);

// The widest pair kernel to use: 4 (AVX2, when available), 2 (SSE2) or 1 (scalar); the
// environment's SAND_SIMD (avx2, sse2, scalar) can lower it, never raise it.
int pair_lanes();

}  // namespace dem
