// SceneView: the live view of a run. It polls the FrameMailbox on a ~60 Hz timer, paints the
// newest frame (into a cached image, so expose events and unchanged frames cost a blit), and
// turns the mouse into pan (drag), zoom around the cursor (wheel), picking (click: track a
// block, select a wall) and a context menu (track, delete, fit).
// Rationale: painting happens only when a new frame or a view change makes the picture stale,
// at most once per timer tick, so the view runs at <= 60 fps however fast the engine steps and
// input is handled between paints (a paint of 10^5 discs takes a few ms; see --bench-view).
#pragma once
#include <QElapsedTimer>
#include <QImage>
#include <QTimer>
#include <QWidget>

#include "camera.hpp"
#include "draw_options.hpp"
#include "frame.hpp"

namespace sand::gui {

class FrameMailbox;

// Editing: an input handler set on the view gets the left button, the keys and an overlay to
// paint (the workbench's editor); the middle button always pans.
class ViewInput {
 public:
  virtual ~ViewInput() = default;
  virtual bool viewMouse(QMouseEvent* e) = 0;  // press, move, release, double-click; true: used
  virtual bool viewKey(QKeyEvent* e) = 0;
  virtual void viewPaint(QPainter& p, const Camera& cam) = 0;
};

class SceneView : public QWidget {
  Q_OBJECT
 public:
  explicit SceneView(QWidget* parent = nullptr);

  void setMailbox(FrameMailbox* box) { box_ = box; }
  void setFrame(FramePtr f);  // shows `f` now (as if it came from the mailbox)
  const FramePtr& frame() const { return frame_; }

  const Camera& camera() const { return cam_; }
  void setCamera(const Camera& c);
  const DrawOptions& options() const { return opt_; }
  void setOptions(const DrawOptions& o);
  const Overlay& overlay() const { return ov_; }
  void setTracked(int block_id);      // -1: none; the path restarts
  void setHighlighted(int block_id);  // -1: none
  void clearSelection();
  void setInput(ViewInput* in);  // nullptr: the viewer's own clicks (track, select)
  ViewInput* input() const { return input_; }

  void setContinuousRepaint(bool on) { continuous_ = on; }  // repaint every tick (benchmark)
  quint64 framesShown() const { return frames_shown_; }     // distinct frames taken
  quint64 paints() const { return paints_; }
  double fps() const { return fps_; }  // paints per second, last second
  double lastRenderMs() const { return render_ms_; }
  double totalRenderMs() const { return render_total_ms_; }  // over all paints

  // The view's picture at its current size, for export.
  QImage renderImage() const;

 public slots:
  void fit();
  void pollMailbox();

 signals:
  void frameArrived(const sand::gui::FramePtr& f);
  void trackRequested(int block_id);
  void deleteBlockRequested(int block_id);
  void deleteWallRequested(int wall_id);
  void cursorMoved(double x, double y);  // m
  void selectionChanged(int block_id, int wall_id);

 protected:
  void paintEvent(QPaintEvent*) override;
  void resizeEvent(QResizeEvent*) override;
  void mousePressEvent(QMouseEvent*) override;
  void mouseMoveEvent(QMouseEvent*) override;
  void mouseReleaseEvent(QMouseEvent*) override;
  void mouseDoubleClickEvent(QMouseEvent*) override;
  void wheelEvent(QWheelEvent*) override;
  void keyPressEvent(QKeyEvent*) override;
  void contextMenuEvent(QContextMenuEvent*) override;

 private:
  void adopt(FramePtr f);
  void stale();                                              // the picture must be redrawn
  double pickTolerance() const { return 4.0 / cam_.scale; }  // 4 pixels, in metres

  FrameMailbox* box_ = nullptr;
  ViewInput* input_ = nullptr;
  FramePtr frame_;
  Camera cam_;
  DrawOptions opt_;
  Overlay ov_;
  QImage buffer_;
  bool dirty_ = true;
  bool fitted_ = false;
  bool continuous_ = false;
  QTimer timer_;
  // Mouse drag.
  QPointF press_pos_, last_pos_;
  bool dragging_ = false, moved_ = false;
  // Rates.
  quint64 frames_shown_ = 0, paints_ = 0, paints_mark_ = 0;
  QElapsedTimer fps_clock_;
  double fps_ = 0.0, render_ms_ = 0.0, render_total_ms_ = 0.0;
};

}  // namespace sand::gui
