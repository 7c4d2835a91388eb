// sand-run --plots: PNG charts of a run's probes, and the charts scripts ask for (sand.plot).
// Rationale: Qt-free interface; plots_qt.cpp draws with src/plot (offscreen Qt) when sand-run
// is built with Qt, plots_none.cpp says clearly that this build cannot.
#pragma once
#include <string>
#include <vector>

#include "script_runner.hpp"

namespace dem {
class Simulation;
}

namespace sand::cli {

bool plots_available();
// PNG plots of `sim`'s probes into `dir`; returns the paths written. Throws std::runtime_error.
std::vector<std::string> write_probe_plots(const dem::Simulation& sim, const std::string& dir);
// Draws a script's sand.plot request. Throws std::runtime_error.
void draw_plot(const lua::PlotRequest& req);

}  // namespace sand::cli
