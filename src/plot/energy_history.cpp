// EnergyHistory: bounded by halving (keep every other sample, then sample half as often).
#include "plot/energy_history.hpp"

#include <algorithm>

namespace sand::plot {

EnergyHistory::EnergyHistory(std::size_t max_points)
    : max_points_(std::max<std::size_t>(max_points, 4)) {}

void EnergyHistory::clear() {
  samples_.clear();
  stride_ = 1;
  skipped_ = 0;
}

void EnergyHistory::add(const EnergySample& s) {
  if (!samples_.empty() && s.time < samples_.back().time) clear();
  if (!samples_.empty() && s.time == samples_.back().time) {
    samples_.back() = s;  // the same instant seen twice (a paused run re-published)
    return;
  }
  if (!samples_.empty() && ++skipped_ < stride_) return;
  skipped_ = 0;
  samples_.push_back(s);
  if (samples_.size() >= max_points_) {
    // Keep samples 0, 2, 4, ... (the first always stays), and from now on one in 2*stride.
    std::size_t w = 0;
    for (std::size_t r = 0; r < samples_.size(); r += 2) samples_[w++] = samples_[r];
    samples_.resize(w);
    stride_ *= 2;
  }
}

}  // namespace sand::plot
