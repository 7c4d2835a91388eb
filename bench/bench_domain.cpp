// bench_domain: memory and time of the same 40,000 discs in ever wider domains (issue #8: the
// NBS search's memory must not grow with the domain's area; a long run-out).
// Usage: bench_domain [N=40000] [steps=2000] [--csv FILE] [--png FILE]
// The settled benchmark pile (bench/pile.hpp), cut into 10 upright slices spread evenly along a
// floor about 4 x (1, 10, 100 and 1,000) times as long as the pile is wide (the removal domain,
// settings.domain, as long and 1,000 times as tall): the same discs, spanning ever wider
// domains, as a long run-out's deposit does. Prints the engine's bytes (search, blocks,
// contacts, walls), the time per particle-step, and the same for the full-grid search for
// contrast (its cells cover the blocks' extent: it grows with the area).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "args.hpp"
#include "pile.hpp"
#include "world.hpp"
#ifdef SAND_BENCH_PLOTS
#include "accuracy/plot.hpp"
#endif

namespace {

struct Row {
  double widen;
  std::string search;
  double bytes, search_bytes, rate, extent;
  long rss_kb;
  unsigned long long searches;
};

std::size_t wall_bytes(const dem::WallPieces& w) {
  std::size_t b = w.pieces.capacity() * sizeof(dem::WallPiece) +
                  w.groups.capacity() * sizeof(w.groups[0]) +
                  w.corners.capacity() * sizeof(dem::WallCorner);
  for (const auto& l : w.wall_lines) b += l.capacity() * sizeof(dem::Vec2);
  return b;
}

Row measure(const dem::Scene& pile, double widen, dem::SearchMethod m, int steps) {
  dem::Scene s = pile;
  const double w = pile.walls[0].points[2].x, h = pile.walls[0].points[0].y;
  // The left wall and a floor about 4 `widen` times as long as the pile is wide; no right wall: the
  // pile runs out. The pile is cut into 10 upright slices spread evenly along the floor (three
  // slices apart when widen = 1, so that they do not touch while timed), so the discs span the
  // whole domain, as a long run-out's deposit does, and every width runs the same physics.
  const double length = 4.0 * w * widen + 0.5 * w;  // the last slice does not reach the end
  s.walls[0].points = {{0, h}, {0, 0}, {length, 0}};
  for (dem::BlockSpec& b : s.blocks) {
    const int slice = std::min(9, static_cast<int>(b.position.x / (0.1 * w)));
    b.position.x += slice * 0.1 * w * (4.0 * widen - 1.0);
  }
  s.settings.domain = dem::Box{{-w, -h}, {length, 1000.0 * h}};
  s.settings.search = m;
  dem::Simulation sim(std::move(s));
  sim.run(100);
  const auto searches0 = sim.searches();
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(steps);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const dem::World& world = sim.world();
  double xmax = 0.0;
  for (double x : sim.blocks().x) xmax = std::max(xmax, x);
  Row r{widen,
        dem::to_string(m),
        static_cast<double>(sim.memory_bytes() + wall_bytes(world.walls)),
        static_cast<double>(world.search->memory_bytes()),
        pile.blocks.size() * 1.0 * steps / secs,
        xmax / w,
        bench::peak_rss_kb(),
        sim.searches() - searches0};
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 40000, steps = 2000;
  std::string csv, png;
  if (!bench::Args("bench_domain [N] [steps] [--csv F] [--png F]")
           .positional(n)
           .positional(steps)
           .option("--csv", csv)
           .option("--png", png)
           .parse(argc, argv))
    return 2;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const dem::Scene pile = bench::settled_pile(n);
  std::vector<Row> rows;
  std::printf("%8s %6s %14s %14s %12s %14s %9s\n", "floor", "search", "engine MB", "search MB",
              "M p-steps/s", "front / width", "searches");
  for (const dem::SearchMethod m : {dem::SearchMethod::Nbs, dem::SearchMethod::Grid})
    for (double widen : {1.0, 10.0, 100.0, 1000.0}) {
      const Row r = measure(pile, widen, m, steps);
      rows.push_back(r);
      std::printf("%7.0fx %6s %14.3f %14.3f %12.2f %14.3f %9llu\n", widen, r.search.c_str(),
                  r.bytes / 1e6, r.search_bytes / 1e6, r.rate / 1e6, r.extent, r.searches);
    }
  if (!csv.empty()) {
    std::ofstream o(csv);
    o << "floor_factor,search,engine_bytes,search_bytes,particle_steps_per_s,front_over_width\n";
    for (const Row& r : rows)
      o << r.widen << ',' << r.search << ',' << r.bytes << ',' << r.search_bytes << ',' << r.rate
        << ',' << r.extent << '\n';
  }
#ifdef SAND_BENCH_PLOTS
  if (!png.empty()) {
    std::vector<acc::Series> series;
    for (const char* name : {"nbs", "grid"}) {
      acc::Series s{std::string("engine memory, ") + name, {}, {}};
      for (const Row& r : rows)
        if (r.search == name) s.x.push_back(r.widen), s.y.push_back(r.bytes / 1e6);
      series.push_back(s);
    }
    acc::save_chart_png(
        png,
        {"Memory of 40,000 discs versus the length of the domain",
         "domain length (multiples of the shortest)", "engine memory (MB)", true, true},
        series);
  }
#else
  if (!png.empty()) std::fprintf(stderr, "bench_domain: built without Qt Charts: no PNG\n");
#endif
  return 0;
}
