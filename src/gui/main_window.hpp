// MainWindow: the workbench's window: the live view in the middle, the run panel, display
// switches and the energy plot in docks, Run/Pause/Step/Reset, open/recent files, export.
// Rationale (Tiled's split): the window only wires widgets to the Session; every change to
// the run is a command sent to the worker, every picture comes from a frame. Layout, recent
// files and display switches persist in QSettings.
#pragma once
#include <QMainWindow>
#include <memory>

#include "frame.hpp"
#include "plot/energy_history.hpp"
#include "worker.hpp"

class QAction;
class QLabel;
class QMenu;
class QTimer;

namespace sand::plot {
class EnergyChart;
}

namespace sand::gui {

class Session;
class SceneView;
class InfoPanel;
class DisplayPanel;
class EditorUi;
class ProbeDock;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(WorkerOptions opt = {}, QWidget* parent = nullptr);
  ~MainWindow() override;

  void openFile(const QString& path);
  void openScene(std::shared_ptr<const dem::Scene> scene, const QString& title);
  Session* session() const { return session_; }
  SceneView* view() const { return view_; }
  InfoPanel* infoPanel() const { return info_; }
  EditorUi* editor() const { return editor_; }  // nullptr without Lua

 protected:
  void closeEvent(QCloseEvent* e) override;

 private:
  void createActions();
  void createDocks();
  void readSettings();
  void writeSettings() const;
  void addRecent(const QString& path);
  void rebuildRecentMenu();
  void onFrame(const FramePtr& f);
  void refreshPanels();
  void onRunning(bool running);
  void onUnstable(const QString& message, int block, quint64 step);
  void warn(const QString& message);
  void chooseFile();
  void exportView(bool svg);
  void exportPlot();
  void deleteSelected();

  Session* session_;
  SceneView* view_;
  EditorUi* editor_ = nullptr;
  InfoPanel* info_ = nullptr;
  DisplayPanel* display_ = nullptr;
  sand::plot::EnergyChart* chart_ = nullptr;
  class QDockWidget* plot_dock_ = nullptr;
  // <= 1000 points: a QtCharts update costs ~15 ms per 1000 points on the GUI thread.
  sand::plot::EnergyHistory history_{1000};
  bool history_dirty_ = false;
  int chart_tick_ = 0;
  FramePtr shown_;  // the newest frame the view took
  std::uint64_t panel_serial_ = 0;
  int tracked_ = -1;
  ProbeDock* probes_ = nullptr;  // the probe plot dock (probe_dock.hpp)
  int selected_block_ = -1, selected_wall_ = -1;
  QString pending_path_;  // the file being opened (added to recent files once it opens)
  QTimer* panel_timer_;
  QMenu* recent_menu_ = nullptr;
  QAction *run_ = nullptr, *pause_ = nullptr, *step_ = nullptr, *advance_ = nullptr,
          *reset_ = nullptr;
  QAction* delete_ = nullptr;
  QLabel *state_label_, *time_label_, *rate_label_, *fps_label_, *cursor_label_;
};

}  // namespace sand::gui
