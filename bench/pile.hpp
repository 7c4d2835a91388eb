// The benchmark pile of issue #2/#8: discs with radii 0.8-1.2 mm, density 2500, kn = 1e5 N/m,
// kt = kn/2, friction 0.5, a little normal damping (restitution 0.7), gravity, box walls,
// dt = 0.1 sqrt(m_min / kn). Built on a lattice (deterministic radii) and settled.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "model/scene.hpp"
#include "simulation.hpp"

namespace bench {

inline dem::Scene pile_scene(int n, double width_factor = 1.0, double rmin = 0.8e-3,
                             double rmax = 1.2e-3) {
  dem::Scene s;
  dem::Material m;
  m.name = "glass";
  m.density = 2500;
  m.kn = 1e5;
  m.kt = 0.5e5;
  m.friction = 0.5;
  m.restitution = 0.7;
  s.add_material(m);
  const int cols = static_cast<int>(std::ceil(std::sqrt(n * 1.0)));
  const double pitch = 2.0 * rmax * 1.001;
  const double w = (cols + 0.5) * pitch;
  const double wall_w = w * width_factor;
  std::uint64_t st = 2024;
  auto u = [&] {
    st = st * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(st >> 11) * 0x1.0p-53;
  };
  for (int k = 0; k < n; ++k) {
    dem::BlockSpec b;
    const int i = k % cols, j = k / cols;
    b.position = {pitch * (i + 0.5 + 0.5 * (j % 2)), rmax + pitch * 0.8660254037844386 * j};
    b.radius = rmin + (rmax - rmin) * u();
    s.add_block(b);
  }
  const double h = pitch * (n / cols + 2) * 1.2;
  dem::WallSpec box;
  box.kind = dem::WallKind::Polyline;
  box.points = {{0, h}, {0, 0}, {wall_w, 0}, {wall_w, h}};
  s.add_wall(box);
  const double mmin = 2500 * dem::kPi * rmin * rmin;
  s.settings.dt = 0.1 * std::sqrt(mmin / 1e5);
  return s;
}

// `s` with the positions cached in the file `cache` (16 bytes a block, in scene order), if it
// holds them all; otherwise `s` settled under gravity with local damping 0.7, in runs of `chunk`
// steps, until its kinetic energy is below 1e-8 J a block (at most `max_steps`), and its
// positions saved there. The damping is not kept: the scene returned is `s` with new positions.
inline dem::Scene settle_cached(dem::Scene s, const char* cache, int chunk, int max_steps,
                                int threads = 0, const char* label = "discs") {
  if (std::FILE* f = std::fopen(cache, "rb")) {
    std::vector<dem::Vec2> pos(s.blocks.size());
    const bool ok = std::fread(pos.data(), sizeof(dem::Vec2), pos.size(), f) == pos.size();
    std::fclose(f);
    if (ok) {
      for (std::size_t k = 0; k < pos.size(); ++k) s.blocks[k].position = pos[k];
      return s;
    }
  }
  dem::Scene damped = s;
  damped.settings.damping = dem::DampingKind::Local;
  damped.settings.damping_value = 0.7;
  dem::SimulationOptions opt;
  opt.threads = threads;
  dem::Simulation sim(damped, opt);
  const double n = static_cast<double>(s.blocks.size());
  int done = 0;
  while (done < max_steps && (done == 0 || sim.energy().kinetic > 1e-8 * n)) {
    sim.run(static_cast<std::uint64_t>(chunk));
    done += chunk;
  }
  std::fprintf(stderr, "settled %zu %s with local damping in %d steps: KE %.3e J\n",
               s.blocks.size(), label, done, sim.energy().kinetic);
  const dem::BlockArrays& B = sim.blocks();
  for (std::size_t k = 0; k < B.size(); ++k) s.blocks[B.id[k]].position = {B.x[k], B.y[k]};
  if (std::FILE* f = std::fopen(cache, "wb")) {
    for (const dem::BlockSpec& b : s.blocks) std::fwrite(&b.position, sizeof(dem::Vec2), 1, f);
    std::fclose(f);
  }
  return s;
}

// The pile after settling under gravity with local damping (then removed): positions of a
// dense, nearly static packing, as the benchmark's starting state.
inline dem::Scene settled_pile(int n, double width_factor = 1.0, int max_settle_steps = 150000,
                               double rmin = 0.8e-3, double rmax = 1.2e-3) {
  dem::Scene s = pile_scene(n, width_factor, rmin, rmax);
  // Cached: settling a large pile takes longer than the benchmark itself.
  char cache[256];
  if (rmin == 0.8e-3 && rmax == 1.2e-3)  // the benchmark radii: the cache name they always had
    std::snprintf(cache, sizeof cache, "bench-cache-pile-%d-%g.bin", n, width_factor);
  else
    std::snprintf(cache, sizeof cache, "bench-cache-pile-%d-%g-r%g-%g.bin", n, width_factor, rmin,
                  rmax);
  return settle_cached(std::move(s), cache, 5000, max_settle_steps);
}

inline long peak_rss_kb() {
  FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return -1;
  char line[256];
  long kb = -1;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmHWM: %ld kB", &kb) == 1) break;
  std::fclose(f);
  return kb;
}

}  // namespace bench
