// EnergyChart: five line series on shared axes, replaced wholesale from an EnergyHistory.
#include "plot/energy_chart.hpp"

#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>
#include <algorithm>
#include <cmath>

#include "plot/energy_history.hpp"

namespace sand::plot {

namespace {
QLineSeries* add_series(QChart* c, const QString& name, QColor colour) {
  auto* s = new QLineSeries(c);
  s->setName(name);
  QPen pen(colour);
  pen.setWidthF(1.6);
  s->setPen(pen);
  c->addSeries(s);
  return s;
}
}  // namespace

EnergyChart::EnergyChart(QGraphicsItem* parent) : QChart(parent) {
  setTitle(tr("Energy"));
  legend()->setAlignment(Qt::AlignBottom);
  kinetic_ = add_series(this, tr("kinetic"), QColor(0xd6, 0x27, 0x28));
  potential_ = add_series(this, tr("potential - start"), QColor(0x1f, 0x77, 0xb4));
  strain_ = add_series(this, tr("strain"), QColor(0x2c, 0xa0, 0x2c));
  dissipated_ = add_series(this, tr("dissipated"), QColor(0xff, 0x7f, 0x0e));
  balance_ = add_series(this, tr("balance error"), QColor(0x44, 0x44, 0x44));
  ax_ = new QValueAxis(this);
  ax_->setTitleText(tr("time (s)"));
  ay_ = new QValueAxis(this);
  ay_->setTitleText(tr("energy (J)"));
  addAxis(ax_, Qt::AlignBottom);
  addAxis(ay_, Qt::AlignLeft);
  for (QAbstractSeries* s : series()) {
    s->attachAxis(ax_);
    s->attachAxis(ay_);
  }
  ax_->setRange(0, 1);
  ay_->setRange(-1, 1);
}

void EnergyChart::setHistory(const EnergyHistory& h) {
  const auto& v = h.samples();
  QList<QPointF> k, p, s, d, b;
  k.reserve(v.size()), p.reserve(v.size()), s.reserve(v.size()), d.reserve(v.size()),
      b.reserve(v.size());
  double lo = 0.0, hi = 0.0;
  const double p0 = v.empty() ? 0.0 : v.front().potential;
  const double e0 = v.empty() ? 0.0 : v.front().total();
  auto put = [&](QList<QPointF>& list, double t, double y) {
    if (!std::isfinite(y)) return;
    list.append({t, y});
    lo = std::min(lo, y), hi = std::max(hi, y);
  };
  for (const EnergySample& e : v) {
    put(k, e.time, e.kinetic);
    put(p, e.time, e.potential - p0);
    put(s, e.time, e.strain);
    put(d, e.time, e.dissipated);
    put(b, e.time, e.total() - e0);
  }
  kinetic_->replace(k);
  potential_->replace(p);
  strain_->replace(s);
  dissipated_->replace(d);
  balance_->replace(b);
  const double t0 = v.empty() ? 0.0 : v.front().time;
  const double t1 = v.empty() ? 1.0 : std::max(v.back().time, t0 + 1e-12);
  ax_->setRange(t0, t1);
  if (hi - lo <= 0.0) hi = lo + 1.0;
  const double pad = 0.05 * (hi - lo);
  ay_->setRange(lo - pad, hi + pad);
}

int EnergyChart::pointCount() const {
  return static_cast<int>(kinetic_->count());
}

}  // namespace sand::plot
