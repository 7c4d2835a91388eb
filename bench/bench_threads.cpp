// bench_threads: the speed-up of T threads over 1 on the same settled pile (issue #8: 2 threads
// at least 1.8x), measured so that the machine's drift cancels.
// Usage: bench_threads [N=40000] [steps=300] [--threads T=2] [--rounds R=7] [--settle S=200]
//                      [--unpinned] [--bind]
// One simulation is built and settled once; then each round runs `steps` steps with T threads
// and `steps` with 1 thread pinned to each core in turn (bench/pin.hpp: a virtual machine's cores
// can differ by 40 % in speed, and an unpinned one-thread run lands on either), the team first in
// even rounds and last in odd ones, and the round's ratios are taken from those neighbouring runs
// (a shared machine's speed wanders 15-30 % over minutes, but little over a second). The speed-up
// is given over each core's one-thread rate and over their mean: on equal cores the three agree.
// --unpinned: one one-thread run a round, wherever the system puts it (the sessions before
// 2026-12-20 measured so); --bind: the team's thread t pinned to core t (else free to move).
// The pile evolves from run to run; results do not depend on the thread count
// (tests/test_determinism.cpp), so each run continues the same trajectory. Prints every round,
// the medians, and each stage's time per step for every run.
#include <omp.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include "pile.hpp"
#include "pin.hpp"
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
  bool pinned = true, bind = false;
  bench::Args args(
      "bench_threads [N=40000] [steps=300] [--threads T=2] [--rounds R=7] [--settle S=200] "
      "[--unpinned] [--bind]");
  args.positional(n).positional(steps).option("--threads", threads).option("--rounds", rounds);
  args.option("--settle", settle).flag("--unpinned", pinned, false).flag("--bind", bind);
  if (!args.parse(argc, argv) || n < 1 || steps < 1 || threads < 1 || rounds < 1) return 2;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const std::vector<int> all = bench::allowed_cpus();
  // The one-thread runs: on each core in turn (pinned), or once wherever the system puts it.
  std::vector<std::vector<int>> places;
  if (pinned && all.size() > 1 && bench::pin_calling_thread(all))
    for (int c : all) places.push_back({c});
  else
    places.push_back(all), pinned = false;
  const std::size_t np = places.size();
  dem::SimulationOptions opt;
  opt.threads = threads;
  dem::Simulation sim(bench::settled_pile(n, 1.0), opt);
  sim.run(settle);
  std::printf("discs %d, %d steps a run, 1 vs %d threads, %d rounds; cores %s\n", n, steps, threads,
              rounds, bench::cpu_list(all).c_str());
  if (pinned)
    std::printf(
        "each round: %d threads (%s), then 1 thread pinned to each core in turn (rotating order);\n"
        "the cores of a virtual machine need not run at the same speed, so the speed-up is given\n"
        "over each core and over the mean of the cores' one-thread rates (what one thread would\n"
        "run at on equal cores)\n",
        threads, bind ? "thread t bound to core t" : "free to move");
  std::vector<std::vector<double>> r1(np), ratio1(np);
  std::vector<double> rt, ratio_mean;
  const auto names = sim.profile();
  std::vector<std::vector<double>> s1(np, std::vector<double>(names.size(), 0.0));
  std::vector<double> st(names.size(), 0.0);
  auto team_run = [&] {
    bench::pin_calling_thread(all);
    if (pinned) bench::pin_team(threads, all, bind);
    return timed(sim, threads, steps, n);
  };
  for (int k = 0; k < rounds; ++k) {
    // Round k: the team first in even rounds, last in odd ones; the cores from core k mod np on.
    std::vector<Run> one(np);
    Run many;
    if (k % 2 == 0) many = team_run();
    for (std::size_t u = 0; u < np; ++u) {
      const std::size_t c = (u + static_cast<std::size_t>(k)) % np;
      bench::pin_calling_thread(places[c]);
      one[c] = timed(sim, 1, steps, n);
    }
    if (k % 2 == 1) many = team_run();
    rt.push_back(many.rate);
    double mean = 0.0;
    std::printf("round %d:", k + 1);
    for (std::size_t c = 0; c < np; ++c) {
      r1[c].push_back(one[c].rate), ratio1[c].push_back(many.rate / one[c].rate);
      mean += one[c].rate / static_cast<double>(np);
      for (std::size_t q = 0; q < names.size(); ++q) s1[c][q] += one[c].stage_s[q];
      if (pinned)
        std::printf(" core %d %.2f M,", places[c][0], one[c].rate / 1e6);
      else
        std::printf(" 1 thread %.2f M,", one[c].rate / 1e6);
    }
    for (std::size_t q = 0; q < names.size(); ++q) st[q] += many.stage_s[q];
    ratio_mean.push_back(many.rate / mean);
    std::printf(" %d threads %.2f M particle-steps/s:", threads, many.rate / 1e6);
    if (pinned) {
      for (std::size_t c = 0; c < np; ++c)
        std::printf(" %.3fx core %d,", ratio1[c].back(), places[c][0]);
      std::printf(" %.3fx their mean\n", ratio_mean.back());
    } else {
      std::printf(" %.3fx\n", ratio_mean.back());
    }
  }
  std::printf("median: %d threads %.2f M;", threads, bench::median(rt) / 1e6);
  for (std::size_t c = 0; c < np; ++c) {
    if (pinned)
      std::printf(" core %d", places[c][0]);
    else
      std::printf(" 1 thread");
    std::printf(" %.2f M (speed-up %.3fx),", bench::median(r1[c]) / 1e6, bench::median(ratio1[c]));
  }
  if (pinned) std::printf(" speed-up over the cores' mean %.3fx", bench::median(ratio_mean));
  std::printf(" (KE %.4e J, contacts %d)\n", sim.energy().kinetic, sim.contact_count());
  const double total = static_cast<double>(rounds) * steps;
  std::printf("stage, us per step");
  for (std::size_t c = 0; c < np; ++c)
    if (pinned)
      std::printf(", core %d", places[c][0]);
    else
      std::printf(", 1 thread");
  std::printf(", %d threads, speed-up over the%s one-thread time\n", threads,
              np > 1 ? " mean" : "");
  for (std::size_t q = 0; q < names.size(); ++q) {
    std::printf("  %-22s", names[q].name.c_str());
    double speed = 0.0;  // the mean of the cores' speeds (1 / time) in this stage
    for (std::size_t c = 0; c < np; ++c) {
      std::printf(" %9.1f", 1e6 * s1[c][q] / total);
      speed += s1[c][q] > 0.0 ? 1.0 / (s1[c][q] * static_cast<double>(np)) : 0.0;
    }
    std::printf(" %9.1f %7.2fx\n", 1e6 * st[q] / total,
                st[q] > 0.0 && speed > 0.0 ? 1.0 / (speed * st[q]) : 0.0);
  }
  return 0;
}
