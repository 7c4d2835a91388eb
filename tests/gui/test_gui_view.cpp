// The live view and the main window, offscreen: frames reach the view while the engine runs,
// the view fits a new scene, zooms around the cursor, pans, tracks a clicked block; the window's
// panel shows the run and a wall deleted from the view goes away.
#include <QApplication>
#include <QSettings>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <QWheelEvent>

#include "gui_scenes.hpp"
#include "info_panel.hpp"
#include "main_window.hpp"
#include "scene_view.hpp"
#include "session.hpp"

using namespace sand::gui;
using guitest::wait_frame;

class TestView : public QObject {
  Q_OBJECT
  QTemporaryDir settings_;

 private slots:
  void initTestCase() {
    // Keep the user's settings out of it.
    QCoreApplication::setOrganizationName(QStringLiteral("SAND-test"));
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
  }

  void frames_reach_the_view_while_the_engine_runs() {
    Session s;
    SceneView view;
    view.setMailbox(&s.mailbox());
    view.resize(400, 300);
    view.show();
    s.setDisplayInterval(10);
    s.open(guitest::three_discs(), QStringLiteral("three"));
    QTRY_VERIFY_WITH_TIMEOUT(view.frame() != nullptr, 20000);
    s.run();
    QTRY_VERIFY_WITH_TIMEOUT(view.framesShown() >= 5 && view.frame()->step > 0, 20000);
    QTRY_VERIFY_WITH_TIMEOUT(view.paints() >= 2, 20000);
    s.pause();
    // Fitted: the whole scene is visible.
    const dem::Box v = view.camera().visible(), b = view.frame()->bounds;
    QVERIFY(v.lo.x <= b.lo.x && v.hi.x >= b.hi.x && v.lo.y <= b.lo.y && v.hi.y >= b.hi.y);
    QVERIFY(!view.renderImage().isNull());
  }

  void wheel_zooms_around_the_cursor_and_drag_pans() {
    SceneView view;
    view.resize(400, 300);
    view.show();
    dem::Simulation sim(*guitest::three_discs());
    view.setFrame(capture_frame(sim, FrameStats{}));
    const QPointF at(100, 80);
    const dem::Vec2 before = view.camera().to_world(at);
    const double scale = view.camera().scale;
    QWheelEvent wheel(at, view.mapToGlobal(at), QPoint(), QPoint(0, 240), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(&view, &wheel);
    QVERIFY(std::abs(view.camera().scale / scale - std::pow(1.0015, 240)) < 1e-9);
    const dem::Vec2 after = view.camera().to_world(at);
    QVERIFY(std::abs(after.x - before.x) < 1e-9 && std::abs(after.y - before.y) < 1e-9);
    const double cx = view.camera().cx;
    QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, QPoint(200, 150));
    QTest::mouseMove(&view, QPoint(230, 150));
    QTest::mouseMove(&view, QPoint(260, 150));
    QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, QPoint(260, 150));
    QVERIFY(std::abs((cx - view.camera().cx) * view.camera().scale - 60.0) < 1e-6);
    view.fit();
    QVERIFY(std::abs(view.camera().scale - scale) < 1e-9);
  }

  void clicking_a_block_tracks_it() {
    SceneView view;
    view.resize(400, 300);
    view.show();
    dem::Simulation sim(*guitest::three_discs());
    view.setFrame(capture_frame(sim, FrameStats{}));
    QSignalSpy track(&view, &SceneView::trackRequested);
    const QPointF p = view.camera().to_pixel(0.2, 0.05);
    QTest::mouseClick(&view, Qt::LeftButton, Qt::NoModifier, p.toPoint());
    QCOMPARE(track.count(), 1);
    QCOMPARE(track.at(0).at(0).toInt(), 2);
    QCOMPARE(view.overlay().tracked, 2);
    sim.run(100);
    FrameStats st;
    st.serial = 2;
    view.setFrame(capture_frame(sim, st));
    QVERIFY(!view.overlay().path.empty());
  }

  void the_window_runs_a_scene_and_deletes_a_wall() {
    MainWindow w;
    w.resize(1000, 700);
    w.show();
    w.openScene(guitest::disc_on_floor(), QStringLiteral("floor"));
    Session& s = *w.session();
    QVERIFY(wait_frame(s, [](const Frame&) { return true; }));
    QTRY_VERIFY_WITH_TIMEOUT(w.infoPanel()->text().contains(QStringLiteral("blocks: 1")), 20000);
    s.step(100);
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.step == 100; }));
    QTRY_VERIFY_WITH_TIMEOUT(w.infoPanel()->text().contains(QStringLiteral("step: 100")), 20000);
    // The expected cost of the accuracy knobs (dem::cost_table): a row per dt_safety option.
    QTRY_VERIFY_WITH_TIMEOUT(w.infoPanel()->text().contains(QStringLiteral("cost: 0.05, ")), 20000);
    // Select the floor by clicking it, then press Delete.
    QTRY_VERIFY_WITH_TIMEOUT(w.view()->frame() && w.view()->frame()->step == 100, 20000);
    const QPointF p = w.view()->camera().to_pixel(0.6, 0.0);
    QTest::mouseClick(w.view(), Qt::LeftButton, Qt::NoModifier, p.toPoint());
    QCOMPARE(w.view()->overlay().selected_wall, 0);
    QTest::keyClick(w.view(), Qt::Key_Delete);
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.walls.empty(); }));
    const double y = s.latest()->y[0];
    s.step(200);
    QVERIFY(wait_frame(s, [y](const Frame& f) { return f.step == 300 && f.y[0] < y - 0.05; }));
  }
};

QTEST_MAIN(TestView)
#include "test_gui_view.moc"
