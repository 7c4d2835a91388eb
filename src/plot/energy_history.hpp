// EnergyHistory: a bounded time series of the energy accounts of a run.
// Rationale: a run can last millions of steps; the chart needs a few thousand points. When the
// history is full it drops every other sample and keeps one in two of the later ones, so the
// whole run stays visible at an even resolution with memory bounded. Plain data, no Qt, no dem:
// sand-run and the workbench both fill it.
#pragma once
#include <cstddef>
#include <vector>

namespace sand::plot {

struct EnergySample {
  double time = 0.0;           // s
  double kinetic = 0.0;        // J
  double potential = 0.0;      // J
  double strain = 0.0;         // J
  double dissipated = 0.0;     // J
  double boundary_work = 0.0;  // J
  double removed = 0.0;        // J
  double total() const {
    return kinetic + potential + strain + dissipated - boundary_work + removed;
  }
};

class EnergyHistory {
 public:
  explicit EnergyHistory(std::size_t max_points = 4000);
  // Appends a sample; a sample earlier than the last one starts a new history (a reset run).
  void add(const EnergySample& s);
  void clear();
  const std::vector<EnergySample>& samples() const { return samples_; }
  bool empty() const { return samples_.empty(); }
  std::size_t max_points() const { return max_points_; }

 private:
  std::vector<EnergySample> samples_;
  std::size_t max_points_;
  std::size_t stride_ = 1;   // keep one sample in `stride_`
  std::size_t skipped_ = 0;  // samples skipped since the last kept one
};

}  // namespace sand::plot
