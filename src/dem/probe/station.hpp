// Station: flow depth, velocity profile and the mass passing a line across the bed.
// Rationale: a pure measurement of the current state (measure_station) plus a small crossing
// memory (StationCrossings) updated at each sample: a block whose centre goes from the upstream
// to the downstream side of the line, crossing it between `from` and `to`, counts +1 (-1 the
// other way), with its area (m^2: its cross-section, the 2D "volume") and mass. Between two
// samples a block is taken to move straight, so the sample interval must be short against the
// time a block takes to cross its own size (it is: ~2 ms by default).
#pragma once
#include <cstdint>
#include <vector>

#include "probe/probe_spec.hpp"

namespace dem {

struct World;

struct StationLayer {
  double z_lo = 0.0, z_hi = 0.0;  // m, along the bed normal from `from`
  int count = 0;                  // block centres in the layer (and the window)
  double mass = 0.0;              // kg
  double u = 0.0, v = 0.0;        // m/s, mass-weighted mean velocity along the flow / the normal
};

struct StationSample {
  double time = 0.0;                 // s
  double depth = 0.0;                // m, top of the material above the bed, along the normal
  int count = 0;                     // blocks in the window
  double u = 0.0;                    // m/s, mass-weighted mean velocity along the flow
  double passed_count = 0.0;         // net signed crossings since the start
  double passed_area = 0.0;          // m^2
  double passed_mass = 0.0;          // kg
  std::vector<StationLayer> layers;  // velocity profile, from the bed up
};

// The station's frame, resolved against the scene (defaults from the mean radius).
struct StationFrame {
  Vec2 a, n, t;         // bed point, unit bed normal, unit flow direction
  double length = 0.0;  // m, |to - from|
  double width = 0.0;   // m
  double layer = 0.0;   // m
};

StationFrame station_frame(const StationSpec& s, double mean_radius);
// Depth, count, mean velocity and profile now (the passed_* fields are left at zero).
StationSample measure_station(const World& w, const StationFrame& f);
// Area (m^2) of block index k: its cross-section (mass / (density * thickness)).
double block_area(const World& w, std::size_t k);

class StationCrossings {
 public:
  // Records where every block is; counts the crossings since the last call.
  void update(const World& w, const StationFrame& f);
  double count = 0.0, area = 0.0, mass = 0.0;

 private:
  std::vector<double> d_, s_;       // by block id: distance along t and along n last time
  std::vector<std::uint8_t> seen_;  // by block id: recorded at the last update
};

}  // namespace dem
