// PairParams: the contact physics of a pair of materials, mixed once when the simulation is
// built (Yade's "physics" part): stiffnesses by the harmonic mean, friction, rolling, cohesion
// and restitution by the smaller value. The dashpot's damping ratio is the clamped-law zeta for
// that restitution; c_n = 2 zeta sqrt(m_eff kn) is set per contact from the pair's masses.
#pragma once
#include <vector>

#include "model/scene.hpp"

namespace dem {

struct PairParams {
  double kn = 0.0;  // N/m
  double kt = 0.0;  // N/m
  double friction = 0.0;
  double restitution = 1.0;
  double zeta = 0.0;  // normal damping ratio (clamped law)
  double rolling = 0.0;
  double rolling_damping = 0.0;  // fraction of the rolling mode's critical damping
  double cohesion = 0.0;         // N
  double inv_kn = 0.0;           // m/N (precomputed: no division in the pair loop)
  double inv_kt = 0.0;           // m/N
};

struct PairTable {
  int n = 0;
  std::vector<PairParams> table;  // n * n, symmetric
  // The material of every disc, when all discs share one (the walls may differ), else -1: then
  // every disc pair has the same parameters and the one-material kernels hoist them out of the
  // pair loop. mix_materials sets 0 for a single material; the simulation sets it from the
  // blocks (blocks never change material, and none is added to a built simulation).
  int disc_material = -1;
  const PairParams& operator()(int a, int b) const { return table[a * n + b]; }
  const PairParams& disc_pair() const { return table[disc_material * n + disc_material]; }
  bool any_damping() const;
  bool any_friction() const;
  bool any_rolling() const;
  double max_cohesive_range() const;  // m, largest cohesion / kn (0 without cohesion)
  double max_zeta() const;
};

PairTable mix_materials(const std::vector<Material>& mats);

}  // namespace dem
