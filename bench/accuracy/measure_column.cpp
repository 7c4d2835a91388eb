// Column collapse cases of the study: run-out against a fine-step run (time step knob), and the
// search margin and search method (wall time, with the state hash as proof of equal results).
#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "measure.hpp"
#include "model/generate.hpp"
#include "simulation.hpp"

namespace acc {

dem::Scene column_scene(std::uint64_t seed, double width, double height, double dt_safety) {
  dem::Scene s;
  s.settings.dt_safety = dt_safety;
  dem::Material m;
  m.name = "glass";
  m.density = 2500;
  m.kn = 1e6;
  m.kt = 5e5;
  m.friction = 0.5;
  m.restitution = 0.5;
  s.add_material(m);
  dem::WallSpec w;
  w.kind = dem::WallKind::Polyline;
  w.points = {{0, 1.5 * height}, {0, 0}, {width + 12 * height, 0}};
  s.add_wall(w);
  dem::GenerateSpec g;
  g.region = dem::Box{{0.001, 0.001}, {width, height}};
  g.r_min = 0.004, g.r_max = 0.006;
  g.layout = dem::Layout::Dense;
  g.seed = seed;
  dem::generate_discs(s, g);
  return s;
}

namespace {
// Front of the main mass: the largest group of blocks closer than 0.2 r_min to each other.
double main_mass_front(const dem::Simulation& sim) {
  const dem::BlockArrays& B = sim.blocks();
  const int n = static_cast<int>(B.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      const double reach = B.radius[i] + B.radius[j] + 0.2 * 0.004;
      const double dx = B.x[i] - B.x[j], dy = B.y[i] - B.y[j];
      if (dx * dx + dy * dy < reach * reach) {
        const int a = find(i), b = find(j);
        if (a != b) parent[a] = b;
      }
    }
  std::vector<int> size(n, 0);
  for (int k = 0; k < n; ++k) ++size[find(k)];
  const int root = static_cast<int>(std::max_element(size.begin(), size.end()) - size.begin());
  double front = 0.0;
  for (int k = 0; k < n; ++k)
    if (find(k) == root) front = std::max(front, B.x[k] + B.radius[k]);
  return front;
}

double percentile_front(const dem::Simulation& sim, double q) {
  const dem::BlockArrays& B = sim.blocks();
  std::vector<double> xs;
  for (std::size_t k = 0; k < B.size(); ++k) xs.push_back(B.x[k] + B.radius[k]);
  std::sort(xs.begin(), xs.end());
  return xs[static_cast<std::size_t>(q * (xs.size() - 1))];
}
}  // namespace

RunoutResult runout(std::uint64_t seed, double dt_safety) {
  dem::Simulation sim(column_scene(seed, 0.07, 0.14, dt_safety), dem::SimulationOptions{1, 200});
  RunoutResult out;
  out.blocks = static_cast<int>(sim.blocks().size());
  const double t0 = wall_seconds();
  const auto n = static_cast<std::uint64_t>(std::ceil(1.0 / sim.dt()));
  sim.run(n);
  out.seconds = wall_seconds() - t0;
  out.steps = sim.steps();
  out.runout = main_mass_front(sim);
  out.p95 = percentile_front(sim, 0.95);
  return out;
}

SearchRunResult search_run(double margin_over_rmin, dem::SearchMethod method, std::uint64_t steps) {
  dem::Scene s = column_scene(7, 0.2, 0.4, 0.2);
  if (margin_over_rmin > 0) s.settings.margin = margin_over_rmin * 0.004;
  s.settings.search = method;
  dem::Simulation sim(s, dem::SimulationOptions{1, 200});
  SearchRunResult out;
  out.blocks = static_cast<int>(sim.blocks().size());
  out.margin = sim.margin();
  const std::uint64_t searches0 = sim.searches();
  const double t0 = wall_seconds();
  sim.run(steps);
  out.seconds = wall_seconds() - t0;
  out.searches = sim.searches() - searches0;
  out.hash = sim.state_hash();
  out.steps = steps;
  return out;
}

}  // namespace acc
