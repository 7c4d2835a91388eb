// SearchStage: re-runs the contact search when the margin is used up (or the scene changed),
// merges the candidates into the persistent contact lists and rebuilds the incidence lists.
#pragma once
#include "stage.hpp"

namespace dem {

class SearchStage final : public Stage {
 public:
  const char* name() const override { return "search"; }
  const char* category() const override { return "search"; }
  void run(World& w) override;
};

void run_search(World& w);             // unconditionally
double contact_critical_dt(World& w);  // s, from the active contacts (inf if none)

}  // namespace dem
