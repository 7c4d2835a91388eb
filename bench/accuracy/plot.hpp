// PNG charts of the accuracy-cost study (Qt Charts, offscreen, through src/plot's save_chart).
#pragma once
#include <string>
#include <vector>

namespace acc {

struct Series {
  std::string name;
  std::vector<double> x, y;
};

struct ChartSpec {
  std::string title, x_label, y_label;
  bool log_x = true, log_y = true;
};

// Writes a line chart with markers; points that a log axis cannot show (<= 0) are left out.
// Creates an offscreen QApplication if the program has none.
bool save_chart_png(const std::string& path, const ChartSpec& spec,
                    const std::vector<Series>& series);

}  // namespace acc
