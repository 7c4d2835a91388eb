// SceneDocument: the scene being edited, its file, and its undo stack.
// Rationale (Tiled's Document): the model (dem::Scene) is plain data with no signals; the
// document owns it and a QUndoStack, and every change goes through a QUndoCommand that calls
// one of the document's change functions, which announce what changed. Tools, panels and
// scripts only ever push commands, so every edit can be undone, and "modified" is simply
// "the undo stack is not at its clean index". A run takes a copy of the scene.
#pragma once
#include <QObject>
#include <QSet>
#include <QString>
#include <QUndoStack>

#include "model/scene.hpp"

namespace sand::gui {

class SceneDocument : public QObject {
  Q_OBJECT
 public:
  explicit SceneDocument(QObject* parent = nullptr);

  const dem::Scene& scene() const { return scene_; }
  QUndoStack* undoStack() { return &stack_; }
  QString path() const { return path_; }
  QString displayName() const;
  bool isModified() const { return !stack_.isClean(); }
  quint64 serial() const { return serial_; }              // changes whenever the scene changes
  quint64 documentSerial() const { return doc_serial_; }  // changes when another scene is loaded

  // A new document (empty scene with one default material), replacing this one's content.
  void reset(dem::Scene scene, const QString& path);
  // Loads a scene script; false (and `error` says why: FILE:LINE: message) if it cannot be
  // edited (a script error, or a script that runs a simulation itself: `self_driving`).
  bool load(const QString& path, QString* error, bool* self_driving = nullptr);
  // The scene a self-driving script has built when it first calls sim:run (an example's set-up),
  // as a new untitled document: saving it never overwrites the script.
  bool loadBuiltScene(const QString& path, QString* error);
  // Writes the scene as a Lua script (atomically: a crash never leaves a half-written file).
  bool save(const QString& path, QString* error);
  void setScriptsDir(const QString& dir) { scripts_dir_ = dir; }  // for `require` in scenes
  QString scriptsDir() const { return scripts_dir_; }
  // Marks the current state as unsaved work restored from an autosave.
  void markRecovered();

  // The selection (block and wall indices); not part of the undo history.
  const QSet<int>& selectedBlocks() const { return sel_blocks_; }
  const QSet<int>& selectedWalls() const { return sel_walls_; }
  void setSelection(QSet<int> blocks, QSet<int> walls);
  void clearSelection() { setSelection({}, {}); }

  // Change functions: called only by undo commands (edit_commands.hpp).
  dem::Scene& mutableScene() { return scene_; }
  void announce();  // after any change by a command: selection pruned, changed() emitted

 signals:
  void changed();  // the scene changed
  void selectionChanged();
  void modifiedChanged(bool modified);
  void pathChanged(const QString& path);
  void loaded();  // another scene was loaded (the view refits)

 private:
  dem::Scene scene_;
  QString path_, scripts_dir_;
  QUndoStack stack_;
  QSet<int> sel_blocks_, sel_walls_;
  quint64 serial_ = 1, doc_serial_ = 1;
};

// An empty scene with one material ("rock") ready to draw in.
dem::Scene default_scene();

}  // namespace sand::gui
