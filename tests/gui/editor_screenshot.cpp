// editor_screenshot OUT.png: the README's picture of the editor (docs/screenshot-editor.png):
// the main window at 1280 x 900 with the spline channel's scene open for editing, its spline
// bed selected (handles on the control points, the LWall pieces and their count, the
// Selection panel) while a control point is being dragged. Run it offscreen:
//   QT_QPA_PLATFORM=offscreen build/tests/gui/editor_screenshot docs/screenshot-editor.png
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QTabWidget>
#include <QTest>

#include "commands.hpp"
#include "editor.hpp"
#include "editor_window.hpp"
#include "main_window.hpp"
#include "scene_document.hpp"
#include "scene_view.hpp"
#include "script_dock.hpp"
#include "script_runner.hpp"
#include "select_tool.hpp"

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  if (argc < 2) return 2;
  QCoreApplication::setOrganizationName(QStringLiteral("SAND-screenshot"));
  qputenv("SAND_RECOVER", "no");
  qputenv("SAND_AUTOSAVE_DIR",
          QDir::temp().filePath(QStringLiteral("sand-screenshot-autosave")).toLocal8Bit());
  sand::gui::WorkerOptions wo;
  wo.scripts_dir = QStringLiteral(SAND_SCRIPTS_DIR);
  sand::gui::MainWindow w(wo);
  w.resize(1280, 900);
  w.show();
  sand::gui::EditorUi* ui = w.editor();
  sand::gui::SceneDocument* doc = ui->document();
  sand::lua::ScriptOptions o;
  o.steps_left = [](const dem::Simulation&) -> std::uint64_t { return 0; };
  o.print = [](const std::string&) {};
  const sand::lua::ScriptResult r = sand::lua::run_file(SAND_EXAMPLES_DIR "/spline_channel.lua", o);
  doc->reset(*r.scene, QDir::temp().filePath(QStringLiteral("spline_channel.lua")));
  ui->scriptDock()->openScript(QStringLiteral(SAND_SCRIPTS_DIR "/gen_dense.lua"));
  if (auto* d = w.findChild<QDockWidget*>(QStringLiteral("script-dock"))) d->raise();
  for (const char* run_only : {"run-dock", "display-dock"})  // the run's panels: not needed to edit
    if (auto* d = w.findChild<QDockWidget*>(QString::fromLatin1(run_only))) d->hide();
  if (auto* d = w.findChild<QDockWidget*>(QStringLiteral("script-dock")))
    w.resizeDocks({d}, {250}, Qt::Vertical);
  QTest::qWait(500);
  // Frame the bed, select it, and drag its fourth control point down a little.
  sand::gui::Camera cam = w.view()->camera();
  cam.fit(dem::Box{{-0.5, -0.25}, {5.2, 1.7}});
  w.view()->setCamera(cam);
  doc->setSelection({}, {0});
  dem::WallSpec bed = doc->scene().walls[0];
  const dem::Vec2 from = bed.points[3];
  const int drag = sand::gui::next_drag_serial();
  for (int k = 1; k <= 5; ++k) {
    bed.points[3] = {from.x, k == 5 ? -0.05 : from.y - 0.05 * k};
    doc->undoStack()->push(
        new sand::gui::ChangeWall(doc, 0, bed, QStringLiteral("Move wall point"), drag));
  }
  QTest::qWait(500);
  const QPixmap shot = w.grab();
  return shot.save(QString::fromLocal8Bit(argv[1])) ? 0 : 1;
}
