// The editor, offscreen: each tool driven by synthetic mouse events creates the expected
// object; drags are one undo step; undo/redo restore the scene exactly (compared through the
// Lua serialisation and field by field); save -> load is identical; the properties, materials
// and settings panels edit through the undo stack and refuse bad values; a script run adds the
// expected discs in one undo step, a script error marks its line, Stop and the sandbox's
// instruction limit end a runaway script.
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QLineEdit>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <cmath>

#include "code_editor.hpp"
#include "commands.hpp"
#include "editor.hpp"
#include "editor_window.hpp"
#include "gui_scenes.hpp"
#include "main_window.hpp"
#include "model/polygon_spec.hpp"
#include "model/scene_compare.hpp"
#include "model/wall_pieces.hpp"
#include "properties_panel.hpp"
#include "scene_document.hpp"
#include "scene_frame.hpp"
#include "scene_panels.hpp"
#include "scene_view.hpp"
#include "scene_writer.hpp"
#include "script_dock.hpp"
#include "script_runner.hpp"
#include "session.hpp"

using namespace sand::gui;

namespace {

std::string text_of(const dem::Scene& s) {
  return sand::lua::write_scene_lua(s);
}

bool near(double a, double b) {
  return std::abs(a - b) < 1e-9;
}

// A document, a view 800 x 600 at 100 pixels per metre centred on (0, 0), an editor on it,
// snapping to a 5 cm grid (so clicked points are exact multiples of 0.05 m).
struct Bench {
  SceneDocument doc;
  SceneView view;
  Editor editor{&doc, &view};
  Bench() {
    view.resize(800, 600);
    view.show();
    Camera c;
    c.cx = 0, c.cy = 0, c.scale = 100;
    view.setCamera(c);
    editor.setActive(true);
    editor.snapOptions().grid = true;
    editor.snapOptions().grid_step = 0.05;
    editor.snapOptions().vertices = false;
  }
  QPoint px(double x, double y) const { return view.camera().to_pixel(x, y).toPoint(); }
  void press(double x, double y) {
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, px(x, y));
  }
  void move(double x, double y) { QTest::mouseMove(&view, px(x, y)); }
  void release(double x, double y) {
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, px(x, y));
  }
  void click(double x, double y, Qt::KeyboardModifiers m = Qt::NoModifier) {
    QTest::mouseClick(&view, Qt::LeftButton, m, px(x, y));
  }
  void drag(double x0, double y0, double x1, double y1, int steps = 5) {
    press(x0, y0);
    for (int k = 1; k <= steps; ++k) move(x0 + (x1 - x0) * k / steps, y0 + (y1 - y0) * k / steps);
    release(x1, y1);
  }
  void key(Qt::Key k) { QTest::keyClick(&view, k); }
  // A move with no button down (QTest's goes through QCursor, which offscreen does not move).
  void hover(double x, double y) {
    const QPointF p = view.camera().to_pixel(x, y);
    QMouseEvent e(QEvent::MouseMove, p, view.mapToGlobal(p), Qt::NoButton, Qt::NoButton,
                  Qt::NoModifier);
    QApplication::sendEvent(&view, &e);
  }
  QUndoStack& undo() { return *doc.undoStack(); }
};

}  // namespace

class TestEditor : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;

 private slots:
  void initTestCase() {
    QCoreApplication::setOrganizationName(QStringLiteral("SAND-test"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir_.path());
  }

  void disc_tool_clicks_the_centre_and_drags_the_radius() {
    Bench b;
    b.editor.setTool(ToolId::Disc);
    b.drag(0.2, 0.1, 0.35, 0.1);
    QCOMPARE(b.doc.scene().blocks.size(), std::size_t(1));
    const dem::BlockSpec& d = b.doc.scene().blocks[0];
    QCOMPARE(d.kind, dem::BlockKind::Disc);
    QVERIFY(near(d.position.x, 0.2) && near(d.position.y, 0.1));
    QVERIFY(near(d.radius, 0.15));
    QCOMPARE(b.undo().count(), 1);
    QVERIFY(b.doc.isModified());
    // A click alone: the last radius.
    b.click(-0.5, -0.5);
    QCOMPARE(b.doc.scene().blocks.size(), std::size_t(2));
    QVERIFY(near(b.doc.scene().blocks[1].radius, 0.15));
  }

  void segment_polyline_arc_and_polygon_tools() {
    Bench b;
    b.editor.setTool(ToolId::Segment);
    b.drag(-1, -1, 1, -0.5);
    QCOMPARE(b.doc.scene().walls.size(), std::size_t(1));
    const dem::WallSpec s = b.doc.scene().walls[0];
    QCOMPARE(s.kind, dem::WallKind::Segment);
    QVERIFY(near(s.points[0].x, -1) && near(s.points[0].y, -1) && near(s.points[1].x, 1) &&
            near(s.points[1].y, -0.5));

    b.editor.setTool(ToolId::Polyline);  // open: double-click finishes
    b.click(-1, 1), b.click(0, 1.5);
    QTest::mouseDClick(&b.view, Qt::LeftButton, Qt::NoModifier, b.px(1, 1));
    QCOMPARE(b.doc.scene().walls.size(), std::size_t(2));
    const dem::WallSpec open = b.doc.scene().walls[1];
    QCOMPARE(open.kind, dem::WallKind::Polyline);
    QCOMPARE(open.points.size(), std::size_t(3));
    QVERIFY(!open.closed);
    QVERIFY(near(open.points[1].y, 1.5));
    b.click(2, 0), b.click(3, 0), b.click(3, 1), b.click(2, 0);  // closed: click the first point
    QCOMPARE(b.doc.scene().walls.size(), std::size_t(3));
    QVERIFY(b.doc.scene().walls[2].closed);
    QCOMPARE(b.doc.scene().walls[2].points.size(), std::size_t(3));

    b.editor.setTool(ToolId::Arc);  // centre, start (radius), end: counter-clockwise
    b.click(0, 0), b.click(0.5, 0), b.click(0, 0.5);
    QCOMPARE(b.doc.scene().walls.size(), std::size_t(4));
    const dem::WallSpec arc = b.doc.scene().walls[3];
    QCOMPARE(arc.kind, dem::WallKind::Arc);
    QVERIFY(near(arc.radius, 0.5) && near(arc.from_deg, 0) && near(arc.to_deg, 90));

    b.editor.setTool(ToolId::Polygon);  // a square, Enter finishes
    b.click(-2, -2), b.click(-1.5, -2), b.click(-1.5, -1.5), b.click(-2, -1.5);
    b.key(Qt::Key_Return);
    QCOMPARE(b.doc.scene().blocks.size(), std::size_t(1));
    const dem::BlockSpec p = b.doc.scene().blocks[0];
    QCOMPARE(p.kind, dem::BlockKind::Polygon);
    QCOMPARE(p.vertices.size(), std::size_t(4));
    QVERIFY(near(p.position.x, -1.75) && near(p.position.y, -1.75));
    QVERIFY(near(p.radius, 0.25 * std::sqrt(2.0)));
    // A concave outline is refused, with the reason.
    QSignalSpy said(&b.editor, &Editor::status);
    b.click(0, -2), b.click(1, -2), b.click(0.2, -1.8), b.click(0, -1);
    b.key(Qt::Key_Return);
    QCOMPARE(b.doc.scene().blocks.size(), std::size_t(1));
    QVERIFY(!said.isEmpty() && said.last().at(0).toString().contains(QStringLiteral("convex")));
    QCOMPARE(b.undo().count(), 5);  // one command per object
  }

  void spline_tool_shows_the_pieces_live_and_its_points_drag() {
    Bench b;
    b.editor.setTool(ToolId::Spline);
    QSignalSpy said(&b.editor, &Editor::status);
    b.click(-2, 0), b.click(-1, 0.5), b.click(0, -0.3), b.click(1, 0.4);
    b.hover(2, 0);  // the preview follows the cursor, with its piece count
    auto* tool = dynamic_cast<PointsTool*>(b.editor.tool());
    QVERIFY(tool);
    const std::vector<dem::Vec2> preview = tool->previewLine();
    QVERIFY(preview.size() > 5);
    QVERIFY(!said.isEmpty());
    QCOMPARE(said.last().at(0).toString(),
             QStringLiteral("LWall: %1 pieces").arg(preview.size() - 1));
    b.key(Qt::Key_Return);
    QCOMPARE(b.doc.scene().walls.size(), std::size_t(1));
    const dem::WallSpec w = b.doc.scene().walls[0];
    QCOMPARE(w.kind, dem::WallKind::Spline);
    QCOMPARE(w.points.size(), std::size_t(4));
    QVERIFY(w.boundary.natural && w.max_curvature == 0.25);
    // Pieces as dem's wall builder cuts them, each turning by at most max_curvature.
    const dem::WallPieces wp = compile_scene_walls(b.doc.scene());
    const std::size_t pieces = wp.wall_lines[0].size() - 1;
    QCOMPARE(b.editor.splineSummary(), QStringLiteral("LWall 0: %1 pieces").arg(pieces));

    // Drag a control point with the select tool: one undo step, and the pieces follow.
    b.editor.setTool(ToolId::Select);
    QCOMPARE(b.doc.selectedWalls(), QSet<int>{0});  // the new wall is selected
    const std::string before = text_of(b.doc.scene());
    const int steps = b.undo().count();
    b.drag(0, -0.3, 0, -1.2, 8);
    QCOMPARE(b.undo().count(), steps + 1);
    QVERIFY(near(b.doc.scene().walls[0].points[2].y, -1.2));
    const std::size_t bent = compile_scene_walls(b.doc.scene()).wall_lines[0].size() - 1;
    QVERIFY(bent > pieces);  // a sharper bend: more pieces
    QCOMPARE(b.editor.splineSummary(), QStringLiteral("LWall 0: %1 pieces").arg(bent));
    b.undo().undo();
    QCOMPARE(text_of(b.doc.scene()), before);
    // Tighter max_curvature from the properties: more pieces.
    b.undo().redo();
  }

  void select_move_rotate_delete_and_undo_exactly() {
    Bench b;
    dem::Scene s = default_scene();
    auto disc = [&s](double x, double y, double r) {
      dem::BlockSpec d;
      d.position = {x, y}, d.radius = r;
      s.add_block(d);
    };
    disc(0.1, 0.1, 0.05), disc(0.5, 0.1, 0.05), disc(-0.5, -0.5, 0.05);
    dem::BlockSpec tri;
    tri.kind = dem::BlockKind::Polygon;
    tri.vertices = {{1, 1}, {1.4, 1}, {1, 1.3}};
    QVERIFY(dem::set_polygon_geometry(tri).empty());
    s.add_block(tri);
    b.doc.reset(s, QString());
    std::vector<std::string> history{text_of(b.doc.scene())};

    b.editor.setTool(ToolId::Select);
    b.click(0.1, 0.1);  // a click selects
    QCOMPARE(b.doc.selectedBlocks(), QSet<int>{0});
    b.click(0.5, 0.1, Qt::ShiftModifier);  // shift adds
    QCOMPARE(b.doc.selectedBlocks(), (QSet<int>{0, 1}));
    b.drag(-0.2, -0.2, 0.7, 0.3);  // a rubber band from empty space
    QCOMPARE(b.doc.selectedBlocks(), (QSet<int>{0, 1}));
    // Dragging the selection: many moves, one undo step, moved by the snapped delta.
    b.drag(0.1, 0.1, 0.3, -0.2, 10);
    QCOMPARE(b.undo().count(), 1);
    QVERIFY(near(b.doc.scene().blocks[0].position.x, 0.3) &&
            near(b.doc.scene().blocks[0].position.y, -0.2));
    QVERIFY(near(b.doc.scene().blocks[1].position.x, 0.7));
    QVERIFY(near(b.doc.scene().blocks[2].position.x, -0.5));  // not selected: not moved
    history.push_back(text_of(b.doc.scene()));

    // Rotate the triangle by a quarter turn about its box centre (Shift: 15 degree steps).
    b.click(1.1, 1.1);
    QCOMPARE(b.doc.selectedBlocks(), QSet<int>{3});
    const dem::Vec2 c = selection_centre(b.doc);
    const dem::BlockSpec t0 = b.doc.scene().blocks[3];
    b.editor.setTool(ToolId::Rotate);
    const double r = 0.5;
    QTest::mousePress(&b.view, Qt::LeftButton, Qt::ShiftModifier, b.px(c.x + r, c.y));
    for (int k = 1; k <= 6; ++k) {
      const double a = M_PI / 2 * k / 6;
      QMouseEvent ev(QEvent::MouseMove,
                     b.view.camera().to_pixel(c.x + r * std::cos(a), c.y + r * std::sin(a)),
                     b.view.mapToGlobal(
                         b.view.camera().to_pixel(c.x + r * std::cos(a), c.y + r * std::sin(a))),
                     Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
      QApplication::sendEvent(&b.view, &ev);
    }
    QTest::mouseRelease(&b.view, Qt::LeftButton, Qt::ShiftModifier, b.px(c.x, c.y + r));
    QCOMPARE(b.undo().count(), 2);
    const dem::BlockSpec t1 = b.doc.scene().blocks[3];
    for (std::size_t k = 0; k < 3; ++k) {  // (x, y) -> (-y, x) about c
      const dem::Vec2 d = t0.vertices[k] - c;
      QVERIFY(near(t1.vertices[k].x, c.x - d.y) && near(t1.vertices[k].y, c.y + d.x));
    }
    QVERIFY(near(t1.angle, M_PI / 2));
    history.push_back(text_of(b.doc.scene()));

    // Delete with the key.
    b.editor.setTool(ToolId::Select);
    b.click(-0.5, -0.5);
    b.key(Qt::Key_Delete);
    QCOMPARE(b.doc.scene().blocks.size(), std::size_t(3));
    history.push_back(text_of(b.doc.scene()));

    // Undo walks back through every state exactly, redo forward again.
    for (int k = static_cast<int>(history.size()) - 2; k >= 0; --k) {
      b.undo().undo();
      QCOMPARE(text_of(b.doc.scene()), history[k]);
    }
    QVERIFY(!b.doc.isModified());
    for (std::size_t k = 1; k < history.size(); ++k) {
      b.undo().redo();
      QCOMPARE(text_of(b.doc.scene()), history[k]);
    }
  }

  void snapping_to_vertices_and_the_grid() {
    Bench b;
    b.editor.snapOptions().grid = false;
    b.editor.snapOptions().vertices = true;
    dem::Scene s = default_scene();
    dem::WallSpec w;
    w.points = {{0.123, 0.456}, {1, 1}};
    s.add_wall(w);
    b.doc.reset(s, QString());
    b.editor.setTool(ToolId::Segment);
    b.drag(0.125, 0.45, -1, 0.3);  // starts 3 pixels from the wall's end: snapped onto it
    QCOMPARE(b.doc.scene().walls.size(), std::size_t(2));
    QCOMPARE(b.doc.scene().walls[1].points[0], (dem::Vec2{0.123, 0.456}));
    SnapOptions o;
    o.vertices = false, o.grid = true, o.grid_step = 0.1;
    const dem::Vec2 g = snap({0.26, -0.34}, s, b.view.camera(), o);
    QVERIFY(near(g.x, 0.3) && near(g.y, -0.3));
  }

  void properties_materials_and_settings_edit_through_the_undo_stack() {
    Bench b;
    dem::Scene s = default_scene();
    dem::BlockSpec d;
    d.position = {0, 0}, d.radius = 0.05;
    s.add_block(d);
    dem::WallSpec sp;
    sp.kind = dem::WallKind::Spline;
    sp.points = {{-1, 0}, {0, 0.4}, {1, 0}};
    s.add_wall(sp);
    b.doc.reset(s, QString());
    PropertiesPanel props(&b.doc, &b.editor);
    b.doc.setSelection({0}, {});
    auto* radius = qobject_cast<QLineEdit*>(props.field(QStringLiteral("radius (m)")));
    QVERIFY(radius);
    QCOMPARE(radius->text(), QStringLiteral("0.05"));
    radius->setText(QStringLiteral("0.07"));
    emit radius->editingFinished();
    QCOMPARE(b.doc.scene().blocks[0].radius, 0.07);
    QCOMPARE(b.undo().count(), 1);
    radius->setText(QStringLiteral("-1"));  // refused, named
    emit radius->editingFinished();
    QCOMPARE(b.doc.scene().blocks[0].radius, 0.07);
    QVERIFY(props.error().contains(QStringLiteral("radius")));
    QCOMPARE(b.undo().count(), 1);

    // A spline's max_curvature: fewer radians per piece, more pieces, shown live.
    b.doc.setSelection({}, {0});
    const std::size_t n0 = compile_scene_walls(b.doc.scene()).wall_lines[0].size() - 1;
    auto* kappa = qobject_cast<QLineEdit*>(props.field(QStringLiteral("max_curvature (rad)")));
    QVERIFY(kappa);
    kappa->setText(QStringLiteral("0.05"));
    emit kappa->editingFinished();
    QCOMPARE(b.doc.scene().walls[0].max_curvature, 0.05);
    const std::size_t n1 = compile_scene_walls(b.doc.scene()).wall_lines[0].size() - 1;
    QVERIFY(n1 > n0);
    QCOMPARE(b.editor.splineSummary(), QStringLiteral("LWall 0: %1 pieces").arg(n1));
    auto* remove_at = qobject_cast<QLineEdit*>(props.field(QStringLiteral("remove_at (s)")));
    remove_at->setText(QStringLiteral("0.25"));
    emit remove_at->editingFinished();
    QCOMPARE(b.doc.scene().walls[0].remove_at, 0.25);

    MaterialsPanel mats(&b.doc);
    mats.table()->item(0, 4)->setText(QStringLiteral("0.3"));  // friction
    QCOMPARE(b.doc.scene().materials[0].friction, 0.3);
    mats.table()->item(0, 1)->setText(QStringLiteral("-5"));  // density: refused, named
    QCOMPARE(b.doc.scene().materials[0].density, 2650.0);
    QVERIFY(mats.error().contains(QStringLiteral("density")));

    SettingsPanel set(&b.doc);
    set.damping()->setCurrentIndex(1);
    emit set.damping()->activated(1);
    QCOMPARE(b.doc.scene().settings.damping, dem::DampingKind::Local);
    QCOMPARE(b.doc.scene().settings.damping_value, 0.7);
    set.dt()->setText(QStringLiteral("2e-6"));
    emit set.dt()->editingFinished();
    QCOMPARE(b.doc.scene().settings.dt, 2e-6);
    const int n = b.undo().count();
    QCOMPARE(n, 6);
    while (b.undo().canUndo()) b.undo().undo();
    QCOMPARE(dem::scene_difference(b.doc.scene(), s), std::string());
  }

  void save_and_load_round_trip_is_identical() {
    Bench b;
    b.editor.setTool(ToolId::Disc);
    b.drag(0, 0, 0.05, 0);
    b.editor.setTool(ToolId::Spline);
    b.click(-1, 0), b.click(0, 0.3), b.click(1, -0.2);
    b.key(Qt::Key_Return);
    b.editor.setTool(ToolId::Arc);
    b.click(0, 1), b.click(0.4, 1), b.click(-0.4, 1);
    const QString path = dir_.filePath(QStringLiteral("saved.lua"));
    QString error;
    QVERIFY2(b.doc.save(path, &error), qPrintable(error));
    QVERIFY(!b.doc.isModified());
    SceneDocument other;
    QVERIFY2(other.load(path, &error), qPrintable(error));
    QCOMPARE(dem::scene_difference(b.doc.scene(), other.scene()), std::string());
    QCOMPARE(text_of(other.scene()), text_of(b.doc.scene()));
    QCOMPARE(other.path(), QFileInfo(path).absoluteFilePath());
  }

  void the_scene_an_example_builds_opens_untitled() {
    SceneDocument doc;
    QString error;
    bool self_driving = false;
    const QString example = QStringLiteral(SAND_EXAMPLES_DIR "/spline_channel.lua");
    QVERIFY(!doc.load(example, &error, &self_driving));  // it runs itself: not for editing as is
    QVERIFY(self_driving);
    QVERIFY2(doc.loadBuiltScene(example, &error), qPrintable(error));
    QCOMPARE(doc.scene().walls.size(), std::size_t(3));
    QCOMPARE(doc.scene().walls[0].kind, dem::WallKind::Spline);
    QVERIFY(doc.scene().blocks.size() > 300);
    QVERIFY(doc.path().isEmpty() && !doc.isModified());
  }

  void a_script_run_is_one_undo_step() {
    Bench b;
    ScriptDock dock(&b.doc);
    const QString code = QStringLiteral(
        "local n = sand.generate { scene = scene, region = {0, 0, 0.2, 0.1}, radius = 0.01, layout "
        "= \"regular\" }\n"
        "print('made ' .. n)\n");
    dem::Scene expected = b.doc.scene();
    sand::lua::run_on_scene(code.toStdString(), "check.lua", expected, {});
    QVERIFY(expected.blocks.size() > 10);
    const std::string before = text_of(b.doc.scene());
    dock.setScript(code, QStringLiteral("gen.lua"));
    QSignalSpy done(&dock, &ScriptDock::finished);
    dock.run();
    QVERIFY(done.wait(30000));
    QCOMPARE(done.first().at(0).toBool(), true);
    QCOMPARE(dem::scene_difference(b.doc.scene(), expected), std::string());
    QCOMPARE(b.undo().count(), 1);
    QVERIFY(dock.console()->toPlainText().contains(
        QStringLiteral("made %1").arg(expected.blocks.size())));
    b.undo().undo();
    QCOMPARE(text_of(b.doc.scene()), before);
  }

  void a_script_error_marks_its_line_and_changes_nothing() {
    Bench b;
    ScriptDock dock(&b.doc);
    dock.setScript(QStringLiteral("scene:disc { x = 0, y = 0, radius = 0.01 }\n"
                                  "local r = 0.02\n"
                                  "scene:disc { x = 1, y = 0, radius = r, colour = 3 }\n"),
                   QStringLiteral("bad.lua"));
    QSignalSpy done(&dock, &ScriptDock::finished);
    dock.run();
    QVERIFY(done.wait(30000));
    QCOMPARE(done.first().at(0).toBool(), false);
    QCOMPARE(dock.editor()->errorLine(), 3);
    QVERIFY(dock.console()->toPlainText().contains(QStringLiteral("bad.lua:3:")));
    QVERIFY(dock.console()->toPlainText().contains(QStringLiteral("colour")));
    QVERIFY(b.doc.scene().blocks.empty());  // all or nothing
    QCOMPARE(b.undo().count(), 0);
  }

  void the_run_takes_a_copy_and_editing_comes_back() {
    MainWindow w;
    w.resize(1000, 700);
    w.show();
    EditorUi* ui = w.editor();
    SceneDocument* doc = ui->document();
    QVERIFY(ui->isEditing());
    dem::Scene s = default_scene();
    dem::WallSpec floor;
    floor.points = {{-1, 0}, {1, 0}};
    s.add_wall(floor);
    dem::BlockSpec d;
    d.position = {0, 0.5}, d.radius = 0.05;
    s.add_block(d);
    doc->reset(s, QString());
    ui->runScene();
    QVERIFY(!ui->isEditing());
    Session& run = *w.session();
    QVERIFY(guitest::wait_frame(run, [](const Frame& f) { return f.step > 200 && f.y[0] < 0.45; }));
    // The document is untouched by the run; an edit goes back to it and leaves the run alone.
    QCOMPARE(doc->scene().blocks[0].position.y, 0.5);
    doc->undoStack()->push(new TransformItems(doc, {0}, {}, {0.3, 0}));
    QVERIFY(ui->isEditing());
    QTRY_VERIFY_WITH_TIMEOUT(!run.running(), 10000);  // paused
    QVERIFY(run.latest()->x[0] == 0.0);
    QCOMPARE(w.view()->frame()->x[0], 0.3);  // the view shows the document
  }

  void closing_asks_about_unsaved_work() {
    MainWindow w;
    w.show();
    SceneDocument* doc = w.editor()->document();
    dem::BlockSpec d;
    d.position = {0, 0}, d.radius = 0.01;
    doc->undoStack()->push(new AddBlock(doc, d));
    QVERIFY(doc->isModified());
    bool asked = false;
    QTimer::singleShot(200, [&asked] {  // answer the question: Cancel
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (!box) return;
      asked = box->text().contains(QStringLiteral("unsaved"));
      box->button(QMessageBox::Cancel)->click();
    });
    QVERIFY(!w.close());  // cancelled: the window stays, the work too
    QVERIFY(asked);
    QVERIFY(doc->isModified() && doc->scene().blocks.size() == 1);
    doc->undoStack()->undo();  // back at the saved state: no question
    QVERIFY(w.close());
  }

  void the_shipped_generation_scripts_add_blocks() {
    const QDir dir(QStringLiteral(SAND_SCRIPTS_DIR));
    const QStringList gens = dir.entryList({QStringLiteral("gen_*.lua")}, QDir::Files, QDir::Name);
    QVERIFY(gens.size() >= 4);
    for (const QString& g : gens) {
      Bench b;
      ScriptDock dock(&b.doc);
      dock.setScriptsDir(dir.absolutePath());
      dock.openScript(dir.absoluteFilePath(g));
      QSignalSpy done(&dock, &ScriptDock::finished);
      dock.run();
      QVERIFY(done.wait(60000));
      QVERIFY2(done.first().at(0).toBool(),
               qPrintable(g + QStringLiteral(": ") + dock.console()->toPlainText()));
      QVERIFY2(b.doc.scene().blocks.size() > 20, qPrintable(g));
      QCOMPARE(b.undo().count(), 1);
    }
  }

  void stop_and_the_instruction_limit_end_a_runaway_script() {
    Bench b;
    ScriptDock dock(&b.doc);
    dock.setScript(
        QStringLiteral("scene:disc { x = 0, y = 0, radius = 0.01 }\nwhile true do end\n"),
        QStringLiteral("loop.lua"));
    QSignalSpy done(&dock, &ScriptDock::finished);
    dock.run();
    QTest::qWait(200);
    QVERIFY(dock.isRunning());
    dock.stop();
    QVERIFY(done.wait(30000));
    QCOMPARE(done.first().at(0).toBool(), false);
    QVERIFY(b.doc.scene().blocks.empty());
    dock.setInstructionLimit(1'000'000);
    dock.run();
    QVERIFY(done.wait(30000));
    QCOMPARE(done.last().at(0).toBool(), false);
    QVERIFY(dock.console()->toPlainText().contains(QStringLiteral("instruction")));
    QCOMPARE(b.undo().count(), 0);
  }
};

QTEST_MAIN(TestEditor)
#include "test_gui_editor.moc"
