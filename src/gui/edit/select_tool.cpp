// Select, move, handle-drag and rotate (see select_tool.hpp).
#include "select_tool.hpp"

#include <cmath>
#include <limits>

#include "commands.hpp"
#include "picking.hpp"

namespace sand::gui {

namespace marks {
QPen preview_pen() {
  QPen p(QColor(20, 110, 200), 1.6, Qt::DashLine);
  p.setCosmetic(true);
  return p;
}
QPen selection_pen() {
  QPen p(QColor(255, 140, 0), 2.5);
  p.setCosmetic(true);
  return p;
}
void handle(QPainter& p, QPointF at, bool active) {
  p.setPen(QPen(QColor(40, 40, 40), 1.0));
  p.setBrush(active ? QColor(255, 140, 0) : QColor(255, 255, 255));
  p.drawRect(QRectF(at.x() - 4, at.y() - 4, 8, 8));
}
}  // namespace marks

std::vector<dem::Vec2> wall_handles(const dem::WallSpec& w) {
  if (w.kind != dem::WallKind::Arc) return w.points;
  const double a0 = w.from_deg * M_PI / 180.0, a1 = w.to_deg * M_PI / 180.0;
  return {w.center, w.center + dem::Vec2{std::cos(a0), std::sin(a0)} * w.radius,
          w.center + dem::Vec2{std::cos(a1), std::sin(a1)} * w.radius};
}

dem::WallSpec with_handle_moved(const dem::WallSpec& w, int h, dem::Vec2 p) {
  dem::WallSpec out = w;
  if (w.kind != dem::WallKind::Arc) {
    if (h >= 0 && h < static_cast<int>(out.points.size())) out.points[h] = p;
    return out;
  }
  if (h == 0) {
    out.center = p;
  } else {
    const dem::Vec2 d = p - w.center;
    if (!(dem::norm(d) > 0.0)) return w;
    const double deg = std::atan2(d.y, d.x) * 180.0 / M_PI;
    if (h == 1) {
      out.radius = dem::norm(d);
      const double sweep = w.to_deg - w.from_deg;
      out.from_deg = deg, out.to_deg = deg + sweep;
    } else {
      double to = deg;
      while (to <= w.from_deg) to += 360.0;
      while (to > w.from_deg + 360.0) to -= 360.0;
      out.to_deg = to;
    }
  }
  return out;
}

dem::Vec2 selection_centre(const SceneDocument& doc) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  dem::Box b{{inf, inf}, {-inf, -inf}};
  auto grow = [&b](dem::Vec2 p) {
    b.lo.x = std::min(b.lo.x, p.x), b.lo.y = std::min(b.lo.y, p.y);
    b.hi.x = std::max(b.hi.x, p.x), b.hi.y = std::max(b.hi.y, p.y);
  };
  const dem::Scene& s = doc.scene();
  for (int i : doc.selectedBlocks()) grow(s.blocks[i].position);
  for (int i : doc.selectedWalls())
    for (const dem::Vec2& p : wall_handles(s.walls[i])) grow(p);
  if (!(b.lo.x <= b.hi.x)) return {};
  return (b.lo + b.hi) * 0.5;
}

namespace {
// What is under the cursor: a block (first) or a wall.
void pick(const ToolContext& c, dem::Vec2 p, int& block, int& wall) {
  block = wall = -1;
  const FramePtr f = c.frame();
  if (!f) return;
  block = pick_block(*f, p, c.pickTolerance());
  if (block < 0) wall = pick_wall(*f, p, c.pickTolerance());
}
}  // namespace

SelectTool::SelectTool(ToolContext ctx) : AbstractTool(QObject::tr("Select"), std::move(ctx)) {}

QString SelectTool::hint() const {
  return QObject::tr(
      "Click or drag a box to select (Shift adds); drag the selection to move it, a handle to "
      "reshape; Delete removes");
}

void SelectTool::press(const ToolEvent& e) {
  if (e.button != Qt::LeftButton) return;
  start_ = e.world, start_raw_ = now_raw_ = e.raw;
  moved_ = false;
  drag_ = next_drag_serial();
  // A handle of a selected wall?
  const double tol = 6.0 / ctx().camera().scale;
  for (int w : doc()->selectedWalls()) {
    const std::vector<dem::Vec2> hs = wall_handles(doc()->scene().walls[w]);
    for (int h = 0; h < static_cast<int>(hs.size()); ++h)
      if (dem::norm(hs[h] - e.raw) <= tol) {
        mode_ = Mode::Handle, handle_wall_ = w, handle_ = h;
        return;
      }
  }
  int b, w;
  pick(ctx(), e.raw, b, w);
  const bool add = e.modifiers & Qt::ShiftModifier;
  if (b < 0 && w < 0) {
    mode_ = Mode::Band;
    if (!add) doc()->clearSelection();
    return;
  }
  const bool selected =
      b >= 0 ? doc()->selectedBlocks().contains(b) : doc()->selectedWalls().contains(w);
  if (!selected) {
    QSet<int> bs = add ? doc()->selectedBlocks() : QSet<int>{},
              ws = add ? doc()->selectedWalls() : QSet<int>{};
    if (b >= 0)
      bs.insert(b);
    else
      ws.insert(w);
    doc()->setSelection(bs, ws);
  }
  mode_ = Mode::Move;
  origin_ = doc()->scene();
}

void SelectTool::move(const ToolEvent& e) {
  if (mode_ == Mode::None) return;
  now_raw_ = e.raw;
  if (!moved_ && (ctx().camera().to_pixel(e.raw.x, e.raw.y) -
                  ctx().camera().to_pixel(start_raw_.x, start_raw_.y))
                         .manhattanLength() < 3)
    return;
  moved_ = true;
  if (mode_ == Mode::Move) {
    doc()->undoStack()->push(new TransformItems(doc(), doc()->selectedBlocks(),
                                                doc()->selectedWalls(), e.world - start_, 0.0, {},
                                                drag_, &origin_));
  } else if (mode_ == Mode::Handle) {
    const dem::WallSpec& w = doc()->scene().walls[handle_wall_];
    dem::WallSpec moved = with_handle_moved(w, handle_, e.world);
    dem::Scene check;  // only valid walls are pushed (no coinciding points)
    check.materials = doc()->scene().materials;
    try {
      check.add_wall(moved);
    } catch (const dem::SceneError& err) {
      status(QString::fromStdString(err.what()));
      return;
    }
    doc()->undoStack()->push(new ChangeWall(doc(), handle_wall_, std::move(moved),
                                            QObject::tr("Move wall point"), drag_));
  }
  repaint();
}

void SelectTool::release(const ToolEvent& e) {
  if (mode_ == Mode::Band && moved_) {
    const dem::Vec2 a = start_raw_, b = e.raw;
    const dem::Box box{{std::min(a.x, b.x), std::min(a.y, b.y)},
                       {std::max(a.x, b.x), std::max(a.y, b.y)}};
    QSet<int> bs = (e.modifiers & Qt::ShiftModifier) ? doc()->selectedBlocks() : QSet<int>{};
    QSet<int> ws = (e.modifiers & Qt::ShiftModifier) ? doc()->selectedWalls() : QSet<int>{};
    const dem::Scene& s = doc()->scene();
    for (int i = 0; i < static_cast<int>(s.blocks.size()); ++i)
      if (box.contains(s.blocks[i].position)) bs.insert(i);
    for (int i = 0; i < static_cast<int>(s.walls.size()); ++i) {
      bool all = true;
      for (const dem::Vec2& p : wall_handles(s.walls[i])) all = all && box.contains(p);
      if (all) ws.insert(i);
    }
    doc()->setSelection(bs, ws);
  }
  mode_ = Mode::None;
  repaint();
}

void SelectTool::deactivate() {
  mode_ = Mode::None;
}

void SelectTool::paint(QPainter& p, const Camera& cam) {
  if (mode_ == Mode::Band && moved_) {
    p.setPen(marks::preview_pen());
    p.setBrush(QColor(20, 110, 200, 30));
    p.drawRect(
        QRectF(cam.to_pixel(start_raw_.x, start_raw_.y), cam.to_pixel(now_raw_.x, now_raw_.y)));
  }
}

RotateTool::RotateTool(ToolContext ctx) : AbstractTool(QObject::tr("Rotate"), std::move(ctx)) {}

QString RotateTool::hint() const {
  return QObject::tr("Drag around the selection to turn it (Shift: 15 degree steps)");
}

void RotateTool::press(const ToolEvent& e) {
  if (e.button != Qt::LeftButton) return;
  if (doc()->selectedBlocks().isEmpty() && doc()->selectedWalls().isEmpty()) {
    status(QObject::tr("Select what to rotate first"));
    return;
  }
  pivot_ = selection_centre(*doc());
  const dem::Vec2 d = e.raw - *pivot_;
  a0_ = std::atan2(d.y, d.x), angle_ = 0.0;
  drag_ = next_drag_serial();
  origin_ = doc()->scene();
}

void RotateTool::move(const ToolEvent& e) {
  if (!pivot_) return;
  const dem::Vec2 d = e.raw - *pivot_;
  if (!(dem::norm(d) > 0.0)) return;
  double a = std::atan2(d.y, d.x) - a0_;
  a = std::remainder(a, 2 * M_PI);
  if (e.modifiers & Qt::ShiftModifier) a = std::round(a / (M_PI / 12)) * (M_PI / 12);
  angle_ = a;
  doc()->undoStack()->push(new TransformItems(doc(), doc()->selectedBlocks(),
                                              doc()->selectedWalls(), {}, angle_, *pivot_, drag_,
                                              &origin_));
  status(QObject::tr("Rotate by %1 degrees").arg(angle_ * 180.0 / M_PI, 0, 'f', 1));
  repaint();
}

void RotateTool::release(const ToolEvent&) {
  pivot_.reset();
  repaint();
}

void RotateTool::paint(QPainter& p, const Camera& cam) {
  const dem::Vec2 c = pivot_ ? *pivot_ : selection_centre(*doc());
  if (doc()->selectedBlocks().isEmpty() && doc()->selectedWalls().isEmpty()) return;
  const QPointF q = cam.to_pixel(c.x, c.y);
  p.setPen(marks::preview_pen());
  p.drawLine(q + QPointF(-8, 0), q + QPointF(8, 0));
  p.drawLine(q + QPointF(0, -8), q + QPointF(0, 8));
}

}  // namespace sand::gui
