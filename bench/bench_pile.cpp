// bench_pile: throughput of a settled dense pile (particle-steps per second) and memory.
// Usage: bench_pile N [search=nbs|grid|all_pairs] [steps=10000] [threads=1] [settle=4000]
//                   [width_factor=1] [reorder_every=0] [shuffle=0]
// reorder_every > 0 turns on the spatial re-ordering (search/reorder_stage.hpp); shuffle = 1
// lists the blocks in a random order first (as a scene assembled from many parts might), so the
// effect of re-ordering on the pair loop's memory access shows. SAND_BENCH_MARGIN=M (metres) in
// the environment sets the search margin (default: the engine's, 0.2 r_min).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "model/generate.hpp"
#include "pile.hpp"
#include "world.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(
        stderr,
        "usage: bench_pile N [nbs|grid|all_pairs] [steps] [threads] [settle] [width_factor] "
        "[reorder_every] [shuffle]\n");
    return 2;
  }
  const int n = std::atoi(argv[1]);
  const std::string method = argc > 2 ? argv[2] : "nbs";
  const int steps = argc > 3 ? std::atoi(argv[3]) : 10000;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 1;
  const int settle = argc > 5 ? std::atoi(argv[5]) : 4000;
  const double widen = argc > 6 ? std::atof(argv[6]) : 1.0;
  const int reorder = argc > 7 ? std::atoi(argv[7]) : 0;
  const bool shuffle = argc > 8 && std::atoi(argv[8]) != 0;
  dem::Scene s = bench::settled_pile(n, widen);
  if (shuffle) {  // Fisher-Yates with the engine's generator: the same order everywhere
    dem::Rng rng(42);
    for (std::size_t k = s.blocks.size(); k > 1; --k)
      std::swap(s.blocks[k - 1], s.blocks[static_cast<std::size_t>(rng.next() % k)]);
  }
  s.settings.reorder_every = reorder;
  s.settings.search = method == "grid"        ? dem::SearchMethod::Grid
                      : method == "all_pairs" ? dem::SearchMethod::AllPairs
                                              : dem::SearchMethod::Nbs;
  if (const char* m = std::getenv("SAND_BENCH_MARGIN")) s.settings.margin = std::atof(m);
  dem::SimulationOptions opt;
  opt.threads = threads;
  dem::Simulation sim(s, opt);
  sim.run(settle);
  std::printf("after settling: KE %.3e J\n", sim.energy().kinetic);
  const auto searches0 = sim.searches();
  std::vector<double> before;
  for (const auto& p : sim.profile()) before.push_back(p.seconds);
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(steps);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double rate = static_cast<double>(n) * steps / secs;
  std::printf(
      "discs %d search %s threads %d steps %d: %.3f s, %.2f M particle-steps/s, "
      "searches %llu, contacts %d, pairs %zu, KE %.4e J, peak RSS %ld kB, engine %zu B/disc\n",
      n, method.c_str(), omp_get_max_threads(), steps, secs, rate / 1e6,
      static_cast<unsigned long long>(sim.searches() - searches0), sim.contact_count(),
      sim.world().s.pairs.size(), sim.energy().kinetic, bench::peak_rss_kb(),
      sim.memory_bytes() / static_cast<std::size_t>(n));
  const auto prof = sim.profile();
  std::printf("  stages:");
  for (std::size_t k = 0; k < prof.size(); ++k)
    std::printf(" %s %.1f%%", prof[k].name.c_str(), 100.0 * (prof[k].seconds - before[k]) / secs);
  std::printf("\n");
  // How far apart in memory contact partners are (re-ordering brings them together).
  const auto& P = sim.world().s.pairs;
  double dist = 0.0;
  for (std::size_t p = 0; p < P.size(); ++p) dist += P.j[p] - P.i[p];
  std::printf("  mean |i - j| over candidate pairs %.1f (shuffled %d)\n",
              P.size() ? dist / P.size() : 0.0, shuffle ? 1 : 0);
  for (std::size_t k = 0; k < prof.size() && reorder > 0; ++k)
    if (prof[k].name == "reorder") {
      const double count = std::max(1.0, static_cast<double>(steps / reorder));
      std::printf("  reorder every %d steps: %.0f re-orderings, %.3f ms each\n", reorder, count,
                  1e3 * (prof[k].seconds - before[k]) / count);
    }
  return 0;
}
