// sand-run: running a scene script and its simulations (see runner.hpp).
// Rationale: one Driver sees every step, whoever runs it: sand-run itself (a returned scene or
// simulation) or the script (sim:run, through ScriptOptions::after_step). It writes the frames
// and stats through one dem::io::RunOutput, so a self-driving script's frames are numbered
// continuously, enforces the --steps/--time cap on the total, and draws the progress bar.
#include "runner.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "io/probe_csv.hpp"
#include "io/run_output.hpp"
#include "plots.hpp"
#include "progress.hpp"
#include "script_runner.hpp"
#include "simulation.hpp"

namespace sand::cli {

namespace {

namespace fs = std::filesystem;

// scripts/ (the Lua library): $SAND_SCRIPTS_DIR, beside the program, installed, or the source tree.
std::string find_scripts_dir() {
  if (const char* env = std::getenv("SAND_SCRIPTS_DIR")) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::vector<fs::path> candidates;
  if (!ec) {
    candidates.push_back(exe.parent_path() / "scripts");
    candidates.push_back(exe.parent_path() / ".." / "share" / "sand" / "scripts");
  }
#ifdef SAND_SOURCE_SCRIPTS_DIR
  candidates.emplace_back(SAND_SOURCE_SCRIPTS_DIR);
#endif
  for (const fs::path& p : candidates)
    if (fs::is_directory(p, ec)) return p.string();
  return {};
}

class Driver {
 public:
  Driver(const CliOptions& o, bool capping)
      : o_(o), capping_(capping), progress_(!o.quiet && isatty(2)) {}

  // A simulation starts (built by the script, or by sand-run): its first frame.
  void attach(const dem::Simulation& sim) {
    if (!out_) out_ = std::make_unique<dem::io::RunOutput>(o_.out, o_.every);
    out_->write_now(sim);
  }

  // After every step: outputs and progress (the cap is steps_left's business).
  bool after_step(const dem::Simulation& sim) {
    ++steps_;
    sim_time_ += sim.dt();
    particle_steps_ += static_cast<double>(sim.blocks().size());
    if (out_) out_->after_step(sim);
    if (checkpoints_at(sim.steps())) checkpoint(sim);
    progress_.update(fraction(), steps_, sim_time_);
    return true;
  }

  // Whether after_step, once the run has made step s, reads the state (a frame and a stats row,
  // a checkpoint) rather than only counting: between two steps it does not read, the engine may
  // leave a step's kick to the next drift (dem::Simulation::run).
  bool looks_at(std::uint64_t s) const { return (out_ && out_->writes_at(s)) || checkpoints_at(s); }
  bool checkpoints_at(std::uint64_t s) const {
    return o_.checkpoint_every > 0 && s % static_cast<std::uint64_t>(o_.checkpoint_every) == 0;
  }

  // How many more steps of `sim` the cap allows (scripts that run themselves).
  std::uint64_t steps_left(const dem::Simulation& sim) {
    std::uint64_t left = ~0ull;
    if (o_.has_steps) left = o_.steps > steps_ ? o_.steps - steps_ : 0;
    if (o_.has_time) {
      const double t = std::ceil((o_.time - sim_time_) / sim.dt() * (1.0 - 1e-12));
      left = t <= 0.0 ? 0 : t < 1e18 ? static_cast<std::uint64_t>(t) : left;
    }
    return left;
  }

  // The run is over: the last frame of `sim` and the summary (`stopped`: by the cap).
  void finish(const dem::Simulation* sim, bool stopped = false) {
    progress_.clear();
    if (sim && out_) out_->write_now(*sim);
    if (sim) write_probes(*sim);
    if (stopped) {
      if (o_.has_steps)
        std::printf("stopped at the --steps cap (%llu steps)\n",
                    static_cast<unsigned long long>(o_.steps));
      else
        std::printf("stopped at the --time cap (%g s simulated)\n", o_.time);
    }
    if (o_.quiet) return;
    const double wall = std::chrono::duration<double>(Clock::now() - start_).count();
    std::printf("%llu steps, %.6g s simulated, %.3g s wall, %.3g particle-steps/s",
                static_cast<unsigned long long>(steps_), sim_time_, wall,
                wall > 0 ? particle_steps_ / wall : 0.0);
    if (out_) std::printf("; %d frames in %s/", out_->frames(), o_.out.c_str());
    std::printf("\n");
    std::fflush(stdout);
  }

  int unstable(const std::string& msg, const std::shared_ptr<dem::Simulation>& sim) {
    progress_.clear();
    std::fprintf(stderr, "%s\n", msg.c_str());
    if (!sim) return kExitUnstable;
    const fs::path beside =
        fs::path(o_.scene.empty() ? o_.restart : o_.scene).parent_path() / "last-good.sandck";
    for (const fs::path& path : {fs::path(o_.out) / "last-good.sandck", beside}) {
      try {
        std::error_code ec;
        fs::create_directories(path.parent_path().empty() ? fs::path(".") : path.parent_path(), ec);
        sim->write_checkpoint(path.string(), sim->last_good());
        std::fprintf(stderr, "the last good state (step %llu, t = %.6g s) is in %s\n",
                     static_cast<unsigned long long>(sim->steps()), sim->time(),
                     path.string().c_str());
        break;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "could not write the last good state to %s: %s\n",
                     path.string().c_str(), e.what());
      }
    }
    return kExitUnstable;
  }

  void print(const std::string& s) {
    progress_.clear();
    std::fwrite(s.data(), 1, s.size(), stdout);
    std::fputc('\n', stdout);
    std::fflush(stdout);
  }

  // The probes' CSV files (and with --plots their PNG plots) of the run's last simulation.
  void write_probes(const dem::Simulation& sim) {
    try {
      const std::vector<std::string> csv = dem::io::write_probe_csvs(sim, o_.out);
      if (!o_.quiet && !csv.empty())
        std::printf("probes: %zu CSV files in %s/\n", csv.size(), o_.out.c_str());
      if (!o_.plots) return;
      if (!plots_available()) {
        std::fprintf(
            stderr,
            "--plots: this sand-run was built without Qt, so it draws no plots (the CSV files "
            "are written)\n");
        return;
      }
      if (!sim.probes()) {
        std::fprintf(
            stderr,
            "--plots: the scene declares no probes (scene:station, scene:track, scene:front, "
            "scene:segregation), so there is nothing to plot\n");
        return;
      }
      const std::vector<std::string> png = write_probe_plots(sim, o_.out);
      if (!o_.quiet) std::printf("plots: %zu PNG files in %s/\n", png.size(), o_.out.c_str());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sand-run: probes: %s\n", e.what());
    }
  }

  // --checkpoint-every: OUT/checkpoint.sandck, atomically (the previous one stays whole until
  // the new one is complete and renamed over it).
  void checkpoint(const dem::Simulation& sim) {
    const fs::path path = fs::path(o_.out) / "checkpoint.sandck";
    fs::create_directories(fs::path(o_.out));
    sim.write_checkpoint(path.string());
  }

  void clear_progress() { progress_.clear(); }
  // sand-run runs n steps itself: no cap, the bar counts towards n.
  void run_for(std::uint64_t n) { capping_ = false, total_steps_ = n; }

 private:
  using Clock = std::chrono::steady_clock;
  double fraction() const {
    if (total_steps_ > 0) return static_cast<double>(steps_) / static_cast<double>(total_steps_);
    if (capping_ && o_.has_steps && o_.steps > 0)
      return static_cast<double>(steps_) / static_cast<double>(o_.steps);
    if (capping_ && o_.has_time) return sim_time_ / o_.time;
    return -1.0;
  }
  CliOptions o_;
  bool capping_;
  Progress progress_;
  std::unique_ptr<dem::io::RunOutput> out_;
  std::uint64_t steps_ = 0, total_steps_ = 0;
  double sim_time_ = 0.0, particle_steps_ = 0.0;
  Clock::time_point start_ = Clock::now();
};

// A returned scene or simulation: sand-run runs it for --steps, --time or the scene's duration.
// The step an uninterrupted run for `time` ends at: ceil(time / dt) (less a rounding guard).
// False (with a message) when that is more steps than a run can count.
bool steps_for_time(double time, double dt, std::uint64_t& steps) {
  const double n = std::ceil(time / dt * (1.0 - 1e-12));
  if (!(n < 1e18)) {
    std::fprintf(stderr, "sand-run: --time %g is too many steps of dt = %g s\n", time, dt);
    return false;
  }
  steps = static_cast<std::uint64_t>(n);
  return true;
}

// Runs n steps of sim under the driver (progress, frames, checkpoints) and finishes the output.
int drive(Driver& d, const std::shared_ptr<dem::Simulation>& sim, std::uint64_t n) {
  d.run_for(n);
  d.attach(*sim);
  try {
    sim->run(
        n, [&]() { return d.after_step(*sim); }, [&](std::uint64_t s) { return d.looks_at(s); });
  } catch (const dem::UnstableError& e) {
    return d.unstable(e.what(), sim);
  }
  d.finish(sim.get());
  return kExitOk;
}

int run_returned(const CliOptions& o, const lua::ScriptResult& res, Driver& d) {
  double time = o.time;
  bool by_time = o.has_time;
  if (!o.has_steps && !o.has_time) {
    if (res.duration > 0.0) {
      time = res.duration, by_time = true;
    } else {
      std::fprintf(stderr,
                   "%s returns a %s: say how long to run it with --time T or --steps N (or give "
                   "sand.scene a duration)\n",
                   o.scene.c_str(),
                   res.kind == lua::ScriptResult::Kind::Scene ? "scene" : "simulation");
      return kExitUsage;
    }
  }
  std::shared_ptr<dem::Simulation> sim = res.simulation;
  if (!sim) {
    try {
      dem::SimulationOptions so;
      so.threads = o.threads;
      sim = std::make_shared<dem::Simulation>(*res.scene, so);
    } catch (const dem::SceneError& e) {
      std::fprintf(stderr, "%s\n", lua::scene_error(res, e).what());
      return kExitScript;
    }
  }
  std::uint64_t n = o.steps;
  if (by_time && !steps_for_time(time, sim->dt(), n)) return kExitUsage;
  return drive(d, sim, n);
}

// --restart FILE: the checkpoint's simulation, run by sand-run up to step N (--steps N) or to
// the step an uninterrupted run for --time T would end at, so a restarted run ends where the
// original would have, bit-identically.
int run_restart(const CliOptions& o) {
  if (!o.has_steps && !o.has_time) {
    std::fprintf(stderr,
                 "sand-run: --restart needs --steps N or --time T (where the whole run ends)\n");
    return kExitUsage;
  }
  std::shared_ptr<dem::Simulation> sim;
  try {
    dem::SimulationOptions so;
    so.threads = o.threads;
    sim = std::make_shared<dem::Simulation>(dem::Simulation::read_checkpoint(o.restart, so));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kExitScript;
  }
  std::uint64_t end = o.steps;
  if (!o.has_steps && !steps_for_time(o.time, sim->dt(), end)) return kExitUsage;
  Driver d(o, false);
  return drive(d, sim, end > sim->steps() ? end - sim->steps() : 0);
}

int run_script(const CliOptions& o) {
  Driver d(o, true);
  lua::ScriptOptions so;
  so.scripts_dir = find_scripts_dir();
  so.out_dir = o.out;
  so.threads = o.threads;
  so.on_simulation = [&](dem::Simulation& sim) { d.attach(sim); };
  so.after_step = [&](dem::Simulation& sim) { return d.after_step(sim); };
  so.looks_at = [&](std::uint64_t s) { return d.looks_at(s); };
  if (o.has_steps || o.has_time)
    so.steps_left = [&](const dem::Simulation& sim) { return d.steps_left(sim); };
  so.print = [&](const std::string& s) { d.print(s); };
  so.plot = [](const lua::PlotRequest& r) { draw_plot(r); };
  lua::ScriptResult res;
  try {
    res = lua::run_file(o.scene, so);
  } catch (const lua::ScriptError& e) {
    if (e.unstable) {
      std::string msg = e.what();
      if (e.line > 0) msg += " (in sim:run at " + e.file + ":" + std::to_string(e.line) + ")";
      return d.unstable(msg, e.simulation);
    }
    d.clear_progress();
    std::fprintf(stderr, "%s\n", e.what());
    return kExitScript;
  }
  if (res.ran || res.stopped_at_cap) {
    d.finish(res.simulation.get(), res.stopped_at_cap);
    return kExitOk;
  }
  if (res.kind != lua::ScriptResult::Kind::Nothing) return run_returned(o, res, d);
  if (!o.quiet)
    std::printf("%s built no simulation to run (return a scene, or call sim:run)\n",
                o.scene.c_str());
  return kExitOk;
}

}  // namespace

int run(const CliOptions& o) {
  if (o.threads > 0) omp_set_num_threads(o.threads);
  try {
    return o.restart.empty() ? run_script(o) : run_restart(o);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sand-run: %s\n", e.what());
    return kExitScript;
  }
}

}  // namespace sand::cli
