// bench_pile: throughput of a settled dense pile (particle-steps per second) and memory.
// Usage: bench_pile N [search=nbs|grid|all_pairs] [steps=10000] [threads=1] [settle=4000]
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pile.hpp"
#include "world.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_pile N [nbs|grid|all_pairs] [steps] [threads] [settle] [width_factor]\n");
    return 2;
  }
  const int n = std::atoi(argv[1]);
  const std::string method = argc > 2 ? argv[2] : "nbs";
  const int steps = argc > 3 ? std::atoi(argv[3]) : 10000;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 1;
  const int settle = argc > 5 ? std::atoi(argv[5]) : 4000;
  const double widen = argc > 6 ? std::atof(argv[6]) : 1.0;
  dem::Scene s = bench::settled_pile(n, widen);
  s.settings.search = method == "grid" ? dem::SearchMethod::Grid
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
  std::printf("discs %d search %s threads %d steps %d: %.3f s, %.2f M particle-steps/s, "
              "searches %llu, contacts %d, pairs %zu, KE %.4e J, peak RSS %ld kB, engine %zu B/disc\n",
              n, method.c_str(), omp_get_max_threads(), steps, secs, rate / 1e6,
              static_cast<unsigned long long>(sim.searches() - searches0), sim.contact_count(), sim.world().s.pairs.size(),
              sim.energy().kinetic, bench::peak_rss_kb(), sim.memory_bytes() / static_cast<std::size_t>(n));
  const auto prof = sim.profile();
  std::printf("  stages:");
  for (std::size_t k = 0; k < prof.size(); ++k)
    std::printf(" %s %.1f%%", prof[k].name.c_str(), 100.0 * (prof[k].seconds - before[k]) / secs);
  std::printf("\n");
  return 0;
}
