// Editor: tools, snapping, the scene's frame and the editing overlay (see editor.hpp).
#include "editor.hpp"

#include <QMouseEvent>
#include <cmath>

#include "commands.hpp"
#include "scene_frame.hpp"

namespace sand::gui {

Editor::Editor(SceneDocument* doc, SceneView* view, QObject* parent)
    : QObject(parent), doc_(doc), view_(view) {
  ToolContext c;
  c.doc = doc;
  c.camera = [this]() -> const Camera& { return view_->camera(); };
  c.frame = [this] { return frame_; };
  c.repaint = [this] { view_->update(); };
  c.status = [this](const QString& s) { emit status(s); };
  tools_[ToolId::Select] = std::make_unique<SelectTool>(c);
  tools_[ToolId::Rotate] = std::make_unique<RotateTool>(c);
  tools_[ToolId::Disc] = std::make_unique<DiscTool>(c, &defaults_);
  tools_[ToolId::Polygon] = std::make_unique<PointsTool>(c, &defaults_, PointsTool::Shape::Polygon);
  tools_[ToolId::Segment] = std::make_unique<SegmentTool>(c, &defaults_);
  tools_[ToolId::Polyline] =
      std::make_unique<PointsTool>(c, &defaults_, PointsTool::Shape::Polyline);
  tools_[ToolId::Arc] = std::make_unique<ArcTool>(c, &defaults_);
  tools_[ToolId::Spline] = std::make_unique<PointsTool>(c, &defaults_, PointsTool::Shape::Spline);
  connect(doc_, &SceneDocument::changed, this, &Editor::refresh);
  connect(doc_, &SceneDocument::selectionChanged, view_, qOverload<>(&QWidget::update));
  connect(doc_, &SceneDocument::loaded, this, [this] {
    refresh();
    if (active_) view_->fit();
  });
  refresh();
}

Editor::~Editor() {
  if (view_->input() == this) view_->setInput(nullptr);
}

void Editor::setActive(bool on) {
  if (on == active_) return;
  active_ = on;
  if (on) {
    view_->setMailbox(nullptr);
    view_->setInput(this);
    view_->setFrame(frame_);
    emit status(tool()->hint());
  } else {
    tool()->deactivate();
    view_->setInput(nullptr);
  }
}

void Editor::setTool(ToolId id) {
  if (id == tool_id_) return;
  tool()->deactivate();
  tool_id_ = id;
  tool()->activate();
  emit status(tool()->hint());
  emit toolChanged(id);
  view_->update();
}

void Editor::refresh() {
  // One scene serial per document: the view keeps its camera across edits.
  frame_ = scene_frame(doc_->scene(), ++frame_serial_, 1'000'000'000ull + doc_->documentSerial(),
                       doc_->displayName().toStdString());
  if (active_) view_->setFrame(frame_);
}

void Editor::deleteSelection() {
  if (doc_->selectedBlocks().isEmpty() && doc_->selectedWalls().isEmpty()) return;
  doc_->undoStack()->push(new RemoveItems(doc_, doc_->selectedBlocks(), doc_->selectedWalls()));
}

QString Editor::splineSummary() const {
  if (doc_->selectedWalls().size() != 1 || !frame_) return {};
  const int w = *doc_->selectedWalls().begin();
  const dem::WallSpec& spec = doc_->scene().walls[w];
  if (spec.kind != dem::WallKind::Spline) return {};
  for (const WallLine& l : frame_->walls)
    if (l.id == w)
      return tr("LWall %1: %2 pieces").arg(w).arg(static_cast<int>(l.points.size()) - 1);
  return {};
}

ToolEvent Editor::event(QMouseEvent* e) const {
  ToolEvent t;
  t.pixel = e->position();
  t.raw = view_->camera().to_world(e->position());
  t.world = snap(t.raw, doc_->scene(), view_->camera(), snap_);
  t.button = e->button();
  t.modifiers = e->modifiers();
  return t;
}

bool Editor::viewMouse(QMouseEvent* e) {
  if (!active_) return false;
  if (e->type() != QEvent::MouseMove && e->button() != Qt::LeftButton) return false;
  const ToolEvent t = event(e);
  switch (e->type()) {
    case QEvent::MouseButtonPress:
      tool()->press(t);
      break;
    case QEvent::MouseMove:
      tool()->move(t);
      break;
    case QEvent::MouseButtonRelease:
      tool()->release(t);
      break;
    case QEvent::MouseButtonDblClick:
      tool()->doubleClick(t);
      break;
    default:
      return false;
  }
  return true;
}

bool Editor::viewKey(QKeyEvent* e) {
  if (!active_) return false;
  if (tool()->key(e)) return true;
  switch (e->key()) {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
      deleteSelection();
      return true;
    case Qt::Key_Escape:
      tool()->deactivate();
      doc_->clearSelection();
      return true;
    default:
      return false;
  }
}

void Editor::viewPaint(QPainter& p, const Camera& cam) {
  if (!active_) return;
  const dem::Scene& s = doc_->scene();
  if (snap_.grid) {  // grid dots, when they are far enough apart to help
    const double h = grid_step(snap_, cam);
    if (h * cam.scale >= 8.0) {
      const dem::Box v = cam.visible();
      p.setPen(QPen(QColor(0, 0, 0, 60), 1.5));
      for (double x = std::floor(v.lo.x / h) * h; x <= v.hi.x; x += h)
        for (double y = std::floor(v.lo.y / h) * h; y <= v.hi.y; y += h)
          p.drawPoint(cam.to_pixel(x, y));
    }
  }
  p.setBrush(Qt::NoBrush);
  p.setPen(marks::selection_pen());
  for (int i : doc_->selectedBlocks()) {
    const dem::BlockSpec& b = s.blocks[i];
    if (b.kind == dem::BlockKind::Disc) {
      const double r = b.radius * cam.scale + 2.0;
      p.drawEllipse(cam.to_pixel(b.position.x, b.position.y), r, r);
    } else {
      QPolygonF poly;
      for (const dem::Vec2& v : b.vertices) poly << cam.to_pixel(v.x, v.y);
      p.drawPolygon(poly);
    }
  }
  if (frame_) {
    for (const WallLine& l : frame_->walls) {
      if (!doc_->selectedWalls().contains(l.id)) continue;
      QPolygonF line;
      for (const dem::Vec2& q : l.points) line << cam.to_pixel(q.x, q.y);
      p.setPen(marks::selection_pen());
      p.drawPolyline(line);
      const dem::WallSpec& w = s.walls[l.id];
      if (w.kind == dem::WallKind::Spline) {  // the pieces' joints, and the control polygon
        p.setPen(QPen(QColor(20, 110, 200), 1.0));
        p.setBrush(QColor(20, 110, 200));
        for (const QPointF& q : line) p.drawEllipse(q, 2.2, 2.2);
        QPen control(QColor(110, 110, 110), 1.0, Qt::DotLine);
        p.setPen(control);
        p.setBrush(Qt::NoBrush);
        QPolygonF ctrl;
        for (const dem::Vec2& q : w.points) ctrl << cam.to_pixel(q.x, q.y);
        p.drawPolyline(ctrl);
        const QPointF at = ctrl.isEmpty() ? QPointF() : ctrl[ctrl.size() / 2];
        p.setPen(QColor(20, 60, 140));
        p.drawText(at + QPointF(10, -12), tr("LWall: %1 pieces").arg(l.points.size() - 1));
      }
      for (const dem::Vec2& h : wall_handles(w)) marks::handle(p, cam.to_pixel(h.x, h.y));
      p.setBrush(Qt::NoBrush);
    }
  }
  tool()->paint(p, cam);
}

}  // namespace sand::gui
