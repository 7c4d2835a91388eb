// sand_plot offscreen: the bounded energy history, the energy chart, PNG and SVG output.
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include "plot/chart_export.hpp"
#include "plot/energy_chart.hpp"
#include "plot/energy_history.hpp"

using namespace sand::plot;

class TestPlot : public QObject {
  Q_OBJECT
 private slots:
  void history_stays_bounded_and_spans_the_run() {
    EnergyHistory h(100);
    for (int k = 0; k <= 10000; ++k) h.add({k * 1e-3, 1.0 * k, 0, 0, 0, 0, 0});
    QVERIFY(h.samples().size() < 100);
    QVERIFY(h.samples().size() >= 40);
    QCOMPARE(h.samples().front().time, 0.0);
    QVERIFY(h.samples().back().time > 9.5);
    for (std::size_t i = 1; i < h.samples().size(); ++i)
      QVERIFY(h.samples()[i].time > h.samples()[i - 1].time);
  }

  void history_restarts_when_time_goes_back() {
    EnergyHistory h;
    h.add({0.0, 1, 0, 0, 0, 0, 0});
    h.add({1.0, 2, 0, 0, 0, 0, 0});
    h.add({1.0, 3, 0, 0, 0, 0, 0});  // the same instant again replaces
    QCOMPARE(h.samples().size(), std::size_t{2});
    QCOMPARE(h.samples().back().kinetic, 3.0);
    h.add({0.0, 5, 0, 0, 0, 0, 0});  // a reset run
    QCOMPARE(h.samples().size(), std::size_t{1});
  }

  void chart_renders_offscreen_to_png_and_svg() {
    EnergyHistory h;
    for (int k = 0; k < 50; ++k) {
      const double t = 0.01 * k;
      h.add({t, 5 * t, -10 * t, 1, 5 * t, 0, 0});
    }
    EnergyChart chart;
    chart.setHistory(h);
    QCOMPARE(chart.pointCount(), 50);
    const QImage img = render_chart(chart, QSize(400, 300));
    QCOMPARE(img.size(), QSize(400, 300));
    int coloured = 0;
    for (int y = 0; y < img.height(); y += 2)
      for (int x = 0; x < img.width(); x += 2) {
        const QColor c = img.pixelColor(x, y);
        coloured += c.saturation() > 100;
      }
    QVERIFY(coloured > 50);  // the curves are drawn
    QTemporaryDir dir;
    QVERIFY(save_chart(chart, dir.filePath(QStringLiteral("e.png")), QSize(400, 300)));
    QCOMPARE(QImage(dir.filePath(QStringLiteral("e.png"))).size(), QSize(400, 300));
    const QString svg = dir.filePath(QStringLiteral("e.svg"));
    QVERIFY(save_chart(chart, svg, QSize(400, 300)));
    QFile f(svg);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY(text.contains("<svg") && text.contains("<path") && text.contains("kinetic"));
  }
};

QTEST_MAIN(TestPlot)
#include "test_plot.moc"
