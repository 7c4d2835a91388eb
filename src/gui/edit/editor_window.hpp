// EditorUi: the workbench's editing half, attached to the MainWindow: the scene document and
// its undo stack, the tools and their tool bar, the Scene dock (selection properties,
// materials, settings), the Script dock and its Scripts menu, New/Save/Save As, autosave and
// crash recovery, and the switch between editing the scene and running a copy of it.
// Rationale: MainWindow stays the run viewer it was (it calls in here at four points: open,
// run, close, and its menus); everything about editing lives in src/gui/edit.
#pragma once
#include <QObject>
#include <QString>

class QAction;
class QActionGroup;
class QMainWindow;
class QDockWidget;

namespace sand::gui {

class Session;
class SceneView;
class SceneDocument;
class Editor;
class Autosave;
class ScriptDock;
class PropertiesPanel;
class MaterialsPanel;
class SettingsPanel;
enum class ToolId;

class EditorUi : public QObject {
  Q_OBJECT
 public:
  EditorUi(QMainWindow* window, Session* session, SceneView* view, const QString& scripts_dir);
  ~EditorUi() override;

  SceneDocument* document() const { return doc_; }
  Editor* editor() const { return editor_; }
  Autosave* autosave() const { return autosave_; }
  ScriptDock* scriptDock() const { return script_; }
  PropertiesPanel* properties() const { return props_; }
  MaterialsPanel* materials() const { return materials_; }
  SettingsPanel* settings() const { return settings_; }
  QAction* toolAction(ToolId id) const;

  bool isEditing() const;
  // Opens a scene script for editing; false when it is not one to edit (a checkpoint, or a
  // script that runs a simulation itself): the window then opens it in the viewer.
  bool openFile(const QString& path);
  bool save();
  bool saveAs(const QString& path = {});  // asks for a path when none is given
  void newScene();
  // Unsaved work: asks to save, discard or cancel ($SAND_UNSAVED = save|discard answers for
  // tests). False: cancelled.
  bool maybeClose();
  void closed();  // a clean close: the autosave goes

 public slots:
  void runScene();       // the run takes a copy of the scene and starts
  void editScene();      // back to the document (the run pauses)
  void showRun();        // the view shows the session's frames (a scene opened in the viewer)
  void offerRecovery();  // autosaves of crashed sessions: offered ($SAND_RECOVER = yes|no)

 private:
  void createActions();
  void createDocks();
  void updateTitle();
  void message(const QString& m);

  QMainWindow* w_;
  Session* session_;
  SceneView* view_;
  QString scripts_dir_;
  SceneDocument* doc_;
  Editor* editor_;
  Autosave* autosave_;
  ScriptDock* script_ = nullptr;
  PropertiesPanel* props_ = nullptr;
  MaterialsPanel* materials_ = nullptr;
  SettingsPanel* settings_ = nullptr;
  QActionGroup* tools_ = nullptr;
  QAction *edit_ = nullptr, *run_scene_ = nullptr;
};

}  // namespace sand::gui
