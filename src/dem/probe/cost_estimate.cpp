// Cost estimates: the study's table (accuracy_table.inc, written by bench/accuracy_cost
// --table), interpolation in it, and the scene's own step and spline figures.
#include "probe/cost_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/spline.hpp"
#include "simulation.hpp"
#include "world.hpp"

namespace dem {

namespace {

struct StepRow {
  double dt_safety, restitution, elastic, duration, incline, runout_bias, runout_spread;
};
struct CurvatureRow {
  double max_curvature, deviation_per_length, travel;
};
struct SearchRow {
  SearchMethod method;
  double relative_step_time;
};
#include "probe/accuracy_table.inc"

// Log-log interpolation of y(x) between the rows, clamped at the ends.
template <class Row, std::size_t N, class X, class Y>
double interpolate(const Row (&rows)[N], double x, X get_x, Y get_y) {
  if (x <= get_x(rows[0])) return get_y(rows[0]);
  if (x >= get_x(rows[N - 1])) return get_y(rows[N - 1]);
  std::size_t k = 1;
  while (get_x(rows[k]) < x) ++k;
  const double x0 = get_x(rows[k - 1]), x1 = get_x(rows[k]);
  const double y0 = get_y(rows[k - 1]), y1 = get_y(rows[k]);
  const double s = std::log(x / x0) / std::log(x1 / x0);
  if (y0 <= 0.0 || y1 <= 0.0) return y0 + s * (y1 - y0);
  return std::exp(std::log(y0) + s * (std::log(y1) - std::log(y0)));
}

double search_factor(SearchMethod m) {
  for (const SearchRow& r : kSearchStudy)
    if (r.method == m) return r.relative_step_time;
  return 1.0;
}

void fill_step_errors(CostEstimate& c, double safety) {
  auto x = [](const StepRow& r) { return r.dt_safety; };
  c.restitution_error =
      interpolate(kStepStudy, safety, x, [](const StepRow& r) { return r.restitution; });
  c.elastic_error = interpolate(kStepStudy, safety, x, [](const StepRow& r) { return r.elastic; });
  c.duration_error =
      interpolate(kStepStudy, safety, x, [](const StepRow& r) { return r.duration; });
  c.incline_error = interpolate(kStepStudy, safety, x, [](const StepRow& r) { return r.incline; });
  c.runout_bias =
      interpolate(kStepStudy, safety, x, [](const StepRow& r) { return r.runout_bias; });
  c.runout_spread =
      interpolate(kStepStudy, safety, x, [](const StepRow& r) { return r.runout_spread; });
}

void fill_splines(CostEstimate& c, const Simulation& sim, double max_curvature) {
  const Scene& sc = sim.scene();
  for (const WallSpec& s : sc.walls) {
    if (s.kind != WallKind::Spline) continue;
    const CubicSpline2D sp(s.points, !s.boundary.natural, s.boundary.start_angle_deg * kPi / 180.0,
                           s.boundary.end_angle_deg * kPi / 180.0);
    const SplineCut cut = cut_spline(sp, max_curvature, sim.world().r_min);  // as compile_walls
    c.spline_pieces += static_cast<int>(cut.points.size()) - 1;
    c.spline_deviation = std::max(c.spline_deviation, cut.max_deviation);
  }
  c.travel_error = interpolate(
      kCurvatureStudy, max_curvature, [](const CurvatureRow& r) { return r.max_curvature; },
      [](const CurvatureRow& r) { return r.travel; });
}

double measured_step_seconds(const Simulation& sim) {
  if (sim.steps() == 0) return -1.0;
  double s = 0.0;
  std::uint64_t calls = 0;
  for (const StageProfile& p : sim.profile()) s += p.seconds, calls = std::max(calls, p.calls);
  return calls > 0 ? s / static_cast<double>(calls) : -1.0;
}

double current_safety(const Simulation& sim) {
  return sim.dt() / sim.critical_dt();
}

}  // namespace

CostEstimate estimate_cost(const Simulation& sim, CostKnob knob, double value) {
  const Settings& st = sim.scene().settings;
  CostEstimate c;
  c.knob = knob, c.value = value;
  const double safety = knob == CostKnob::DtSafety ? value : current_safety(sim);
  c.dt = knob == CostKnob::DtSafety ? value * sim.critical_dt() : sim.dt();
  c.steps_per_sim_second = 1.0 / c.dt;
  c.step_seconds = measured_step_seconds(sim);
  if (knob == CostKnob::Search && c.step_seconds > 0.0)
    c.step_seconds *= search_factor(static_cast<SearchMethod>(static_cast<int>(value))) /
                      search_factor(st.search);
  if (c.step_seconds > 0.0) c.seconds_per_sim_second = c.step_seconds * c.steps_per_sim_second;
  fill_step_errors(c, safety);
  if (knob == CostKnob::MaxCurvature) fill_splines(c, sim, value);
  return c;
}

CostTable cost_table(const Simulation& sim) {
  CostTable t;
  t.current = estimate_cost(sim, CostKnob::DtSafety, current_safety(sim));
  for (double s : {0.05, 0.1, 0.2, 0.5})
    t.dt_options.push_back(estimate_cost(sim, CostKnob::DtSafety, s));
  for (SearchMethod m : {SearchMethod::Nbs, SearchMethod::Grid, SearchMethod::AllPairs})
    t.search_options.push_back(
        estimate_cost(sim, CostKnob::Search, static_cast<double>(static_cast<int>(m))));
  const bool splines = std::any_of(sim.scene().walls.begin(), sim.scene().walls.end(),
                                   [](const WallSpec& w) { return w.kind == WallKind::Spline; });
  if (splines) {
    double now = 0.25;
    for (const WallSpec& w : sim.scene().walls)
      if (w.kind == WallKind::Spline) now = w.max_curvature;
    std::vector<double> ks = {0.05, 0.1, 0.25, 0.5};
    if (std::find(ks.begin(), ks.end(), now) == ks.end())
      ks.push_back(now), std::sort(ks.begin(), ks.end());
    for (double k : ks)
      t.curvature_options.push_back(estimate_cost(sim, CostKnob::MaxCurvature, k));
  }
  return t;
}

}  // namespace dem
