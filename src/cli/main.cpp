// sand-run: runs a SAND scene script headless (SCENE-API.md "Running").
//   sand-run SCENE.lua [--time T | --steps N] [--out DIR] [--every K] [--threads N] [--quiet] [--plots]
// Rationale: the command line only; what happens then is in runner.cpp. Every command-line
// mistake exits with status 2 (CLI11's own codes are not part of the contract).
#include <CLI/CLI.hpp>

#include "runner.hpp"

int main(int argc, char** argv) {
  sand::cli::CliOptions o;
  CLI::App app{
      "Runs a SAND scene script without the workbench: VTK frames, stats.csv, checkpoints.",
      "sand-run"};
  app.add_option("scene", o.scene, "the scene script (.lua)")->required()->check(CLI::ExistingFile);
  auto* time =
      app.add_option("--time", o.time, "simulated time to run, s (caps a script that runs itself)")
          ->check(CLI::PositiveNumber);
  auto* steps = app.add_option("--steps", o.steps, "steps to run (caps a script that runs itself)")
                    ->check(CLI::NonNegativeNumber);
  time->excludes(steps);
  app.add_option("--out", o.out, "output folder (frames/, series.pvd, stats.csv)")
      ->capture_default_str();
  app.add_option("--every", o.every, "steps between frames")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--threads", o.threads, "engine threads (0: OpenMP's default)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--quiet,-q", o.quiet, "no progress bar and no summary");
  app.add_flag("--plots", o.plots, "also write PNG plots of the scene's probes into the output folder");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : sand::cli::kExitUsage;
  }
  o.has_time = time->count() > 0;
  o.has_steps = steps->count() > 0;
  return sand::cli::run(o);
}
