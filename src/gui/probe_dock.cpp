// ProbeDock: history from frames, one chart for the chosen probe (see probe_dock.hpp).
#include "probe_dock.hpp"

#include <QComboBox>
#include <QVBoxLayout>
#include <QtCharts/QChartView>

#include "probe_values.hpp"

namespace sand::gui {

namespace {
void append(QList<QPointF>& list, QPointF p, int max) {
  list.append(p);
  if (list.size() <= max) return;
  QList<QPointF> half;  // thin: keep every other point (the newest always stays)
  half.reserve(list.size() / 2 + 1);
  for (int k = list.size() % 2 == 0 ? 1 : 0; k < list.size(); k += 2) half.append(list[k]);
  list.swap(half);
}
}  // namespace

ProbeDock::ProbeDock(QWidget* parent) : QWidget(parent) {
  auto* lay = new QVBoxLayout(this);
  lay->setContentsMargins(2, 2, 2, 2);
  choice_ = new QComboBox(this);
  lay->addWidget(choice_);
  view_ = new QChartView(this);
  view_->setRenderHint(QPainter::Antialiasing);
  view_->setMinimumHeight(220);
  lay->addWidget(view_, 1);
  choices_.push_back({0, -1});
  choice_->addItem(tr("front position (main mass, percentile)"));
  choices_.push_back({3, -1});
  choice_->addItem(tr("tracked paths (scene:track and the clicked block)"));
  connect(choice_, &QComboBox::currentIndexChanged, this, [this] {
    dirty_ = true;
    refresh();
  });
}

QStringList ProbeDock::choices() const {
  QStringList out;
  for (int k = 0; k < choice_->count(); ++k) out << choice_->itemText(k);
  return out;
}

void ProbeDock::choose(int index) {
  choice_->setCurrentIndex(index);
}

void ProbeDock::rebuildChoices(const Frame& f) {
  const ProbeValues* v = f.probes.get();
  const std::vector<std::string> names = v ? v->station_names : std::vector<std::string>{};
  if (names == station_names_ && choice_->count() > 0) return;
  station_names_ = names;
  const QSignalBlocker block(choice_);
  choice_->clear();
  choices_.clear();
  choices_.push_back({0, -1});
  choice_->addItem(tr("front position (main mass, percentile)"));
  for (std::size_t s = 0; s < names.size(); ++s) {
    const QString n = QString::fromStdString(names[s]);
    choices_.push_back({1, static_cast<int>(s)});
    choice_->addItem(tr("station %1: flow depth").arg(n));
    choices_.push_back({2, static_cast<int>(s)});
    choice_->addItem(tr("station %1: velocity profile").arg(n));
  }
  choices_.push_back({3, -1});
  choice_->addItem(tr("tracked paths (scene:track and the clicked block)"));
  built_for_ = -1;
}

void ProbeDock::addFrame(const Frame& f, int tracked) {
  if (f.scene_serial != scene_serial_ || f.time < last_time_) {  // a new scene, or a reset
    scene_serial_ = f.scene_serial;
    main_front_.clear(), pct_front_.clear(), depth_.clear(), latest_station_.clear(),
        paths_.clear();
    station_names_.clear();
    rebuildChoices(f);
  } else {
    rebuildChoices(f);
  }
  last_time_ = f.time;
  if (const ProbeValues* v = f.probes.get()) {
    front_percentile_ = v->front_percentile;
    if (v->front.blocks > 0) {
      append(main_front_, {f.time, v->front.main_front}, kMax);
      append(pct_front_, {f.time, v->front.percentile_front}, kMax);
    }
    depth_.resize(v->stations.size());
    latest_station_ = v->stations;
    for (std::size_t s = 0; s < v->stations.size(); ++s)
      append(depth_[s], {f.time, v->stations[s].depth}, kMax);
    for (std::size_t t = 0; t < v->tracks.size(); ++t)
      if (v->track_present[t])
        append(paths_[v->track_ids[t]], {v->tracks[t].x, v->tracks[t].y}, kMax);
  }
  if (tracked >= 0) {
    const int k = f.index_of(tracked);
    if (k >= 0) append(paths_[tracked], {f.x[k], f.y[k]}, kMax);
  }
  dirty_ = true;
}

plot::ChartSpec ProbeDock::build() const {
  const int c = choice_->currentIndex();
  const Choice ch = c >= 0 && c < static_cast<int>(choices_.size()) ? choices_[c] : Choice{};
  plot::ChartSpec s;
  switch (ch.kind) {
    case 0: {
      s = {tr("Front position"), tr("time (s)"), tr("front along the flow (m)"), {}};
      s.curves.push_back({tr("main mass"), main_front_});
      s.curves.push_back({tr("percentile %1").arg(front_percentile_), pct_front_});
      break;
    }
    case 1: {
      const QString n = QString::fromStdString(station_names_.at(ch.station));
      s = {tr("Station %1: flow depth").arg(n),
           tr("time (s)"),
           tr("depth along the bed normal (m)"),
           {}};
      s.curves.push_back({tr("depth"), ch.station < static_cast<int>(depth_.size())
                                           ? depth_[ch.station]
                                           : QList<QPointF>{}});
      break;
    }
    case 2: {
      const QString n = QString::fromStdString(station_names_.at(ch.station));
      s = {tr("Station %1: velocity profile now").arg(n),
           tr("mean velocity along the flow (m/s)"),
           tr("height above the bed (m)"),
           {}};
      plot::Curve c{tr("u"), {}, false};
      if (ch.station < static_cast<int>(latest_station_.size()))
        for (const dem::StationLayer& l : latest_station_[ch.station].layers)
          if (l.count > 0) c.points.append({l.u, 0.5 * (l.z_lo + l.z_hi)});
      c.markers = c.points.size() < 2;
      s.curves.push_back(std::move(c));
      break;
    }
    default: {
      s = {tr("Tracked paths"), tr("x (m)"), tr("y (m)"), {}};
      for (const auto& [id, path] : paths_) s.curves.push_back({tr("block %1").arg(id), path});
      break;
    }
  }
  return s;
}

void ProbeDock::refresh() {
  if (!dirty_ || !isVisible()) return;
  dirty_ = false;
  spec_ = build();
  const int c = choice_->currentIndex();
  if (c != built_for_ || spec_.curves.size() != built_curves_ || !view_->chart()) {
    QChart* old = view_->chart();
    QChart* chart = plot::make_line_chart(spec_).release();
    chart->setMargins(QMargins(2, 2, 2, 2));
    view_->setChart(chart);  // the view owns the new chart; the old one is ours to delete
    delete old;
    built_for_ = c, built_curves_ = spec_.curves.size();
  } else {
    plot::update_line_chart(*view_->chart(), spec_);
  }
}

}  // namespace sand::gui
