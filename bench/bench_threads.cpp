// bench_threads: the speed-up of T threads over 1 on the same settled pile (issue #8: 2 threads
// at least 1.8x), measured so that the machine's drift cancels.
// Usage: bench_threads [N=40000] [steps=300] [--threads T=2] [--rounds R=7] [--settle S=200]
// One simulation is built and settled once; then each round runs `steps` steps with 1 thread
// and `steps` with T threads, the two in the order 1,T in even rounds and T,1 in odd ones, and
// the round's ratio is taken from those two neighbouring runs (a shared machine's speed wanders
// 15-30 % over minutes, but little over a second). The pile evolves from run to run; results do
// not depend on the thread count (tests/test_determinism.cpp), so each run continues the same
// trajectory. Prints every round, the median ratio, and each stage's time per step for both.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include "pile.hpp"
#include "world.hpp"

namespace {

struct Run {
  double rate = 0.0;            // particle-steps per second
  std::vector<double> stage_s;  // seconds in each stage over the run
};

Run timed(dem::Simulation& sim, int threads, int steps, int n) {
  omp_set_num_threads(threads);
  std::vector<double> before;
  for (const auto& p : sim.profile()) before.push_back(p.seconds);
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(steps);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Run r;
  r.rate = static_cast<double>(n) * steps / s;
  const auto prof = sim.profile();
  for (std::size_t k = 0; k < prof.size(); ++k) r.stage_s.push_back(prof[k].seconds - before[k]);
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  int n = 40000, steps = 300, threads = 2, rounds = 7, settle = 200;
  bench::Args args(
      "bench_threads [N=40000] [steps=300] [--threads T=2] [--rounds R=7] "
      "[--settle S=200]");
  args.positional(n).positional(steps).option("--threads", threads).option("--rounds", rounds);
  args.option("--settle", settle);
  if (!args.parse(argc, argv) || n < 1 || steps < 1 || threads < 1 || rounds < 1) return 2;
  dem::SimulationOptions opt;
  opt.threads = threads;
  dem::Simulation sim(bench::settled_pile(n, 1.0), opt);
  sim.run(settle);
  std::printf("discs %d, %d steps a run, 1 vs %d threads, %d rounds\n", n, steps, threads, rounds);
  std::vector<double> ratios, r1, rt;
  const auto names = sim.profile();
  std::vector<double> s1(names.size(), 0.0), st(names.size(), 0.0);
  for (int k = 0; k < rounds; ++k) {
    Run one, many;
    if (k % 2 == 0)
      one = timed(sim, 1, steps, n), many = timed(sim, threads, steps, n);
    else
      many = timed(sim, threads, steps, n), one = timed(sim, 1, steps, n);
    ratios.push_back(many.rate / one.rate);
    r1.push_back(one.rate), rt.push_back(many.rate);
    for (std::size_t q = 0; q < names.size(); ++q)
      s1[q] += one.stage_s[q], st[q] += many.stage_s[q];
    std::printf("round %d: 1 thread %.2f M, %d threads %.2f M particle-steps/s: %.3fx\n", k + 1,
                one.rate / 1e6, threads, many.rate / 1e6, ratios.back());
  }
  std::printf(
      "median: 1 thread %.2f M, %d threads %.2f M, speed-up %.3fx (KE %.4e J, contacts %d)\n",
      bench::median(r1) / 1e6, threads, bench::median(rt) / 1e6, bench::median(ratios),
      sim.energy().kinetic, sim.contact_count());
  const double total = static_cast<double>(rounds) * steps;
  std::printf("stage, us per step at 1 thread, at %d threads, speed-up\n", threads);
  for (std::size_t q = 0; q < names.size(); ++q)
    std::printf("  %-22s %9.1f %9.1f %7.2fx\n", names[q].name.c_str(), 1e6 * s1[q] / total,
                1e6 * st[q] / total, st[q] > 0.0 ? s1[q] / st[q] : 0.0);
  return 0;
}
