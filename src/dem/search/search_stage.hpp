// SearchStage: re-runs the contact search when the margin is used up (or the scene changed),
// merges the candidates into the persistent contact lists and rebuilds the incidence lists.
// On several threads the disc pairs' merge and the critical time step's stiffness sums run by
// the contact stage's ranges of blocks, each thread on its own blocks (search_stage.cpp).
#pragma once
#include "stage.hpp"

namespace dem {

class SearchStage final : public Stage {
 public:
  const char* name() const override { return "search"; }
  const char* category() const override { return "search"; }
  void run(World& w) override;
};

// Unconditionally; also sets w.current_critical_dt (s, from the contacts; inf if none).
void run_search(World& w);

}  // namespace dem
