// The Lua side of SAND: runs scene scripts in a sandbox and turns them into dem::Scene /
// dem::Simulation. Public header of sand_lua (used by src/cli and src/gui).
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "model/scene.hpp"
#include "simulation.hpp"

namespace sand::lua {

// sand.plot{...}: a chart a script asks for (drawn by whoever runs it: sand-run with Qt).
struct PlotSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;
  bool markers = false;  // points instead of a line
};
struct PlotRequest {
  std::string path;  // resolved: inside --out (or beside the script)
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<PlotSeries> series;
};

struct ScriptOptions {
  std::string scripts_dir;  // the project's scripts/ folder (for require); "" = none
  std::string out_dir;      // relative checkpoint paths resolve here if set, else beside the script
  // Lua VM instructions (sim:run time excluded)
  std::uint64_t instruction_limit = 20'000'000'000ull;
  std::size_t memory_limit = 1ull << 30;  // bytes of Lua heap
  int threads = 0;                        // for simulations the script builds (0: default)
  // Called after every step of every sim:run; return false to stop the script (a cap reached:
  // the run ends cleanly, ScriptResult::stopped_at_cap).
  std::function<bool(dem::Simulation&)> after_step;
  // Whether after_step, once a run has made step s, reads the simulation's state rather than
  // only its step count, time, dt and block count (dem::Simulation::run: the steps between may
  // run faster). Unset: every step is read.
  std::function<bool(std::uint64_t)> looks_at;
  // A cap on the steps scripts may run (sand-run --steps/--time): how many more steps `sim`
  // may take. A sim:run asking for more runs that many, then the script stops as above.
  std::function<std::uint64_t(const dem::Simulation&)> steps_left;
  // Called when a script builds a simulation (scene:simulate() or sand.read_checkpoint).
  std::function<void(dem::Simulation&)> on_simulation;
  std::function<void(const std::string&)> print;  // Lua print(); default: stdout
  // sand.plot: draws the request to its path (throws std::runtime_error on failure); unset:
  // sand.plot is an error that says this program cannot draw plots.
  std::function<void(const PlotRequest&)> plot;
  const std::atomic<bool>* cancel = nullptr;  // set to stop a running script
};

struct ScriptResult {
  enum class Kind { Nothing, Scene, Simulation } kind = Kind::Nothing;
  std::shared_ptr<dem::Scene> scene;            // returned scene (or the sim's scene)
  std::shared_ptr<dem::Simulation> simulation;  // returned or last-run simulation
  bool stopped_at_cap = false;
  bool ran = false;       // the script ran a simulation itself (sim:run): self-driving
  double duration = 0.0;  // s, sand.scene{duration = ...} of a returned scene (0: not given)
  std::string file;       // where the returned scene was made (the sand.scene call) ...
  int scene_line = 0;     // ... for messages about it
};

// A script or scene error. what() is "FILE:LINE: message" when a line is known.
struct ScriptError : std::runtime_error {
  std::string file;
  int line = 0;
  std::string message;                          // without the FILE:LINE prefix
  bool unstable = false;                        // the run became unstable (sand-run exit status 3)
  std::shared_ptr<dem::Simulation> simulation;  // for unstable: the sim (rolled back to last good)
  ScriptError(const std::string& what) : std::runtime_error(what) {}
};

// "FILE:LINE: what (key 'k')" for an engine error about a scene the script returned (the line
// of its sand.scene call).
ScriptError scene_error(const ScriptResult& result, const dem::SceneError& e);

ScriptResult run_file(const std::string& path, const ScriptOptions& opt);
ScriptResult run_string(const std::string& code, const std::string& chunkname,
                        const ScriptOptions& opt);
// Workbench generation scripts: the global `scene` is bound to `scene`, which the script edits.
void run_on_scene(const std::string& code, const std::string& chunkname, dem::Scene& scene,
                  const ScriptOptions& opt);

}  // namespace sand::lua
