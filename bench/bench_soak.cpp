// bench_soak: a long run with checkpoints, to show that memory stays flat.
// Usage: bench_soak [discs=2000] [particle_steps=1e8] [checkpoint_every=1e7 particle-steps]
//                   [threads=1] [dir=.]
// A pile of discs (bench/pile.hpp's material, dt and radii) in a box whose floor has a gate;
// the gate goes away at t = 0.05 s and the pile drains into a bin below, so contacts are made
// and broken all along. Every `checkpoint_every` particle-steps it writes DIR/soak.sandck
// (atomically), reads it back and checks the state hash, and prints VmRSS and VmHWM from
// /proc/self/status. The contact lists grow while the pile first collapses; memory is flat when
// the peak (VmHWM) at the last checkpoint is within 5 % of the peak at the halfway checkpoint
// (nothing accumulates over the second half: no leak in the step, the checkpoint writer or
// reader).
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "pile.hpp"

namespace {

struct Mem {
  long rss_kb = -1, hwm_kb = -1;
};

Mem memory() {
  Mem m;
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f)) {
      std::sscanf(line, "VmRSS: %ld kB", &m.rss_kb);
      std::sscanf(line, "VmHWM: %ld kB", &m.hwm_kb);
    }
    std::fclose(f);
  }
  return m;
}

// The pile of pile_scene(n) over a gated floor, and a bin below.
dem::Scene draining_pile(int n) {
  dem::Scene s = bench::pile_scene(n);
  const std::vector<dem::Vec2> box = s.walls[0].points;  // {0,h}, {0,0}, {w,0}, {w,h}
  const double w = box[2].x, h = box[0].y, gap = 8 * 1.2e-3;
  s.walls.clear();
  auto wall = [&](std::vector<dem::Vec2> pts, double remove_at = INFINITY) {
    dem::WallSpec ws;
    ws.kind = pts.size() == 2 ? dem::WallKind::Segment : dem::WallKind::Polyline;
    ws.points = std::move(pts);
    ws.remove_at = remove_at;
    s.add_wall(ws);
  };
  wall({{0, h}, {0, 0}, {0.5 * (w - gap), 0}});
  wall({{0.5 * (w + gap), 0}, {w, 0}, {w, h}});
  wall({{0.5 * (w - gap), 0}, {0.5 * (w + gap), 0}}, 0.05);                      // the gate
  wall({{-w, -0.2 * h}, {-w, -1.2 * h}, {2 * w, -1.2 * h}, {2 * w, -0.2 * h}});  // the bin
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const int n = argc > 1 ? std::atoi(argv[1]) : 2000;
  const double total = argc > 2 ? std::atof(argv[2]) : 1e8;
  const double every = argc > 3 ? std::atof(argv[3]) : 1e7;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 1;
  const std::string dir = argc > 5 ? argv[5] : ".";
  if (n <= 0 || !(total > 0) || !(every > 0) || threads < 0) {
    std::fprintf(stderr,
                 "usage: bench_soak [discs] [particle_steps] [checkpoint_every] [threads] [dir]\n");
    return 2;
  }
  const Mem start = memory();
  dem::SimulationOptions opt;
  opt.threads = threads;
  dem::Simulation sim(draining_pile(n), opt);
  const Mem built = memory();
  std::printf(
      "discs %d, threads %d, dt %.3g s; VmRSS %ld kB, VmHWM %ld kB at start (before the "
      "simulation: %ld / %ld kB)\n",
      n, omp_get_max_threads(), sim.dt(), built.rss_kb, built.hwm_kb, start.rss_kb, start.hwm_kb);
  std::printf("%10s %12s %8s %8s %9s %11s %11s %9s\n", "step", "part-steps", "blocks", "contacts",
              "ck kB", "VmRSS kB", "VmHWM kB", "wall s");
  const std::string path = (std::filesystem::path(dir) / "soak.sandck").string();
  double done = 0.0, next = every;
  Mem first{}, half{}, last{};
  int checkpoints = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (done < total && sim.blocks().size() > 0) {
    sim.step();
    done += static_cast<double>(sim.blocks().size());
    if (done < next && done < total) continue;
    next += every;
    sim.write_checkpoint(path);
    {
      const dem::Simulation back = dem::Simulation::read_checkpoint(path);
      if (back.state_hash() != sim.state_hash()) {
        std::fprintf(stderr, "checkpoint at step %llu does not read back the same\n",
                     static_cast<unsigned long long>(sim.steps()));
        return 1;
      }
    }
    last = memory();
    if (checkpoints++ == 0) first = last;
    if (done <= 0.5 * total + 0.5 * every) half = last;
    std::printf("%10llu %12.4g %8zu %8d %9.0f %11ld %11ld %9.1f\n",
                static_cast<unsigned long long>(sim.steps()), done, sim.blocks().size(),
                sim.contact_count(), static_cast<double>(std::filesystem::file_size(path)) / 1024.0,
                last.rss_kb, last.hwm_kb,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::fflush(stdout);
  }
  std::remove(path.c_str());
  const double growth = half.hwm_kb > 0 ? 100.0 * (last.hwm_kb - half.hwm_kb) / half.hwm_kb : 0.0;
  std::printf(
      "%d checkpoints, %.4g particle-steps; VmRSS %ld kB at the first checkpoint, %ld kB "
      "halfway, %ld kB at the end; VmHWM %ld -> %ld -> %ld kB (%+.1f%% over the second "
      "half): memory %s\n",
      checkpoints, done, first.rss_kb, half.rss_kb, last.rss_kb, first.hwm_kb, half.hwm_kb,
      last.hwm_kb, growth, growth < 5.0 ? "flat" : "NOT flat");
  return 0;
}
