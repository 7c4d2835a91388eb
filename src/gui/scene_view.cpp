// SceneView: mailbox polling, the cached picture, and mouse/keyboard handling.
#include "scene_view.hpp"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <chrono>
#include <cmath>

#include "frame_mailbox.hpp"
#include "picking.hpp"
#include "renderer.hpp"

namespace sand::gui {

SceneView::SceneView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(true);
  setMinimumSize(200, 150);
  timer_.setTimerType(Qt::PreciseTimer);
  timer_.setInterval(16);  // <= 60 fps
  connect(&timer_, &QTimer::timeout, this, &SceneView::pollMailbox);
  timer_.start();
  fps_clock_.start();
  cam_.width = width(), cam_.height = height();
}

void SceneView::stale() {
  dirty_ = true;  // painted on the next timer tick: <= 60 fps whatever the input rate
}

void SceneView::pollMailbox() {
  if (box_) {
    FramePtr f = box_->latest();
    if (f && f != frame_) adopt(std::move(f));
  }
  if (continuous_) dirty_ = true;
  if (dirty_) update();
  const qint64 ms = fps_clock_.elapsed();
  if (ms >= 1000) {
    fps_ = 1000.0 * static_cast<double>(paints_ - paints_mark_) / static_cast<double>(ms);
    paints_mark_ = paints_;
    fps_clock_.restart();
  }
}

void SceneView::setFrame(FramePtr f) {
  if (f) adopt(std::move(f));
}

void SceneView::adopt(FramePtr f) {
  const bool new_scene = !frame_ || f->scene_serial != frame_->scene_serial;
  const bool went_back = frame_ && f->step < frame_->step;  // a reset: the path restarts
  frame_ = std::move(f);
  ++frames_shown_;
  if (new_scene) {
    ov_ = Overlay{};
    fitted_ = false;
  }
  if (!fitted_ && width() > 1) {
    fit();
    fitted_ = true;
  }
  if (ov_.tracked >= 0) {
    const int k = frame_->index_of(ov_.tracked);
    if (k >= 0) {
      const dem::Vec2 q{frame_->x[k], frame_->y[k]};
      if (went_back) ov_.path.clear();
      if (ov_.path.empty() || !(ov_.path.back() == q)) ov_.path.push_back(q);
      if (ov_.path.size() > 20000) {  // keep every other point: bounded, whole path still shown
        std::size_t w = 0;
        for (std::size_t r = 0; r < ov_.path.size(); r += 2) ov_.path[w++] = ov_.path[r];
        ov_.path.resize(w);
      }
    }
  }
  dirty_ = true;
  emit frameArrived(frame_);
}

void SceneView::setCamera(const Camera& c) {
  cam_ = c;
  cam_.width = std::max(1, width()), cam_.height = std::max(1, height());
  fitted_ = true;
  stale();
}

void SceneView::setOptions(const DrawOptions& o) {
  opt_ = o;
  stale();
}

void SceneView::setTracked(int id) {
  ov_.tracked = id;
  ov_.path.clear();
  if (frame_ && id >= 0) {
    const int k = frame_->index_of(id);
    if (k >= 0) ov_.path.push_back({frame_->x[k], frame_->y[k]});
  }
  stale();
}

void SceneView::setHighlighted(int id) {
  ov_.highlighted = id;
  stale();
}

void SceneView::clearSelection() {
  ov_.selected_block = ov_.selected_wall = -1;
  emit selectionChanged(-1, -1);
  stale();
}

void SceneView::setInput(ViewInput* in) {
  input_ = in;
  dragging_ = false;
  update();
}

void SceneView::fit() {
  if (frame_) cam_.fit(frame_->bounds);
  stale();
}

QImage SceneView::renderImage() const {
  QImage img(cam_.width, cam_.height, QImage::Format_RGB32);
  if (frame_)
    render_image(img, *frame_, cam_, opt_, ov_);
  else
    img.fill(kBackground);
  return img;
}

void SceneView::paintEvent(QPaintEvent*) {
  if (buffer_.size() != size()) {
    buffer_ = QImage(size(), QImage::Format_RGB32);
    dirty_ = true;
  }
  if (dirty_) {
    const auto t0 = std::chrono::steady_clock::now();
    if (frame_) {
      render_image(buffer_, *frame_, cam_, opt_, ov_);
    } else {
      buffer_.fill(kBackground);
      QPainter p(&buffer_);
      p.setPen(QColor(90, 90, 90));
      p.drawText(buffer_.rect(), Qt::AlignCenter, tr("Open a scene: File > Open (Ctrl+O)"));
    }
    render_ms_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    render_total_ms_ += render_ms_;
    dirty_ = false;
    ++paints_;
  }
  QPainter p(this);
  p.drawImage(0, 0, buffer_);
  if (input_) {
    p.setRenderHint(QPainter::Antialiasing);
    input_->viewPaint(p, cam_);
  }
}

void SceneView::resizeEvent(QResizeEvent*) {
  // Keep the world point at the centre where it is.
  cam_.width = std::max(1, width()), cam_.height = std::max(1, height());
  if (frame_ && !fitted_) {
    fit();
    fitted_ = true;
  }
  dirty_ = true;
}

void SceneView::mousePressEvent(QMouseEvent* e) {
  if (input_ && e->button() != Qt::MiddleButton && input_->viewMouse(e)) return;
  if (e->button() != Qt::LeftButton && e->button() != Qt::MiddleButton) return;
  press_pos_ = last_pos_ = e->position();
  dragging_ = true;
  moved_ = false;
  setCursor(Qt::ClosedHandCursor);
}

void SceneView::mouseMoveEvent(QMouseEvent* e) {
  const dem::Vec2 w = cam_.to_world(e->position());
  emit cursorMoved(w.x, w.y);
  if (!dragging_) {
    if (input_) input_->viewMouse(e);
    return;
  }
  const QPointF d = e->position() - last_pos_;
  last_pos_ = e->position();
  if (!moved_ && (e->position() - press_pos_).manhattanLength() < 4) return;
  moved_ = true;
  cam_.pan(d);
  stale();
}

void SceneView::mouseReleaseEvent(QMouseEvent* e) {
  if (input_ && !dragging_ && input_->viewMouse(e)) return;
  if ((e->button() != Qt::LeftButton && e->button() != Qt::MiddleButton) || !dragging_) return;
  dragging_ = false;
  unsetCursor();
  if (moved_) {
    const QPointF d = e->position() - last_pos_;
    cam_.pan(d);
    stale();
    return;
  }
  if (!frame_ || input_) return;
  // A click: a block is tracked (and selected), a wall is selected; empty space clears.
  const dem::Vec2 w = cam_.to_world(e->position());
  const int b = pick_block(*frame_, w, pickTolerance());
  const int wall = b < 0 ? pick_wall(*frame_, w, pickTolerance()) : -1;
  ov_.selected_block = b;
  ov_.selected_wall = wall;
  if (b >= 0) {
    setTracked(b);
    emit trackRequested(b);
  }
  emit selectionChanged(b, wall);
  stale();
}

void SceneView::mouseDoubleClickEvent(QMouseEvent* e) {
  if (input_ && input_->viewMouse(e)) return;
  // On empty space: fit the scene (on a block the first click already tracked it).
  if (e->button() == Qt::LeftButton &&
      (!frame_ || pick_block(*frame_, cam_.to_world(e->position()), pickTolerance()) < 0))
    fit();
}

void SceneView::wheelEvent(QWheelEvent* e) {
  const double steps = e->angleDelta().y() != 0 ? e->angleDelta().y() : e->pixelDelta().y();
  if (steps == 0) return;
  cam_.zoom_at(e->position(), std::pow(1.0015, steps));
  stale();
  e->accept();
}

void SceneView::keyPressEvent(QKeyEvent* e) {
  if (input_ && input_->viewKey(e)) return;
  switch (e->key()) {
    case Qt::Key_F:
      fit();
      return;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      cam_.zoom_at(QPointF(width() / 2.0, height() / 2.0), 1.25);
      stale();
      return;
    case Qt::Key_Minus:
      cam_.zoom_at(QPointF(width() / 2.0, height() / 2.0), 0.8);
      stale();
      return;
    case Qt::Key_Escape:
      clearSelection();
      return;
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
      if (ov_.selected_block >= 0)
        emit deleteBlockRequested(ov_.selected_block);
      else if (ov_.selected_wall >= 0)
        emit deleteWallRequested(ov_.selected_wall);
      clearSelection();
      return;
    default:
      QWidget::keyPressEvent(e);
  }
}

void SceneView::contextMenuEvent(QContextMenuEvent* e) {
  QMenu menu(this);
  if (frame_ && !input_) {  // the run's blocks and walls (while editing, the editor's keys act)
    const dem::Vec2 w = cam_.to_world(e->pos());
    const int b = pick_block(*frame_, w, pickTolerance());
    const int wall = b < 0 ? pick_wall(*frame_, w, pickTolerance()) : -1;
    if (b >= 0) {
      menu.addAction(tr("Track block %1").arg(b), this, [this, b] {
        setTracked(b);
        emit trackRequested(b);
      });
      menu.addAction(tr("Delete block %1").arg(b), this,
                     [this, b] { emit deleteBlockRequested(b); });
    }
    if (wall >= 0)
      menu.addAction(tr("Delete wall %1").arg(wall), this,
                     [this, wall] { emit deleteWallRequested(wall); });
    if (ov_.tracked >= 0)
      menu.addAction(tr("Stop tracking"), this, [this] {
        setTracked(-1);
        emit trackRequested(-1);
      });
    menu.addSeparator();
  }
  menu.addAction(tr("Fit to view"), this, &SceneView::fit);
  menu.exec(e->globalPos());
}

}  // namespace sand::gui
