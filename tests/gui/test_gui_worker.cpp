// The worker thread and its commands, through a Session: opening scenes, Run/Pause/Step/Reset,
// frame publishing, edits between steps, instability.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "gui_scenes.hpp"
#include "session.hpp"

using namespace sand::gui;
using guitest::wait_frame;

class TestWorker : public QObject {
  Q_OBJECT
 private slots:
  void opening_a_scene_puts_every_item_in_the_frame() {
    Session s;
    QSignalSpy opened(&s, &Session::opened);
    s.open(guitest::three_discs(), QStringLiteral("three"));
    QVERIFY(opened.wait(20000));
    QCOMPARE(opened.at(0).at(1).toInt(), 3);
    QCOMPARE(opened.at(0).at(2).toInt(), 3);
    QVERIFY(wait_frame(s, [](const Frame&) { return true; }));
    const FramePtr f = s.latest();
    QCOMPARE(f->size(), std::size_t{3});
    QCOMPARE(f->walls.size(), std::size_t{3});
    QCOMPARE(f->walls[0].points.size(), std::size_t{2});
    QCOMPARE(f->step, std::uint64_t{0});
    QCOMPARE(f->title, std::string("three"));
    QVERIFY(f->radius[1] == 0.05 && f->x[2] == 0.2 && f->y0[0] == 0.0495);
    QVERIFY(f->contact_count >= 3);  // each disc touches the floor (and its neighbours)
    QCOMPARE(f->links.size(), std::size_t(f->contact_count));
    QVERIFY(!f->profile.empty());
  }

  void run_pause_and_step_advance_the_step_count() {
    Session s;
    s.open(guitest::three_discs(), QStringLiteral("three"));
    QVERIFY(wait_frame(s, [](const Frame&) { return true; }));
    s.step(1);
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.step == 1; }));
    s.step(10);
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.step == 11 && !f.running; }));
    QTest::qWait(100);
    QCOMPARE(s.latest()->step, std::uint64_t{11});  // Step stops by itself
    s.run();
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.step > 1000; }));
    QTRY_VERIFY(s.running());
    s.pause();
    QVERIFY(wait_frame(s, [](const Frame& f) { return !f.running; }));
    QTRY_VERIFY(!s.running());
    const std::uint64_t paused_at = s.latest()->step;
    QTest::qWait(200);
    QCOMPARE(s.latest()->step, paused_at);  // nothing moves while paused
    s.step(5);
    QVERIFY(wait_frame(s, [&](const Frame& f) { return f.step == paused_at + 5; }));
  }

  void frames_are_published_while_the_engine_runs() {
    Session s;
    s.setDisplayInterval(10);
    s.open(guitest::three_discs(), QStringLiteral("three"));
    QVERIFY(wait_frame(s, [](const Frame&) { return true; }));
    s.run();
    std::uint64_t last = 0;
    int distinct = 0;
    QElapsedTimer t;
    t.start();
    while (distinct < 5 && t.elapsed() < 20000) {
      const FramePtr f = s.latest();
      if (f->serial != last) last = f->serial, ++distinct;
      QVERIFY(f->running || f->step == 0);
      QTest::qWait(10);
    }
    QVERIFY(distinct >= 5);
    QVERIFY(s.latest()->step > 0);
    s.pause();
  }

  void reset_returns_to_the_start() {
    Session s;
    s.open(guitest::three_discs(), QStringLiteral("three"));
    QVERIFY(wait_frame(s, [](const Frame&) { return true; }));
    s.step(50);
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.step == 50; }));
    s.removeBlock(1);
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.size() == 2; }));
    s.reset();
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.step == 0 && f.size() == 3; }));
  }

  void deleting_the_floor_while_paused_lets_the_disc_fall() {
    Session s;
    s.open(guitest::disc_on_floor(), QStringLiteral("floor"));
    QVERIFY(wait_frame(s, [](const Frame&) { return true; }));
    // Control: on its floor the disc stays put.
    s.step(300);
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.step == 300; }));
    const double y_rest = s.latest()->y[0];
    QVERIFY(std::abs(y_rest - 0.05) < 0.01);
    s.removeWall(0);
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.walls.empty(); }));
    QCOMPARE(s.latest()->step, std::uint64_t{300});  // applied between steps, nothing run
    s.step(300);
    QVERIFY(wait_frame(s, [](const Frame& f) { return f.step == 600; }));
    const FramePtr f = s.latest();
    const double fallen = y_rest - f->y[0];
    const double t = 300 * f->dt;
    QVERIFY2(std::abs(fallen - 0.5 * 9.81 * t * t) < 0.05 * fallen + 1e-3,
             qPrintable(QStringLiteral("fell %1 m in %2 s").arg(fallen).arg(t)));
    QVERIFY(f->vy[0] < -1.0 * t);
  }

  void deleting_a_missing_wall_is_reported() {
    Session s;
    QSignalSpy failed(&s, &Session::failed);
    s.open(guitest::disc_on_floor(), QStringLiteral("floor"));
    QVERIFY(wait_frame(s, [](const Frame&) { return true; }));
    s.removeWall(7);
    QVERIFY(failed.wait(20000));
    QVERIFY(failed.at(0).at(0).toString().contains(QStringLiteral("wall 7")));
  }

  void instability_pauses_and_names_the_block() {
    Session s;
    QSignalSpy unstable(&s, &Session::unstable);
    s.open(guitest::runaway_spin(), QStringLiteral("spin"));
    QVERIFY(wait_frame(s, [](const Frame&) { return true; }));
    s.run();
    QVERIFY(unstable.wait(20000));
    QCOMPARE(unstable.at(0).at(1).toInt(), 1);             // the block
    QCOMPARE(unstable.at(0).at(2).toULongLong(), 200ull);  // the step it was found at
    QVERIFY(unstable.at(0).at(0).toString().contains(QStringLiteral("unstable")));
    QTRY_VERIFY(!s.running());
    const FramePtr f = s.latest();
    QVERIFY(!f->running);
    QCOMPARE(f->step, std::uint64_t{0});  // rolled back to the last good state
  }

  void opening_a_missing_file_fails_cleanly() {
    Session s;
    QSignalSpy failed(&s, &Session::failed);
    s.open(QStringLiteral("/nonexistent/scene.lua"));
    QVERIFY(failed.wait(20000));
    QVERIFY(!s.latest());
  }

#if SAND_HAVE_LUA
  void opening_a_lua_scene_puts_every_item_in_the_frame() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("tiny.lua"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"(local scene = sand.scene { gravity = {0, -9.81} }
local rock = scene:material { name = "rock", density = 2000, kn = 1e5 }
scene:segment { from = {-1, 0}, to = {1, 0}, material = rock }
scene:polyline { points = {{-1, 0}, {-1, 1}, {1, 1}, {1, 0}}, material = rock }
for i = 1, 4 do scene:disc { x = -0.3 + 0.2 * i, y = 0.05, radius = 0.05, material = rock } end
return scene
)");
    f.close();
    Session s;
    QSignalSpy opened(&s, &Session::opened);
    s.open(path);
    QVERIFY(opened.wait(20000));
    QVERIFY(wait_frame(s, [](const Frame&) { return true; }));
    QCOMPARE(s.latest()->size(), std::size_t{4});
    QCOMPARE(s.latest()->walls.size(), std::size_t{2});
    QCOMPARE(s.latest()->walls[1].points.size(), std::size_t{4});
    s.step(20);
    QVERIFY(wait_frame(s, [](const Frame& fr) { return fr.step == 20; }));
    s.reset();
    QVERIFY(wait_frame(s, [](const Frame& fr) { return fr.step == 0; }));
  }

  void a_self_driving_script_shows_its_run_and_resets_to_its_start() {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("drive.lua"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(R"(local scene = sand.scene {}
local rock = scene:material { name = "rock", density = 2000, kn = 1e5 }
local floor = scene:segment { from = {-1, 0}, to = {1, 0}, material = rock }
scene:disc { x = 0, y = 0.05, radius = 0.05, material = rock }
local sim = scene:simulate()
sim:run { steps = 400 }
sim:remove_wall(floor)
sim:run { steps = 100 }
)");
    f.close();
    Session s;
    QSignalSpy opened(&s, &Session::opened);
    s.open(path);
    QVERIFY(opened.wait(30000));
    QVERIFY(wait_frame(s, [](const Frame& fr) { return fr.step == 500 && fr.walls.empty(); }));
    s.reset();
    QVERIFY(wait_frame(s, [](const Frame& fr) { return fr.step == 0 && fr.walls.size() == 1; }));
  }
#endif
};

QTEST_MAIN(TestWorker)
#include "test_gui_worker.moc"
