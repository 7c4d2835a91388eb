// sand-run built without Qt: no plots (see plots.hpp).
#include <stdexcept>

#include "plots.hpp"

namespace sand::cli {

bool plots_available() {
  return false;
}

std::vector<std::string> write_probe_plots(const dem::Simulation&, const std::string&) {
  throw std::runtime_error(
      "--plots: this sand-run was built without Qt (SAND_GUI=OFF or Qt6 Charts not "
      "found), so it cannot draw plots; the probe CSV files are written all the same");
}

void draw_plot(const lua::PlotRequest&) {
  throw std::runtime_error(
      "sand.plot: this sand-run was built without Qt, so it cannot draw plots");
}

}  // namespace sand::cli
