// The measurements of the accuracy-cost study (bench/accuracy_cost): each runs one small scene
// with one knob set, times it (wall clock, one thread) and compares a result with a reference
// (an analytic solution, or a fine-step run). Every function is deterministic but the timing.
#pragma once
#include <cstdint>
#include <string>

#include "model/scene.hpp"

namespace acc {

// Binary head-on impact of two equal discs (restitution e, no gravity, no friction), dt_safety
// given.
// Touch and release instants are interpolated between steps (release: kn d + cn d' = 0), so the
// measured duration is not quantised to the step.
struct ImpactResult {
  double omega_dt = 0.0;         // omega0 * dt of the pair
  double restitution_err = 0.0;  // |e_measured - e| / e
  double duration_err = 0.0;     // |T_measured - T_exact| / T_exact
  double steps_per_contact = 0.0;
  double seconds = 0.0;  // wall time of the run
  std::uint64_t steps = 0;
};
ImpactResult impact(double dt_safety, double e = 0.5);

// A disc rolling without slip down a 20 degree incline (mu = 0.5): acceleration (least-squares
// fit of the velocity along the slope over 0.05..0.45 s) against a = 2/3 g sin(theta), and
// against the same with the contact's compliance: the lever is r - delta (delta the static
// overlap m g cos(theta) / kn), so a = g sin(theta) / (1 + r^2 / (2 (r - delta)^2)).
struct InclineResult {
  double accel_err = 0.0;        // relative, against 2/3 g sin(theta)
  double accel_err_lever = 0.0;  // relative, against the compliant-lever solution
  double seconds = 0.0;
  std::uint64_t steps = 0;
};
InclineResult incline(double dt_safety);

// A small column collapse (dense random packing by seed, aspect ratio 2, ~100 discs) run for
// 1 s: the front of the main mass (the largest group of blocks closer than 0.2 r_min to each
// other, so that flickering contacts do not split it), and the 95th percentile of x + r.
struct RunoutResult {
  double runout = 0.0;  // m, main mass
  double p95 = 0.0;     // m
  double seconds = 0.0;
  std::uint64_t steps = 0;
  int blocks = 0;
};
dem::Scene column_scene(std::uint64_t seed, double width, double height, double dt_safety);
RunoutResult runout(std::uint64_t seed, double dt_safety);

// The same collapse, bigger (~1000 discs), for a fixed number of steps with a given search margin
// (multiple of the smallest radius; <= 0: automatic) and search method: the wall time, the number
// of searches and the state hash (equal hashes prove the results did not change).
struct SearchRunResult {
  double seconds = 0.0;
  std::uint64_t searches = 0;
  std::uint64_t hash = 0;
  double margin = 0.0;  // m
  int blocks = 0;
  std::uint64_t steps = 0;
};
SearchRunResult search_run(double margin_over_rmin, dem::SearchMethod method, std::uint64_t steps);

// A disc rolling down a cubic-spline bed cut with max_curvature: pieces, the largest distance
// from the true curve to the pieces (measured here by sampling the curve), the engine's own
// figure, and the travel time to x_end against the analytic time on the true curve.
struct SplineResult {
  int pieces = 0;
  double deviation = 0.0;         // m, measured
  double engine_deviation = 0.0;  // m, reported by compile_walls
  double travel = 0.0;            // s
  double travel_exact = 0.0;      // s, rolling without slip on the true curve
  double seconds = 0.0;
  std::uint64_t steps = 0;
};
SplineResult spline_bed(double max_curvature);

// Damping kinds: the cost of settling a pile (steps and wall time until the kinetic energy falls
// below 1e-6 of the potential energy released) against the error damping makes in a dynamic
// motion (a disc in free fall for 0.2 s: relative error of the distance fallen).
struct DampingResult {
  std::string label;
  double fall_err = 0.0;
  double settle_seconds = 0.0;  // wall time to rest (or to the cap)
  std::uint64_t settle_steps = 0;
  bool settled = false;
  double floor_err = 0.0;  // |floor reaction - weight| / weight at the end
};
DampingResult damping_case(dem::DampingKind kind, double value);

double wall_seconds();  // monotonic clock

}  // namespace acc
