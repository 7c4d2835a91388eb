// The critical time step's per-block stiffness sums by ranges of blocks (stiffness_sums.hpp).
#include "search/stiffness_sums.hpp"

#include <algorithm>

#include "contact/rolling.hpp"
#include "world.hpp"

namespace dem {

namespace {
// R^2 / I of block b: a tangential spring's rotational share of |g|^2.
double rotational(const BlockArrays& B, int b) {
  return B.radius[b] * B.radius[b] * B.inv_inertia[b];
}

// omega_max^2 <= max_i sum_{contacts c of i} k_c |g_c|^2 (Cauchy-Schwarz on the scaled stiffness
// matrix); |g|^2 = 1/m_i + 1/m_j (normal) and 1/m_i + R_i^2/I_i + ... (tangential). A pair's
// term, or -1 when the two discs do not touch (they add nothing).
double pair_term(const World& w, std::int32_t i, std::int32_t j) {
  const BlockArrays& B = w.s.blocks;
  const double dx = B.x[j] - B.x[i], dy = B.y[j] - B.y[i], rs = B.radius[i] + B.radius[j];
  if (dx * dx + dy * dy >= rs * rs) return -1.0;
  const PairParams& pp = w.table(B.material[i], B.material[j]);
  double g =
      pp.kn * (B.inv_mass[i] + B.inv_mass[j]) +
      (w.friction ? pp.kt * (B.inv_mass[i] + rotational(B, i) + B.inv_mass[j] + rotational(B, j))
                  : 0.0);
  if (w.rolling) {  // the rolling spring (contact/rolling.hpp)
    const double r_eff = B.radius[i] * B.radius[j] / rs;
    g += rolling_stiffness(pp, r_eff) * (B.inv_inertia[i] + B.inv_inertia[j]);
  }
  return g;
}

}  // namespace

void stiffness_seam(const World& w, const std::vector<std::uint64_t>& keys, std::int32_t b0,
                    std::int32_t b1, SeamTerms& seam) {
  seam.clear();
  const auto [k0, k1] =
      first_block_slice(keys, static_cast<std::uint32_t>(b0), static_cast<std::uint32_t>(b1));
  for (std::size_t k = k0; k < k1; ++k) {
    const std::int32_t j = static_cast<std::int32_t>(key_lo(keys[k]));
    if (j >= b1) seam.emplace_back(j, pair_term(w, static_cast<std::int32_t>(key_hi(keys[k])), j));
  }
}

void stiffness_range(World& w, const std::vector<std::uint64_t>& keys, std::int32_t b0,
                     std::int32_t b1, const std::vector<SeamTerms>& seams, std::size_t range) {
  const BlockArrays& B = w.s.blocks;
  double* s = w.stiffness_sum.data();
  std::fill(s + b0, s + b1, 0.0);
  // The lower ranges' pairs first (their first blocks come first in pair order), range by range.
  for (std::size_t q = 0; q < range; ++q)
    for (const auto& [j, g] : seams[q])
      if (j >= b0 && j < b1 && g >= 0.0) s[j] += g;
  // Then this range's pairs in order; a seam pair's term is the next on the range's own list.
  const auto [k0, k1] =
      first_block_slice(keys, static_cast<std::uint32_t>(b0), static_cast<std::uint32_t>(b1));
  const SeamTerms& own = seams[range];
  std::size_t next = 0;
  for (std::size_t k = k0; k < k1; ++k) {
    const std::int32_t i = static_cast<std::int32_t>(key_hi(keys[k]));
    const std::int32_t j = static_cast<std::int32_t>(key_lo(keys[k]));
    const bool seam = j >= b1;
    const double g = seam ? own[next++].second : pair_term(w, i, j);
    if (g < 0.0) continue;
    s[i] += g;
    if (!seam) s[j] += g;
  }
  // Then the range's wall contacts (sorted by block): a candidate within the margin counts
  // (conservative).
  const WallContacts& C = w.s.wall_contacts;
  for (std::size_t k = static_cast<std::size_t>(
           std::lower_bound(C.block.begin(), C.block.end(), b0) - C.block.begin());
       k < C.size() && C.block[k] < b1; ++k) {
    const int b = C.block[k];
    const PairParams& pp =
        w.table(B.material[b], w.walls.wall_material[w.walls.groups[C.group[k]].wall]);
    s[b] += pp.kn * B.inv_mass[b] + (w.friction ? pp.kt * (B.inv_mass[b] + rotational(B, b)) : 0.0);
    if (w.rolling) s[b] += rolling_stiffness(pp, B.radius[b]) * B.inv_inertia[b];
  }
}

}  // namespace dem
