// CostEstimate: what a setting of an accuracy knob costs in time and what error to expect, from
// the accuracy-cost study (bench/accuracy_cost, docs/accuracy-cost.md) and this run's own
// measured step time.
// Rationale: users choose dt_safety, max_curvature and the search method by trading accuracy
// for time; the study measured the trade on reference cases, and this turns it into figures for
// the scene at hand: steps per simulated second follow from the critical step of this scene,
// the step time is measured on this run, the errors are the study's (interpolated in log-log
// between its rows, clamped at its ends), and spline walls are cut again with the asked-for
// max_curvature to count their pieces and their largest deviation from the curve. Read-only: it
// builds nothing and changes nothing.
#pragma once
#include <cstdint>
#include <vector>

#include "model/scene.hpp"

namespace dem {

class Simulation;

enum class CostKnob : std::uint8_t { DtSafety, MaxCurvature, Search };

struct CostEstimate {
  CostKnob knob = CostKnob::DtSafety;
  double value = 0.0;                 // dt_safety, max_curvature, or the SearchMethod as a number
  double dt = 0.0;                    // s, the step this setting gives
  double steps_per_sim_second = 0.0;  // 1 / dt
  double step_seconds = -1.0;  // s of wall time per step, measured on this run (< 0: none yet)
  double seconds_per_sim_second = -1.0;  // wall time per simulated second (< 0: not measured yet)
  // Expected relative errors at this dt_safety (from the study's reference cases).
  double restitution_error = 0.0;  // binary impact, e = 0.5
  double elastic_error = 0.0;      // elastic rebound, e = 1
  double duration_error = 0.0;     // contact duration
  double incline_error = 0.0;      // incline acceleration (dt-dependent part)
  double runout_bias = 0.0;        // small column collapse: bias of the mean run-out
  double runout_spread = 0.0;      //   and the seed-to-seed spread it is to be compared with
  // Splines (knob MaxCurvature only: all of this scene's spline walls cut with that value).
  int spline_pieces = 0;
  double spline_deviation = 0.0;  // m, largest distance from a curve to its pieces
  double travel_error = 0.0;      // study: a disc's travel time down a bed
};

// The estimate for one knob set to `value` (the other knobs as the scene has them).
CostEstimate estimate_cost(const Simulation& sim, CostKnob knob, double value);

// The scene's current settings and the alternatives a user would weigh.
struct CostTable {
  CostEstimate current;                         // dt_safety as run now
  std::vector<CostEstimate> dt_options;         // dt_safety 0.05, 0.1, 0.2, 0.5
  std::vector<CostEstimate> search_options;     // nbs, grid, all_pairs
  std::vector<CostEstimate> curvature_options;  // 0.05, 0.1, 0.25, 0.5 and the scene's own
                                                //   value; only when it has spline walls
};
CostTable cost_table(const Simulation& sim);

}  // namespace dem
