// Worker: commands, the run loop of time slices, and frame publishing.
#include "worker.hpp"

#include <QMetaObject>
#include <QTemporaryDir>
#include <algorithm>
#include <limits>

#include "frame_mailbox.hpp"

namespace sand::gui {

namespace {
constexpr auto kSlice = std::chrono::milliseconds(20);  // run this long, then yield
constexpr std::uint64_t kForever = std::numeric_limits<std::uint64_t>::max();
}  // namespace

Worker::Worker(FrameMailbox& mailbox, WorkerOptions opt, QObject* parent)
    : QObject(parent), box_(mailbox), opt_(std::move(opt)) {}

Worker::~Worker() = default;

void Worker::setBudget(std::uint64_t steps) {
  const bool was = budget_ > 0;
  budget_ = sim_ ? steps : 0;
  const bool now = budget_ > 0;
  if (now && !was) {
    rate_mark_ = Clock::now();
    rate_steps_ = sim_->steps();
  }
  if (now) schedule();
  if (now != was) emit runningChanged(now);
}

void Worker::run() {
  setBudget(kForever);
}

void Worker::pause() {
  if (budget_ == 0) return;
  setBudget(0);
  if (sim_) publish(*sim_);
}

void Worker::step(int n) {
  if (!sim_ || n <= 0) return;
  setBudget(static_cast<std::uint64_t>(n));
}

void Worker::setDisplayInterval(int k) {
  interval_ = std::clamp(k, 1, 100000);
}

void Worker::schedule() {
  if (tick_queued_) return;
  tick_queued_ = true;
  QMetaObject::invokeMethod(this, &Worker::tick, Qt::QueuedConnection);
}

void Worker::tick() {
  tick_queued_ = false;
  if (!sim_ || budget_ == 0) return;
  const auto t0 = Clock::now();
  // The slice's steps in one run: between the steps nothing reads (a frame goes out only at a
  // multiple of the display interval), a step's kick may wait for the next step's drift
  // (dem::Simulation::run); the run ends with the state whole when this stops it.
  const std::uint64_t every = static_cast<std::uint64_t>(interval_);
  const auto after = [&] {
    if (budget_ != kForever) --budget_;
    if (budget_ == 0) return false;
    if (sim_->steps() % every == 0 && Clock::now() - published_at_ >= kMinFrameGap) publish(*sim_);
    return Clock::now() - t0 < kSlice;
  };
  if (!runSteps(after, [every](std::uint64_t s) { return s % every == 0; })) return;
  if (budget_ == 0) {
    publish(*sim_);
    emit runningChanged(false);
    return;
  }
  schedule();
}

bool Worker::runSteps(const std::function<bool()>& after,
                      const std::function<bool(std::uint64_t)>& looks) {
  try {
    sim_->run(budget_, after, looks);
    return true;
  } catch (const dem::UnstableError& e) {
    budget_ = 0;
    publish(*sim_);  // the rolled-back state
    QString msg = QString::fromStdString(e.what());
    msg +=
        tr(" — rolled back to step %1 (t = %2 s)").arg(sim_->steps()).arg(sim_->time(), 0, 'g', 6);
    emit unstable(msg, e.block, e.step);
  } catch (const std::exception& e) {
    budget_ = 0;
    publish(*sim_);
    emit failed(tr("The step failed: %1").arg(QString::fromStdString(e.what())));
  }
  emit runningChanged(false);
  return false;
}

void Worker::publish(const dem::Simulation& sim) {
  const auto t0 = Clock::now();
  if ((budget_ > 0 || in_script_) && t0 - rate_mark_ >= std::chrono::milliseconds(500)) {
    const double secs = std::chrono::duration<double>(t0 - rate_mark_).count();
    steps_per_second_ = static_cast<double>(sim.steps() - rate_steps_) / secs;
    rate_mark_ = t0;
    rate_steps_ = sim.steps();
  }
  FrameStats st;
  st.serial = ++serial_;
  st.scene_serial = scene_serial_;
  st.title = title_.toStdString();
  st.steps_per_second = steps_per_second_;
  st.publish_seconds = publish_seconds_;
  st.running = budget_ > 0 || (in_script_ && !hold_);
  st.shapes = shapes_;
  box_.post(capture_frame(sim, st));
  published_at_ = Clock::now();
  publish_seconds_ += std::chrono::duration<double>(published_at_ - t0).count();
}

void Worker::removeWall(int id) {
  if (!sim_) return;
  try {
    sim_->remove_wall(id);
  } catch (const std::exception& e) {
    emit failed(tr("Cannot delete wall %1: %2").arg(id).arg(QString::fromStdString(e.what())));
    return;
  }
  publish(*sim_);
}

void Worker::removeBlock(int id) {
  if (!sim_) return;
  try {
    sim_->remove_block(id);
  } catch (const std::exception& e) {
    emit failed(tr("Cannot delete block %1: %2").arg(id).arg(QString::fromStdString(e.what())));
    return;
  }
  publish(*sim_);
}

void Worker::install(std::unique_ptr<dem::Simulation> sim, const QString& title, Install how) {
  setBudget(0);
  sim_ = std::move(sim);
  if (how == Install::Open) ++scene_serial_;
  title_ = title;
  shapes_ = polygon_shapes(*sim_);
  steps_per_second_ = 0.0;
  publish_seconds_ = 0.0;
  publish(*sim_);
  if (how != Install::Reset)
    emit opened(title, static_cast<int>(sim_->blocks().size()),
                static_cast<int>(sim_->scene().walls.size()));
}

void Worker::reset() {
  if (!sim_) return;
  try {
    install(rebuild(), title_, Install::Reset);
  } catch (const std::exception& e) {
    emit failed(tr("Reset failed: %1").arg(QString::fromStdString(e.what())));
  }
}

std::unique_ptr<dem::Simulation> Worker::rebuild() {
  dem::SimulationOptions so;
  so.threads = opt_.threads;
  if (start_scene_) return std::make_unique<dem::Simulation>(*start_scene_, so);
  return std::make_unique<dem::Simulation>(
      dem::Simulation::read_checkpoint(start_checkpoint_.toStdString()));
}

void Worker::openScene(std::shared_ptr<const dem::Scene> scene, const QString& title) {
  setBudget(0);
  try {
    start_scene_ = std::move(scene);
    start_checkpoint_.clear();
    install(rebuild(), title, Install::Open);
  } catch (const std::exception& e) {
    emit failed(tr("Cannot open %1: %2").arg(title, QString::fromStdString(e.what())));
  }
}

}  // namespace sand::gui
