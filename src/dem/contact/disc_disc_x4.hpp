// Disc-disc contacts four pairs at a time (AVX2), picked at run time where the processor has it
// (simd.hpp); the same arithmetic as disc_disc_x2.hpp and disc_disc.hpp, so the same bits: for
// one material or a table of them, with or without rolling resistance and cohesion.
// Rationale: in a dense pile that fits the caches the pair loop is limited by how many
// instructions it issues (disc_disc_x2.hpp); AVX2 does four pairs' arithmetic per instruction.
// Only this kernel is compiled for AVX2, by a function attribute (simd_avx2.hpp).
#pragma once
#include <cstddef>

namespace dem {

struct BlockArrays;
struct HotBlock;
struct BlockPairs;
struct PairTable;
struct PairScatter;
struct KernelEnergy;

// B: the blocks (their materials read by the kernel for several materials, masses and inertias
// by the rolling kernel with a rolling dashpot).
using PairRange = void (*)(const HotBlock* hot, const BlockArrays& B, BlockPairs& pairs,
                           const PairTable& table, double dt, std::size_t begin, std::size_t end,
                           const PairScatter& out, KernelEnergy& e);

// The four-lane kernel, or nullptr where this processor lacks AVX2 (simd.hpp: avx2_available;
// the contact stage picks by simd_lanes). `one`: every disc of one material (pair_params.hpp:
// disc_material), its parameters hoisted; else each pair's from the table. `rolling`: with
// rolling resistance (contact/rolling.hpp; the scalar kernel's arithmetic, lane by lane);
// `cohesion`: with bonds (contact/cohesion.hpp).
PairRange disc_disc_x4_kernel(bool dashpot, bool friction, bool one, bool rolling = false,
                              bool cohesion = false);

}  // namespace dem
