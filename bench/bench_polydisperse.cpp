// bench_polydisperse: the cost per particle-step of a settled pile whose radii span 1:1, 1:2
// and 1:5 (issue #8: 1:5 at most 2x the monodisperse cost).
// Usage: bench_polydisperse [N=10000] [steps=3000] [threads=1]
// Radii uniform in [r_min, ratio r_min] with the mean kept at 1 mm (ratio 1: all 1 mm, a
// crystal), otherwise the benchmark pile (bench/pile.hpp): density 2500, kn = 1e5 N/m,
// friction 0.5, restitution 0.7, gravity, box walls, settled once and cached. One NBS level:
// cells are 2 r_max + margin wide, and a cell of small discs holds many; the search lists only
// pairs within r_i + r_j + margin, so the contact kernel sees no more candidates per disc.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "pile.hpp"
#include "world.hpp"

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 10000;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 3000;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 1;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  std::printf("%6s %10s %10s %12s %10s %12s %12s %9s %8s\n", "ratio", "r_min mm", "ns/p-step",
              "M p-steps/s", "vs 1:1", "pairs/disc", "contacts/N", "searches", "B/disc");
  double mono = 0.0;
  for (double ratio : {1.0, 2.0, 5.0}) {
    const double rmin = 2.0e-3 / (1.0 + ratio), rmax = ratio * rmin;
    const dem::Scene s = bench::settled_pile(n, 1.0, 300000, rmin, rmax);
    dem::SimulationOptions opt;
    opt.threads = threads;
    dem::Simulation sim(s, opt);
    sim.run(200);
    const auto searches0 = sim.searches();
    const auto t0 = std::chrono::steady_clock::now();
    sim.run(steps);
    const double secs =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double ns = secs / (n * 1.0 * steps) * 1e9;
    if (ratio == 1.0) mono = ns;
    std::printf("%6.0f %10.3f %10.1f %12.2f %10.2f %12.2f %12.2f %9llu %8zu\n", ratio, rmin * 1e3,
                ns, 1e3 / ns, ns / mono, sim.world().s.pairs.size() / static_cast<double>(n),
                sim.contact_count() / static_cast<double>(n),
                static_cast<unsigned long long>(sim.searches() - searches0),
                sim.memory_bytes() / static_cast<std::size_t>(n));
  }
  return 0;
}
