// ProbeValues: the probes' current values, copied into a frame for the workbench's probe dock.
// Rationale: the GUI never reads the engine; the worker copies the latest sample of every
// declared probe (a few small structs) into each published frame, and the dock keeps its own
// history from the frames, as the energy chart does. The front is measured for every scene
// (declared or not, along +x by default): it costs one pass over the blocks and contacts.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "probe/probe_set.hpp"

namespace dem {
class Simulation;
}

namespace sand::gui {

struct ProbeValues {
  std::vector<std::string> station_names;
  std::vector<dem::StationSample> stations;  // the latest sample of each station
  dem::FrontSample front;
  double front_percentile = 0.95;
  std::vector<int> track_ids;
  std::vector<dem::TrackSample> tracks;  // the latest sample of each tracked block
  std::vector<bool> track_present;
};

std::shared_ptr<const ProbeValues> capture_probes(const dem::Simulation& sim);

}  // namespace sand::gui
