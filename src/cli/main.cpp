// sand-run: runs a SAND scene script headless (SCENE-API.md "Running").
//   sand-run SCENE.lua [--time T | --steps N] [--out DIR] [--every K] [--threads N] [--quiet]
//            [--plots] [--checkpoint-every N]
//   sand-run --restart FILE.sandck (--time T | --steps N) [same options]
// Rationale: the command line only; what happens then is in runner.cpp. Every command-line
// mistake exits with status 2 (CLI11's own codes are not part of the contract).
#include <CLI/CLI.hpp>
#include <cstdio>

#include "runner.hpp"
#include "validators.hpp"

int main(int argc, char** argv) {
  sand::cli::CliOptions o;
  CLI::App app{
      "Runs a SAND scene script without the workbench: VTK frames, stats.csv, checkpoints.",
      "sand-run"};
  auto* scene = app.add_option("scene", o.scene, "the scene script (.lua); not with --restart")
                    ->check(CLI::ExistingFile);
  auto* time =
      app.add_option("--time", o.time, "simulated time to run, s (caps a script that runs itself)")
          ->check(sand::cli::seconds());
  auto* steps = app.add_option("--steps", o.steps, "steps to run (caps a script that runs itself)")
                    ->check(sand::cli::whole_number(0));
  time->excludes(steps);
  app.add_option("--out", o.out, "output folder (frames/, series.pvd, stats.csv)")
      ->capture_default_str();
  app.add_option("--every", o.every, "steps between frames")
      ->check(sand::cli::whole_number(1, 1'000'000'000))
      ->capture_default_str();
  app.add_option("--threads", o.threads, "engine threads (0: OpenMP's default)")
      ->check(sand::cli::whole_number(0, 4096));
  app.add_flag("--quiet,-q", o.quiet, "no progress bar and no summary");
  app.add_flag("--plots", o.plots,
               "also write PNG plots of the scene's probes into the output folder");
  app.add_option("--checkpoint-every", o.checkpoint_every,
                 "steps between checkpoints, written atomically to OUT/checkpoint.sandck (the "
                 "previous one stays valid until the new one is complete)")
      ->check(sand::cli::whole_number(1));
  auto* restart =
      app.add_option("--restart", o.restart,
                     "continue the simulation saved in this checkpoint, bit-identically; "
                     "--steps N / --time T then give the end of the whole run (step N, time T), "
                     "not what is added")
          ->check(CLI::ExistingFile);
  restart->excludes(scene);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : sand::cli::kExitUsage;
  }
  if (o.scene.empty() && o.restart.empty()) {
    std::fprintf(stderr, "sand-run: give a scene script (or --restart FILE)\n%s",
                 app.help().c_str());
    return sand::cli::kExitUsage;
  }
  o.has_time = time->count() > 0;
  o.has_steps = steps->count() > 0;
  return sand::cli::run(o);
}
