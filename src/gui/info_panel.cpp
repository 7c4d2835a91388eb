// InfoPanel: labels and per-category cost bars, refreshed from frames at <= 10 Hz.
#include "info_panel.hpp"

#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QProgressBar>
#include <QStringList>
#include <QVBoxLayout>
#include <cmath>

#include "cost_text.hpp"

namespace sand::gui {

namespace {
QString num(double v, int digits = 4) {
  return QString::number(v, 'g', digits);
}
QString joules(double v) {
  return QString::number(v, 'g', 4) + QStringLiteral(" J");
}
}  // namespace

InfoPanel::InfoPanel(QWidget* parent) : QWidget(parent) {
  setMinimumWidth(270);
  auto* top = new QVBoxLayout(this);
  banner_ = new QLabel(this);
  banner_->setWordWrap(true);
  banner_->setStyleSheet(
      QStringLiteral("QLabel { background: #c62828; color: white; padding: 6px; }"));
  banner_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  banner_->hide();
  top->addWidget(banner_);
  auto* box = new QGroupBox(tr("Run"), this);
  form_ = new QFormLayout(box);
  top->addWidget(box);
  time_ = add(tr("time")), step_ = add(tr("step")), dt_ = add(tr("dt")),
  ratio_ = add(tr("dt / critical"));
  rate_ = add(tr("steps/s")), blocks_ = add(tr("blocks")), contacts_ = add(tr("contacts"));
  overlap_ = add(tr("max overlap / r"));
  kinetic_ = add(tr("kinetic")), potential_ = add(tr("potential change")),
  strain_ = add(tr("strain"));
  dissipated_ = add(tr("dissipated")), balance_ = add(tr("balance error"));
  auto* cost = new QGroupBox(tr("Cost of a step"), this);
  cost_ = new QVBoxLayout(cost);
  top->addWidget(cost);
  auto* acc = new QGroupBox(tr("Accuracy and cost (expected)"), this);
  auto* acc_layout = new QVBoxLayout(acc);
  accuracy_ = new QLabel(QStringLiteral("-"));
  accuracy_->setTextFormat(Qt::RichText);
  accuracy_->setWordWrap(true);
  acc_layout->addWidget(accuracy_);
  top->addWidget(acc);
  auto* track = new QGroupBox(tr("Tracked block (click one)"), this);
  auto* tf = new QFormLayout(track);
  track_id_ = new QLabel(QStringLiteral("-")), track_pos_ = new QLabel(QStringLiteral("-")),
  track_vel_ = new QLabel(QStringLiteral("-"));
  tf->addRow(tr("id"), track_id_);
  tf->addRow(tr("position (m)"), track_pos_);
  tf->addRow(tr("velocity (m/s)"), track_vel_);
  top->addWidget(track);
  top->addStretch(1);
}

QLabel* InfoPanel::add(const QString& name) {
  auto* l = new QLabel(QStringLiteral("-"));
  l->setTextInteractionFlags(Qt::TextSelectableByMouse);
  form_->addRow(name, l);
  return l;
}

void InfoPanel::showUnstable(const QString& message) {
  banner_->setText(message);
  banner_->show();
}

void InfoPanel::clearUnstable() {
  banner_->hide();
}

void InfoPanel::showFrame(const Frame& f, int tracked) {
  if (f.scene_serial != scene_ || f.step == 0) {
    scene_ = f.scene_serial;
    potential0_ = f.energy.potential;
    total0_ = f.energy.total();
  }
  time_->setText(num(f.time, 6) + QStringLiteral(" s"));
  step_->setText(QString::number(f.step));
  dt_->setText(num(f.dt, 3) + QStringLiteral(" s"));
  ratio_->setText(QStringLiteral("%1 (now %2)")
                      .arg(num(f.dt / f.critical_dt, 3))
                      .arg(std::isfinite(f.current_critical_dt)
                               ? num(f.dt / f.current_critical_dt, 3)
                               : QStringLiteral("-")));
  rate_->setText(f.running ? QString::number(f.steps_per_second, 'f', 0) : tr("paused"));
  blocks_->setText(QString::number(f.size()));
  contacts_->setText(QString::number(f.contact_count));
  overlap_->setText(num(f.max_overlap_ratio, 3));
  kinetic_->setText(joules(f.energy.kinetic));
  potential_->setText(joules(f.energy.potential - potential0_));
  strain_->setText(joules(f.energy.strain));
  dissipated_->setText(joules(f.energy.dissipated));
  balance_->setText(joules(f.energy.total() - total0_));

  // Shares by category, and what building frames costs the worker.
  std::map<QString, double> secs;
  std::map<QString, QStringList> stages;  // each category's stages, for its bar's tooltip
  double total = f.publish_seconds;
  for (const dem::StageProfile& s : f.profile) {
    secs[QString::fromStdString(s.category)] += s.seconds;
    total += s.seconds;
    const double ms = f.step > 0 ? 1e3 * s.seconds / static_cast<double>(f.step) : 0.0;
    stages[QString::fromStdString(s.category)]
        << tr("%1: %2 ms per step").arg(QString::fromStdString(s.name)).arg(ms, 0, 'g', 3);
  }
  secs[tr("frame publishing")] = f.publish_seconds;
  for (const auto& [name, s] : secs) {
    QProgressBar*& bar = bars_[name];
    if (!bar) {
      bar = new QProgressBar(this);
      bar->setRange(0, 1000);
      bar->setTextVisible(true);
      cost_->addWidget(bar);
    }
    const double share = total > 0 ? s / total : 0.0;
    bar->setValue(static_cast<int>(std::lround(1000 * share)));
    const double per_step = f.step > 0 ? 1e3 * s / static_cast<double>(f.step) : 0.0;
    bar->setFormat(QStringLiteral("%1  %2%").arg(name).arg(100 * share, 0, 'f', 1));
    QString tip = tr("%1 ms per step").arg(per_step, 0, 'g', 3);
    if (stages.count(name)) tip += QStringLiteral("\n") + stages[name].join(QStringLiteral("\n"));
    bar->setToolTip(tip);
  }

  accuracy_->setText(cost_html(f.cost));
  accuracy_text_ = cost_plain(f.cost);
  accuracy_->setToolTip(accuracy_text_);

  const int k = tracked >= 0 ? f.index_of(tracked) : -1;
  if (k < 0) {
    track_id_->setText(tracked >= 0 ? tr("%1 (gone)").arg(tracked) : QStringLiteral("-"));
    track_pos_->setText(QStringLiteral("-"));
    track_vel_->setText(QStringLiteral("-"));
  } else {
    track_id_->setText(QString::number(tracked));
    track_pos_->setText(QStringLiteral("%1, %2").arg(num(f.x[k], 6), num(f.y[k], 6)));
    track_vel_->setText(QStringLiteral("%1, %2  |v| = %3")
                            .arg(num(f.vx[k]), num(f.vy[k]), num(std::hypot(f.vx[k], f.vy[k]))));
  }
}

QString InfoPanel::text() const {
  QString out;
  for (int r = 0; r < form_->rowCount(); ++r) {
    auto* l = qobject_cast<QLabel*>(form_->itemAt(r, QFormLayout::LabelRole)->widget());
    auto* v = qobject_cast<QLabel*>(form_->itemAt(r, QFormLayout::FieldRole)->widget());
    if (l && v) out += l->text() + QStringLiteral(": ") + v->text() + QLatin1Char('\n');
  }
  for (const auto& [name, bar] : bars_) out += bar->text() + QLatin1Char('\n');
  out += accuracy_text_;
  out += QStringLiteral("tracked: %1 %2 %3\n")
             .arg(track_id_->text(), track_pos_->text(), track_vel_->text());
  return out;
}

}  // namespace sand::gui
