// Worker: the simulation's thread. It owns the dem::Simulation, applies the GUI's commands
// between steps, and publishes an immutable Frame every K steps into a FrameMailbox.
// Rationale (DESIGN.md, "Threads and the GUI"): the GUI never touches the engine. Commands are
// queued slot calls (the Worker lives on its own QThread), so they are applied in order and only
// between steps. Running is a chain of short time slices (~20 ms) re-queued on the worker's
// event loop, so a Pause or an edit is applied at most one slice (plus one step) after it is
// sent, however long a run is. Self-driving Lua scripts run inside openFile on this thread;
// they publish frames through the script's after_step hook and honour Pause/Stop through
// thread-safe flags (holdScript, cancelScript) because the event loop is busy while they run.
#pragma once
#include <QObject>
#include <QString>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>

#include "frame.hpp"

class QTemporaryDir;

namespace sand::gui {

class FrameMailbox;

struct WorkerOptions {
  int threads = 0;      // engine threads (0: OpenMP's default)
  QString scripts_dir;  // the project's scripts/ folder for Lua `require`
};

class Worker : public QObject {
  Q_OBJECT
 public:
  Worker(FrameMailbox& mailbox, WorkerOptions opt, QObject* parent = nullptr);
  ~Worker() override;

  // Thread-safe, for a self-driving script that blocks this thread's event loop.
  void cancelScript() { cancel_ = true; }
  void holdScript(bool hold) { hold_ = hold; }
  bool scriptRunning() const { return in_script_; }

 public slots:
  void openFile(const QString& path);  // .lua scene script or .sandck checkpoint
  void openScene(std::shared_ptr<const dem::Scene> scene, const QString& title);
  void run();
  void pause();
  void step(int n);  // n steps, then pause
  void reset();      // back to the state the scene was opened in (paused)
  void removeWall(int id);
  void removeBlock(int id);
  void setDisplayInterval(int k);  // steps between frames, clamped to [1, 100000]

 signals:
  void opened(const QString& title, int blocks, int walls);
  void failed(const QString& message);
  void runningChanged(bool running);
  void unstable(const QString& message, int block, quint64 step);
  void scriptOutput(const QString& line);  // a script's print()

 private:
  using Clock = std::chrono::steady_clock;
  static constexpr std::chrono::microseconds kMinFrameGap{4000};  // <= 250 frames/s to the GUI
  void tick();
  void schedule();
  void setBudget(std::uint64_t steps);
  // Runs up to budget_ steps (dem::Simulation::run with `after` and `looks`); false when the
  // run went unstable or failed (then paused).
  bool runSteps(const std::function<bool()>& after,
                const std::function<bool(std::uint64_t)>& looks);
  void publish(const dem::Simulation& sim);
  // Open: a new scene (the view fits it); Reopen: the scene a script was showing, now run by
  // the GUI; Reset: the same scene back at its start.
  enum class Install { Open, Reopen, Reset };
  void install(std::unique_ptr<dem::Simulation> sim, const QString& title, Install how);
  void markStart(const dem::Simulation& sim);  // Reset will come back to this state
  void openScript(const QString& path, const QString& title);
  bool afterScriptStep(const dem::Simulation& sim);
  void adopt(dem::Simulation&& sim, const QString& title, Install how);
  std::unique_ptr<dem::Simulation> rebuild();

  FrameMailbox& box_;
  WorkerOptions opt_;
  std::unique_ptr<dem::Simulation> sim_;
  // How to get back to the start: rebuild from the scene, or re-read a checkpoint.
  std::shared_ptr<const dem::Scene> start_scene_;
  QString start_checkpoint_;
  std::unique_ptr<QTemporaryDir> tmp_;

  std::uint64_t budget_ = 0;  // steps still to run (huge while running)
  int interval_ = 50;
  bool tick_queued_ = false;
  std::uint64_t serial_ = 0, scene_serial_ = 0;
  QString title_;
  std::shared_ptr<const PolygonShapes> shapes_;
  Clock::time_point published_at_{};
  double publish_seconds_ = 0.0;
  // Steps per second over windows of >= 0.5 s of running.
  Clock::time_point rate_mark_{};
  std::uint64_t rate_steps_ = 0;
  double steps_per_second_ = 0.0;
  std::atomic<bool> in_script_{false};
  bool script_built_ = false;  // the running script built a simulation (its start is marked)
  std::atomic<bool> cancel_{false}, hold_{false};
};

}  // namespace sand::gui
