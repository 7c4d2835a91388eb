// ProbeDock: the workbench's live plot of one chosen probe (Qt Charts): front position versus
// time, a station's flow depth versus time or its current velocity profile, and the paths of
// tracked blocks (the scene's scene:track blocks and the block clicked in the view).
// Rationale: the dock keeps its own bounded history from the frames (the GUI never reads the
// engine) and draws with plot::make_line_chart, the builder sand-run --plots uses, so the
// workbench and the PNG files show the same pictures. A new scene or a reset clears it.
#pragma once
#include <QWidget>
#include <map>
#include <memory>
#include <vector>

#include "frame.hpp"
#include "plot/line_chart.hpp"
#include "probe/station.hpp"

class QComboBox;
class QChartView;

namespace sand::gui {

class ProbeDock : public QWidget {
  Q_OBJECT
 public:
  explicit ProbeDock(QWidget* parent = nullptr);
  // Takes a frame's probe values into the history (every frame); `tracked`: the clicked block.
  void addFrame(const Frame& f, int tracked);
  // Redraws the chosen chart (call at the panel refresh rate).
  void refresh();
  QStringList choices() const;  // for tests
  void choose(int index);
  const plot::ChartSpec& spec() const { return spec_; }

 private:
  void rebuildChoices(const Frame& f);
  plot::ChartSpec build() const;

  struct Choice {
    int kind = 0;  // 0: front, 1: station depth, 2: station profile, 3: tracked paths
    int station = -1;
  };
  QComboBox* choice_;
  QChartView* view_;
  std::vector<Choice> choices_;
  plot::ChartSpec spec_;
  int built_for_ = -1;  // the choice the chart was built for
  std::size_t built_curves_ = 0;
  bool dirty_ = false;
  std::uint64_t scene_serial_ = ~0ull;
  double last_time_ = -1.0;
  // History, thinned to at most kMax points per curve.
  static constexpr int kMax = 2000;
  QList<QPointF> main_front_, pct_front_;
  std::vector<std::string> station_names_;
  std::vector<QList<QPointF>> depth_;
  std::vector<dem::StationSample> latest_station_;
  std::map<int, QList<QPointF>> paths_;  // by block id
  double front_percentile_ = 0.95;
};

}  // namespace sand::gui
