// Damping ratio for a coefficient of restitution, for the linear spring-dashpot whose normal
// force is clamped at zero (it never pulls).
// Rationale: with the clamp the contact ends when kn*d + cn*d' reaches zero, before the overlap
// does, so the textbook zeta = -ln e / sqrt(pi^2 + ln^2 e) rebounds too fast (0.550 for e = 0.5).
// We invert the exact clamped-law restitution e(zeta) (Schwager & Poeschel 2007) by bisection.
#pragma once

namespace dem {

struct ImpactSolution {
  double restitution = 1.0;  // rebound / impact normal speed
  double duration = 0.0;     // contact time in units of 1/omega0 (first touch to F = 0)
};

// Exact binary impact of the clamped linear spring-dashpot, zeta in [0, 1).
ImpactSolution clamped_impact(double zeta);
// zeta giving restitution e (e in (e_min, 1]); throws std::invalid_argument below e_min.
double zeta_for_restitution(double e);
double min_restitution();

}  // namespace dem
