// Stage: one step of the pipeline (search, contacts, forces, an effect, integration, ...).
// Rationale: the pipeline is built once from what the scene enables (LAMMPS's fix masks): a
// stage the scene does not call for is simply not in the list, so it costs nothing. Each
// stage is timed, so users see what every part of the step costs.
#pragma once
#include <string>

namespace dem {

struct World;

class Stage {
 public:
  virtual ~Stage() = default;
  virtual const char* name() const = 0;      // e.g. "local damping"
  virtual const char* category() const = 0;  // search | contacts | forces | effects | integration
  virtual void run(World& w) = 0;
  // The forces at the initial positions, before the first step (contacts and forces stages):
  // what run does, less any integration a stage does too (ForceStage with the kick).
  virtual void prime(World& w) { run(w); }
  double seconds = 0.0;  // accumulated wall time
  unsigned long long calls = 0;
};

}  // namespace dem
