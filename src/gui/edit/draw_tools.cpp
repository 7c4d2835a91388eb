// The drawing tools (see draw_tools.hpp).
#include "draw_tools.hpp"

#include <cmath>

#include "commands.hpp"
#include "model/polygon_spec.hpp"
#include "scene_frame.hpp"

namespace sand::gui {

namespace {
QPolygonF to_pixels(const std::vector<dem::Vec2>& pts, const Camera& cam) {
  QPolygonF poly;
  for (const dem::Vec2& p : pts) poly << cam.to_pixel(p.x, p.y);
  return poly;
}
// Adds `w` if the engine accepts it; otherwise says why in the status bar.
bool push_wall(SceneDocument* doc, dem::WallSpec w,
               const std::function<void(const QString&)>& status) {
  dem::Scene check;
  check.materials = doc->scene().materials;
  try {
    check.add_wall(w);
  } catch (const dem::SceneError& e) {
    if (status) status(QObject::tr("Not added: %1").arg(QString::fromStdString(e.what())));
    return false;
  }
  doc->undoStack()->push(new AddWall(doc, std::move(w)));
  return true;
}
dem::WallSpec new_wall(dem::WallKind kind, const DrawDefaults& d) {
  dem::WallSpec w;
  w.kind = kind;
  w.material = d.material;
  return w;
}
}  // namespace

DiscTool::DiscTool(ToolContext ctx, DrawDefaults* d)
    : AbstractTool(QObject::tr("Disc"), std::move(ctx)), d_(d) {}

QString DiscTool::hint() const {
  return QObject::tr("Click the centre and drag the radius (a click alone: the last radius)");
}

void DiscTool::press(const ToolEvent& e) {
  if (e.button != Qt::LeftButton) return;
  centre_ = e.world;
  radius_ = 0.0;
}

void DiscTool::move(const ToolEvent& e) {
  if (!centre_) return;
  radius_ = dem::norm(e.world - *centre_);
  status(QObject::tr("radius %1 m").arg(radius_, 0, 'g', 5));
  repaint();
}

void DiscTool::release(const ToolEvent& e) {
  if (!centre_ || e.button != Qt::LeftButton) return;
  radius_ = dem::norm(e.world - *centre_);
  const double pixels = radius_ * ctx().camera().scale;
  dem::BlockSpec b;
  b.position = *centre_;
  b.radius = pixels >= 2.0 ? radius_ : d_->disc_radius;
  b.material = d_->material;
  d_->disc_radius = b.radius;  // the next click uses it
  centre_.reset();
  doc()->undoStack()->push(new AddBlock(doc(), b));
  repaint();
}

void DiscTool::paint(QPainter& p, const Camera& cam) {
  if (!centre_) return;
  const QPointF c = cam.to_pixel(centre_->x, centre_->y);
  const double r = radius_ * cam.scale;
  p.setPen(marks::preview_pen());
  p.setBrush(Qt::NoBrush);
  p.drawEllipse(c, r, r);
}

SegmentTool::SegmentTool(ToolContext ctx, const DrawDefaults* d)
    : AbstractTool(QObject::tr("Segment"), std::move(ctx)), d_(d) {}

QString SegmentTool::hint() const {
  return QObject::tr("Drag from one end of the segment to the other");
}

void SegmentTool::press(const ToolEvent& e) {
  if (e.button != Qt::LeftButton) return;
  a_ = b_ = e.world;
}

void SegmentTool::move(const ToolEvent& e) {
  if (!a_) return;
  b_ = e.world;
  status(QObject::tr("length %1 m").arg(dem::norm(b_ - *a_), 0, 'g', 5));
  repaint();
}

void SegmentTool::release(const ToolEvent& e) {
  if (!a_ || e.button != Qt::LeftButton) return;
  b_ = e.world;
  dem::WallSpec w = new_wall(dem::WallKind::Segment, *d_);
  w.points = {*a_, b_};
  a_.reset();
  push_wall(doc(), std::move(w), [this](const QString& s) { status(s); });
  repaint();
}

void SegmentTool::paint(QPainter& p, const Camera& cam) {
  if (!a_) return;
  p.setPen(marks::preview_pen());
  p.drawLine(cam.to_pixel(a_->x, a_->y), cam.to_pixel(b_.x, b_.y));
}

PointsTool::PointsTool(ToolContext ctx, const DrawDefaults* d, Shape shape)
    : AbstractTool(shape == Shape::Polygon    ? QObject::tr("Polygon")
                   : shape == Shape::Polyline ? QObject::tr("Polyline")
                                              : QObject::tr("Spline"),
                   std::move(ctx)),
      d_(d),
      shape_(shape) {}

QString PointsTool::hint() const {
  switch (shape_) {
    case Shape::Polygon:
      return QObject::tr("Click the vertices of a convex polygon; double-click or Enter finishes");
    case Shape::Polyline:
      return QObject::tr(
          "Click the points; click the first point to close, double-click or Enter to finish open");
    case Shape::Spline:
      return QObject::tr(
          "Click the control points; double-click or Enter finishes (ends and max curvature: tool "
          "bar)");
  }
  return {};
}

void PointsTool::press(const ToolEvent& e) {
  if (e.button != Qt::LeftButton) return;
  if (shape_ == Shape::Polyline && points_.size() >= 3) {
    const QPointF first = ctx().camera().to_pixel(points_[0].x, points_[0].y);
    if ((first - e.pixel).manhattanLength() <= 8) {
      finish(true);
      return;
    }
  }
  if (!points_.empty() && points_.back() == e.world) return;  // the second click of a double-click
  points_.push_back(e.world);
  cursor_ = e.world;
  repaint();
}

void PointsTool::move(const ToolEvent& e) {
  cursor_ = e.world;
  if (shape_ == Shape::Spline && points_.size() >= 1) {
    const std::vector<dem::Vec2> line = previewLine();
    if (line.size() >= 2) status(QObject::tr("LWall: %1 pieces").arg(line.size() - 1));
  }
  if (!points_.empty()) repaint();
}

void PointsTool::doubleClick(const ToolEvent& e) {
  // Qt sends press, release, double-click, release: the press has added the point already.
  if (points_.empty() || !(points_.back() == e.world)) points_.push_back(e.world);
  finish(false);
}

bool PointsTool::key(QKeyEvent* e) {
  if (e->key() == Qt::Key_Return || e->key() == Qt::Key_Enter) return finish(false) || true;
  if (e->key() == Qt::Key_Backspace && !points_.empty()) {
    points_.pop_back();
    repaint();
    return true;
  }
  if (e->key() == Qt::Key_Escape && !points_.empty()) {
    points_.clear();
    repaint();
    return true;
  }
  return false;
}

std::vector<dem::Vec2> PointsTool::withCursor() const {
  std::vector<dem::Vec2> pts = points_;
  if (pts.empty() || !(pts.back() == cursor_)) pts.push_back(cursor_);
  return pts;
}

std::vector<dem::Vec2> PointsTool::previewLine() const {
  dem::Scene s = doc()->scene();
  dem::WallSpec w = new_wall(dem::WallKind::Spline, *d_);
  w.points = withCursor();  // the cursor is the next control point
  w.boundary = d_->boundary, w.max_curvature = d_->max_curvature;
  s.walls = {w};
  try {
    dem::Scene check;
    check.materials = s.materials;
    check.add_wall(w);
    return compile_scene_walls(s).wall_lines.at(0);
  } catch (const std::exception&) {
    return {};
  }
}

bool PointsTool::finish(bool closed) {
  if (points_.empty()) return false;
  bool ok = false;
  const auto say = [this](const QString& s) { status(s); };
  if (shape_ == Shape::Polygon) {
    dem::BlockSpec b;
    b.kind = dem::BlockKind::Polygon;
    b.vertices = points_;
    b.material = d_->material;
    const std::string wrong = dem::set_polygon_geometry(b);
    if (!wrong.empty()) {
      say(QObject::tr("Not added: %1").arg(QString::fromStdString(wrong)));
    } else {
      doc()->undoStack()->push(new AddBlock(doc(), std::move(b)));
      ok = true;
    }
  } else {
    dem::WallSpec w =
        new_wall(shape_ == Shape::Spline ? dem::WallKind::Spline : dem::WallKind::Polyline, *d_);
    w.points = points_;
    w.closed = closed;
    if (shape_ == Shape::Spline) w.boundary = d_->boundary, w.max_curvature = d_->max_curvature;
    ok = push_wall(doc(), std::move(w), say);
  }
  points_.clear();
  repaint();
  return ok;
}

void PointsTool::paint(QPainter& p, const Camera& cam) {
  if (points_.empty()) return;
  const std::vector<dem::Vec2> pts = withCursor();
  p.setBrush(Qt::NoBrush);
  if (shape_ == Shape::Spline) {
    QPen control(QColor(120, 120, 120), 1.0, Qt::DotLine);
    control.setCosmetic(true);
    p.setPen(control);
    p.drawPolyline(to_pixels(pts, cam));
    const std::vector<dem::Vec2> line = previewLine();
    p.setPen(marks::preview_pen());
    p.drawPolyline(to_pixels(line, cam));
    p.setPen(QPen(QColor(20, 110, 200), 1.0));
    for (const dem::Vec2& q : line) p.drawEllipse(cam.to_pixel(q.x, q.y), 2.0, 2.0);
  } else {
    p.setPen(marks::preview_pen());
    QPolygonF poly = to_pixels(pts, cam);
    if (shape_ == Shape::Polygon)
      p.drawPolygon(poly);
    else
      p.drawPolyline(poly);
  }
  for (const dem::Vec2& q : points_) marks::handle(p, cam.to_pixel(q.x, q.y));
}

ArcTool::ArcTool(ToolContext ctx, const DrawDefaults* d)
    : AbstractTool(QObject::tr("Arc"), std::move(ctx)), d_(d) {}

QString ArcTool::hint() const {
  switch (clicks_.size()) {
    case 0:
      return QObject::tr("Click the centre of the arc");
    case 1:
      return QObject::tr("Click the start of the arc (sets the radius)");
    default:
      return QObject::tr("Click the end of the arc (counter-clockwise from the start)");
  }
}

std::optional<dem::WallSpec> ArcTool::preview() const {
  if (clicks_.size() < 2) return std::nullopt;
  const dem::Vec2 c = clicks_[0], s = clicks_[1] - c, e = cursor_ - c;
  if (!(dem::norm(s) > 0.0) || !(dem::norm(e) > 0.0)) return std::nullopt;
  dem::WallSpec w = new_wall(dem::WallKind::Arc, *d_);
  w.center = c;
  w.radius = dem::norm(s);
  w.from_deg = std::atan2(s.y, s.x) * 180.0 / M_PI;
  double to = std::atan2(e.y, e.x) * 180.0 / M_PI;
  while (to <= w.from_deg) to += 360.0;
  w.to_deg = to;
  return w;
}

void ArcTool::press(const ToolEvent& e) {
  if (e.button != Qt::LeftButton) return;
  cursor_ = e.world;
  if (clicks_.size() < 2) {
    if (clicks_.size() == 1 && clicks_[0] == e.world) return;
    clicks_.push_back(e.world);
    status(hint());
    repaint();
    return;
  }
  if (std::optional<dem::WallSpec> w = preview())
    push_wall(doc(), *w, [this](const QString& s) { status(s); });
  clicks_.clear();
  repaint();
}

void ArcTool::move(const ToolEvent& e) {
  cursor_ = e.world;
  if (const std::optional<dem::WallSpec> w = preview())
    status(QObject::tr("radius %1 m, from %2 to %3 degrees")
               .arg(w->radius, 0, 'g', 5)
               .arg(w->from_deg, 0, 'f', 1)
               .arg(w->to_deg, 0, 'f', 1));
  if (!clicks_.empty()) repaint();
}

bool ArcTool::key(QKeyEvent* e) {
  if (e->key() == Qt::Key_Escape && !clicks_.empty()) {
    clicks_.clear();
    repaint();
    return true;
  }
  return false;
}

void ArcTool::paint(QPainter& p, const Camera& cam) {
  if (clicks_.empty()) return;
  p.setPen(marks::preview_pen());
  p.setBrush(Qt::NoBrush);
  const QPointF c = cam.to_pixel(clicks_[0].x, clicks_[0].y);
  marks::handle(p, c);
  p.setPen(marks::preview_pen());
  const dem::Vec2 r = (clicks_.size() >= 2 ? clicks_[1] : cursor_);
  p.drawLine(c, cam.to_pixel(r.x, r.y));
  if (const std::optional<dem::WallSpec> w = preview()) {
    const double rad = w->radius * cam.scale;
    p.drawArc(QRectF(c.x() - rad, c.y() - rad, 2 * rad, 2 * rad),
              static_cast<int>(std::lround(w->from_deg * 16)),
              static_cast<int>(std::lround((w->to_deg - w->from_deg) * 16)));
  }
}

}  // namespace sand::gui
