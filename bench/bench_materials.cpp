// bench_materials: what a scene's materials cost per particle-step, on the settled 40,000-disc
// benchmark pile (bench/pile.hpp), in alternating runs of one process.
// Usage: bench_materials [N=40000] [steps=300] [threads=1] [--rounds R=3]
// Three scenes of the same physics, so the same state hash:
//   one       the pile as built: discs and box of one material;
//   bed       the box of a second material (stiffer, less friction): the discs still share one,
//             so the pair kernels hoist its parameters (pair_params.hpp: disc_material);
//   two       the bed, and every other disc of a copy of the discs' material: the discs differ
//             in material, so every pair takes its parameters from the table (the four-lane
//             kernel looks them up per lane; SAND_SIMD=sse2 or scalar: the scalar loop).
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include "args.hpp"
#include "pile.hpp"
#include "world.hpp"

namespace {
dem::Scene with_bed(dem::Scene s, bool two) {
  dem::Material bed = s.materials[0];
  bed.name = "bed", bed.kn *= 2.0, bed.friction = 0.3;
  const int b = s.add_material(bed);
  for (dem::WallSpec& w : s.walls) w.material = b;
  if (two) {
    dem::Material copy = s.materials[0];
    copy.name = "copy";
    const int m = s.add_material(copy);
    for (std::size_t k = 1; k < s.blocks.size(); k += 2) s.blocks[k].material = m;
  }
  return s;
}
}  // namespace

int main(int argc, char** argv) {
  int n = 40000, steps = 300, threads = 1, rounds = 3;
  if (!bench::Args("bench_materials [N] [steps] [threads] [--rounds R]")
           .positional(n)
           .positional(steps)
           .positional(threads)
           .option("--rounds", rounds)
           .parse(argc, argv))
    return 2;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const dem::Scene pile = bench::settled_pile(n);
  const char* names[3] = {"one", "bed", "two"};
  std::vector<std::unique_ptr<dem::Simulation>> sims;
  dem::SimulationOptions opt;
  opt.threads = threads;
  for (int v = 0; v < 3; ++v) {
    sims.push_back(std::make_unique<dem::Simulation>(v == 0 ? pile : with_bed(pile, v == 2), opt));
    sims.back()->run(50);  // untimed: the first searches and allocations
  }
  std::vector<double> rate[3];
  for (int r = 0; r < std::max(1, rounds); ++r) {
    std::printf("round %d:", r + 1);
    for (int v = 0; v < 3; ++v) {
      const auto t0 = std::chrono::steady_clock::now();
      sims[v]->run(static_cast<std::uint64_t>(steps));
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rate[v].push_back(n * 1.0 * steps / s);
      std::printf(" %s %.2f M", names[v], rate[v].back() / 1e6);
    }
    std::printf(" p-steps/s\n");
  }
  const double one = bench::median(rate[0]);
  std::printf("%6s %14s %8s %18s %18s\n", "scene", "M p-steps/s", "vs one", "disc_material",
              "state hash");
  for (int v = 0; v < 3; ++v)
    std::printf("%6s %14.2f %8.2f %18d %18llx\n", names[v], bench::median(rate[v]) / 1e6,
                bench::median(rate[v]) / one, sims[v]->world().table.disc_material,
                static_cast<unsigned long long>(sims[v]->state_hash()));
  std::printf("(medians over the rounds; 'bed' and 'two' run the same physics: the same hash)\n");
  return 0;
}
