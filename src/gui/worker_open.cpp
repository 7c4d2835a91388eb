// Worker: opening scene scripts (through the Lua layer's public header) and checkpoints.
// A script that returns a scene is rebuilt from that scene on Reset; a script that returns
// (or ran) a simulation, and a checkpoint, go back to a checkpoint of the state they came with.
#include <QFileInfo>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QThread>

#include "frame_mailbox.hpp"
#include "worker.hpp"

#if SAND_HAVE_LUA
#include "script_runner.hpp"
#endif

namespace sand::gui {

void Worker::openFile(const QString& path) {
  setBudget(0);
  cancel_ = false;
  hold_ = false;
  sim_.reset();  // the previous scene is closed, whatever becomes of this one
  start_scene_.reset();
  start_checkpoint_.clear();
  const QFileInfo fi(path);
  const QString title = fi.fileName();
  try {
    if (!fi.isFile()) {
      emit failed(tr("Cannot open %1: no such file").arg(path));
    } else if (fi.suffix().compare(QLatin1String("sandck"), Qt::CaseInsensitive) == 0) {
      start_scene_.reset();
      start_checkpoint_ = fi.absoluteFilePath();
      install(rebuild(), title, Install::Open);
    } else {
      openScript(fi.absoluteFilePath(), title);
    }
  } catch (const std::exception& e) {
    in_script_ = false;
    emit failed(tr("Cannot open %1: %2").arg(title, QString::fromStdString(e.what())));
  }
}

void Worker::markStart(const dem::Simulation& sim) {
  if (!tmp_) tmp_ = std::make_unique<QTemporaryDir>();
  start_scene_.reset();
  start_checkpoint_ = tmp_->filePath(QStringLiteral("start.sandck"));
  sim.write_checkpoint(start_checkpoint_.toStdString());
}

void Worker::adopt(dem::Simulation&& sim, const QString& title, Install how) {
  if (!script_built_) markStart(sim);
  install(std::make_unique<dem::Simulation>(std::move(sim)), title, how);
}

bool Worker::afterScriptStep(const dem::Simulation& sim) {
  if (sim.steps() % static_cast<std::uint64_t>(interval_) == 0 &&
      Clock::now() - published_at_ >= kMinFrameGap)
    publish(sim);
  if (hold_ && !cancel_) {
    publish(sim);
    emit runningChanged(false);
    while (hold_ && !cancel_) QThread::msleep(20);
    rate_mark_ = Clock::now();
    rate_steps_ = sim.steps();
    emit runningChanged(true);
  }
  return !cancel_;
}

#if SAND_HAVE_LUA

void Worker::openScript(const QString& path, const QString& title) {
  sand::lua::ScriptOptions so;
  so.scripts_dir = opt_.scripts_dir.toStdString();
  so.threads = opt_.threads;
  so.cancel = &cancel_;
  so.on_simulation = [this, title](dem::Simulation& s) {
    // A self-driving script built its simulation: show it while the script runs it, and make
    // its start the state Reset comes back to.
    ++scene_serial_;
    title_ = title;
    shapes_ = polygon_shapes(s);
    markStart(s);
    script_built_ = true;
    rate_mark_ = Clock::now();
    rate_steps_ = s.steps();
    steps_per_second_ = 0.0;
    publish(s);
    emit runningChanged(true);
  };
  so.after_step = [this](dem::Simulation& s) { return afterScriptStep(s); };
  so.print = [this](const std::string& line) { emit scriptOutput(QString::fromStdString(line)); };
  in_script_ = true;
  script_built_ = false;
  sand::lua::ScriptResult r;
  try {
    r = sand::lua::run_file(path.toStdString(), so);
  } catch (const sand::lua::ScriptError& e) {
    in_script_ = false;
    emit runningChanged(false);
    const QString msg = QString::fromStdString(e.what());
    if (e.unstable && e.simulation) {
      adopt(std::move(*e.simulation), title, script_built_ ? Install::Reopen : Install::Open);
      const auto b = QRegularExpression(QStringLiteral("block (\\d+)")).match(msg);
      const auto at = QRegularExpression(QStringLiteral("at step (\\d+)")).match(msg);
      emit unstable(msg, b.hasMatch() ? b.captured(1).toInt() : -1,
                    at.hasMatch() ? at.captured(1).toULongLong() : sim_->steps());
      return;
    }
    emit failed(msg);
    return;
  }
  in_script_ = false;
  emit runningChanged(false);
  if (r.kind == sand::lua::ScriptResult::Kind::Scene && r.scene) {
    start_scene_ = r.scene;
    start_checkpoint_.clear();
    install(rebuild(), title, Install::Open);
  } else if (r.simulation) {  // returned, or the last one the script ran
    adopt(std::move(*r.simulation), title, script_built_ ? Install::Reopen : Install::Open);
  } else {
    emit failed(tr("%1 returned neither a scene nor a simulation").arg(title));
  }
}

#else

void Worker::openScript(const QString& path, const QString&) {
  emit failed(tr("Cannot open %1: this build of sand has no Lua layer (sand_lua)").arg(path));
}

#endif

}  // namespace sand::gui
