// bench_peers: SAND and LAMMPS side by side on the identical settled pile (issue #8).
// Usage: bench_peers [N=40000] [steps=10000] [--dir DIR] [--skins S1,S2,...] [--sweep-steps K]
//                    [--rounds R=3] [--threads T] [--tiles T1,T2,...] [--no-lammps] [--unpinned]
// Runs R rounds (LAMMPS then SAND, each the full run) and reports each round's ratio and the
// median: this machine's speed drifts over minutes, so only runs made next to each other compare.
// Both codes of a round run on the same core (bench/pin.hpp: a virtual machine's cores can differ
// by 40 % in speed, and two unpinned runs may land on different ones), round r on the r-th
// allowed core in turn, and the medians are given per core as well; --unpinned leaves the
// placement to the system (as before 2026-12-20). With --threads T > 1 SAND runs unpinned.
// --tiles 1,100 runs bench_scaling's piles instead of N discs (N is then unused; T copies of the
// settled 10,000-disc tile side by side: 1e4 and 1e6 discs), every pile in every round, and prints
// each code's rate over its own rate on the first pile in the same round: how LAMMPS scales on the
// machine beside how SAND does (docs/performance.md, Scaling with N).
// Writes the pile as a LAMMPS data file and input script (same positions, radii, masses,
// stiffnesses, damping, friction, dt, gravity and box walls; `dimension 2`, `fix nve/sphere
// disc`, `fix enforce2d`, `pair_style gran/hooke/history`), runs `lmp` if it is on the PATH
// (first a short run per neighbour skin, then the full run at the fastest skin), then SAND on
// the same scene, and prints both throughputs, the ratio, and the final translational kinetic
// energies and contact counts of both (the same physics: both near the same values).
//
// What cannot be made identical (said in docs/performance.md): LAMMPS's dashpot is per unit of
// effective mass (gamma_n m_eff v_n), SAND's is 2 zeta sqrt(kn m_eff) v_n; gamma_n is set from
// the mean disc, so pairs of other sizes are damped within +-20 % of SAND's. LAMMPS's tangential
// velocity uses the full radii, SAND's the contact point (radius - overlap / 2). Pair forces never
// pull in either (LAMMPS: limit_damping); LAMMPS 2021's fix wall/gran has no such keyword, so its
// wall dashpot may pull a separating disc slightly (a few discs of the pile touch the walls).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../args.hpp"
#include "../pile.hpp"
#include "../pin.hpp"
#include "../tiles.hpp"
#include "contact/restitution.hpp"
#include "world.hpp"

namespace {

struct Result {
  double seconds = 0.0;
  double kinetic = 0.0;  // J, translational
  long contacts = 0;     // disc-disc pairs with d <= r_i + r_j
  bool ok = false;
};

// The scene's parameters, as the LAMMPS script needs them.
struct Params {
  double kn, kt, friction, gamma_pair, gamma_wall, dt, width, height;
};

Params params_of(const dem::Scene& s) {
  const dem::Material& m = s.materials[0];
  const double zeta = dem::zeta_for_restitution(m.restitution);
  const double r_mean = 1.0e-3;  // the mean of radii uniform in [0.8, 1.2] mm
  const double m_mean = m.density * dem::kPi * r_mean * r_mean * s.settings.thickness;
  Params p;
  p.kn = m.kn, p.kt = m.kt, p.friction = m.friction, p.dt = s.settings.dt;
  // SAND: c = 2 zeta sqrt(kn m_eff); LAMMPS: c = gamma m_eff, so gamma = 2 zeta sqrt(kn / m_eff).
  p.gamma_pair = 2.0 * zeta * std::sqrt(m.kn / (0.5 * m_mean));
  p.gamma_wall = 2.0 * zeta * std::sqrt(m.kn / m_mean);
  const dem::WallSpec& box = s.walls[0];
  p.width = box.points[2].x, p.height = box.points[0].y;
  return p;
}

void write_lammps(const dem::Scene& s, const Params& p, const std::string& dir) {
  std::ofstream d(dir + "/pile.data");
  d.precision(17);
  d << "LAMMPS data file: SAND benchmark pile (bench/peers)\n\n"
    << s.blocks.size() << " atoms\n1 atom types\n\n";
  d << "0 " << p.width << " xlo xhi\n0 " << 2.0 * p.height
    << " ylo yhi\n-0.0005 0.0005 zlo zhi\n\n";
  d << "Atoms # sphere\n\n";
  // LAMMPS's read_data takes a density and makes the mass 4/3 pi r^3 density (also in 2d): the
  // per-atom density that gives SAND's disc mass rho pi r^2 t.
  const double rho = s.materials[0].density, t = s.settings.thickness;
  for (std::size_t k = 0; k < s.blocks.size(); ++k) {
    const dem::BlockSpec& b = s.blocks[k];
    const double r = b.radius;
    const double mass = rho * dem::kPi * r * r * t;
    const double dens = mass / (4.0 / 3.0 * dem::kPi * r * r * r);
    d << k + 1 << " 1 " << 2.0 * r << ' ' << dens << ' ' << b.position.x << ' ' << b.position.y
      << " 0\n";
  }
  std::ofstream in(dir + "/in.pile");
  in.precision(17);
  in << "# SAND benchmark pile (bench/peers/bench_peers.cpp writes this): run with\n"
        "#   lmp -in in.pile -var skin 2e-4 -var steps 10000\n"
        "units si\ndimension 2\natom_style sphere\nboundary f f p\ncomm_modify vel yes\n"
        "read_data pile.data\n";
  in << "pair_style gran/hooke/history " << p.kn << ' ' << p.kt << ' ' << p.gamma_pair << " 0.0 "
     << p.friction << " 0 limit_damping\npair_coeff * *\n";
  in << "neighbor ${skin} bin\nneigh_modify delay 0 every 1 check yes\n";
  in << "timestep " << p.dt << "\n";
  in << "fix integrate all nve/sphere disc\nfix plane all enforce2d\nfix weight all gravity 9.81 "
        "vector 0 -1 0\n";
  in << "fix sides all wall/gran hooke/history " << p.kn << ' ' << p.kt << ' ' << p.gamma_wall
     << " 0.0 " << p.friction << " 0 xplane 0 " << p.width << "\n";
  in << "fix floor all wall/gran hooke/history " << p.kn << ' ' << p.kt << ' ' << p.gamma_wall
     << " 0.0 " << p.friction << " 0 yplane 0 NULL\n";
  in << "compute touching all contact/atom\ncompute contacts all reduce sum c_touching\n";
  in << "thermo_style custom step ke c_contacts\nthermo ${steps}\nthermo_modify norm no\nrun "
        "${steps}\n";
}

// Runs lmp in `dir`; reads the loop time and the last thermo line (step, ke, 2 x contacts).
Result run_lammps(const std::string& dir, double skin, int steps) {
  Result r;
  char cmd[1024];
  std::snprintf(
      cmd, sizeof cmd,
      "cd '%s' && OMP_NUM_THREADS=1 lmp -in in.pile -var skin %.6g -var steps %d -log log.lammps "
      "-screen none > lmp.out 2>&1",
      dir.c_str(), skin, steps);
  if (std::system(cmd) != 0) {
    std::fprintf(stderr, "lmp failed: see %s/log.lammps and %s/lmp.out\n", dir.c_str(),
                 dir.c_str());
    return r;
  }
  std::ifstream log(dir + "/log.lammps");
  std::string line;
  bool thermo = false;
  while (std::getline(log, line)) {
    if (line.rfind("Step", 0) == 0 || line.find(" Step ") != std::string::npos) {
      thermo = true;
      continue;
    }
    if (line.rfind("Loop time of", 0) == 0) {
      thermo = false;
      r.ok = std::sscanf(line.c_str(), "Loop time of %lf", &r.seconds) == 1;
      continue;
    }
    if (thermo) {
      long step = 0;
      double ke = 0.0, twice = 0.0;
      if (std::sscanf(line.c_str(), "%ld %lf %lf", &step, &ke, &twice) == 3)
        r.kinetic = ke, r.contacts = std::lround(twice / 2);
    }
  }
  return r;
}

Result run_sand(const dem::Scene& s, int steps, int threads) {
  dem::SimulationOptions opt;
  opt.threads = threads;
  dem::Simulation sim(s, opt);
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(steps);
  Result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const dem::BlockArrays& B = sim.blocks();
  for (std::size_t k = 0; k < B.size(); ++k)
    r.kinetic += 0.5 * B.mass[k] * (B.vx[k] * B.vx[k] + B.vy[k] * B.vy[k]);
  const dem::BlockPairs& P = sim.world().s.pairs;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const int i = P.i[p], j = P.j[p];
    const double dx = B.x[j] - B.x[i], dy = B.y[j] - B.y[i], rs = B.radius[i] + B.radius[j];
    r.contacts += dx * dx + dy * dy <= rs * rs;
  }
  r.ok = true;
  return r;
}

std::vector<double> parse_list(const char* s) {
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) v.push_back(std::atof(item.c_str()));
  return v;
}

// One pile of the run: its scene, the LAMMPS input beside it, the skin LAMMPS ran fastest at, and
// each round's rates (particle-steps per second; 0 where LAMMPS did not run).
struct PileRun {
  int n = 0;
  dem::Scene scene;
  std::string dir;
  double best_skin = 0.0;
  std::vector<double> lmp, sand;
};

// "WHAT, median of K rounds: M (min A, max B)", with `digits` decimals; nothing for no rounds.
void print_spread(const std::string& what, const std::vector<double>& v, int digits) {
  if (v.empty()) return;
  std::printf("%s, median of %zu rounds: %.*f (min %.*f, max %.*f)\n", what.c_str(), v.size(),
              digits, bench::median(v), digits, *std::min_element(v.begin(), v.end()), digits,
              *std::max_element(v.begin(), v.end()));
}

}  // namespace

int main(int argc, char** argv) {
  int n = 40000, steps = 10000, sweep_steps = 1000, threads = 1, rounds = 3;
  std::string dir = "peers-run";
  std::vector<double> skins = {0.8e-4, 1.6e-4, 3.2e-4, 6.4e-4}, tiles;
  bool lammps = true, pinned = true;
  if (!bench::Args("bench_peers [N] [steps] [--dir D] [--skins a,b] [--sweep-steps K] "
                   "[--threads T] [--rounds R] [--tiles T1,T2,...] [--no-lammps] [--unpinned]")
           .positional(n)
           .positional(steps)
           .option("--dir", dir)
           .option("--skins", [&](const char* v) { skins = parse_list(v); })
           .option("--sweep-steps", sweep_steps)
           .option("--threads", threads)
           .option("--tiles", [&](const char* v) { tiles = parse_list(v); })
           .flag("--no-lammps", lammps, false)
           .flag("--unpinned", pinned, false)
           .option("--rounds", rounds)
           .parse(argc, argv))
    return 2;
  rounds = std::max(1, rounds);
  for (double t : tiles)
    if (!(t >= 1.0) || t > 10000.0 || t != static_cast<int>(t)) {
      std::fprintf(stderr, "bench_peers: --tiles wants whole numbers from 1 to 10,000\n");
      return 2;
    }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  // The piles: the settled pile of N discs, or with --tiles bench_scaling's piles (T copies of
  // the settled 10,000-disc tile side by side, mirrored in turn and settled; the same caches).
  std::vector<PileRun> piles;
  if (tiles.empty()) {
    PileRun p;
    p.n = n, p.scene = bench::settled_pile(n), p.dir = dir;
    piles.push_back(std::move(p));
  } else {
    const dem::Scene tile = bench::settled_pile(10000);
    for (double t : tiles) {
      const int k = static_cast<int>(t);
      PileRun p;
      p.scene = bench::settle_tiled(bench::tiled_pile(tile, k, false), k, false,
                                    bench::kTiledSettleSteps, omp_get_num_procs());
      p.n = static_cast<int>(p.scene.blocks.size());
      p.dir = dir + "/tiles-" + std::to_string(k);
      piles.push_back(std::move(p));
    }
  }
  const bool have_lmp = lammps && std::system("command -v lmp > /dev/null 2>&1") == 0;
  if (lammps && !have_lmp)
    std::printf("  lmp is not installed (Debian package `lammps`): SAND only\n");
  // The cores a round runs on (a child process inherits the calling thread's cores).
  const std::vector<int> all = bench::allowed_cpus();
  pinned = pinned && all.size() > 1 && bench::pin_calling_thread({all[0]});
  // A round runs on one named core where a code runs on it alone: LAMMPS, or SAND on one thread
  // (SAND's team runs free on every core).
  const bool core_runs = pinned && (have_lmp || threads == 1);
  for (PileRun& pile : piles) {
    const Params p = params_of(pile.scene);
    std::filesystem::create_directories(pile.dir);
    write_lammps(pile.scene, p, pile.dir);
    std::printf("pile: %d discs, dt %.4g s, kn %.3g N/m, %d steps; LAMMPS input in %s/in.pile\n",
                pile.n, p.dt, p.kn, steps, pile.dir.c_str());
    if (pinned && &pile == &piles.front()) {
      if (threads == 1)
        std::printf(
            "  both codes of a round pinned to one core, the cores in turn (%s); skin sweep "
            "on core %d\n",
            bench::cpu_list(all).c_str(), all[0]);
      else if (have_lmp)
        std::printf(
            "  LAMMPS pinned to one core, the cores in turn (%s), SAND's %d threads free on "
            "every core; skin sweep on core %d\n",
            bench::cpu_list(all).c_str(), threads, all[0]);
      else
        std::printf("  SAND's %d threads free on every core (%s)\n", threads,
                    bench::cpu_list(all).c_str());
    }
    if (!have_lmp) continue;
    double best = 1e300;
    for (double skin : skins) {
      const Result r = run_lammps(pile.dir, skin, sweep_steps);
      if (!r.ok) continue;
      std::printf("  LAMMPS skin %.3g m: %.2f M particle-steps/s (%d steps)\n", skin,
                  pile.n * 1.0 * sweep_steps / r.seconds / 1e6, sweep_steps);
      if (r.seconds < best) best = r.seconds, pile.best_skin = skin;
    }
  }
  const std::string sand_name =
      "SAND (" + std::to_string(threads) + (threads > 1 ? " threads)" : " thread)");
  std::printf("%-6s %-24s %10s %14s %16s %10s\n", "round", "code", "seconds", "M p-steps/s",
              "KE (J)", "contacts");
  for (int round = 1; round <= rounds; ++round) {
    const int core = all[static_cast<std::size_t>(round - 1) % all.size()];
    for (PileRun& pile : piles) {
      if (core_runs) {
        bench::pin_calling_thread({core});
        if (piles.size() > 1)
          std::printf("%-6d core %d, %d discs\n", round, core, pile.n);
        else
          std::printf("%-6d core %d\n", round, core);
      } else if (piles.size() > 1) {
        std::printf("%-6d %d discs\n", round, pile.n);
      }
      Result lmp;
      if (pile.best_skin > 0.0) lmp = run_lammps(pile.dir, pile.best_skin, steps);
      if (pinned && threads > 1) bench::pin_calling_thread(all);  // the team free on every core
      const Result sand = run_sand(pile.scene, steps, threads);
      const double sand_rate = pile.n * 1.0 * steps / sand.seconds;
      const double lmp_rate = lmp.ok ? pile.n * 1.0 * steps / lmp.seconds : 0.0;
      char name[64];
      std::snprintf(name, sizeof name, "LAMMPS (skin %.3g m)", pile.best_skin);
      if (lmp.ok)
        std::printf("%-6d %-24s %10.3f %14.2f %16.6e %10ld\n", round, name, lmp.seconds,
                    lmp_rate / 1e6, lmp.kinetic, lmp.contacts);
      std::printf("%-6d %-24s %10.3f %14.2f %16.6e %10ld\n", round, sand_name.c_str(), sand.seconds,
                  sand_rate / 1e6, sand.kinetic, sand.contacts);
      pile.lmp.push_back(lmp_rate), pile.sand.push_back(sand_rate);
      if (lmp.ok) std::printf("%-6d ratio SAND / LAMMPS: %.2f\n", round, sand_rate / lmp_rate);
    }
  }
  // Each pile's rates and SAND / LAMMPS over the rounds (one pile: per core too, round r ran on
  // core r mod the cores), and with several piles each code's scaling: each round's rate over the
  // same round's rate of the first pile (timed minutes apart, rates would not compare).
  const PileRun& first = piles.front();
  const bool several = piles.size() > 1;
  for (const PileRun& pile : piles) {
    std::vector<double> vs, lmp_scale, sand_scale, lmp_m, sand_m;
    std::vector<std::vector<double>> core_vs(all.size());
    for (std::size_t r = 0; r < pile.sand.size(); ++r) {
      sand_m.push_back(pile.sand[r] / 1e6);
      sand_scale.push_back(pile.sand[r] / first.sand[r]);
      if (pile.lmp[r] <= 0.0) continue;  // LAMMPS did not run
      lmp_m.push_back(pile.lmp[r] / 1e6);
      vs.push_back(pile.sand[r] / pile.lmp[r]);
      core_vs[r % all.size()].push_back(vs.back());
      if (first.lmp[r] > 0.0) lmp_scale.push_back(pile.lmp[r] / first.lmp[r]);
    }
    if (!several) {
      print_spread("ratio SAND / LAMMPS", vs, 2);
      if (pinned)
        for (std::size_t c = 0; c < all.size(); ++c)
          print_spread("  on core " + std::to_string(all[c]), core_vs[c], 2);
      break;
    }
    std::printf("%d discs:\n", pile.n);
    print_spread("  LAMMPS, M particle-steps/s", lmp_m, 2);
    print_spread("  SAND, M particle-steps/s", sand_m, 2);
    print_spread("  SAND / LAMMPS", vs, 2);
    if (&pile == &first) continue;
    const std::string over = "'s rate over its " + std::to_string(first.n) + "-disc rate";
    print_spread("  LAMMPS" + over, lmp_scale, 3);
    print_spread("  SAND" + over, sand_scale, 3);
  }
  return 0;
}
