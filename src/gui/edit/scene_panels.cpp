// Materials and settings panels (see scene_panels.hpp).
#include "scene_panels.hpp"

#include <QComboBox>
#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>
#include <cmath>

#include "commands.hpp"
#include "model/scene_compare.hpp"
#include "properties_panel.hpp"

namespace sand::gui {

namespace {
const QStringList kColumns = {QStringLiteral("name"),     QStringLiteral("density"),
                              QStringLiteral("kn"),       QStringLiteral("kt"),
                              QStringLiteral("friction"), QStringLiteral("restitution"),
                              QStringLiteral("rolling"),  QStringLiteral("cohesion")};
double* field(dem::Material& m, int c) {
  switch (c) {
    case 1:
      return &m.density;
    case 2:
      return &m.kn;
    case 3:
      return &m.kt;
    case 4:
      return &m.friction;
    case 5:
      return &m.restitution;
    case 6:
      return &m.rolling;
    case 7:
      return &m.cohesion;
    default:
      return nullptr;
  }
}
QLabel* error_label() {
  auto* l = new QLabel;
  l->setStyleSheet(QStringLiteral("color: #b00020"));
  l->setWordWrap(true);
  return l;
}
}  // namespace

MaterialsPanel::MaterialsPanel(SceneDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* v = new QVBoxLayout(this);
  table_ = new QTableWidget(0, static_cast<int>(kColumns.size()));
  table_->setHorizontalHeaderLabels(kColumns);
  table_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  table_->setToolTip(tr("kn, kt in N/m (kt empty: kn/2), density in kg/m3, cohesion in N"));
  v->addWidget(table_);
  auto* add = new QPushButton(tr("Add material"));
  v->addWidget(add);
  error_ = error_label();
  v->addWidget(error_);
  connect(add, &QPushButton::clicked, this, [this] {
    dem::Material m = default_scene().materials[0];
    m.name = "material" + std::to_string(doc_->scene().materials.size() + 1);
    while (doc_->scene().find_material(m.name) >= 0) m.name += "_";
    doc_->undoStack()->push(new AddMaterial(doc_, m));
  });
  connect(table_, &QTableWidget::cellChanged, this, &MaterialsPanel::cellEdited);
  connect(doc_, &SceneDocument::changed, this, &MaterialsPanel::refresh);
  refresh();
}

QString MaterialsPanel::error() const {
  return error_->text();
}

void MaterialsPanel::refresh() {
  updating_ = true;
  const auto& ms = doc_->scene().materials;
  table_->setRowCount(static_cast<int>(ms.size()));
  for (int r = 0; r < static_cast<int>(ms.size()); ++r) {
    dem::Material m = ms[r];
    for (int c = 0; c < kColumns.size(); ++c) {
      QString text = c == 0 ? QString::fromStdString(m.name) : exact(*field(m, c));
      if (c == 3 && m.kt < 0) text.clear();
      QTableWidgetItem* it = table_->item(r, c);
      if (!it) table_->setItem(r, c, it = new QTableWidgetItem);
      if (it->text() != text) it->setText(text);
    }
  }
  updating_ = false;
}

void MaterialsPanel::cellEdited(int row, int column) {
  if (updating_ || row >= static_cast<int>(doc_->scene().materials.size())) return;
  dem::Material m = doc_->scene().materials[row];
  const QString text = table_->item(row, column)->text().trimmed();
  if (column == 0) {
    const int other = doc_->scene().find_material(text.toStdString());
    if (text.isEmpty() || (other >= 0 && other != row)) {
      error_->setText(tr("A material needs a name of its own"));
      return refresh();
    }
    m.name = text.toStdString();
  } else if (column == 3 && text.isEmpty()) {
    m.kt = -1.0;
  } else if (!parse_number(text, *field(m, column))) {
    error_->setText(tr("%1: not a number").arg(kColumns[column]));
    return refresh();
  }
  dem::Scene check;
  try {
    dem::Material probe = m;
    check.add_material(probe);
  } catch (const dem::SceneError& e) {
    error_->setText(
        tr("%1 (key '%2')").arg(QString::fromStdString(e.what()), QString::fromStdString(e.key)));
    return refresh();
  }
  error_->clear();
  doc_->undoStack()->push(
      new ChangeMaterial(doc_, row, m, tr("Change material %1").arg(kColumns[column])));
}

SettingsPanel::SettingsPanel(SceneDocument* doc, QWidget* parent) : QWidget(parent), doc_(doc) {
  auto* v = new QVBoxLayout(this);
  auto* f = new QFormLayout;
  v->addLayout(f);
  gx_ = new QLineEdit, gy_ = new QLineEdit, dt_ = new QLineEdit, dt_safety_ = new QLineEdit;
  thickness_ = new QLineEdit, damping_value_ = new QLineEdit;
  damping_ = new QComboBox, search_ = new QComboBox;
  damping_->addItems({QStringLiteral("none"), QStringLiteral("local"), QStringLiteral("viscous"),
                      QStringLiteral("adaptive")});
  search_->addItems({QStringLiteral("nbs"), QStringLiteral("all_pairs"), QStringLiteral("grid")});
  dt_->setPlaceholderText(tr("automatic: dt_safety x critical step"));
  f->addRow(tr("gravity x (m/s2)"), gx_);
  f->addRow(tr("gravity y (m/s2)"), gy_);
  f->addRow(tr("dt (s)"), dt_);
  f->addRow(tr("dt_safety"), dt_safety_);
  f->addRow(tr("thickness (m)"), thickness_);
  f->addRow(tr("damping"), damping_);
  f->addRow(tr("alpha / c / ratio"), damping_value_);
  f->addRow(tr("search"), search_);
  effects_ = new QLabel;
  effects_->setWordWrap(true);
  v->addWidget(effects_);
  error_ = error_label();
  v->addWidget(error_);
  v->addStretch(1);
  for (QLineEdit* e : {gx_, gy_, dt_, dt_safety_, thickness_, damping_value_})
    connect(e, &QLineEdit::editingFinished, this, &SettingsPanel::commit);
  for (QComboBox* c : {damping_, search_})
    connect(c, qOverload<int>(&QComboBox::activated), this, &SettingsPanel::commit);
  connect(doc_, &SceneDocument::changed, this, &SettingsPanel::refresh);
  refresh();
}

QString SettingsPanel::error() const {
  return error_->text();
}

void SettingsPanel::refresh() {
  updating_ = true;
  const dem::Settings& s = doc_->scene().settings;
  auto set = [](QLineEdit* e, const QString& t) {
    if (!e->hasFocus() && e->text() != t) e->setText(t);
  };
  set(gx_, exact(s.gravity.x)), set(gy_, exact(s.gravity.y));
  set(dt_, s.dt > 0 ? exact(s.dt) : QString());
  set(dt_safety_, exact(s.dt_safety)), set(thickness_, exact(s.thickness));
  set(damping_value_, s.damping == dem::DampingKind::None ? QString() : exact(s.damping_value));
  damping_->setCurrentIndex(static_cast<int>(s.damping));
  search_->setCurrentIndex(static_cast<int>(s.search));
  // What the step will run, from the scene's content.
  const dem::Scene& sc = doc_->scene();
  QStringList fx;
  if (s.gravity.x != 0 || s.gravity.y != 0) fx << tr("gravity");
  if (s.damping != dem::DampingKind::None)
    fx << tr("%1 damping").arg(QString::fromStdString(dem::to_string(s.damping)));
  bool rolling = false, cohesion = false, moving = false, timed = false;
  for (const dem::Material& m : sc.materials) rolling |= m.rolling > 0, cohesion |= m.cohesion > 0;
  for (const dem::WallSpec& w : sc.walls)
    moving |= !(w.velocity == dem::Vec2{}), timed |= std::isfinite(w.remove_at);
  if (rolling) fx << tr("rolling resistance");
  if (cohesion) fx << tr("cohesion");
  if (moving) fx << tr("moving walls");
  if (timed) fx << tr("timed wall removal");
  if (sc.fluid && sc.fluid->density > 0)
    fx << tr("pore fluid (%1 drag, level %2 m)")
              .arg(QString::fromUtf8(dem::to_string(sc.fluid->drag)), exact(sc.fluid->level));
  if (sc.probes.any()) fx << tr("probes");
  effects_->setText(tr("Effects (from the scene's content): %1")
                        .arg(fx.isEmpty() ? tr("none") : fx.join(QStringLiteral(", "))));
  updating_ = false;
}

void SettingsPanel::commit() {
  if (updating_) return;
  dem::Settings s = doc_->scene().settings;
  const auto num = [this](QLineEdit* e, double& out, const QString& key) {
    if (parse_number(e->text(), out)) return true;
    error_->setText(tr("%1: not a number").arg(key));
    return false;
  };
  if (!num(gx_, s.gravity.x, tr("gravity x")) || !num(gy_, s.gravity.y, tr("gravity y"))) return;
  if (dt_->text().trimmed().isEmpty())
    s.dt = 0.0;
  else if (!num(dt_, s.dt, QStringLiteral("dt")))
    return;
  if (!num(dt_safety_, s.dt_safety, QStringLiteral("dt_safety")) ||
      !num(thickness_, s.thickness, tr("thickness")))
    return;
  const auto kind = static_cast<dem::DampingKind>(damping_->currentIndex());
  if (kind != s.damping) {  // a new kind starts from its usual parameter
    s.damping = kind;
    s.damping_value = kind == dem::DampingKind::Local      ? 0.7
                      : kind == dem::DampingKind::Adaptive ? 0.5
                      : kind == dem::DampingKind::Viscous  ? 1.0
                                                           : 0.0;
  } else if (kind != dem::DampingKind::None &&
             !num(damping_value_, s.damping_value, tr("damping parameter"))) {
    return;
  }
  s.search = static_cast<dem::SearchMethod>(search_->currentIndex());
  dem::Scene check;
  check.settings = s;
  try {
    check.validate();
  } catch (const dem::SceneError& e) {
    error_->setText(
        tr("%1 (key '%2')").arg(QString::fromStdString(e.what()), QString::fromStdString(e.key)));
    return refresh();
  }
  error_->clear();
  dem::Scene a, b;
  a.settings = s, b.settings = doc_->scene().settings;
  if (dem::scene_difference(a, b).empty()) return;
  doc_->undoStack()->push(new ChangeSettings(doc_, 0, s, tr("Change settings")));
}

}  // namespace sand::gui
