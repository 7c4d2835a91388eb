// bench_scaling: particle-steps per second versus the number of discs (issue #8: within 20 %
// from 10,000 to 1,000,000 discs), and bytes per disc.
// Usage: bench_scaling [steps=100] [max_n=1000000] [threads=1] [--rounds R=3] [--csv FILE]
//                      [--png FILE] [--reorder K] [--shuffle] [--min N] [--warmup W=100]
//                      [--translate] [--settle S=20000] [--unpinned]
// Every pile is the same physical state: the settled 10,000-disc benchmark tile (bench/pile.hpp,
// 100 x 100 discs) repeated side by side in one box, every other copy mirrored, so a pile of N
// discs is N / 10,000 tiles wide and 100 discs high (a pile 1,000 discs high would squeeze its
// bottom discs by 80 % of a radius at kn = 1e5 N/m), then settled as the tile was (at most S
// damped steps, cached: --settle 0 skips it; --translate repeats the tile unmirrored). A pile is
// built from the cached tile, not settled for hours (CLARIFICATIONS.md). --shuffle numbers the
// discs in random order (the order a generator or a long flow leaves them in); --reorder K
// re-orders them spatially every K steps. --png FILE draws each round's rates, and
// FILE-ratio.png each round's ratios to the 10,000-disc pile. On one thread, round r runs on the
// r-th allowed core in turn, pinned (bench/pin.hpp: a virtual machine's cores can differ by 40 %
// in speed, and the system may move a thread between the piles of a round), and the ratios are
// given per core as well; --unpinned leaves the placement to the system (as before 2026-12-20).
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "args.hpp"
#include "pile.hpp"
#include "pin.hpp"
#include "tiles.hpp"
#include "world.hpp"
#ifdef SAND_BENCH_PLOTS
#include "accuracy/plot.hpp"
#endif

namespace {

void shuffle_blocks(dem::Scene& s) {
  std::uint64_t st = 77;
  for (std::size_t k = s.blocks.size(); k > 1; --k) {  // Fisher-Yates, a fixed seed
    st = st * 6364136223846793005ull + 1442695040888963407ull;
    std::swap(s.blocks[k - 1], s.blocks[(st >> 33) % k]);
  }
}

struct Row {
  int n;
  double rate, ratio, bytes_per_disc, contacts_per_disc, searches_per_1000;
};

struct Pile {
  int n = 0;
  std::unique_ptr<dem::Simulation> sim;
  std::vector<double> stage0;  // stage seconds before the timed rounds
  std::vector<double> rates, ratios;
  double seconds = 0.0;
  unsigned long long steps = 0, searches = 0;
};

}  // namespace

int main(int argc, char** argv) {
  int steps = 100, max_n = 1000000, threads = 1, reorder = 0, min_n = 0, rounds = 3, warmup = 100,
      settle_steps = bench::kTiledSettleSteps;
  bool shuffle = false, translate = false, pinned = true;
  std::string csv, png;
  if (!bench::Args("bench_scaling [steps] [max_n] [threads] [--rounds R] [--csv F] [--png F] "
                   "[--reorder K] [--shuffle] [--translate] [--min N] [--warmup W] "
                   "[--settle S] [--unpinned]")
           .positional(steps)
           .positional(max_n)
           .positional(threads)
           .option("--csv", csv)
           .option("--png", png)
           .option("--reorder", reorder)
           .option("--rounds", rounds)
           .flag("--shuffle", shuffle)
           .flag("--translate", translate)
           .option("--min", min_n)
           .option("--warmup", warmup)
           .option("--settle", settle_steps)
           .flag("--unpinned", pinned, false)
           .parse(argc, argv))
    return 2;
  rounds = std::max(1, rounds);
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const dem::Scene tile = bench::settled_pile(10000);
  // Every pile is built first and kept; then each round runs every pile for the same `steps`
  // steps (the same stretch of the same physics at every size), one after the other, and the
  // rates of one round are compared with each other: this machine's speed drifts over minutes,
  // so piles timed minutes apart would not compare.
  std::vector<Pile> piles;
  for (int tiles : {1, 4, 10, 25, 50, 100}) {
    const int n = tiles * 10000;
    if (n > max_n) break;
    if (n < min_n) continue;
    dem::Scene s = bench::settle_tiled(bench::tiled_pile(tile, tiles, translate), tiles, translate,
                                       settle_steps, std::max(threads, omp_get_num_procs()));
    if (shuffle) shuffle_blocks(s);
    s.settings.reorder_every = reorder;
    dem::SimulationOptions opt;
    opt.threads = threads;
    Pile p;
    p.n = n;
    p.sim = std::make_unique<dem::Simulation>(std::move(s), opt);
    // Untimed: the seams between tiles settle; the first searches and allocations.
    p.sim->run(static_cast<std::uint64_t>(std::max(0, warmup)));
    for (const auto& st : p.sim->profile()) p.stage0.push_back(st.seconds);
    piles.push_back(std::move(p));
  }
  if (piles.empty()) return 0;
  const std::vector<int> all = bench::allowed_cpus();
  pinned = pinned && threads == 1 && all.size() > 1 && bench::pin_calling_thread({all[0]});
  std::printf("%d rounds of %d steps of every pile%s\n", rounds, steps,
              pinned ? ", round r pinned to the r-th core in turn" : "");
  for (int r = 0; r < rounds; ++r) {
    const int core = all[static_cast<std::size_t>(r) % all.size()];
    if (pinned) bench::pin_calling_thread({core});
    std::printf("round %d", r + 1);
    if (pinned) std::printf(" (core %d)", core);
    std::printf(":");
    for (Pile& p : piles) {
      const int k = steps;
      const auto searches0 = p.sim->searches();
      const auto t0 = std::chrono::steady_clock::now();
      p.sim->run(k);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      p.seconds += secs, p.steps += k, p.searches += p.sim->searches() - searches0;
      p.rates.push_back(p.n * 1.0 * k / secs);
      p.ratios.push_back(p.rates.back() / piles[0].rates.back());
      std::printf(" %.2f", p.rates.back() / 1e6);
    }
    std::printf(" M p-steps/s\n");
  }
  std::printf("%9s %12s %14s %9s %11s %11s %15s\n", "discs", "steps", "M p-steps/s", "vs 10k",
              "B/disc", "contacts/N", "searches/1000");
  std::vector<Row> rows;
  for (Pile& p : piles) {
    Row r{p.n,
          bench::median(p.rates),
          bench::median(p.ratios),
          p.sim->memory_bytes() / static_cast<double>(p.n),
          p.sim->contact_count() / static_cast<double>(p.n),
          1000.0 * p.searches / p.steps};
    rows.push_back(r);
    const auto prof = p.sim->profile();
    std::string stages;
    for (std::size_t k = 0; k < prof.size(); ++k) {
      char part[96];
      std::snprintf(part, sizeof part, " %s %.1f%%", prof[k].name.c_str(),
                    100.0 * (prof[k].seconds - p.stage0[k]) / p.seconds);
      stages += part;
    }
    std::printf("%9d %12llu %14.2f %9.3f %11.0f %11.3f %15.1f   stages:%s\n", p.n, p.steps,
                r.rate / 1e6, r.ratio, r.bytes_per_disc, r.contacts_per_disc, r.searches_per_1000,
                stages.c_str());
  }
  std::printf("(medians over the rounds; 'vs 10k' is the median of each round's ratio)\n");
  if (pinned)
    for (std::size_t c = 0; c < all.size() && c < static_cast<std::size_t>(rounds); ++c) {
      std::printf("core %d, median of its rounds' ratios to 10k:", all[c]);
      for (const Pile& p : piles) {
        std::vector<double> mine;
        for (std::size_t r = c; r < p.ratios.size(); r += all.size()) mine.push_back(p.ratios[r]);
        std::printf(" %d %.3f", p.n, bench::median(mine));
      }
      std::printf("\n");
    }
  if (!csv.empty()) {
    std::ofstream o(csv);
    o << "discs,particle_steps_per_s,ratio_to_first,bytes_per_disc,contacts_per_disc,"
         "searches_per_1000_steps\n";
    for (const Row& r : rows)
      o << r.n << ',' << r.rate << ',' << r.ratio << ',' << r.bytes_per_disc << ','
        << r.contacts_per_disc << ',' << r.searches_per_1000 << '\n';
  }
#ifdef SAND_BENCH_PLOTS
  if (!png.empty() && !rows.empty()) {
    // Each round's rates as one line (the piles of a round are timed close together; the
    // machine's speed moves between rounds), and each round's ratios to its 10,000-disc rate
    // beside the target's floor (0.8) in a second chart, FILE with "-ratio" before ".png".
    std::vector<acc::Series> rates, ratios;
    for (int r = 0; r < rounds; ++r) {
      acc::Series a{"round " + std::to_string(r + 1), {}, {}}, b = a;
      for (const Pile& p : piles) {
        a.x.push_back(p.n), a.y.push_back(p.rates[static_cast<std::size_t>(r)] / 1e6);
        b.x.push_back(p.n), b.y.push_back(p.ratios[static_cast<std::size_t>(r)]);
      }
      rates.push_back(a), ratios.push_back(b);
    }
    acc::Series floor{"target: 0.8", {}, {}};
    for (const Row& r : rows) floor.x.push_back(r.n), floor.y.push_back(0.8);
    ratios.push_back(floor);
    const std::string title = "settled pile, 100 discs high, " + std::to_string(threads) +
                              " thread(s), " + std::to_string(steps) + " steps a round";
    acc::save_chart_png(png,
                        {"Throughput versus pile size (" + title + ")", "discs",
                         "million particle-steps per second", true, false},
                        rates);
    std::string ratio_png = png;
    const std::size_t dot = ratio_png.rfind(".png");
    ratio_png.insert(dot == std::string::npos ? ratio_png.size() : dot, "-ratio");
    acc::save_chart_png(ratio_png,
                        {"Rate over the same round's 10,000-disc rate (" + title + ")", "discs",
                         "ratio", true, false},
                        ratios);
  }
#else
  if (!png.empty()) std::fprintf(stderr, "bench_scaling: built without Qt Charts: no PNG\n");
#endif
  return 0;
}
