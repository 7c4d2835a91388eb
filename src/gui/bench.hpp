// The view benchmark (`sand --bench-view N`) and the debris-flow-like scene it runs.
// Rationale: the speed targets (40,000 discs at >= 30 fps, 100,000 at >= 20 fps, input
// within 50 ms) are measured by the program itself, in a real window, while the engine runs:
// the view repaints on every timer tick (as while panning), a wheel event is posted every
// 100 ms from another thread and the time until the view receives it is the input latency.
#pragma once
#include <memory>

#include "draw_options.hpp"
#include "model/scene.hpp"

namespace sand::gui {

// N discs (radius ~5 mm, +-20 %) in a reservoir on top of a 30 degree slope with a flat run-out;
// the reservoir's gate (wall 1) opens by itself at t = gate_time (s); < 0: never.
std::shared_ptr<dem::Scene> debris_scene(int discs, double gate_time = 0.02);

struct BenchOptions {
  int discs = 40000;
  double seconds = 10.0;  // of measurement, after the first frame
  bool bare = false;      // the view alone at 1280x900 (else the whole main window)
  int threads = 1;        // engine threads
  DrawOptions draw;       // what is drawn
  bool quit = true;       // quit after `seconds` (else keep the window for a screenshot)
  bool zoom = false;      // fit the view to the discs (a few pixels each), not the whole scene
};

// Runs the benchmark in the current QApplication; prints per-second and summary lines.
int run_view_benchmark(const BenchOptions& opt);

}  // namespace sand::gui
