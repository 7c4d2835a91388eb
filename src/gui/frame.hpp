// Frame: an immutable snapshot of a run, the only thing the GUI thread ever sees of it.
// Rationale: the worker thread owns the dem::Simulation; every K steps it copies what the view
// and panels need into a Frame and publishes it as std::shared_ptr<const Frame>. The GUI reads
// frames, never the engine's arrays, so drawing can take as long as it likes without locking
// or slowing the engine, and a frame stays valid while anyone holds it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "geometry/vec2.hpp"
#include "probe/cost_estimate.hpp"
#include "probe/energy.hpp"
#include "simulation.hpp"

namespace sand::gui {

// A contact drawn as a link: from block a's centre to block b's centre, or to the wall point.
struct Link {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;  // m
  double fn = 0;                          // N, normal force
  bool wall = false;
};

struct WallLine {
  int id = -1;                    // wall id
  std::vector<dem::Vec2> points;  // m, the drawn polyline (current position)
};

// Polygon outlines by block id, relative to the centroid at angle 0 (empty for discs).
using PolygonShapes = std::vector<std::vector<dem::Vec2>>;
struct ProbeValues;  // probe_values.hpp

struct Frame {
  std::uint64_t serial = 0;        // increases with every published frame
  std::uint64_t scene_serial = 0;  // increases with every scene opened (not on reset)
  std::string title;               // the scene's name

  // The run.
  double time = 0.0;  // s
  std::uint64_t step = 0;
  double dt = 0.0;                   // s
  double critical_dt = 0.0;          // s, at build
  double current_critical_dt = 0.0;  // s, from the contacts at the last search
  double steps_per_second = 0.0;     // engine throughput (wall clock)
  double publish_seconds = 0.0;      // s, worker time spent building frames so far
  bool running = false;
  int contact_count = 0;
  double max_overlap_ratio = 0.0;
  dem::Energy energy;
  std::vector<dem::StageProfile> profile;
  dem::CostTable cost;  // expected cost and error per accuracy knob (the study)

  // Blocks, by index (ids in `id`).
  std::vector<double> x, y, angle, radius, vx, vy, x0, y0, fx, fy;
  std::vector<std::uint16_t> material;
  std::vector<std::uint8_t> kind;  // dem::BlockKind
  std::vector<std::int32_t> id;
  std::shared_ptr<const PolygonShapes> shapes;
  std::vector<std::string> material_names;

  std::vector<Link> links;
  double max_fn = 0.0;                        // N
  std::vector<WallLine> walls;                // alive walls only
  dem::Box bounds;                            // m, blocks and walls
  std::shared_ptr<const ProbeValues> probes;  // the probes now (probe_values.hpp)

  std::size_t size() const { return x.size(); }
  int index_of(int block_id) const;  // -1 if absent
};

using FramePtr = std::shared_ptr<const Frame>;

struct FrameStats {
  std::uint64_t serial = 0, scene_serial = 0;
  std::string title;
  double steps_per_second = 0.0;
  double publish_seconds = 0.0;
  bool running = false;
  std::shared_ptr<const PolygonShapes> shapes;
};

// Copies the simulation's state into a new frame.
FramePtr capture_frame(const dem::Simulation& sim, const FrameStats& stats);
// Polygon outlines as the engine holds them (empty entries for discs); null without polygons.
std::shared_ptr<const PolygonShapes> polygon_shapes(const dem::Simulation& sim);
// The same from a scene's block specs (the editor's frames, before any simulation).
std::shared_ptr<const PolygonShapes> polygon_shapes(const dem::Scene& scene);

}  // namespace sand::gui
