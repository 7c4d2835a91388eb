// DisplayPanel: check boxes and combos mapped one to one onto DrawOptions.
#include "display_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QSpinBox>
#include <QVBoxLayout>

namespace sand::gui {

DisplayPanel::DisplayPanel(QWidget* parent) : QWidget(parent) {
  auto* top = new QVBoxLayout(this);
  auto* form = new QFormLayout;
  top->addLayout(form);
  interval_ = new QSpinBox(this);
  interval_->setRange(10, 500);
  interval_->setSingleStep(10);
  interval_->setValue(50);
  interval_->setSuffix(tr(" steps"));
  interval_->setToolTip(tr("The display is refreshed every K steps"));
  form->addRow(tr("Refresh every"), interval_);
  colour_ = new QComboBox(this);
  colour_->addItems({tr("speed"), tr("material"), tr("stratigraphy (y0 bands)")});
  form->addRow(tr("Colour by"), colour_);
  bands_ = new QSpinBox(this);
  bands_->setRange(2, 64);
  bands_->setValue(8);
  form->addRow(tr("Bands"), bands_);
  walls_ = box(tr("Walls"));
  blocks_ = box(tr("Blocks"));
  orientation_ = box(tr("Orientation marks"));
  links_ = box(tr("Contact links"));
  chains_ = box(tr("Force chains (width ~ normal force)"));
  velocities_ = box(tr("Velocity arrows"));
  displacements_ = box(tr("Displacement since start"));
  resultants_ = box(tr("Resultant force at centroids"));
  legend_ = box(tr("Legend and scale bar"));
  for (QCheckBox* b : {walls_, blocks_, orientation_, links_, chains_, velocities_, displacements_,
                       resultants_, legend_})
    top->addWidget(b);
  top->addStretch(1);
  auto changed = [this] {
    bands_->setEnabled(colour_->currentIndex() == static_cast<int>(ColourMode::Strata));
    if (!quiet_) emit optionsChanged(options());
  };
  connect(colour_, &QComboBox::currentIndexChanged, this, changed);
  connect(bands_, &QSpinBox::valueChanged, this, changed);
  for (QCheckBox* b : findChildren<QCheckBox*>()) connect(b, &QCheckBox::toggled, this, changed);
  connect(interval_, &QSpinBox::valueChanged, this, [this](int k) {
    if (!quiet_) emit intervalChanged(k);
  });
  setOptions(DrawOptions{});
}

QCheckBox* DisplayPanel::box(const QString& text) {
  return new QCheckBox(text, this);
}

void DisplayPanel::setOptions(const DrawOptions& o) {
  quiet_ = true;
  walls_->setChecked(o.walls), blocks_->setChecked(o.blocks),
      orientation_->setChecked(o.orientation);
  links_->setChecked(o.links), chains_->setChecked(o.force_chains),
      velocities_->setChecked(o.velocities);
  displacements_->setChecked(o.displacements), resultants_->setChecked(o.resultants),
      legend_->setChecked(o.legend);
  colour_->setCurrentIndex(static_cast<int>(o.colour));
  bands_->setValue(o.strata_bands);
  bands_->setEnabled(o.colour == ColourMode::Strata);
  quiet_ = false;
}

DrawOptions DisplayPanel::options() const {
  DrawOptions o;
  o.walls = walls_->isChecked(), o.blocks = blocks_->isChecked(),
  o.orientation = orientation_->isChecked();
  o.links = links_->isChecked(), o.force_chains = chains_->isChecked(),
  o.velocities = velocities_->isChecked();
  o.displacements = displacements_->isChecked(), o.resultants = resultants_->isChecked(),
  o.legend = legend_->isChecked();
  o.colour = static_cast<ColourMode>(colour_->currentIndex());
  o.strata_bands = bands_->value();
  return o;
}

void DisplayPanel::setInterval(int k) {
  quiet_ = true;
  interval_->setValue(k);
  quiet_ = false;
}

int DisplayPanel::interval() const {
  return interval_->value();
}

}  // namespace sand::gui
