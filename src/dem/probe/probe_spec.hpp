// ProbeSpecs: the measurements a scene asks for (stations, tracked blocks, front, segregation).
// Rationale: plain data in the Scene, like its walls and blocks; dem::Simulation adds a probe
// stage to the step only when a scene declares at least one probe, and that stage samples
// every `every` steps, so a scene without probes pays nothing. Units are SI.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/vec2.hpp"

namespace dem {

// A line across the bed: `from` on the bed, `to` above it. The bed normal n points from `from`
// to `to`; downstream is n turned clockwise by 90 degrees (for a vertical station drawn bottom
// to top, +x). Blocks whose centres lie within `width`/2 of the line (along the flow) are
// measured; layers parallel to the bed are `layer` thick.
struct StationSpec {
  std::string name;
  Vec2 from, to;        // m
  double width = 0.0;   // m, window across the line; <= 0: 4 mean radii
  double layer = 0.0;   // m, layer thickness of the velocity profile; <= 0: one mean diameter
  int source_line = 0;  // script line (for error messages)
};

// Front, run-out and deposit along a straight direction.
struct FrontSpec {
  Vec2 origin;               // m, positions are measured from here along `direction`
  Vec2 direction{1.0, 0.0};  // the flow direction (normalised when the simulation is built)
  double percentile = 0.95;  // the percentile front: this fraction of the blocks is behind it
  double bin = 0.0;          // m, deposit bins along the direction; <= 0: 4 mean radii
  double gap = 0.1;          // joined: touching, or a gap below gap * the smaller radius
};

// Large versus small blocks and stratigraphy bands (by initial height).
struct SegregationSpec {
  double split = 0.0;  // m, blocks with radius > split are "large"; <= 0: mid-way (r_min + r_max)/2
  int bands = 8;       // bands by initial height y0 (the workbench's stratigraphy colours)
};

struct ProbeSpecs {
  std::vector<StationSpec> stations;
  std::vector<int> tracked;  // block ids
  bool front = false;
  FrontSpec front_spec;
  bool segregation = false;
  SegregationSpec segregation_spec;
  int every = 0;  // steps between samples; 0: about every 2 ms of simulated time
  bool any() const { return !stations.empty() || !tracked.empty() || front || segregation; }
};

}  // namespace dem
