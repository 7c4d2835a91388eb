// bench_effects: what each optional effect costs, on the benchmark's settled 40,000-disc pile
// (bench/pile.hpp). For rolling resistance, cohesion, pore fluid, local damping and a moving
// wall: (a) the scene that never mentions it, (b) the effect present but off (a zero
// coefficient, a fluid of density 0, a wall velocity of {0, 0}), (c) the effect on. Prints
// throughput (million particle-steps per second), the stages, and whether (a) and (b) end
// bit-identical. On a shared machine timings are noisy: each effect's three runs are repeated
// `repeat` times, interleaved (a b c a b c ...), and the best and the median of each are reported.
// Usage: bench_effects [N=40000] [steps=500] [threads=1] [repeat=3]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "pile.hpp"

namespace {
struct Result {
  double rate = 0.0;  // M particle-steps/s
  std::uint64_t hash = 0;
  std::string stages;
};

Result time_run(const dem::Scene& s, int steps, int threads) {
  dem::SimulationOptions opt;
  opt.threads = threads;
  dem::Simulation sim(s, opt);
  sim.run(20);  // warm up (first search, allocations)
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(steps);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  Result r;
  r.rate = static_cast<double>(s.blocks.size()) * steps / secs / 1e6;
  r.hash = sim.state_hash();
  for (const auto& e : sim.effects()) r.stages += (r.stages.empty() ? "" : " | ") + e;
  return r;
}
}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 40000;
  const int steps = argc > 2 ? std::atoi(argv[2]) : 500;
  const int threads = argc > 3 ? std::atoi(argv[3]) : 1;
  const int repeat = std::max(1, argc > 4 ? std::atoi(argv[4]) : 3);
  const dem::Scene base = bench::settled_pile(n);
  double top = 0.0;
  for (const auto& b : base.blocks) top = std::max(top, b.position.y);

  using Edit = std::function<void(dem::Scene&)>;
  struct Effect {
    const char* name;
    Edit off, on;
  };
  const Effect effects[] = {
      {"rolling resistance", [](dem::Scene& s) { s.materials[0].rolling = 0.0; },
       [](dem::Scene& s) { s.materials[0].rolling = 0.1; }},
      {"cohesion", [](dem::Scene& s) { s.materials[0].cohesion = 0.0; },
       [](dem::Scene& s) { s.materials[0].cohesion = 0.01; }},  // N (a disc weighs ~0.08 N)
      {"pore fluid",
       [](dem::Scene& s) {
         dem::FluidSpec f;
         f.density = 0.0;  // no fluid
         s.set_fluid(f);
       },
       [top](dem::Scene& s) {
         dem::FluidSpec f;
         f.level = 0.5 * top;  // half the pile submerged, some discs cut by the surface
         s.set_fluid(f);
       }},
      {"local damping",
       [](dem::Scene& s) {
         s.settings.damping = dem::DampingKind::Local;
         s.settings.damping_value = 0.0;
       },
       [](dem::Scene& s) {
         s.settings.damping = dem::DampingKind::Local;
         s.settings.damping_value = 0.7;
       }},
      {"moving wall",
       [](dem::Scene& s) {
         s.walls[0].velocity = {0.0, 0.0};
       },
       [](dem::Scene& s) {
         s.walls[0].velocity = {1e-3, 0.0};
       }},  // the box moves sideways
  };

  std::printf("%d discs, %d steps, %d thread(s), best (median) of %d interleaved runs\n", n, steps,
              threads, repeat);
  std::printf("| effect | (a) absent | (b) present, off | (c) on | (a) == (b) bitwise |\n");
  std::printf("|---|---|---|---|---|\n");
  std::vector<std::string> stage_lines;
  for (const Effect& e : effects) {
    dem::Scene off = base, on = base;
    e.off(off), e.on(on);
    std::vector<double> ra, rb, rc;
    std::uint64_t ha = 0, hb = 0;
    std::string stages_a, stages_c;
    for (int k = 0; k < repeat; ++k) {
      const Result a = time_run(base, steps, threads);
      const Result b = time_run(off, steps, threads);
      const Result c = time_run(on, steps, threads);
      ra.push_back(a.rate), rb.push_back(b.rate), rc.push_back(c.rate);
      ha = a.hash, hb = b.hash, stages_a = a.stages, stages_c = c.stages;
    }
    auto best = [](std::vector<double> v) { return *std::max_element(v.begin(), v.end()); };
    auto median = [](std::vector<double> v) {
      std::sort(v.begin(), v.end());
      return v[v.size() / 2];
    };
    std::printf("| %s | %.2f (%.2f) | %.2f (%.2f) | %.2f (%.2f) | %s |\n", e.name, best(ra),
                median(ra), best(rb), median(rb), best(rc), median(rc), ha == hb ? "yes" : "NO");
    std::fflush(stdout);
    stage_lines.push_back(std::string(e.name) + ": (a) " + stages_a + "; (c) " + stages_c);
  }
  std::printf("\nStages (sim:effects()):\n");
  for (const auto& l : stage_lines) std::printf("  %s\n", l.c_str());
  return 0;
}
