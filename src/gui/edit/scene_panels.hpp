// The scene's materials (a table: one row per material, a column per property, Add) and its
// settings (gravity, dt or dt_safety, damping kind and parameter, search method, thickness).
// Each edit is validated by the engine's own rules and pushed as one undo command; the
// effects a scene enables follow from its content (SCENE-API.md) and are listed, not set.
#pragma once
#include <QWidget>

#include "scene_document.hpp"

class QTableWidget;
class QLabel;
class QLineEdit;
class QComboBox;

namespace sand::gui {

class MaterialsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit MaterialsPanel(SceneDocument* doc, QWidget* parent = nullptr);
  QTableWidget* table() const { return table_; }
  QString error() const;

 private:
  void refresh();
  void cellEdited(int row, int column);
  SceneDocument* doc_;
  QTableWidget* table_;
  QLabel* error_;
  bool updating_ = false;
};

class SettingsPanel : public QWidget {
  Q_OBJECT
 public:
  explicit SettingsPanel(SceneDocument* doc, QWidget* parent = nullptr);
  QLineEdit* gx() const { return gx_; }
  QLineEdit* dt() const { return dt_; }
  QComboBox* damping() const { return damping_; }
  QLineEdit* dampingValue() const { return damping_value_; }
  QComboBox* search() const { return search_; }
  QString error() const;

 private:
  void refresh();
  void commit();
  SceneDocument* doc_;
  QLineEdit *gx_, *gy_, *dt_, *dt_safety_, *thickness_, *damping_value_;
  QComboBox *damping_, *search_;
  QLabel *effects_, *error_;
  bool updating_ = false;
};

}  // namespace sand::gui
