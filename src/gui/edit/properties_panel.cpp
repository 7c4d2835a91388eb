// The properties panel (see properties_panel.hpp).
#include "properties_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QRegularExpression>
#include <QVBoxLayout>
#include <cmath>

#include "commands.hpp"
#include "editor.hpp"
#include "model/polygon_spec.hpp"
#include "model/scene_compare.hpp"
#include "scene_writer.hpp"

namespace sand::gui {

QString exact(double v) {
  return QString::fromStdString(sand::lua::lua_number(v));
}

bool parse_number(const QString& s, double& out) {
  bool ok = false;
  const QString t = s.trimmed();
  if (t == QLatin1String("math.huge")) return out = INFINITY, true;
  out = t.toDouble(&ok);
  return ok && std::isfinite(out);
}

namespace {
QString points_text(const std::vector<dem::Vec2>& pts) {
  QStringList lines;
  for (const dem::Vec2& p : pts) lines << exact(p.x) + QStringLiteral(", ") + exact(p.y);
  return lines.join(QLatin1Char('\n'));
}
bool parse_points(const QString& text, std::vector<dem::Vec2>& out) {
  out.clear();
  for (const QString& line : text.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
    const QStringList xy =
        line.split(QRegularExpression(QStringLiteral("[,;\\s]+")), Qt::SkipEmptyParts);
    dem::Vec2 p;
    if (xy.size() != 2 || !parse_number(xy[0], p.x) || !parse_number(xy[1], p.y)) return false;
    out.push_back(p);
  }
  return true;
}
bool same_block(const dem::BlockSpec& a, const dem::BlockSpec& b) {
  dem::Scene x, y;
  x.blocks = {a}, y.blocks = {b};
  return dem::scene_difference(x, y).empty();
}
bool same_wall(const dem::WallSpec& a, const dem::WallSpec& b) {
  dem::Scene x, y;
  x.walls = {a}, y.walls = {b};
  return dem::scene_difference(x, y).empty();
}
}  // namespace

PropertiesPanel::PropertiesPanel(SceneDocument* doc, Editor* editor, QWidget* parent)
    : QWidget(parent), doc_(doc), editor_(editor) {
  auto* v = new QVBoxLayout(this);
  title_ = new QLabel;
  title_->setWordWrap(true);
  v->addWidget(title_);
  form_ = new QFormLayout;
  v->addLayout(form_);
  error_ = new QLabel;
  error_->setStyleSheet(QStringLiteral("color: #b00020"));
  error_->setWordWrap(true);
  v->addWidget(error_);
  v->addStretch(1);
  connect(doc_, &SceneDocument::selectionChanged, this, &PropertiesPanel::rebuild);
  connect(doc_, &SceneDocument::changed, this, &PropertiesPanel::update);
  rebuild();
}

QWidget* PropertiesPanel::field(const QString& label) const {
  for (const auto& [l, w] : fields_)
    if (l == label) return w;
  return nullptr;
}

QString PropertiesPanel::error() const {
  return error_->text();
}

void PropertiesPanel::rebuild() {
  while (form_->rowCount() > 0) form_->removeRow(0);
  updaters_.clear();
  fields_.clear();
  pieces_ = nullptr;
  error_->clear();
  const int nb = static_cast<int>(doc_->selectedBlocks().size()),
            nw = static_cast<int>(doc_->selectedWalls().size());
  if (nb + nw == 0) {
    title_->setText(
        tr("Nothing selected. Select a block or a wall to edit it; the Materials and Settings tabs "
           "edit the scene."));
  } else if (nb + nw > 1) {
    title_->setText(
        tr("%1 blocks and %2 walls selected: drag to move, Rotate tool to turn, Delete to remove.")
            .arg(nb)
            .arg(nw));
  } else if (nb == 1) {
    addBlockFields(*doc_->selectedBlocks().begin());
  } else {
    addWallFields(*doc_->selectedWalls().begin());
  }
  update();
}

void PropertiesPanel::update() {
  updating_ = true;
  for (const auto& u : updaters_) u();
  if (pieces_) pieces_->setText(editor_->splineSummary());
  updating_ = false;
}

QWidget* PropertiesPanel::addLine(const QString& label, std::function<QString()> get,
                                  std::function<void(const QString&)> set) {
  auto* e = new QLineEdit;
  form_->addRow(label, e);
  fields_.emplace_back(label, e);
  updaters_.push_back([e, get] {
    if (!e->hasFocus() || e->text().isEmpty()) e->setText(get());
  });
  connect(e, &QLineEdit::editingFinished, this, [this, e, set] {
    if (!updating_) set(e->text());
  });
  return e;
}

void PropertiesPanel::commitBlock(int i, const std::function<bool(dem::BlockSpec&)>& change,
                                  const QString& what) {
  dem::BlockSpec b = doc_->scene().blocks.at(i);
  if (!change(b)) return void(error_->setText(tr("%1: not a valid value").arg(what)));
  if (b.kind == dem::BlockKind::Polygon) {
    const std::string wrong = dem::set_polygon_geometry(b);
    if (!wrong.empty()) return void(error_->setText(QString::fromStdString(wrong)));
  }
  dem::Scene check;
  check.materials = doc_->scene().materials;
  try {
    check.add_block(b);
  } catch (const dem::SceneError& e) {
    return void(error_->setText(
        tr("%1 (%2)").arg(QString::fromStdString(e.what()), QString::fromStdString(e.key))));
  }
  error_->clear();
  if (!same_block(b, doc_->scene().blocks.at(i)))
    doc_->undoStack()->push(new ChangeBlock(doc_, i, b, tr("Change block %1").arg(what)));
}

void PropertiesPanel::commitWall(int i, const std::function<bool(dem::WallSpec&)>& change,
                                 const QString& what) {
  dem::WallSpec w = doc_->scene().walls.at(i);
  if (!change(w)) return void(error_->setText(tr("%1: not a valid value").arg(what)));
  dem::Scene check;
  check.materials = doc_->scene().materials;
  try {
    check.add_wall(w);
  } catch (const dem::SceneError& e) {
    return void(error_->setText(
        tr("%1 (%2)").arg(QString::fromStdString(e.what()), QString::fromStdString(e.key))));
  }
  error_->clear();
  if (!same_wall(w, doc_->scene().walls.at(i)))
    doc_->undoStack()->push(new ChangeWall(doc_, i, w, tr("Change wall %1").arg(what)));
}

void PropertiesPanel::addBlockFields(int i) {
  const dem::BlockSpec& b0 = doc_->scene().blocks.at(i);
  const bool disc = b0.kind == dem::BlockKind::Disc;
  title_->setText(disc ? tr("Disc %1").arg(i)
                       : tr("Polygon %1 (%2 vertices)").arg(i).arg(b0.vertices.size()));
  auto num = [this, i](const QString& label, double dem::BlockSpec::*m) {
    addLine(
        label, [this, i, m] { return exact(doc_->scene().blocks.at(i).*m); },
        [this, i, m, label](const QString& t) {
          commitBlock(
              i, [&](dem::BlockSpec& b) { return parse_number(t, b.*m); }, label);
        });
  };
  auto vec = [this, i](const QString& label, dem::Vec2 dem::BlockSpec::*m, bool x) {
    addLine(
        label,
        [this, i, m, x] {
          const dem::Vec2& v = doc_->scene().blocks.at(i).*m;
          return exact(x ? v.x : v.y);
        },
        [this, i, m, x, label](const QString& t) {
          commitBlock(
              i,
              [&](dem::BlockSpec& b) {
                double v = 0;
                if (!parse_number(t, v)) return false;
                if (b.kind == dem::BlockKind::Polygon &&
                    m == &dem::BlockSpec::position) {  // moves the vertices
                  const dem::Vec2 d =
                      x ? dem::Vec2{v - b.position.x, 0} : dem::Vec2{0, v - b.position.y};
                  for (dem::Vec2& p : b.vertices) p += d;
                  return true;
                }
                (x ? (b.*m).x : (b.*m).y) = v;
                return true;
              },
              label);
        });
  };
  vec(tr("x (m)"), &dem::BlockSpec::position, true);
  vec(tr("y (m)"), &dem::BlockSpec::position, false);
  if (disc) num(tr("radius (m)"), &dem::BlockSpec::radius);
  auto* mat = new QComboBox;
  for (const dem::Material& m : doc_->scene().materials)
    mat->addItem(QString::fromStdString(m.name));
  form_->addRow(tr("material"), mat);
  fields_.emplace_back(tr("material"), mat);
  updaters_.push_back(
      [this, i, mat] { mat->setCurrentIndex(doc_->scene().blocks.at(i).material); });
  connect(mat, qOverload<int>(&QComboBox::activated), this, [this, i](int m) {
    commitBlock(
        i, [m](dem::BlockSpec& b) { return b.material = m, true; }, tr("material"));
  });
  vec(tr("vx (m/s)"), &dem::BlockSpec::velocity, true);
  vec(tr("vy (m/s)"), &dem::BlockSpec::velocity, false);
  num(tr("spin (rad/s)"), &dem::BlockSpec::spin);
  addLine(
      tr("density (kg/m3)"),
      [this, i] {
        const double d = doc_->scene().blocks.at(i).density;
        return d < 0 ? QString() : exact(d);
      },
      [this, i](const QString& t) {
        commitBlock(
            i,
            [&](dem::BlockSpec& b) {
              if (t.trimmed().isEmpty()) return b.density = -1.0, true;
              return parse_number(t, b.density) && b.density > 0;
            },
            tr("density"));
      });
}

void PropertiesPanel::addWallFields(int i) {
  const dem::WallSpec& w0 = doc_->scene().walls.at(i);
  static const char* kinds[] = {"Segment", "Polyline", "Arc", "Spline wall (LWall)"};
  title_->setText(tr("%1 %2").arg(tr(kinds[static_cast<int>(w0.kind)])).arg(i));
  auto wallnum = [this, i](const QString& label, double dem::WallSpec::*m) {
    addLine(
        label, [this, i, m] { return exact(doc_->scene().walls.at(i).*m); },
        [this, i, m, label](const QString& t) {
          commitWall(
              i, [&](dem::WallSpec& w) { return parse_number(t, w.*m); }, label);
        });
  };
  auto wallvec = [this, i](const QString& label, dem::Vec2 dem::WallSpec::*m, bool x) {
    addLine(
        label,
        [this, i, m, x] {
          const dem::Vec2& v = doc_->scene().walls.at(i).*m;
          return exact(x ? v.x : v.y);
        },
        [this, i, m, x, label](const QString& t) {
          commitWall(
              i, [&](dem::WallSpec& w) { return parse_number(t, x ? (w.*m).x : (w.*m).y); }, label);
        });
  };
  if (w0.kind == dem::WallKind::Arc) {
    wallvec(tr("centre x (m)"), &dem::WallSpec::center, true);
    wallvec(tr("centre y (m)"), &dem::WallSpec::center, false);
    wallnum(tr("radius (m)"), &dem::WallSpec::radius);
    wallnum(tr("from (deg)"), &dem::WallSpec::from_deg);
    wallnum(tr("to (deg)"), &dem::WallSpec::to_deg);
  } else {
    const QString label = w0.kind == dem::WallKind::Spline    ? tr("control points")
                          : w0.kind == dem::WallKind::Segment ? tr("end points")
                                                              : tr("points");
    auto* pts = new QPlainTextEdit;
    pts->setToolTip(tr("One point per line: x, y (m). Applied when the field loses focus."));
    pts->setMinimumHeight(90);
    form_->addRow(label, pts);
    fields_.emplace_back(label, pts);
    updaters_.push_back([this, i, pts] {
      if (!pts->hasFocus()) pts->setPlainText(points_text(doc_->scene().walls.at(i).points));
    });
    // Applied on focus out (QPlainTextEdit has no editingFinished).
    struct Filter : QObject {
      std::function<void()> f;
      bool eventFilter(QObject*, QEvent* e) override {
        if (e->type() == QEvent::FocusOut) f();
        return false;
      }
    };
    auto* filter = new Filter;
    filter->setParent(pts);
    filter->f = [this, i, pts] {
      commitWall(
          i, [&](dem::WallSpec& w) { return parse_points(pts->toPlainText(), w.points); },
          tr("points"));
    };
    pts->installEventFilter(filter);
  }
  if (w0.kind == dem::WallKind::Polyline) {
    auto* closed = new QCheckBox(tr("closed (a polygon wall)"));
    form_->addRow(QString(), closed);
    fields_.emplace_back(tr("closed"), closed);
    updaters_.push_back(
        [this, i, closed] { closed->setChecked(doc_->scene().walls.at(i).closed); });
    connect(closed, &QCheckBox::clicked, this, [this, i](bool on) {
      commitWall(
          i, [on](dem::WallSpec& w) { return w.closed = on, true; }, tr("closed"));
    });
  }
  if (w0.kind == dem::WallKind::Spline) {
    auto* ends = new QComboBox;
    ends->addItems({tr("natural"), tr("clamped")});
    form_->addRow(tr("ends"), ends);
    fields_.emplace_back(tr("ends"), ends);
    updaters_.push_back([this, i, ends] {
      ends->setCurrentIndex(doc_->scene().walls.at(i).boundary.natural ? 0 : 1);
    });
    connect(ends, qOverload<int>(&QComboBox::activated), this, [this, i](int k) {
      commitWall(
          i, [k](dem::WallSpec& w) { return w.boundary.natural = k == 0, true; }, tr("ends"));
    });
    auto angle = [this, i](const QString& label, bool start) {
      addLine(
          label,
          [this, i, start] {
            const dem::SplineBoundary& b = doc_->scene().walls.at(i).boundary;
            return exact(start ? b.start_angle_deg : b.end_angle_deg);
          },
          [this, i, start, label](const QString& t) {
            commitWall(
                i,
                [&](dem::WallSpec& w) {
                  return parse_number(
                      t, start ? w.boundary.start_angle_deg : w.boundary.end_angle_deg);
                },
                label);
          });
    };
    angle(tr("start angle (deg)"), true);
    angle(tr("end angle (deg)"), false);
    wallnum(tr("max_curvature (rad)"), &dem::WallSpec::max_curvature);
    pieces_ = new QLabel;
    form_->addRow(tr("pieces"), pieces_);
  }
  auto* mat = new QComboBox;
  for (const dem::Material& m : doc_->scene().materials)
    mat->addItem(QString::fromStdString(m.name));
  form_->addRow(tr("material"), mat);
  fields_.emplace_back(tr("material"), mat);
  updaters_.push_back([this, i, mat] { mat->setCurrentIndex(doc_->scene().walls.at(i).material); });
  connect(mat, qOverload<int>(&QComboBox::activated), this, [this, i](int m) {
    commitWall(
        i, [m](dem::WallSpec& w) { return w.material = m, true; }, tr("material"));
  });
  wallvec(tr("velocity x (m/s)"), &dem::WallSpec::velocity, true);
  wallvec(tr("velocity y (m/s)"), &dem::WallSpec::velocity, false);
  addLine(
      tr("remove_at (s)"),
      [this, i] {
        const double t = doc_->scene().walls.at(i).remove_at;
        return std::isfinite(t) ? exact(t) : QString();
      },
      [this, i](const QString& t) {
        commitWall(
            i,
            [&](dem::WallSpec& w) {
              if (t.trimmed().isEmpty()) return w.remove_at = INFINITY, true;
              return parse_number(t, w.remove_at) && w.remove_at >= 0;
            },
            tr("remove_at"));
      });
}

}  // namespace sand::gui
