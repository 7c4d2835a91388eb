// The workbench's probe dock, offscreen: frames of a run with a station and a tracked block
// give the dock its choices, and the curves it draws are the values the engine measured
// (the tracked disc's path is the free-fall parabola); the line-chart builder drops values a
// log axis cannot show.
#include <QTest>
#include <QtCharts/QXYSeries>
#include <cmath>

#include "frame.hpp"
#include "plot/line_chart.hpp"
#include "probe_dock.hpp"
#include "probe_values.hpp"

using namespace sand::gui;

class TestProbeDock : public QObject {
  Q_OBJECT
 private slots:
  void dock_shows_the_measured_probes() {
    dem::Scene sc;
    sc.settings.gravity = {0, -10};
    sc.settings.dt = 1e-4;
    dem::Material m;
    m.name = "m", m.density = 2000, m.kn = 1e5;
    sc.add_material(m);
    dem::BlockSpec b;
    b.position = {0, 1}, b.radius = 0.01, b.velocity = {1, 2};
    sc.add_block(b);
    dem::StationSpec s;
    s.name = "gate", s.from = {0.3, 0}, s.to = {0.3, 2};
    sc.probes.stations.push_back(s);
    sc.probes.tracked.push_back(0);
    dem::Simulation sim(sc);
    ProbeDock dock;
    dock.resize(500, 300);
    dock.show();
    FrameStats st;
    st.scene_serial = 1;
    for (int k = 0; k <= 40; ++k) {
      if (k) sim.run(100);
      st.serial = k;
      const FramePtr f = capture_frame(sim, st);
      QVERIFY(f->probes);
      dock.addFrame(*f, -1);
    }
    const QStringList c = dock.choices();
    QCOMPARE(c.size(), 4);  // front, station depth, station profile, tracked paths
    QVERIFY(c[1].contains(QStringLiteral("gate")));
    dock.choose(3);
    dock.refresh();
    QCOMPARE(dock.spec().curves.size(), std::size_t{1});
    const QList<QPointF>& path = dock.spec().curves[0].points;
    QCOMPARE(path.size(), 41);
    for (int k = 0; k < path.size(); ++k) {
      const double t = k * 100 * 1e-4;
      QVERIFY(std::abs(path[k].x() - t) < 1e-9);
      QVERIFY(std::abs(path[k].y() - (1 + 2 * t - 5 * t * t)) < 1e-9);
    }
    dock.choose(1);
    dock.refresh();
    // The disc passes x = 0.3 at t = 0.3 s: the depth is its top above the bed (y + r) while
    // its centre is within the window (4 radii wide), zero otherwise.
    const QList<QPointF>& depth = dock.spec().curves.at(0).points;
    QCOMPARE(depth.size(), 41);
    int seen = 0;
    for (const QPointF& p : depth) {
      const double t = p.x(), x = t;
      if (std::abs(x - 0.3) <= 0.02 - 1e-9) {
        ++seen;
        QVERIFY(std::abs(p.y() - (1 + 2 * t - 5 * t * t + 0.01)) < 1e-9);
      } else if (std::abs(x - 0.3) > 0.02 + 1e-9) {
        QCOMPARE(p.y(), 0.0);
      }
    }
    QVERIFY(seen >= 3);
  }

  void log_axes_drop_values_they_cannot_show() {
    sand::plot::ChartSpec s{QStringLiteral("t"), QStringLiteral("x"), QStringLiteral("y"), {}};
    s.log_x = s.log_y = true;
    s.curves.push_back({QStringLiteral("c"), {{0.0, 1.0}, {1.0, 2.0}, {2.0, -1.0}, {4.0, 8.0}}});
    auto chart = sand::plot::make_line_chart(s);
    auto* xy = qobject_cast<QXYSeries*>(chart->series().at(0));
    QVERIFY(xy);
    QCOMPARE(xy->count(), 2);
  }
};

QTEST_MAIN(TestProbeDock)
#include "test_probe_dock.moc"
