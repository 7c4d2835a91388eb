// RunOutput: what `sand-run --out DIR` writes while a simulation runs: VTK frames every K steps
// (DIR/frames/NNNNNN.vtp + walls), the DIR/series.pvd series, and DIR/stats.csv. Frames are
// numbered continuously across several runs of one simulation (self-driving scripts).
#pragma once
#include <cstdio>
#include <string>
#include <vector>

#include "io/vtk_writer.hpp"

namespace dem {
class Simulation;
namespace io {

class RunOutput {
 public:
  RunOutput(std::string dir, int every, bool frames = true);
  ~RunOutput();
  // Call after each step; writes when the step count is a multiple of `every`.
  void after_step(const Simulation& sim);
  void write_now(const Simulation& sim);  // a frame and a stats row now
  // Whether after_step writes once the run has made step `step`.
  bool writes_at(std::uint64_t step) const {
    return step % static_cast<std::uint64_t>(every_) == 0;
  }
  const std::string& dir() const { return dir_; }
  int frames() const { return frame_; }
  bool warned_overlap() const { return warned_overlap_; }

 private:
  std::string dir_;
  int every_;
  bool write_frames_;
  int frame_ = 0;
  std::uint64_t last_step_ = ~0ull;
  const Simulation* last_sim_ = nullptr;  // a script may build several simulations
  std::FILE* stats_ = nullptr;
  std::vector<SeriesEntry> series_;
  bool warned_overlap_ = false;
};

}  // namespace io
}  // namespace dem
