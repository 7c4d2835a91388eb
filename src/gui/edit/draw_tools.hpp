// The drawing tools: disc (click the centre, drag the radius), polygon (click vertices),
// segment (drag), polyline (click points; click the first again to close), arc (centre, then
// the start point (radius), then the end: counter-clockwise), spline wall (click control points;
// the LWall pieces that the engine will use are drawn live with their count). Double-click or
// Enter finishes a multi-point shape, Backspace drops the last point, Escape cancels.
#pragma once
#include <optional>
#include <vector>

#include "tool.hpp"

namespace sand::gui {

// Options of new walls and blocks (material, spline ends), set from the tool bar.
struct DrawDefaults {
  int material = 0;
  double disc_radius = 0.01;  // m, a click without a drag
  dem::SplineBoundary boundary;
  double max_curvature = 0.25;
};

class DiscTool : public AbstractTool {
 public:
  DiscTool(ToolContext ctx, DrawDefaults* d);
  void press(const ToolEvent&) override;
  void move(const ToolEvent&) override;
  void release(const ToolEvent&) override;
  void paint(QPainter&, const Camera&) override;
  void deactivate() override { centre_.reset(); }
  QString hint() const override;

 private:
  DrawDefaults* d_;  // a drawn radius becomes the default
  std::optional<dem::Vec2> centre_;
  double radius_ = 0.0;
};

class SegmentTool : public AbstractTool {
 public:
  SegmentTool(ToolContext ctx, const DrawDefaults* d);
  void press(const ToolEvent&) override;
  void move(const ToolEvent&) override;
  void release(const ToolEvent&) override;
  void paint(QPainter&, const Camera&) override;
  void deactivate() override { a_.reset(); }
  QString hint() const override;

 private:
  const DrawDefaults* d_;
  std::optional<dem::Vec2> a_;
  dem::Vec2 b_;
};

// Polygon blocks, polylines and splines: a list of clicked points.
class PointsTool : public AbstractTool {
 public:
  enum class Shape { Polygon, Polyline, Spline };
  PointsTool(ToolContext ctx, const DrawDefaults* d, Shape shape);
  void press(const ToolEvent&) override;
  void move(const ToolEvent&) override;
  void doubleClick(const ToolEvent&) override;
  bool key(QKeyEvent*) override;
  void paint(QPainter&, const Camera&) override;
  void deactivate() override { points_.clear(); }
  QString hint() const override;
  // The spline being placed (the cursor as its next point) as the engine would cut it: its
  // drawn line (pieces + 1 points).
  std::vector<dem::Vec2> previewLine() const;
  int pointCount() const { return static_cast<int>(points_.size()); }
  bool finish(bool closed = false);  // false: not enough points or not a valid shape

 private:
  std::vector<dem::Vec2> withCursor() const;
  const DrawDefaults* d_;
  Shape shape_;
  std::vector<dem::Vec2> points_;
  dem::Vec2 cursor_;
};

class ArcTool : public AbstractTool {
 public:
  ArcTool(ToolContext ctx, const DrawDefaults* d);
  void press(const ToolEvent&) override;
  void move(const ToolEvent&) override;
  bool key(QKeyEvent*) override;
  void paint(QPainter&, const Camera&) override;
  void deactivate() override { clicks_.clear(); }
  QString hint() const override;

 private:
  std::optional<dem::WallSpec> preview() const;
  const DrawDefaults* d_;
  std::vector<dem::Vec2> clicks_;  // centre, start
  dem::Vec2 cursor_;
};

}  // namespace sand::gui
