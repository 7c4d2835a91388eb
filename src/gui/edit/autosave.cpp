// Autosave and crash recovery (see autosave.hpp).
#include "autosave.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>

#include "scene_writer.hpp"
#include "script_runner.hpp"

namespace sand::gui {

namespace {
const QByteArray kHeader = "-- sand autosave of: ";
}

QString Autosave::directory() {
  const QByteArray env = qgetenv("SAND_AUTOSAVE_DIR");
  if (!env.isEmpty()) return QString::fromLocal8Bit(env);
  return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) +
         QStringLiteral("/autosave");
}

Autosave::Autosave(SceneDocument* doc, QObject* parent) : QObject(parent), doc_(doc) {
  QDir().mkpath(directory());
  const QString base =
      directory() + QStringLiteral("/autosave-%1").arg(QCoreApplication::applicationPid());
  file_ = base + QStringLiteral(".lua");
  lock_ = std::make_unique<QLockFile>(base + QStringLiteral(".lock"));
  lock_->setStaleLockTime(0);
  lock_->tryLock(0);
  delay_.setSingleShot(true);
  delay_.setInterval(kDelayMs);
  period_.setInterval(kPeriodMs);
  connect(&delay_, &QTimer::timeout, this, [this] {
    if (doc_->isModified()) saveNow();
  });
  connect(&period_, &QTimer::timeout, this, [this] {
    if (doc_->isModified()) saveNow();
  });
  period_.start();
  // After the stack has moved (during a command's redo the document is not yet "modified").
  connect(doc_->undoStack(), &QUndoStack::indexChanged, this, &Autosave::edited);
  connect(doc_, &SceneDocument::modifiedChanged, this, [this](bool modified) {
    if (!modified) discard();  // saved, or undone back to the saved state
  });
}

Autosave::~Autosave() = default;  // a crash never gets here: the files stay for recovery

void Autosave::edited() {
  if (!doc_->isModified()) return;  // back at the saved state (modifiedChanged discards)
  if (++pending_ >= kEditsNow) return void(saveNow());
  if (!delay_.isActive()) delay_.start();  // not restarted: a long drag still saves every second
}

bool Autosave::saveNow() {
  delay_.stop();
  pending_ = 0;
  QSaveFile f(file_);
  const QByteArray text =
      kHeader + doc_->path().toUtf8() + "\n" +
      QByteArray::fromStdString(sand::lua::write_scene_lua(doc_->scene(), "autosave"));
  if (!f.open(QIODevice::WriteOnly) || f.write(text) != text.size() || !f.commit()) {
    error_ = f.errorString();
    return false;
  }
  ++saves_;
  emit saved(file_);
  return true;
}

void Autosave::discard() {
  delay_.stop();
  pending_ = 0;
  QFile::remove(file_);
}

QList<Autosave::Orphan> Autosave::orphans() {
  QList<Orphan> out;
  const QDir dir(directory());
  const QString own = QStringLiteral("autosave-%1.lua").arg(QCoreApplication::applicationPid());
  for (const QFileInfo& fi :
       dir.entryInfoList({QStringLiteral("autosave-*.lua")}, QDir::Files, QDir::Time)) {
    if (fi.fileName() == own) continue;
    Orphan o;
    o.file = fi.absoluteFilePath();
    o.lock = o.file.chopped(4) + QStringLiteral(".lock");
    {
      QLockFile l(o.lock);
      l.setStaleLockTime(0);
      if (!l.tryLock(0)) continue;  // its session is still running
      l.unlock();                   // (removes the lock file; the autosave stays)
    }
    QFile f(o.file);
    if (f.open(QIODevice::ReadOnly)) {
      const QByteArray first = f.readLine().trimmed();
      if (first.startsWith(kHeader)) o.original = QString::fromUtf8(first.mid(kHeader.size()));
    }
    out << o;
  }
  return out;
}

bool Autosave::recover(const Orphan& o, SceneDocument* doc, QString* error) {
  sand::lua::ScriptOptions opt;
  opt.steps_left = [](const dem::Simulation&) -> std::uint64_t { return 0; };
  try {
    const sand::lua::ScriptResult r = sand::lua::run_file(o.file.toStdString(), opt);
    if (r.kind != sand::lua::ScriptResult::Kind::Scene || !r.scene) {
      if (error) *error = QObject::tr("%1 holds no scene").arg(o.file);
      return false;
    }
    doc->reset(*r.scene, o.original);
    doc->markRecovered();
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  remove(o);
  return true;
}

void Autosave::remove(const Orphan& o) {
  QFile::remove(o.file);
  QFile::remove(o.lock);
}

}  // namespace sand::gui
