// ScriptDock: a Lua generation script beside the scene: open, edit (line numbers, Lua colours),
// run it against the current scene, read its output and errors in a console.
// Rationale (DESIGN.md): a script runs on its own thread against a copy of the document's scene
// (sand::lua::run_on_scene, the global `scene`), so the window stays live and Stop (a cancel
// flag the sandbox's instruction hook reads) or the sandbox's own limits end a runaway. When it
// succeeds, the new scene replaces the old in one undo command: one script run = one undo
// step; an error changes nothing and its line is marked in the editor.
#pragma once
#include <QWidget>
#include <atomic>
#include <memory>
#include <thread>

#include "scene_document.hpp"

class QPlainTextEdit;
class QPushButton;
class QLabel;

namespace sand::gui {

class CodeEditor;

class ScriptDock : public QWidget {
  Q_OBJECT
 public:
  explicit ScriptDock(SceneDocument* doc, QWidget* parent = nullptr);
  ~ScriptDock() override;

  CodeEditor* editor() const { return editor_; }
  QPlainTextEdit* console() const { return console_; }
  bool isRunning() const { return running_; }
  QString scriptPath() const { return path_; }
  void setScriptsDir(const QString& dir) { scripts_dir_ = dir; }
  void setInstructionLimit(quint64 n) { instruction_limit_ = n; }

  void openScript(const QString& path);
  void setScript(const QString& code, const QString& name);  // unsaved text under `name`
  bool saveScript(const QString& path);

 public slots:
  void run();
  void stop();

 signals:
  void runningChanged(bool running);
  void finished(bool ok);

 private:
  void done(bool ok, const QString& error, int line, const QString& file,
            std::shared_ptr<dem::Scene> result);
  void print(const QString& line, bool error = false);

  SceneDocument* doc_;
  CodeEditor* editor_;
  QPlainTextEdit* console_;
  QPushButton *run_, *stop_;
  QLabel* name_;
  QString path_, chunk_, scripts_dir_;
  quint64 instruction_limit_ = 2'000'000'000ull;
  std::atomic<bool> cancel_{false};
  std::thread thread_;
  bool running_ = false;
};

}  // namespace sand::gui
