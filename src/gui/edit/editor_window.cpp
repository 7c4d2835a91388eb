// EditorUi: actions, docks, files, autosave and the edit/run switch (see editor_window.hpp).
#include "editor_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>

#include "autosave.hpp"
#include "editor.hpp"
#include "properties_panel.hpp"
#include "scene_document.hpp"
#include "scene_panels.hpp"
#include "scene_view.hpp"
#include "script_dock.hpp"
#include "session.hpp"

namespace sand::gui {

EditorUi::EditorUi(QMainWindow* window, Session* session, SceneView* view,
                   const QString& scripts_dir)
    : QObject(window), w_(window), session_(session), view_(view), scripts_dir_(scripts_dir) {
  doc_ = new SceneDocument(this);
  doc_->setScriptsDir(scripts_dir);
  editor_ = new Editor(doc_, view_, this);
  autosave_ = new Autosave(doc_, this);
  createDocks();
  createActions();
  connect(editor_, &Editor::status, this, &EditorUi::message);
  connect(doc_, &SceneDocument::modifiedChanged, this, &EditorUi::updateTitle);
  connect(doc_, &SceneDocument::pathChanged, this, &EditorUi::updateTitle);
  connect(doc_, &SceneDocument::changed, this, [this] {
    if (!isEditing()) editScene();  // an edit (a script, undo) shows the document
  });
  editor_->setActive(true);
  updateTitle();
}

EditorUi::~EditorUi() = default;

QAction* EditorUi::toolAction(ToolId id) const {
  for (QAction* a : tools_->actions())
    if (a->data().toInt() == static_cast<int>(id)) return a;
  return nullptr;
}

bool EditorUi::isEditing() const {
  return editor_->isActive();
}

void EditorUi::message(const QString& m) {
  w_->statusBar()->showMessage(m, 8000);
}

void EditorUi::updateTitle() {
  if (!isEditing()) return;
  w_->setWindowTitle(tr("%1[*] — sand (editing)").arg(doc_->displayName()));
  w_->setWindowModified(doc_->isModified());
}

void EditorUi::createDocks() {
  auto* tabs = new QTabWidget;
  props_ = new PropertiesPanel(doc_, editor_);
  materials_ = new MaterialsPanel(doc_);
  settings_ = new SettingsPanel(doc_);
  tabs->addTab(props_, tr("Selection"));
  tabs->addTab(materials_, tr("Materials"));
  tabs->addTab(settings_, tr("Settings"));
  auto* d = new QDockWidget(tr("Scene"), w_);
  d->setObjectName(QStringLiteral("scene-dock"));
  d->setWidget(tabs);
  w_->addDockWidget(Qt::LeftDockWidgetArea, d);
  script_ = new ScriptDock(doc_);
  script_->setScriptsDir(scripts_dir_);
  auto* s = new QDockWidget(tr("Script"), w_);
  s->setObjectName(QStringLiteral("script-dock"));
  s->setWidget(script_);
  w_->addDockWidget(Qt::BottomDockWidgetArea, s);
  if (auto* plot = w_->findChild<QDockWidget*>(QStringLiteral("plot-dock")))
    w_->tabifyDockWidget(plot, s);
  connect(script_, &ScriptDock::runningChanged, this, [this](bool on) {
    // No edits while a script works on a copy of the scene (its result would replace them).
    for (QWidget* x : std::initializer_list<QWidget*>{view_, props_, materials_, settings_})
      x->setEnabled(!on);
    run_scene_->setEnabled(!on);
  });
  if (QMenu* view = w_->findChild<QMenu*>(QStringLiteral("menu-view"))) {
    view->addAction(d->toggleViewAction());
    view->addAction(s->toggleViewAction());
  }
}

void EditorUi::createActions() {
  QMenu* file = w_->findChild<QMenu*>(QStringLiteral("menu-file"));
  QMenu* edit = w_->findChild<QMenu*>(QStringLiteral("menu-edit"));
  QMenu* run = w_->findChild<QMenu*>(QStringLiteral("menu-run"));
  QAction* first = file && !file->actions().isEmpty() ? file->actions().front() : nullptr;
  auto* fresh = new QAction(tr("&New scene"), this);
  fresh->setShortcut(QKeySequence::New);
  connect(fresh, &QAction::triggered, this, &EditorUi::newScene);
  auto* save = new QAction(tr("&Save"), this);
  save->setShortcut(QKeySequence::Save);
  connect(save, &QAction::triggered, this, &EditorUi::save);
  auto* save_as = new QAction(tr("Save &As..."), this);
  save_as->setShortcut(QKeySequence::SaveAs);
  connect(save_as, &QAction::triggered, this, [this] { saveAs(); });
  auto* built = new QAction(tr("Edit the scene a &script builds..."), this);
  built->setToolTip(
      tr("A self-driving script (an example) runs up to its first sim:run; its scene opens as a "
         "new, untitled document"));
  connect(built, &QAction::triggered, this, [this] {
    const QString p = QFileDialog::getOpenFileName(w_, tr("Edit the scene a script builds"),
                                                   QString(), tr("Lua (*.lua)"));
    if (p.isEmpty() || !maybeClose()) return;
    QString error;
    if (!doc_->loadBuiltScene(p, &error))
      return void(QMessageBox::warning(w_, QStringLiteral("sand"), error));
    editScene();
    message(tr("The scene %1 builds: %2 blocks, %3 walls (untitled: Save As to keep it)")
                .arg(QFileInfo(p).fileName())
                .arg(doc_->scene().blocks.size())
                .arg(doc_->scene().walls.size()));
  });
  if (file) {
    file->insertAction(first, fresh);
    file->insertAction(first, built);
    QAction* after_recent = file->actions().size() > 3 ? file->actions()[3] : nullptr;
    file->insertAction(after_recent, save);
    file->insertAction(after_recent, save_as);
  }

  QAction* undo = doc_->undoStack()->createUndoAction(this, tr("&Undo"));
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = doc_->undoStack()->createRedoAction(this, tr("&Redo"));
  redo->setShortcut(QKeySequence::Redo);
  auto* select_all = new QAction(tr("Select &all"), this);
  select_all->setShortcut(QKeySequence::SelectAll);
  connect(select_all, &QAction::triggered, this, [this] {
    QSet<int> b, w;
    for (int i = 0; i < static_cast<int>(doc_->scene().blocks.size()); ++i) b.insert(i);
    for (int i = 0; i < static_cast<int>(doc_->scene().walls.size()); ++i) w.insert(i);
    doc_->setSelection(b, w);
  });
  auto* del = new QAction(tr("Delete the selection"), this);
  connect(del, &QAction::triggered, editor_, &Editor::deleteSelection);
  if (edit) {
    QAction* top = edit->actions().isEmpty() ? nullptr : edit->actions().front();
    edit->insertActions(top, {undo, redo});
    edit->insertSeparator(top);
    edit->addAction(select_all);
    edit->addAction(del);
  }

  // The edit/run switch.
  edit_ = new QAction(tr("&Edit the scene"), this);
  edit_->setShortcut(QKeySequence(tr("Ctrl+Shift+R")));
  connect(edit_, &QAction::triggered, this, &EditorUi::editScene);
  run_scene_ = new QAction(tr("Run the &edited scene"), this);
  run_scene_->setShortcut(QKeySequence(tr("Ctrl+Return")));
  connect(run_scene_, &QAction::triggered, this, &EditorUi::runScene);
  if (run) {
    run->insertActions(run->actions().isEmpty() ? nullptr : run->actions().front(),
                       {run_scene_, edit_});
    run->insertSeparator(run->actions()[2]);
  }

  // Tools.
  QMenu* tools_menu = w_->menuBar()->addMenu(tr("&Tools"));
  auto* bar = w_->addToolBar(tr("Tools"));
  bar->setObjectName(QStringLiteral("tools-toolbar"));
  tools_ = new QActionGroup(this);
  struct T {
    ToolId id;
    QString name, key;
  };
  const T list[] = {{ToolId::Select, tr("Select"), QStringLiteral("S")},
                    {ToolId::Rotate, tr("Rotate"), QStringLiteral("R")},
                    {ToolId::Disc, tr("Disc"), QStringLiteral("D")},
                    {ToolId::Polygon, tr("Polygon"), QStringLiteral("P")},
                    {ToolId::Segment, tr("Segment"), QStringLiteral("G")},
                    {ToolId::Polyline, tr("Polyline"), QStringLiteral("L")},
                    {ToolId::Arc, tr("Arc"), QStringLiteral("A")},
                    {ToolId::Spline, tr("Spline"), QStringLiteral("W")}};
  for (const T& t : list) {
    QAction* a = tools_->addAction(t.name);
    a->setCheckable(true);
    a->setData(static_cast<int>(t.id));
    a->setShortcut(QKeySequence(t.key));
    a->setChecked(t.id == ToolId::Select);
    connect(a, &QAction::triggered, this, [this, id = t.id] {
      if (!isEditing()) editScene();
      editor_->setTool(id);
    });
    tools_menu->addAction(a);
    bar->addAction(a);
  }
  connect(editor_, &Editor::toolChanged, this, [this](ToolId id) {
    if (QAction* a = toolAction(id)) a->setChecked(true);
  });
  tools_menu->addSeparator();
  bar->addSeparator();
  auto* grid = new QAction(tr("Snap to &grid"), this);
  grid->setCheckable(true);
  auto* vertices = new QAction(tr("Snap to &vertices"), this);
  vertices->setCheckable(true);
  vertices->setChecked(editor_->snapOptions().vertices);
  connect(grid, &QAction::toggled, this, [this](bool on) {
    editor_->snapOptions().grid = on;
    view_->update();
  });
  connect(vertices, &QAction::toggled, this,
          [this](bool on) { editor_->snapOptions().vertices = on; });
  for (QAction* a : {grid, vertices}) tools_menu->addAction(a), bar->addAction(a);
  // New splines: ends and max curvature.
  auto* ends = new QComboBox;
  ends->addItems({tr("natural ends"), tr("clamped ends")});
  ends->setToolTip(
      tr("End conditions of new spline walls (clamped: the start/end tangent angles)"));
  auto *a0 = new QDoubleSpinBox, *a1 = new QDoubleSpinBox, *kappa = new QDoubleSpinBox;
  for (QDoubleSpinBox* s : {a0, a1})
    s->setRange(-360, 360), s->setSuffix(QStringLiteral("°")), s->setEnabled(false);
  a0->setToolTip(tr("Clamped start tangent angle (degrees)"));
  a1->setToolTip(tr("Clamped end tangent angle (degrees)"));
  kappa->setRange(0.01, 3.0), kappa->setSingleStep(0.05), kappa->setDecimals(3),
      kappa->setValue(0.25);
  kappa->setPrefix(tr("max_curvature "));
  kappa->setToolTip(tr("Radians a spline piece may turn (the thesis's 0.25)"));
  connect(ends, qOverload<int>(&QComboBox::currentIndexChanged), this, [this, a0, a1](int k) {
    editor_->drawDefaults().boundary.natural = k == 0;
    a0->setEnabled(k == 1), a1->setEnabled(k == 1);
  });
  connect(a0, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double v) { editor_->drawDefaults().boundary.start_angle_deg = v; });
  connect(a1, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double v) { editor_->drawDefaults().boundary.end_angle_deg = v; });
  connect(kappa, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double v) { editor_->drawDefaults().max_curvature = v; });
  auto* options = w_->addToolBar(tr("Spline options"));
  options->setObjectName(QStringLiteral("spline-toolbar"));
  options->addWidget(new QLabel(tr(" New splines: ")));
  for (QWidget* x : std::initializer_list<QWidget*>{ends, a0, a1, kappa}) options->addWidget(x);

  // Scripts shipped under scripts/.
  QMenu* scripts = w_->menuBar()->addMenu(tr("&Scripts"));
  const QStringList names =
      scripts_dir_.isEmpty()
          ? QStringList()
          : QDir(scripts_dir_).entryList({QStringLiteral("*.lua")}, QDir::Files, QDir::Name);
  for (const QString& n : names)
    scripts->addAction(n, this, [this, p = QDir(scripts_dir_).absoluteFilePath(n)] {
      script_->openScript(p);
      if (auto* d = w_->findChild<QDockWidget*>(QStringLiteral("script-dock")))
        d->show(), d->raise();
    });
  if (names.isEmpty()) scripts->addAction(tr("(no scripts folder found)"))->setEnabled(false);
  scripts->addSeparator();
  scripts->addAction(tr("Run the script on the scene"), QKeySequence(tr("Ctrl+Shift+Return")),
                     script_, &ScriptDock::run);
  scripts->addAction(tr("Stop the script"), script_, &ScriptDock::stop);
}

bool EditorUi::openFile(const QString& path) {
  if (!path.endsWith(QLatin1String(".lua"), Qt::CaseInsensitive)) return false;
  if (!maybeClose()) return true;
  QString error;
  bool self_driving = false;
  if (doc_->load(path, &error, &self_driving)) {
    editScene();
    message(tr("Opened %1 for editing: %2 blocks, %3 walls")
                .arg(doc_->displayName())
                .arg(doc_->scene().blocks.size())
                .arg(doc_->scene().walls.size()));
    return true;
  }
  if (self_driving) {
    showRun();
    return false;  // the viewer runs it
  }
  auto* box =
      new QMessageBox(QMessageBox::Warning, QStringLiteral("sand"), error, QMessageBox::Ok, w_);
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->open();
  message(error);
  return true;
}

bool EditorUi::save() {
  if (doc_->path().isEmpty()) return saveAs();
  QString error;
  if (!doc_->save(doc_->path(), &error)) {
    QMessageBox::warning(w_, QStringLiteral("sand"), error);
    return false;
  }
  message(tr("Saved %1").arg(doc_->path()));
  return true;
}

bool EditorUi::saveAs(const QString& given) {
  QString path = given;
  if (path.isEmpty())
    path = QFileDialog::getSaveFileName(w_, tr("Save the scene as a Lua script"), doc_->path(),
                                        tr("Lua scene (*.lua)"));
  if (path.isEmpty()) return false;
  if (!path.endsWith(QLatin1String(".lua"), Qt::CaseInsensitive)) path += QStringLiteral(".lua");
  QString error;
  if (!doc_->save(path, &error)) {
    QMessageBox::warning(w_, QStringLiteral("sand"), error);
    return false;
  }
  message(tr("Saved %1").arg(path));
  return true;
}

void EditorUi::newScene() {
  if (!maybeClose()) return;
  doc_->reset(default_scene(), QString());
  editScene();
}

bool EditorUi::maybeClose() {
  if (!doc_->isModified()) return true;
  const QByteArray answer = qgetenv("SAND_UNSAVED");
  QMessageBox::StandardButton b;
  if (answer == "save")
    b = QMessageBox::Save;
  else if (answer == "discard")
    b = QMessageBox::Discard;
  else
    b = QMessageBox::question(w_, QStringLiteral("sand"),
                              tr("%1 has unsaved changes. Save them?").arg(doc_->displayName()),
                              QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                              QMessageBox::Save);
  if (b == QMessageBox::Cancel) return false;
  if (b == QMessageBox::Save) return save();
  return true;
}

void EditorUi::closed() {
  autosave_->discard();
}

void EditorUi::runScene() {
  auto copy = std::make_shared<const dem::Scene>(doc_->scene());
  try {
    copy->validate();
  } catch (const dem::SceneError& e) {
    QMessageBox::warning(w_, QStringLiteral("sand"),
                         tr("The scene cannot run: %1 (key '%2')")
                             .arg(QString::fromStdString(e.what()), QString::fromStdString(e.key)));
    return;
  }
  if (copy->blocks.empty() && copy->walls.empty())
    return message(tr("Nothing to run: draw walls and discs first"));
  showRun();
  session_->open(copy, doc_->displayName());
  session_->run();
  message(tr("Running a copy of %1; Run > Edit the scene goes back to editing")
              .arg(doc_->displayName()));
}

void EditorUi::editScene() {
  if (session_->running()) session_->pause();
  editor_->setActive(true);
  edit_->setEnabled(false);
  updateTitle();
}

void EditorUi::showRun() {
  editor_->setActive(false);
  view_->setMailbox(&session_->mailbox());
  edit_->setEnabled(true);
}

void EditorUi::offerRecovery() {
  const QList<Autosave::Orphan> list = Autosave::orphans();
  if (list.isEmpty()) return;
  const Autosave::Orphan& o = list.front();  // the newest
  const QByteArray answer = qgetenv("SAND_RECOVER");
  bool yes;
  if (answer == "yes")
    yes = true;
  else if (answer == "no")
    yes = false;
  else
    yes = QMessageBox::question(
              w_, QStringLiteral("sand"),
              tr("sand did not close cleanly last time. Recover the unsaved scene%1?")
                  .arg(o.original.isEmpty() ? QString()
                                            : tr(" (%1)").arg(QFileInfo(o.original).fileName())),
              QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
  if (!yes) {
    for (const Autosave::Orphan& x : list) Autosave::remove(x);
    return;
  }
  QString error;
  if (!Autosave::recover(o, doc_, &error)) return message(tr("Could not recover: %1").arg(error));
  for (int k = 1; k < list.size(); ++k) Autosave::remove(list[k]);
  editScene();
  autosave_->saveNow();  // the recovered work is this session's now
  message(tr("Recovered the unsaved scene: %1 blocks, %2 walls (save it to keep it)")
              .arg(doc_->scene().blocks.size())
              .arg(doc_->scene().walls.size()));
}

}  // namespace sand::gui
