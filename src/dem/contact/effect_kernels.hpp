// The disc kernels with rolling resistance and/or cohesion (contact/rolling.hpp,
// contact/cohesion.hpp), picked once when the pipeline is built, only for a scene whose
// materials ask for them. A scene without either never instantiates or runs this code. The disc
// pairs go four at a time where the processor has AVX2 (disc_disc_x4.hpp), else scalar.
#pragma once
#include <cstddef>

namespace dem {

struct World;
struct KernelEnergy;

using ContactKernel = void (*)(World&, std::size_t, std::size_t, KernelEnergy&);
using PairKernel = void (*)(World&, std::size_t block_chunk, KernelEnergy&);

struct EffectKernels {
  PairKernel pairs = nullptr;
  ContactKernel walls = nullptr;
};

EffectKernels pick_effect_kernels(bool dashpot, bool friction, bool one_material, bool rolling,
                                  bool cohesion);

}  // namespace dem
