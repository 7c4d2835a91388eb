// Autosave: the open document written to disk shortly after every edit (and every 30 s while
// there is unsaved work), so a crash loses nothing; the next start offers the recovered scene.
// Rationale: each session holds a lock file (QLockFile, owner's pid inside) beside its autosave;
// a clean close removes both, a crash leaves them, and a later session that can take the stale
// lock knows its owner is gone. Writes are atomic (QSaveFile: write a temporary, then rename),
// so a kill during a write leaves the previous autosave whole. The folder is
// QStandardPaths::AppDataLocation/autosave, or $SAND_AUTOSAVE_DIR (tests).
#pragma once
#include <QLockFile>
#include <QObject>
#include <QTimer>
#include <memory>

#include "scene_document.hpp"

namespace sand::gui {

class Autosave : public QObject {
  Q_OBJECT
 public:
  static constexpr int kDelayMs = 1000;    // after an edit
  static constexpr int kPeriodMs = 30000;  // while there is unsaved work
  static constexpr int kEditsNow = 20;     // this many edits within the delay: save at once

  explicit Autosave(SceneDocument* doc, QObject* parent = nullptr);
  ~Autosave() override;

  static QString directory();
  QString file() const { return file_; }
  bool saveNow();  // false if it could not write (says why in lastError)
  void discard();  // the work is saved or thrown away: no autosave left
  QString lastError() const { return error_; }
  int saves() const { return saves_; }

  // The autosave of a session that did not close cleanly.
  struct Orphan {
    QString file;      // the autosaved scene (a Lua scene script)
    QString original;  // the document's own path ("" for an untitled scene)
    QString lock;
  };
  static QList<Orphan> orphans();
  // Loads an orphan into `doc` as unsaved work (its original path kept), and removes it.
  static bool recover(const Orphan& o, SceneDocument* doc, QString* error);
  static void remove(const Orphan& o);

 signals:
  void saved(const QString& file);

 private:
  void edited();
  SceneDocument* doc_;
  QString file_, error_;
  std::unique_ptr<QLockFile> lock_;
  QTimer delay_, period_;
  int pending_ = 0, saves_ = 0;
};

}  // namespace sand::gui
