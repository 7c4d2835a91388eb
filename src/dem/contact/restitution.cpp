#include "contact/restitution.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace dem {

ImpactSolution clamped_impact(double zeta) {
  // Dimensionless: omega0 = 1, v0 = 1. d(t) = e^{-zt} sin(wt)/w, w = sqrt(1 - z^2).
  // Force ~ d + 2 z d' = e^{-zt} [ (1 - 2z^2)/w sin(wt) + 2z cos(wt) ] vanishes at
  // w t = pi - atan2(2 z w, 1 - 2 z^2).
  const double w = std::sqrt(1.0 - zeta * zeta);
  const double wt = M_PI - std::atan2(2.0 * zeta * w, 1.0 - 2.0 * zeta * zeta);
  const double t = wt / w;
  const double dv = std::exp(-zeta * t) * (std::cos(wt) - zeta / w * std::sin(wt));
  return {-dv, t};
}

double min_restitution() {
  return clamped_impact(0.999).restitution;
}

double zeta_for_restitution(double e) {
  if (e >= 1.0) return 0.0;
  if (!(e > min_restitution()))
    throw std::invalid_argument("restitution below " + std::to_string(min_restitution()) +
                                " cannot be reached by the linear dashpot");
  double lo = 0.0, hi = 0.999;  // e(zeta) decreases monotonically
  for (int it = 0; it < 200 && hi - lo > 1e-16; ++it) {
    const double mid = 0.5 * (lo + hi);
    (clamped_impact(mid).restitution > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace dem
