// sand-run's work once the command line is parsed: run the script, drive or cap the
// simulation, write the outputs, and map the outcome to the exit status (SCENE-API.md).
#pragma once
#include <cstdint>
#include <string>

namespace sand::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitScript = 1;    // script or scene error
inline constexpr int kExitUsage = 2;     // bad command line
inline constexpr int kExitUnstable = 3;  // the run became unstable

struct CliOptions {
  std::string scene;  // the script
  bool has_time = false;
  double time = 0.0;  // s, --time
  bool has_steps = false;
  std::uint64_t steps = 0;             // --steps
  std::string out = "out";             // --out
  int every = 100;                     // --every: steps between frames
  int threads = 0;                     // --threads (0: OpenMP's default)
  bool quiet = false;                  // --quiet
  bool plots = false;                  // --plots: PNG plots of the probes into --out
  std::uint64_t checkpoint_every = 0;  // --checkpoint-every: steps between checkpoints (0: none)
  std::string restart;                 // --restart: the checkpoint to continue
};

int run(const CliOptions& o);

}  // namespace sand::cli
