// Editor: the editing side of the view. It shows the document's scene in the SceneView (as a
// frame made from the scene), owns the tools and routes the view's input to the current one
// (with snapping), and paints the selection, handles, spline pieces and the tool's preview.
// Rationale: the view stays a viewer; the window switches between the run (frames from the
// worker's mailbox) and editing (frames from the document) by setting the view's input handler.
#pragma once
#include <QObject>
#include <map>
#include <memory>

#include "draw_tools.hpp"
#include "scene_view.hpp"
#include "select_tool.hpp"
#include "snapping.hpp"

namespace sand::gui {

enum class ToolId { Select, Rotate, Disc, Polygon, Segment, Polyline, Arc, Spline };

class Editor : public QObject, public ViewInput {
  Q_OBJECT
 public:
  Editor(SceneDocument* doc, SceneView* view, QObject* parent = nullptr);
  ~Editor() override;

  SceneDocument* document() const { return doc_; }
  SceneView* view() const { return view_; }
  // Editing on: the view shows the document and its input comes here. Off: the view is left to
  // the run.
  void setActive(bool on);
  bool isActive() const { return active_; }
  void setTool(ToolId id);
  ToolId toolId() const { return tool_id_; }
  AbstractTool* tool() const { return tools_.at(tool_id_).get(); }
  SnapOptions& snapOptions() { return snap_; }
  DrawDefaults& drawDefaults() { return defaults_; }
  FramePtr sceneFrame() const { return frame_; }
  void deleteSelection();
  // "LWall: N pieces, max deviation D mm" for a selected spline wall, else "".
  QString splineSummary() const;

  bool viewMouse(QMouseEvent* e) override;
  bool viewKey(QKeyEvent* e) override;
  void viewPaint(QPainter& p, const Camera& cam) override;

 signals:
  void status(const QString& message);
  void toolChanged(sand::gui::ToolId id);

 private:
  void refresh();  // the document changed: a new frame of it
  ToolEvent event(QMouseEvent* e) const;

  SceneDocument* doc_;
  SceneView* view_;
  bool active_ = false;
  std::map<ToolId, std::unique_ptr<AbstractTool>> tools_;
  ToolId tool_id_ = ToolId::Select;
  SnapOptions snap_;
  DrawDefaults defaults_;
  FramePtr frame_;
  quint64 frame_serial_ = 0;
};

}  // namespace sand::gui
