// InfoPanel: what the run is doing and what it costs: simulated time, step, dt and its ratio to
// the critical step, steps per second, contacts, energies, the share of each stage category of
// the step (dem::Simulation::profile()) and of frame publishing, and the tracked block.
#pragma once
#include <QWidget>
#include <map>

#include "frame.hpp"

class QFormLayout;
class QLabel;
class QProgressBar;
class QVBoxLayout;

namespace sand::gui {

class InfoPanel : public QWidget {
  Q_OBJECT
 public:
  explicit InfoPanel(QWidget* parent = nullptr);
  void showFrame(const Frame& f, int tracked_id);
  void showUnstable(const QString& message);  // a red banner until cleared
  void clearUnstable();
  QString text() const;  // all values as plain text (tests, copy)

 private:
  QLabel* add(const QString& name);
  QLabel* banner_;
  QLabel *time_, *step_, *dt_, *ratio_, *rate_, *blocks_, *contacts_, *overlap_;
  QLabel *kinetic_, *potential_, *strain_, *dissipated_, *balance_;
  QLabel *track_id_, *track_pos_, *track_vel_;
  std::map<QString, QProgressBar*> bars_;
  QVBoxLayout* cost_;
  QLabel* accuracy_;  // expected cost and error per accuracy knob (read-only)
  QString accuracy_text_;
  QFormLayout* form_;
  double potential0_ = 0.0, total0_ = 0.0;
  std::uint64_t scene_ = ~0ull;
};

}  // namespace sand::gui
