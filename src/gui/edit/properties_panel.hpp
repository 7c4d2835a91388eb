// PropertiesPanel: the selected block or wall as editable fields (position, radius, material,
// velocity, spin; a wall's points or control points, arc geometry, spline ends and
// max_curvature with the live piece count, wall velocity and remove_at). An edit is checked by
// the engine's own validation and pushed as one undo command; a bad value is named in red.
#pragma once
#include <QWidget>
#include <functional>
#include <vector>

#include "scene_document.hpp"

class QFormLayout;
class QLabel;

namespace sand::gui {

class Editor;

class PropertiesPanel : public QWidget {
  Q_OBJECT
 public:
  PropertiesPanel(SceneDocument* doc, Editor* editor, QWidget* parent = nullptr);
  // For tests: the editable field labelled `label` (a QLineEdit, QComboBox, QCheckBox or
  // QPlainTextEdit), or nullptr.
  QWidget* field(const QString& label) const;
  QString error() const;

 private:
  void rebuild();  // the selection changed
  void update();   // the scene changed: the fields show its values
  void addBlockFields(int i);
  void addWallFields(int i);
  void commitBlock(int i, const std::function<bool(dem::BlockSpec&)>& change, const QString& what);
  void commitWall(int i, const std::function<bool(dem::WallSpec&)>& change, const QString& what);
  QWidget* addLine(const QString& label, std::function<QString()> get,
                   std::function<void(const QString&)> set);

  SceneDocument* doc_;
  Editor* editor_;
  QFormLayout* form_;
  QLabel* title_;
  QLabel* error_;
  QLabel* pieces_ = nullptr;
  std::vector<std::function<void()>> updaters_;
  std::vector<std::pair<QString, QWidget*>> fields_;
  bool updating_ = false;
};

// Text of a double that reads back exactly (the writer's shortest form).
QString exact(double v);
// Reads a number ("" is not one); false if it is not one.
bool parse_number(const QString& s, double& out);

}  // namespace sand::gui
