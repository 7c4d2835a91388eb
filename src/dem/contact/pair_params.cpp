#include "contact/pair_params.hpp"

#include <algorithm>

#include "contact/restitution.hpp"

namespace dem {

namespace {
double harmonic(double a, double b) {
  return 2.0 * a * b / (a + b);
}
}  // namespace

PairTable mix_materials(const std::vector<Material>& mats) {
  PairTable t;
  t.n = static_cast<int>(mats.size());
  t.table.resize(static_cast<std::size_t>(t.n) * t.n);
  t.disc_material = t.n == 1 ? 0 : -1;
  for (int a = 0; a < t.n; ++a)
    for (int b = 0; b < t.n; ++b) {
      const Material &p = mats[a], &q = mats[b];
      PairParams& pp = t.table[a * t.n + b];
      pp.kn = harmonic(p.kn, q.kn);
      pp.kt = harmonic(p.tangential_stiffness(), q.tangential_stiffness());
      pp.friction = std::min(p.friction, q.friction);
      pp.restitution = std::min(p.restitution, q.restitution);
      pp.zeta = zeta_for_restitution(pp.restitution);
      pp.rolling = std::min(p.rolling, q.rolling);
      pp.cohesion = std::min(p.cohesion, q.cohesion);
      pp.rolling_damping = pp.rolling > 0.0 ? std::min(p.rolling_damping, q.rolling_damping) : 0.0;
      pp.inv_kn = 1.0 / pp.kn;
      pp.inv_kt = 1.0 / pp.kt;
    }
  return t;
}

bool PairTable::any_damping() const {
  return std::any_of(table.begin(), table.end(), [](const PairParams& p) { return p.zeta > 0; });
}
bool PairTable::any_friction() const {
  return std::any_of(table.begin(), table.end(),
                     [](const PairParams& p) { return p.friction > 0; });
}
bool PairTable::any_rolling() const {
  return std::any_of(table.begin(), table.end(), [](const PairParams& p) { return p.rolling > 0; });
}
double PairTable::max_cohesive_range() const {
  double r = 0.0;
  for (const PairParams& p : table) r = std::max(r, p.cohesion * p.inv_kn);
  return r;
}
double PairTable::max_zeta() const {
  double z = 0.0;
  for (const PairParams& p : table) z = std::max(z, p.zeta);
  return z;
}

}  // namespace dem
