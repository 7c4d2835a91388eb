// The select tool (click, shift-click, rubber band; drag the selection to move it; drag a
// selected wall's handle: its end points, control points, an arc's centre and ends) and the
// rotate tool (drag around the selection's centre; polygons and walls turn, discs orbit).
#pragma once
#include <optional>

#include "tool.hpp"

namespace sand::gui {

// A selected wall's draggable points.
std::vector<dem::Vec2> wall_handles(const dem::WallSpec& w);
dem::WallSpec with_handle_moved(const dem::WallSpec& w, int handle, dem::Vec2 p);

class SelectTool : public AbstractTool {
 public:
  explicit SelectTool(ToolContext ctx);
  void press(const ToolEvent&) override;
  void move(const ToolEvent&) override;
  void release(const ToolEvent&) override;
  void paint(QPainter&, const Camera&) override;
  void deactivate() override;
  QString hint() const override;

 private:
  enum class Mode { None, Band, Move, Handle } mode_ = Mode::None;
  dem::Vec2 start_, start_raw_, now_raw_;
  int drag_ = 0;
  dem::Scene origin_;  // the scene when the drag began
  int handle_wall_ = -1, handle_ = -1;
  bool moved_ = false;
};

class RotateTool : public AbstractTool {
 public:
  explicit RotateTool(ToolContext ctx);
  void press(const ToolEvent&) override;
  void move(const ToolEvent&) override;
  void release(const ToolEvent&) override;
  void paint(QPainter&, const Camera&) override;
  QString hint() const override;

 private:
  std::optional<dem::Vec2> pivot_;
  double a0_ = 0.0, angle_ = 0.0;
  int drag_ = 0;
  dem::Scene origin_;
};

// The centre of the selection's bounding box (m).
dem::Vec2 selection_centre(const SceneDocument& doc);

}  // namespace sand::gui
