// DisplayPanel: the switches of what is drawn (DrawOptions) and the display interval K.
#pragma once
#include <QWidget>

#include "draw_options.hpp"

class QCheckBox;
class QComboBox;
class QSpinBox;

namespace sand::gui {

class DisplayPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DisplayPanel(QWidget* parent = nullptr);
  void setOptions(const DrawOptions& o);  // without emitting
  DrawOptions options() const;
  void setInterval(int k);
  int interval() const;

 signals:
  void optionsChanged(const sand::gui::DrawOptions& o);
  void intervalChanged(int k);

 private:
  QCheckBox* box(const QString& text);
  QCheckBox *walls_, *blocks_, *orientation_, *links_, *chains_, *velocities_, *displacements_,
      *resultants_, *legend_;
  QComboBox* colour_;
  QSpinBox* bands_;
  QSpinBox* interval_;
  bool quiet_ = false;
};

}  // namespace sand::gui
