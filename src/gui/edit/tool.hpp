// AbstractTool: what an editing tool is (Tiled's AbstractTool). The editor hands it the view's
// mouse and key events in world coordinates (raw and snapped); a tool changes the scene only by
// pushing commands on the document's undo stack, and paints its preview on top of the view.
#pragma once
#include <QKeyEvent>
#include <QPainter>
#include <QString>
#include <functional>

#include "camera.hpp"
#include "frame.hpp"
#include "scene_document.hpp"
#include "snapping.hpp"

namespace sand::gui {

struct ToolEvent {
  dem::Vec2 world;  // m, snapped
  dem::Vec2 raw;    // m, under the cursor
  QPointF pixel;
  Qt::MouseButton button = Qt::NoButton;
  Qt::KeyboardModifiers modifiers;
};

// What a tool may use: the document, the camera, the drawn frame of the scene (for picking),
// and a way to ask for a repaint or to say something in the status bar.
struct ToolContext {
  SceneDocument* doc = nullptr;
  std::function<const Camera&()> camera;
  std::function<FramePtr()> frame;
  std::function<void()> repaint;
  std::function<void(const QString&)> status;
  double pickTolerance() const { return 5.0 / camera().scale; }  // 5 pixels, in metres
};

class AbstractTool {
 public:
  AbstractTool(QString name, ToolContext ctx) : name_(std::move(name)), ctx_(std::move(ctx)) {}
  virtual ~AbstractTool() = default;
  const QString& name() const { return name_; }

  virtual void press(const ToolEvent&) {}
  virtual void move(const ToolEvent&) {}  // with or without a button down
  virtual void release(const ToolEvent&) {}
  virtual void doubleClick(const ToolEvent&) {}
  virtual bool key(QKeyEvent*) { return false; }  // true: handled
  virtual void paint(QPainter&, const Camera&) {}
  virtual void activate() {}
  virtual void deactivate() {}                 // drops anything half drawn
  virtual QString hint() const { return {}; }  // what to do next (status bar)

 protected:
  SceneDocument* doc() const { return ctx_.doc; }
  const ToolContext& ctx() const { return ctx_; }
  void repaint() const {
    if (ctx_.repaint) ctx_.repaint();
  }
  void status(const QString& s) const {
    if (ctx_.status) ctx_.status(s);
  }

 private:
  QString name_;
  ToolContext ctx_;
};

// Pens and marks shared by tools and the editor overlay.
namespace marks {
QPen preview_pen();
QPen selection_pen();
void handle(QPainter& p, QPointF at, bool active = false);
}  // namespace marks

}  // namespace sand::gui
