#include "contact/effect_kernels.hpp"

#include "contact/disc_disc.hpp"
#include "contact/disc_disc_x4.hpp"
#include "contact/disc_wall.hpp"
#include "simd.hpp"
#include "world.hpp"

namespace dem {

namespace {
template <bool D, bool F, bool One, bool R, bool C>
void pairs_kernel(World& w, std::size_t c, KernelEnergy& en) {
  const PairScatter out = begin_block_chunk(w, c);
  disc_disc_range<D, F, One, R, C>(w.s.blocks, w.hot.data(), w.s.pairs, w.table, w.dt,
                                   w.pair_chunk[c], w.pair_chunk[c + 1], out, en);
}
// Rolling resistance, cohesion or both, four pairs at a time (contact/disc_disc_x4.hpp).
template <bool D, bool F, bool One, bool R, bool C>
void effect_pairs_x4(World& w, std::size_t c, KernelEnergy& en) {
  const PairScatter out = begin_block_chunk(w, c);
  static const PairRange x4 = disc_disc_x4_kernel(D, F, One, R, C);
  x4(w.hot.data(), w.s.blocks, w.s.pairs, w.table, w.dt, w.pair_chunk[c], w.pair_chunk[c + 1], out,
     en);
}
template <bool D, bool F, bool R, bool C>
void walls_kernel(World& w, std::size_t b, std::size_t e, KernelEnergy& en) {
  disc_wall_range<D, F, R, C>(w.s.blocks, w.s.wall_contacts, w.walls, w.table, w.dt, b, e, en);
}
template <bool D, bool F, bool R, bool C>
EffectKernels pick(bool one) {
  if (simd_lanes() == 4)  // the widest loop (simd.hpp: simd_lanes)
    return {one ? effect_pairs_x4<D, F, true, R, C> : effect_pairs_x4<D, F, false, R, C>,
            walls_kernel<D, F, R, C>};
  return {one ? pairs_kernel<D, F, true, R, C> : pairs_kernel<D, F, false, R, C>,
          walls_kernel<D, F, R, C>};
}
template <bool R, bool C>
EffectKernels pick(bool dashpot, bool friction, bool one) {
  if (dashpot) return friction ? pick<true, true, R, C>(one) : pick<true, false, R, C>(one);
  return friction ? pick<false, true, R, C>(one) : pick<false, false, R, C>(one);
}
}  // namespace

EffectKernels pick_effect_kernels(bool dashpot, bool friction, bool one, bool rolling,
                                  bool cohesion) {
  if (rolling && cohesion) return pick<true, true>(dashpot, friction, one);
  if (rolling) return pick<true, false>(dashpot, friction, one);
  if (cohesion) return pick<false, true>(dashpot, friction, one);
  return {};
}

}  // namespace dem
