// Checks shared by the stability tests.
#pragma once
#include <cmath>

#include "simulation.hpp"

namespace test {

inline bool all_finite(const dem::Simulation& sim) {
  const dem::BlockArrays& B = sim.blocks();
  for (std::size_t k = 0; k < B.size(); ++k)
    if (!std::isfinite(B.x[k]) || !std::isfinite(B.y[k]) || !std::isfinite(B.vx[k]) ||
        !std::isfinite(B.vy[k]) || !std::isfinite(B.spin[k]) || !std::isfinite(B.angle[k]))
      return false;
  return true;
}

inline double mechanical(const dem::Energy& e) {
  return e.kinetic + e.potential + e.strain;
}

}  // namespace test
