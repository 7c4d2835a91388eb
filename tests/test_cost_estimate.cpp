// Cost estimates (probe/cost_estimate.hpp): the step figures follow from this scene's critical
// step and measured step time, the spline figures from cutting its walls again, the errors from
// the accuracy-cost study (they shrink with the step).
#include <catch2/catch.hpp>

#include "helpers.hpp"
#include "probe/cost_estimate.hpp"

using namespace dem;

namespace {
Scene bed_scene(double max_curvature) {
  Scene s;
  s.add_material(test::material(2500, 1e6, 0.5, 0.5));
  WallSpec w;
  w.kind = WallKind::Spline;
  w.points = {{0, 0.5}, {0.4, 0.2}, {0.8, 0.05}, {1.2, 0.0}, {1.6, 0.0}};
  w.max_curvature = max_curvature;
  s.add_wall(w);
  test::disc(s, 0.1, 0.6, 0.01);
  return s;
}
}  // namespace

TEST_CASE("cost estimate: steps per simulated second and measured step time", "[cost]") {
  Simulation sim(bed_scene(0.25));
  const CostEstimate before = estimate_cost(sim, CostKnob::DtSafety, 0.1);
  CHECK(before.step_seconds < 0.0);  // nothing measured yet
  CHECK(before.steps_per_sim_second == Approx(1.0 / (0.1 * sim.critical_dt())).epsilon(1e-12));
  sim.run(500);
  const CostEstimate a = estimate_cost(sim, CostKnob::DtSafety, 0.1);
  const CostEstimate b = estimate_cost(sim, CostKnob::DtSafety, 0.05);
  CHECK(a.step_seconds > 0.0);
  CHECK(b.steps_per_sim_second == Approx(2.0 * a.steps_per_sim_second).epsilon(1e-12));
  CHECK(b.seconds_per_sim_second == Approx(2.0 * a.seconds_per_sim_second).epsilon(1e-12));
  // The study's errors shrink with the step.
  CHECK(b.restitution_error < a.restitution_error);
  CHECK(b.duration_error < a.duration_error);
  const CostTable t = cost_table(sim);
  CHECK(t.current.value == Approx(sim.dt() / sim.critical_dt()));
  CHECK(t.dt_options.size() == 4);
  CHECK(t.search_options.size() == 3);
}

TEST_CASE("cost estimate: spline pieces and deviation as the engine cuts them", "[cost]") {
  for (double k : {0.05, 0.25, 0.5}) {
    Simulation sim(bed_scene(k));
    Simulation other(bed_scene(k == 0.25 ? 0.05 : 0.25));
    // Estimating k from a scene built with another value gives what building with k gives.
    const CostEstimate e = estimate_cost(other, CostKnob::MaxCurvature, k);
    int cut = 0;  // LWall pieces: the spline's segments (each maybe split at search cells)
    for (const WallPiece& p : sim.walls().pieces) cut += p.spline >= 0 && p.t0 == 0.0;
    CHECK(e.spline_pieces == cut);
    CHECK(e.spline_deviation == Approx(sim.walls().wall_deviation[0]).epsilon(1e-12));
    CHECK(e.travel_error > 0.0);
  }
  Simulation sim(bed_scene(0.1));
  const CostTable t = cost_table(sim);
  REQUIRE(t.curvature_options.size() == 4);  // 0.1 is among the alternatives
  for (std::size_t i = 1; i < t.curvature_options.size(); ++i) {
    CHECK(t.curvature_options[i].spline_pieces <= t.curvature_options[i - 1].spline_pieces);
    CHECK(t.curvature_options[i].spline_deviation >= t.curvature_options[i - 1].spline_deviation);
  }
}
